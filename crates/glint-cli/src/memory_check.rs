//! Refusing a render whose images would not fit in memory, before it starts: a 16384 x 16384
//! render with layers needs about 88 GiB, and failing to allocate that after the scene is
//! built, or halfway through, helps nobody.

use crate::Failure;
use glint_core::render::{RenderSettings, image_bytes};
use glint_io::system_memory::{available_bytes, gibibytes};

/// An error if the render's images need more memory than the machine has available now.
/// Where the available memory cannot be read (no `/proc/meminfo`), the render goes ahead.
pub fn check(settings: &RenderSettings, layers: bool) -> Result<(), Failure> {
    let needed = image_bytes(settings, layers);
    match available_bytes() {
        Some(available) if needed > available => Err(Failure::Input(refusal(settings, layers, needed, available))),
        _ => Ok(()),
    }
}

fn refusal(settings: &RenderSettings, layers: bool, needed: u64, available: u64) -> String {
    let what = if layers { "with layers " } else { "" };
    format!(
        "glint: error: a {}x{} render {what}needs {} of memory for its images, but {} is available: \
         render a smaller image{}",
        settings.width,
        settings.height,
        gibibytes(needed),
        gibibytes(available),
        if layers { ", or without --layers" } else { "" }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_refusal_names_the_size_and_the_way_out() {
        let settings = RenderSettings { width: 16_384, height: 16_384, ..RenderSettings::default() };
        let message = refusal(&settings, true, image_bytes(&settings, true), 20 << 30);
        assert!(message.contains("16384x16384 render with layers needs"), "{message}");
        assert!(message.contains("20.0 GiB is available") && message.contains("without --layers"), "{message}");
    }
}
