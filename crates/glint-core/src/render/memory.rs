//! How much memory a render will take for its images, known before it starts, so that a huge
//! resolution is refused with a message instead of failing an allocation halfway.

use super::RenderSettings;
use crate::film::LayerPixel;
use crate::math::Color;

/// What a render of `settings` allocates for its pixels: each tile's results are kept until
/// all are done (one value per pixel) and then copied into the film (another), so twice the
/// image in `Color`s, or in [`LayerPixel`]s for a render with layers.
pub fn image_bytes(settings: &RenderSettings, layers: bool) -> u64 {
    let pixels = u64::from(settings.width) * u64::from(settings.height);
    let per_pixel = if layers { std::mem::size_of::<LayerPixel>() } else { std::mem::size_of::<Color>() };
    2 * pixels * per_pixel as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twice_the_image() {
        let settings = RenderSettings { width: 100, height: 50, ..RenderSettings::default() };
        let color = std::mem::size_of::<Color>() as u64;
        assert_eq!(image_bytes(&settings, false), 2 * 5_000 * color);
        assert!(image_bytes(&settings, true) > image_bytes(&settings, false));
        // The largest image glint accepts, with layers, is far beyond this machine's memory:
        // the check has something to refuse.
        let largest = RenderSettings { width: 16_384, height: 16_384, ..RenderSettings::default() };
        assert!(image_bytes(&largest, true) > 24 << 30);
    }
}
