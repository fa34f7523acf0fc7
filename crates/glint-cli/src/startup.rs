//! How long a user waits before the image starts to appear: the time from the start of the
//! process (the first line of `main`) to the scene being loaded and to the first finished
//! tile. `--stats` reports it; bench/peers.sh compares it with POV-Ray's start-up.

pub use glint_report::stats::StartupTimes;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The clock started by `main`, and the moments it recorded.
#[derive(Debug)]
pub struct Startup {
    started: Instant,
    scene_loaded: OnceLock<Duration>,
    first_tile: OnceLock<Duration>,
}

impl Startup {
    /// Starts the clock; `main` calls it before anything else.
    pub fn now() -> Self {
        Self { started: Instant::now(), scene_loaded: OnceLock::new(), first_tile: OnceLock::new() }
    }

    pub fn scene_loaded(&self) {
        let _ = self.scene_loaded.set(self.started.elapsed());
    }

    /// Called after every finished tile, from the worker that finished it: only the first
    /// call is kept.
    pub fn tile_finished(&self) {
        if self.first_tile.get().is_none() {
            let _ = self.first_tile.set(self.started.elapsed());
        }
    }

    pub fn times(&self) -> StartupTimes {
        StartupTimes { scene_loaded: self.scene_loaded.get().copied(), first_tile: self.first_tile.get().copied() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_first_tile_and_the_first_load_are_kept_and_they_come_in_order() {
        let startup = Startup::now();
        assert_eq!(startup.times(), StartupTimes::default());
        startup.scene_loaded();
        startup.tile_finished();
        let first = startup.times();
        std::thread::sleep(Duration::from_millis(2));
        startup.scene_loaded();
        startup.tile_finished();
        assert_eq!(startup.times(), first);
        let (Some(loaded), Some(tile)) = (first.scene_loaded, first.first_tile) else {
            panic!("both recorded: {first:?}");
        };
        assert!(loaded <= tile);
    }
}
