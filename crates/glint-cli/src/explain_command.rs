//! `glint explain`: the ray tree of one pixel's sample, traced by the render's own code.

use crate::Failure;
use crate::cli::{ExplainArgs, ExplainFormat};
use crate::scene_input;
use glint_core::explain::explain_pixel;
use glint_report::explain::{Explained, dot, json, svg, text};
use std::io::Write;

pub fn run(args: &ExplainArgs) -> Result<(), Failure> {
    let loaded = scene_input::load(args.scene.as_deref())?;
    let settings = scene_input::settings(&loaded, &args.image)?;
    let (x, y) = args.pixel;
    let scene = &loaded.built.scene;
    let explanation =
        explain_pixel(scene, &settings, x, y).map_err(|error| Failure::Input(format!("glint: error: {error}")))?;
    let samples = explanation.trees.len();
    let sample = args.sample as usize;
    if sample >= samples {
        return Err(Failure::Input(format!(
            "glint: error: --sample {sample} does not exist: the pixel has {samples} samples (0 to {})",
            samples - 1
        )));
    }
    let scene_name =
        args.scene.as_ref().map_or_else(|| "the built-in scene".to_string(), |path| path.display().to_string());
    let explained = Explained {
        scene_name: &scene_name,
        scene,
        settings: &settings,
        explanation: &explanation,
        sample,
        all_samples: args.all_samples,
    };
    let document = match args.format {
        ExplainFormat::Text => text(&explained),
        ExplainFormat::Json => format!("{:#}\n", json(&explained)),
        ExplainFormat::Dot => dot(&explained),
        ExplainFormat::Svg => svg(&explained, args.view.into()),
    };
    match &args.output {
        Some(path) => glint_io::atomic::write_atomically(path, document.as_bytes())
            .map_err(|error| Failure::Runtime(format!("cannot write `{}`: {error}", path.display()))),
        None => {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(document.as_bytes())
                .map_err(|error| Failure::Runtime(format!("cannot write the explanation: {error}")))
        }
    }
}
