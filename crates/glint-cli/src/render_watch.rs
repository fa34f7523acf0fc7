//! The observer of `glint render`: the progress bar, the stop signals, and the checkpoint.

use crate::checkpoint_writer::CheckpointWriter;
use crate::progress::TileProgress;
use crate::stop_signals::StopRequest;
use glint_core::film::Tile;
use glint_core::math::Color;
use glint_core::render::RenderObserver;

/// Forwards each hook to the part that wants it.
pub struct RenderWatch<'a> {
    pub progress: &'a TileProgress,
    pub stop: &'a StopRequest,
    pub checkpoint: Option<&'a CheckpointWriter>,
}

impl RenderObserver for RenderWatch<'_> {
    fn tile_finished(&self, finished: usize, total: usize) {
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
