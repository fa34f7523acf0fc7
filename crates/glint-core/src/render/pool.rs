//! Render threads that a caller owns. A render runs on the rayon pool it is called from:
//! rayon's global pool (one thread per core), a pool of `settings.threads` started for it
//! ([`super::on_threads`]), or a [`RenderPool`] the caller keeps. Several renders on pools of
//! their own (the studio's previews, renders from Python threads) run side by side, each on
//! its own threads and none on the global pool, and a kept pool starts its threads once for
//! every render it runs. The pixels are the same on any pool (principle 9).

use super::part::{PartError, RenderPart, render_part};
use super::{RenderError, RenderObserver, RenderOutput, RenderSettings, render};
use crate::scene::Scene;

/// A pool of render threads, kept by whoever renders on it.
#[derive(Debug)]
pub struct RenderPool {
    pool: rayon::ThreadPool,
}

impl RenderPool {
    /// A pool of `threads` threads, started now.
    pub fn new(threads: usize) -> Result<Self, RenderError> {
        if threads == 0 {
            return Err(RenderError::ThreadPool { threads, reason: "a pool needs at least one thread".to_string() });
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|index| format!("glint-render-{index}"))
            .build()
            .map_err(|error| RenderError::ThreadPool { threads, reason: error.to_string() })?;
        Ok(Self { pool })
    }

    /// How many threads the pool has.
    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    /// Runs `work` on the pool's threads, waiting for it. A render `work` starts runs on this
    /// pool when its settings leave `threads` at `None` or give the pool's own count; other
    /// counts start a pool of their own, as they do anywhere ([`super::on_threads`]).
    pub fn run<T: Send>(&self, work: impl FnOnce() -> T + Send) -> T {
        self.pool.install(work)
    }

    /// [`render`] on this pool's threads.
    pub fn render(
        &self,
        scene: &Scene,
        settings: &RenderSettings,
        observer: &dyn RenderObserver,
    ) -> Result<RenderOutput, RenderError> {
        self.agrees(settings)?;
        self.run(|| render(scene, settings, observer))
    }

    /// [`render_part`] on this pool's threads.
    pub fn render_part(
        &self,
        scene: &Scene,
        settings: &RenderSettings,
        part: &RenderPart,
        observer: &dyn RenderObserver,
    ) -> Result<RenderOutput, PartError> {
        self.agrees(settings)?;
        self.run(|| render_part(scene, settings, part, observer))
    }

    /// Refuses settings that ask for another number of threads than the pool has, which
    /// would otherwise start a pool of that many beside this one.
    fn agrees(&self, settings: &RenderSettings) -> Result<(), RenderError> {
        match settings.threads {
            Some(threads) if threads != self.threads() => Err(RenderError::ThreadPool {
                threads,
                reason: format!("the render pool given has {} threads", self.threads()),
            }),
            _ => Ok(()),
        }
    }
}

impl From<rayon::ThreadPool> for RenderPool {
    /// A pool the caller built with its own settings (stack size, thread names, handlers).
    fn from(pool: rayon::ThreadPool) -> Self {
        Self { pool }
    }
}
