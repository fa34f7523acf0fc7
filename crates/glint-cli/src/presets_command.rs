use glint_core::material::{Medium, Metal, ReadyMaterial};
use glint_core::math::Color;
use std::fmt::Write;

/// Prints what `material = "..."`, `ior = "..."` and `metal = "..."` accept.
pub fn run() {
    print!("{}", listing());
}

/// The listing `glint presets` prints: the ready materials (marking those whose weights
/// follow Fresnel's equations), the seed's table of indices, and the measured metals.
fn listing() -> String {
    let mut text = String::new();
    // Writing to a String cannot fail; `let _ =` keeps the command free of panics.
    let _ = write_listing(&mut text);
    text
}

fn write_listing(text: &mut String) -> std::fmt::Result {
    writeln!(text, "Ready materials (material = \"NAME\" or preset = \"NAME\"):")?;
    for ready in ReadyMaterial::ALL {
        // `Fresnel`: the reflected and refracted weights follow the Fresnel equations (a
        // dielectric's, or a conductor's for the metals) instead of the seed's fixed ones.
        let weights = if ready.uses_fresnel() { "Fresnel" } else { "" };
        writeln!(text, "  {:<10} {:<8} {}", ready.name(), weights, ready.description())?;
    }
    writeln!(text, "  (Fresnel: reflects more at grazing angles, by Fresnel's equations; the others")?;
    writeln!(text, "  keep fixed reflected and refracted weights, as the seed's model has them)")?;
    writeln!(text)?;
    writeln!(text, "Refractive indices (ior = \"NAME\"), from the seed's table:")?;
    for medium in Medium::ALL {
        writeln!(text, "  {:<14} {:<7} {}", medium.name(), medium.ior(), medium.description())?;
    }
    writeln!(text)?;
    writeln!(text, "Metals (metal = \"NAME\"): complex refractive index n + ik at 630, 532 and 465 nm")?;
    writeln!(text, "  {:<10} {:<20} {:<20} measured by", "", "n (red green blue)", "k (red green blue)")?;
    for metal in Metal::ALL {
        let (n, k) = metal.complex_ior();
        writeln!(text, "  {:<10} {:<20} {:<20} {}", metal.name(), channels(n), channels(k), metal.source())?;
    }
    writeln!(text, "  (each is also a ready material, a polished metal, except chrome: the ready")?;
    writeln!(text, "  `chrome` keeps its seed-style look, and measured chromium is metal = \"chrome\")")?;
    Ok(())
}

/// A colour's three channels to three decimals, as the metals' tables give them.
fn channels(color: Color) -> String {
    let [red, green, blue] = color.to_array();
    format!("{red:.3} {green:.3} {blue:.3}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line_of<'a>(text: &'a str, start: &str) -> &'a str {
        text.lines().find(|line| line.trim_start().starts_with(start)).unwrap_or("")
    }

    #[test]
    fn marks_the_ready_materials_that_use_fresnel() {
        let text = listing();
        for name in ["glass ", "water ", "diamond ", "gold ", "titanium "] {
            assert!(line_of(&text, name).contains("Fresnel"), "{name}: {}", line_of(&text, name));
        }
        for name in ["mirror ", "chrome ", "plastic ", "matte "] {
            let line = line_of(&text, name);
            assert!(!line.contains("Fresnel"), "{name}: {line}");
        }
    }

    #[test]
    fn lists_every_metal_with_its_index_and_source() {
        let text = listing();
        let metals = text.split("Metals (").nth(1).unwrap_or("");
        for metal in Metal::ALL {
            let line = line_of(metals, &format!("{} ", metal.name()));
            assert!(line.contains(metal.source()), "{line}");
        }
        // Johnson and Christy's gold: n = 0.1884 and k = 3.4034 at 630 nm.
        let gold = line_of(metals, "gold ");
        assert!(gold.contains("0.188 0.544 1.332") && gold.contains("3.403 2.231 1.869"), "{gold}");
        assert!(line_of(metals, "aluminium ").contains("Rakic 1995"));
    }
}
