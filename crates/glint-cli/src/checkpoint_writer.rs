//! Keeping a render's finished tiles and saving them as a [`Checkpoint`] every so often, so
//! a killed or crashed render loses at most that much work.

use crate::checkpoint::Checkpoint;
use glint_core::math::Color;
use glint_io::atomic::write_atomically;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, PoisonError};
use std::time::{Duration, Instant};

/// The finished tiles so far, and when they were last saved.
#[derive(Debug)]
pub struct CheckpointWriter {
    path: PathBuf,
    every: Duration,
    state: Mutex<State>,
}

#[derive(Debug)]
struct State {
    checkpoint: Checkpoint,
    last_save: Instant,
    /// The last save's error, so a full disk warns once rather than at every save.
    last_error: Option<String>,
}

impl CheckpointWriter {
    /// Starts from `checkpoint` (the tiles a resumed render already has, or none).
    pub fn new(path: &Path, every: Duration, checkpoint: Checkpoint) -> Self {
        let state = State { checkpoint, last_save: Instant::now(), last_error: None };
        Self { path: path.to_path_buf(), every, state: Mutex::new(state) }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Keeps tile `index`'s pixels, and saves if the last save is `every` ago. Called from
    /// the worker that finished the tile; the others wait on the lock while it saves.
    pub fn record(&self, index: usize, pixels: &[Color]) {
        let mut state = self.lock();
        if let Some(slot) = state.checkpoint.tiles.get_mut(index) {
            *slot = Some(pixels.to_vec());
        }
        if state.last_save.elapsed() >= self.every {
            self.save_locked(&mut state);
        }
    }

    /// Saves now; a failure is reported on standard error once and returned.
    pub fn save(&self) -> Result<(), String> {
        let mut state = self.lock();
        self.save_locked(&mut state);
        state.last_error.clone().map_or(Ok(()), Err)
    }

    fn save_locked(&self, state: &mut State) {
        let written = write_atomically(&self.path, &state.checkpoint.encode());
        state.last_save = Instant::now();
        match written {
            Ok(()) => state.last_error = None,
            Err(error) => {
                let message = format!("cannot save the checkpoint `{}`: {error}", self.path.display());
                if state.last_error.as_ref() != Some(&message) {
                    eprintln!("glint: warning: {message}; the render goes on");
                }
                state.last_error = Some(message);
            }
        }
    }

    /// A worker that panicked while holding the lock leaves tiles that are still whole (a
    /// slot is replaced in one assignment), so the state is used as it is.
    fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }
}
