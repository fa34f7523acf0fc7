//! Explaining a pixel: the ray trees its samples traced, recorded by the same
//! [`PixelRenderer::pixel_recorded`] a render calls, so the explained colour is the
//! rendered one bit for bit.

mod groups;
mod tree;

pub use groups::{GlossyGroup, GlossyTally, LightGroup, SampleTally};
pub use tree::{Absorbed, HitNode, LocalColor, PrunedRay, RayEnd, RayNode, TreeRecorder};

use crate::integrator::RayCounters;
use crate::math::Color;
use crate::render::{PixelRenderer, RenderError, RenderSettings};
use crate::scene::Scene;

/// Why a pixel cannot be explained.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExplainError {
    #[error(transparent)]
    Settings(#[from] RenderError),
    #[error("pixel ({x}, {y}) is outside the {width}x{height} image (x runs 0 to {}, y 0 to {})", width - 1, height - 1)]
    OutsideImage { x: u32, y: u32, width: u32, height: u32 },
}

/// Every sample of one pixel, with its ray tree.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelExplanation {
    pub x: u32,
    pub y: u32,
    /// One tree per sample, in sample order.
    pub trees: Vec<RayNode>,
    /// The pixel's colour: the mean of its samples, as the render computes it.
    pub pixel_color: Color,
    /// What tracing the pixel counted.
    pub rays: RayCounters,
}

impl PixelExplanation {
    /// What sample `index` added to the pixel before averaging: its tree's colour, or black
    /// where that was not finite (as the render counts it).
    pub fn sample_color(&self, index: usize) -> Option<Color> {
        let color = self.trees.get(index)?.color;
        Some(if color.is_finite() { color } else { Color::BLACK })
    }
}

/// Traces pixel `(x, y)` of a render of `scene` with `settings`, recording every sample.
pub fn explain_pixel(
    scene: &Scene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
) -> Result<PixelExplanation, ExplainError> {
    settings.validate()?;
    let (width, height) = (settings.width, settings.height);
    if x >= width || y >= height {
        return Err(ExplainError::OutsideImage { x, y, width, height });
    }
    let renderer = PixelRenderer::new(scene, settings);
    let mut rays = RayCounters::default();
    let mut recorder = TreeRecorder::default();
    let pixel_color = renderer.pixel_recorded(x, y, &mut rays, &mut recorder);
    Ok(PixelExplanation { x, y, trees: recorder.trees, pixel_color, rays })
}
