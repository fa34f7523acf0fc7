use glint_core::render::RenderObserver;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// A progress bar over tiles on standard error, drawn only on a terminal.
pub struct TileProgress {
    bar: ProgressBar,
}

impl TileProgress {
    pub fn new(tiles: usize, quiet: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(tiles as u64), ProgressDrawTarget::hidden());
        if !quiet && std::io::stderr().is_terminal() {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template(
                "{spinner} rendering [{bar:40}] {percent:>3}%  {elapsed} elapsed, {eta} left",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
        }
        Self { bar }
    }

    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl RenderObserver for TileProgress {
    fn tile_finished(&self, finished: usize, _total: usize) {
        self.bar.set_position(finished as u64);
    }
}
