//! The `glint` command.

mod bench_command;
mod builtin;
mod check_command;
mod checkpoint;
mod checkpoint_writer;
mod cli;
mod dask_command;
mod diff_command;
mod explain_command;
mod image_assembly;
mod memory_check;
mod partial_image;
mod presets_command;
mod progress;
mod render_command;
mod render_frames;
mod render_identity;
mod render_watch;
mod resume;
mod scene_input;
mod startup;
mod stop_signals;
mod streamed_png;

use clap::Parser;
use cli::{Cli, Command};
use std::process::ExitCode;

/// How a command failed, which decides the exit status.
#[derive(Debug)]
pub enum Failure {
    /// The input was wrong (a scene error, a bad option): exit status 2, like a usage error.
    Input(String),
    /// Something went wrong doing the work (writing the image): exit status 1.
    Runtime(String),
    /// A stop signal ended the work early; what was finished is written. The message is
    /// printed as it is, and the status is the signal's (130 for SIGINT, 143 for SIGTERM).
    Interrupted { message: String, status: u8 },
    /// Another program did the work and has reported its outcome (`--dask`): exit with its
    /// status, printing nothing more.
    Exit(u8),
}

fn main() -> ExitCode {
    // First: `--stats` reports the start-up time (to the first finished tile) from here.
    let startup = startup::Startup::now();
    let cli = Cli::parse();
    let result = match cli.command {
        None => render_command::run(&cli::RenderArgs::default(), &startup),
        Some(Command::Render(args)) => render_command::run(&args, &startup),
        Some(Command::Explain(args)) => explain_command::run(&args),
        Some(Command::Check(args)) => check_command::run(&args),
        Some(Command::Diff(args)) => diff_command::run(&args),
        Some(Command::Bench(args)) => bench_command::run(&args),
        Some(Command::Presets) => {
            presets_command::run();
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(message)) => {
            eprintln!("{message}");
            ExitCode::from(2)
        }
        Err(Failure::Runtime(message)) => {
            eprintln!("glint: error: {message}");
            ExitCode::from(1)
        }
        Err(Failure::Interrupted { message, status }) => {
            eprintln!("{message}");
            ExitCode::from(status)
        }
        Err(Failure::Exit(status)) => ExitCode::from(status),
    }
}
