//! `glint render --dask ADDRESS`: the render handed to Python's glint module, which farms it
//! out on a Dask cluster (`python3 -m glint.dask`, crates/glint-py/python/glint/dask.py).
//! The command checks first that Python, glint and Dask's distributed scheduler are there,
//! and says how to get them if not; then it runs the module with the same options and takes
//! its exit status.

use crate::Failure;
use crate::cli::RenderArgs;
use std::ffi::OsString;
use std::process::{Command, Stdio};

/// The interpreter: $GLINT_PYTHON, else `python3`.
fn python() -> OsString {
    std::env::var_os("GLINT_PYTHON").filter(|python| !python.is_empty()).unwrap_or_else(|| "python3".into())
}

pub fn run(args: &RenderArgs, address: &str) -> Result<(), Failure> {
    let python = python();
    let shown = python.to_string_lossy().into_owned();
    let Some(scene) = &args.scene else {
        return Err(input("--dask renders a scene file; name one (the built-in scene has no file to send)"));
    };
    if args.checkpoint.is_some() || args.resume.is_some() || args.layers.is_some() || args.stats.is_some() {
        return Err(input("--dask cannot be used with --checkpoint, --resume, --layers or --stats"));
    }
    if args.image.sampler.is_some() {
        return Err(input("--dask cannot be used with --sampler; set `sampler` in the scene's [render] instead"));
    }
    let check = Command::new(&python)
        .args(["-c", "import glint.dask, distributed"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .map_err(|error| {
            input(format!(
                "--dask runs Python's glint module, but `{shown}` cannot be run: {error}\n  = help: install Python 3.10 or later, or set GLINT_PYTHON to its path"
            ))
        })?;
    if !check.status.success() {
        let reason = String::from_utf8_lossy(&check.stderr);
        let reason = reason.lines().last().unwrap_or("it failed").trim().to_string();
        return Err(input(format!(
            "--dask needs glint and Dask for `{shown}`: {reason}\n  = help: pip install ./crates/glint-py 'dask[distributed]' (or set GLINT_PYTHON to a Python that has them)"
        )));
    }
    let mut command = Command::new(&python);
    command.args(["-m", "glint.dask"]).arg(scene).arg("--address").arg(address);
    let output = match (&args.output, args.frames) {
        (Some(output), _) => output.clone().into_os_string(),
        (None, frames) => {
            let stem = scene.file_stem().map_or_else(|| "glint".into(), |stem| stem.to_string_lossy().into_owned());
            if frames.is_some() { format!("{stem}-####.png") } else { format!("{stem}.png") }.into()
        }
    };
    command.arg("--output").arg(output);
    if let Some((first, last)) = args.frames {
        command.arg("--frames").arg(format!("{first}-{last}"));
    }
    let image = &args.image;
    let options: [(&str, Option<String>); 6] = [
        ("--width", image.width.map(|v| v.to_string())),
        ("--height", image.height.map(|v| v.to_string())),
        ("--samples", image.samples.map(|v| v.to_string())),
        ("--max-depth", image.max_depth.map(|v| v.to_string())),
        ("--min-weight", image.min_weight.map(|v| v.to_string())),
        ("--threads", args.threads.map(|v| v.to_string())),
    ];
    for (flag, value) in options {
        if let Some(value) = value {
            command.arg(flag).arg(value);
        }
    }
    if args.quiet {
        command.arg("--quiet");
    }
    let status =
        command.status().map_err(|error| Failure::Runtime(format!("cannot run `{shown} -m glint.dask`: {error}")))?;
    match status.code() {
        Some(0) => Ok(()),
        // The module has printed its error; its status is the command's.
        Some(code) => Err(Failure::Exit(u8::try_from(code).unwrap_or(1))),
        None => Err(Failure::Runtime(format!("`{shown} -m glint.dask` was stopped by a signal"))),
    }
}

fn input(message: impl std::fmt::Display) -> Failure {
    Failure::Input(format!("glint: error: {message}"))
}
