use glint_core::material::{Medium, ReadyMaterial};

/// Prints what `material = "..."` and `ior = "..."` accept.
pub fn run() {
    println!("Ready materials (material = \"NAME\" or preset = \"NAME\"):");
    for ready in ReadyMaterial::ALL {
        println!("  {:<10} {}", ready.name(), ready.description());
    }
    println!();
    println!("Refractive indices (ior = \"NAME\"), from the seed's table:");
    for medium in Medium::ALL {
        println!("  {:<14} {:<7} {}", medium.name(), medium.ior(), medium.description());
    }
}
