use crate::Failure;
use crate::cli::CheckArgs;
use glint_scene::{LoadError, load_file};

/// Validates each file; reports every error of every file, then fails if any had one.
pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let mut failed = 0;
    for path in &args.scenes {
        match load_file(path) {
            Ok(loaded) => {
                let scene = &loaded.built.scene;
                let settings = &loaded.built.settings;
                println!(
                    "{}: ok ({}, {} objects, {} lights, {} materials used, {}x{})",
                    path.display(),
                    loaded.format.name(),
                    scene.objects().len(),
                    scene.lights().len(),
                    scene.materials().len(),
                    settings.width,
                    settings.height,
                );
                for note in &loaded.built.notes {
                    println!("  {note}");
                }
            }
            Err(LoadError::Invalid(report)) => {
                failed += 1;
                eprintln!("{report}");
            }
            Err(error) => {
                failed += 1;
                eprintln!("glint: error: {error}");
            }
        }
    }
    if failed == 0 {
        Ok(())
    } else {
        Err(Failure::Input(format!("glint: {failed} of {} scene files have errors", args.scenes.len())))
    }
}
