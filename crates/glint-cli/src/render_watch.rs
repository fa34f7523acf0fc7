//! The observer of `glint render`: the progress bar, the stop signals, the checkpoint, and
//! the start-up clock.

use crate::checkpoint_writer::CheckpointWriter;
use crate::progress::TileProgress;
use crate::startup::Startup;
use crate::stop_signals::StopRequest;
use glint_core::film::Tile;
use glint_core::math::Color;
use glint_core::render::RenderObserver;

/// What `glint render` hands to each way of rendering: the parts of its watch that outlive
/// one render.
#[derive(Clone, Copy, Debug)]
pub struct Watchers<'a> {
    pub stop: &'a StopRequest,
    pub startup: &'a Startup,
}

/// Forwards each hook to the part that wants it.
pub struct RenderWatch<'a> {
    pub progress: &'a TileProgress,
    pub stop: &'a StopRequest,
    pub checkpoint: Option<&'a CheckpointWriter>,
    pub startup: &'a Startup,
}

impl RenderObserver for RenderWatch<'_> {
    fn tile_finished(&self, finished: usize, total: usize) {
        self.startup.tile_finished();
        self.progress.tile_finished(finished, total);
    }

    fn should_stop(&self) -> bool {
        self.stop.received().is_some()
    }

    fn tile_rendered(&self, index: usize, _tile: &Tile, pixels: &[Color]) {
        if let Some(checkpoint) = self.checkpoint {
            checkpoint.record(index, pixels);
        }
    }
}
