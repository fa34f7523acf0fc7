use super::PixelSampling;
use crate::integrator::RayCounters;
use std::time::Duration;

/// What a render did and how long it took.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderStats {
    pub rays: RayCounters,
    pub width: u32,
    pub height: u32,
    /// The grid's samples per pixel: every pixel's, or in adaptive sampling the supersampled
    /// ones' (the rest took one; [`RayCounters::supersampled_pixels`] counts them).
    pub samples_per_pixel: u32,
    pub sampling: PixelSampling,
    pub threads: usize,
    pub tiles: usize,
    /// Wall-clock time of tracing, without scene loading or writing the image.
    pub elapsed: Duration,
}

impl RenderStats {
    /// Rays of every kind per second of wall-clock time, in millions.
    pub fn mrays_per_second(&self) -> f64 {
        let seconds = self.elapsed.as_secs_f64();
        if seconds > 0.0 { self.rays.total() as f64 / seconds / 1e6 } else { 0.0 }
    }
}
