//! Refusing a render whose images would not fit in memory, before it starts: a 16384 x 16384
//! render with layers needs about 88 GiB, and failing to allocate that after the scene is
//! built, or halfway through, helps nobody.

use crate::Failure;
use glint_core::math::Color;
use glint_core::render::{RenderSettings, image_bytes};
use glint_io::system_memory::{available_bytes, gibibytes};

/// What a render keeps beside its images.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keeping {
    /// Its images only.
    Images,
    /// Every layer (`--layers`).
    Layers,
    /// A checkpoint (`--checkpoint`): every finished tile again, and while it is saved, the
    /// file's bytes.
    Checkpoint,
    /// A resumed checkpoint (`--resume`): as [`Keeping::Checkpoint`], and the tiles read back
    /// once more, to place in the image at the end.
    Resume,
}

/// What a render's tiles are assembled in ([`crate::image_assembly::ImageAssembly`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assembled {
    /// A linear film, and the image written from it.
    Film,
    /// An sRGB PNG's 8-bit codes, and the PNG's bytes.
    Srgb8Codes,
}

/// An sRGB PNG's bytes a pixel: its three codes, and the file at most its filtered rows (3
/// bytes a pixel and 1 a row) with the deflate stream's few bytes of framing a block.
const SRGB8_BYTES_PER_PIXEL: u64 = 3 + 4;

/// An error if the render's images need more memory than the machine has available now.
/// Where the available memory cannot be read (no `/proc/meminfo`), the render goes ahead.
pub fn check(settings: &RenderSettings, keeping: Keeping, assembled: Assembled) -> Result<(), Failure> {
    let needed = needed_bytes(settings, keeping, assembled);
    match available_bytes() {
        Some(available) if needed > available => Err(Failure::Input(refusal(settings, keeping, needed, available))),
        _ => Ok(()),
    }
}

fn needed_bytes(settings: &RenderSettings, keeping: Keeping, assembled: Assembled) -> u64 {
    let pixels = u64::from(settings.width) * u64::from(settings.height);
    let images = match (keeping, assembled) {
        (Keeping::Layers, _) => image_bytes(settings, true),
        (_, Assembled::Film) => image_bytes(settings, false),
        (_, Assembled::Srgb8Codes) => pixels * SRGB8_BYTES_PER_PIXEL,
    };
    // The kept tiles, a colour a pixel, and the saved file's three 32-bit floats a pixel.
    let colour = std::mem::size_of::<Color>() as u64;
    match keeping {
        Keeping::Images | Keeping::Layers => images,
        Keeping::Checkpoint => images + pixels * (colour + 12),
        Keeping::Resume => images + pixels * (2 * colour + 12),
    }
}

fn refusal(settings: &RenderSettings, keeping: Keeping, needed: u64, available: u64) -> String {
    let (what, way_out) = match keeping {
        Keeping::Images => ("", ""),
        Keeping::Layers => ("with layers ", ", or without --layers"),
        Keeping::Checkpoint => ("with a checkpoint ", ", or without --checkpoint"),
        Keeping::Resume => ("resumed from a checkpoint ", ""),
    };
    format!(
        "glint: error: a {}x{} render {what}needs {} of memory for its images, but {} is available: \
         render a smaller image{way_out}",
        settings.width,
        settings.height,
        gibibytes(needed),
        gibibytes(available),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_refusal_names_the_size_and_the_way_out() {
        let settings = RenderSettings { width: 16_384, height: 16_384, ..RenderSettings::default() };
        let message =
            refusal(&settings, Keeping::Layers, needed_bytes(&settings, Keeping::Layers, Assembled::Film), 20 << 30);
        assert!(message.contains("16384x16384 render with layers needs"), "{message}");
        assert!(message.contains("20.0 GiB is available") && message.contains("without --layers"), "{message}");
        let message = refusal(&settings, Keeping::Checkpoint, 30 << 30, 20 << 30);
        assert!(message.contains("render with a checkpoint needs 30.0 GiB"), "{message}");
        assert!(message.ends_with("render a smaller image, or without --checkpoint"), "{message}");
    }

    #[test]
    fn a_checkpoint_keeps_the_tiles_again_and_its_file() {
        let settings = RenderSettings { width: 100, height: 50, ..RenderSettings::default() };
        let images = needed_bytes(&settings, Keeping::Images, Assembled::Film);
        assert_eq!(images, image_bytes(&settings, false));
        assert_eq!(needed_bytes(&settings, Keeping::Checkpoint, Assembled::Film), images + 5_000 * (16 + 12));
        assert_eq!(needed_bytes(&settings, Keeping::Resume, Assembled::Film), images + 5_000 * (2 * 16 + 12));
        assert_eq!(needed_bytes(&settings, Keeping::Layers, Assembled::Film), image_bytes(&settings, true));
        // An sRGB PNG keeps 8-bit codes, not a film: 7 bytes a pixel instead of 28.
        assert_eq!(needed_bytes(&settings, Keeping::Images, Assembled::Srgb8Codes), 5_000 * 7);
        assert_eq!(needed_bytes(&settings, Keeping::Checkpoint, Assembled::Srgb8Codes), 5_000 * (7 + 16 + 12));
        // With layers the beauty image is a film whatever the format.
        assert_eq!(needed_bytes(&settings, Keeping::Layers, Assembled::Srgb8Codes), image_bytes(&settings, true));
    }
}
