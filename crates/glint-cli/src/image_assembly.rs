//! The image a render's tiles are assembled into. An sRGB PNG needs only its 8-bit codes, so
//! its tiles are converted as they are finished, on the threads that rendered them, and no
//! linear film is kept: 3 bytes a pixel instead of 16, and at 1920x1080 33 MB of memory less
//! to touch page by page and give back (docs/performance.md, the row "8-bit codes straight
//! from the tiles"). Every other output (OpenEXR, PPM, the book's codes) keeps the film.
//! The codes are those of [`Rgb8Image::from_film`] for the film the render would have made.
//! The PNG is compressed behind the render, band by band as the bands are complete
//! ([`StreamedPng`]).

use crate::Failure;
use crate::memory_check::Assembled;
use crate::partial_image::{hatch_unfinished, hatch_unfinished_with};
use crate::render_command::{write_failure, write_on_render_threads};
use crate::streamed_png::StreamedPng;
use glint_core::film::{Film, Tile, TileBands, copy_into};
use glint_core::math::Color;
use glint_core::render::{PlacedRender, RenderError, RenderObserver, RenderSettings, render_tiles_placed};
use glint_core::scene::Scene;
use glint_io::srgb::Srgb8Encoder;
use glint_io::{DisplayEncoding, ImageFormat, Rgb8Image, write_png_bytes, write_png_codes};
use glint_scene::SceneFormat;
use std::path::Path;

/// A linear film, or the 8-bit sRGB codes of a PNG.
pub enum ImageAssembly {
    Film(Film),
    /// `png` is the file compressed behind the render, from the last [`ImageAssembly::render`].
    Srgb8 {
        image: Rgb8Image,
        png: Option<Box<StreamedPng>>,
    },
}

/// The codes of a tile's pixels.
fn codes_of(pixels: &[Color]) -> Vec<[u8; 3]> {
    pixels.iter().map(|color| Srgb8Encoder.encode_color(*color)).collect()
}

impl ImageAssembly {
    /// What an image of `format` written with `encoding` is assembled in.
    pub fn kind_for(format: ImageFormat, encoding: DisplayEncoding) -> Assembled {
        match (format, encoding) {
            (ImageFormat::Png, DisplayEncoding::Srgb) => Assembled::Srgb8Codes,
            _ => Assembled::Film,
        }
    }

    /// An empty image of [`ImageAssembly::kind_for`] the output.
    pub fn for_output(format: ImageFormat, encoding: DisplayEncoding, width: u32, height: u32) -> Self {
        match Self::kind_for(format, encoding) {
            Assembled::Srgb8Codes => Self::Srgb8 { image: Rgb8Image::black(width, height), png: None },
            Assembled::Film => Self::Film(Film::new(width, height)),
        }
    }

    /// Renders the tiles `skip` leaves into the image, each placed as it is finished.
    pub fn render(
        &mut self,
        scene: &Scene,
        settings: &RenderSettings,
        observer: &dyn RenderObserver,
        skip: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<PlacedRender, RenderError> {
        match self {
            Self::Film(film) => {
                let bands = TileBands::new(film.pixels_mut(), settings.width, settings.tile_size);
                render_tiles_placed(scene, settings, observer, skip, &|tile, pixels| bands.place(tile, pixels))
            }
            Self::Srgb8 { image, png } => {
                // Each render starts its own stream, which counts only the tiles it places; a
                // band it leaves incomplete (a resumed render's restored tiles) and those after
                // it are compressed after the render. Without a stream (a compressor that cannot
                // start) the whole image is.
                let streamed = StreamedPng::new(settings.width, settings.height, settings.tile_size).ok().map(Box::new);
                let bands = TileBands::new(&mut image.pixels, settings.width, settings.tile_size);
                let rendered = render_tiles_placed(scene, settings, observer, skip, &|tile, pixels| {
                    bands.place(tile, &codes_of(pixels));
                    if let Some(streamed) = &streamed {
                        streamed.tile_placed(tile, &bands);
                    }
                });
                *png = streamed;
                rendered
            }
        }
    }

    /// Puts a tile made before (read back from a checkpoint) in place.
    pub fn write_tile(&mut self, tile: &Tile, pixels: &[Color]) {
        match self {
            Self::Film(film) => film.write_tile(tile, pixels),
            Self::Srgb8 { image, .. } => copy_into(&mut image.pixels, image.width, tile, &codes_of(pixels)),
        }
    }

    /// Hatches the unfinished tiles of a stopped render where the format is for looking at
    /// (OpenEXR keeps them black, so its finished pixels stay exact data).
    pub fn mark_unfinished(&mut self, format: ImageFormat, tiles: &[Tile], finished: &[bool]) {
        match (self, format) {
            (_, ImageFormat::Exr) => {}
            (Self::Film(film), ImageFormat::Png | ImageFormat::Ppm) => hatch_unfinished(film, tiles, finished),
            (Self::Srgb8 { image, .. }, ImageFormat::Png | ImageFormat::Ppm) => {
                let width = image.width as usize;
                hatch_unfinished_with(tiles, finished, |x, y, color| {
                    if let Some(pixel) = image.pixels.get_mut(y as usize * width + x as usize) {
                        *pixel = Srgb8Encoder.encode_color(color);
                    }
                });
            }
        }
    }

    /// Writes the image to `output`, in the encoding a scene of `scene_format` asks for.
    pub fn write(self, output: &Path, scene_format: SceneFormat, settings: &RenderSettings) -> Result<(), Failure> {
        match self {
            Self::Film(film) => write_on_render_threads(output, film, scene_format, settings),
            Self::Srgb8 { image, png: Some(png), .. } => {
                write_png_bytes(output, png.finish(&image)).map_err(write_failure)
            }
            Self::Srgb8 { image, png: None, .. } => write_png_codes(output, &image).map_err(write_failure),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // Tests may fail loudly.
mod tests {
    use super::*;
    use glint_core::film::tiles;
    use glint_core::render::{Unobserved, render_tiles};
    use glint_scene::load_file;

    /// `examples/whitted.toml` at 70 x 40 in tiles of 16: tiles cut by the image's edges.
    fn whitted() -> (glint_scene::LoadedScene, RenderSettings) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/whitted.toml");
        let loaded = load_file(&path).unwrap();
        let mut settings = loaded.built.settings.clone();
        (settings.width, settings.height, settings.tile_size, settings.samples_per_axis) = (70, 40, 16, 2);
        (loaded, settings)
    }

    fn codes(assembly: &ImageAssembly) -> &[[u8; 3]] {
        match assembly {
            ImageAssembly::Srgb8 { image, .. } => &image.pixels,
            ImageAssembly::Film(_) => panic!("an sRGB PNG is assembled in codes"),
        }
    }

    #[test]
    fn an_srgb_png_is_assembled_in_the_codes_of_the_film_a_render_makes() {
        let (loaded, settings) = whitted();
        let scene = &loaded.built.scene;
        let film = render_tiles(scene, &settings, &Unobserved, &|_| false).unwrap().film;
        let mut assembly = ImageAssembly::for_output(ImageFormat::Png, DisplayEncoding::Srgb, 70, 40);
        let placed = assembly.render(scene, &settings, &Unobserved, &|_| false).unwrap();
        assert!(!placed.stopped);
        assert_eq!(codes(&assembly), Rgb8Image::from_film(&film).pixels);
        // Every other output keeps the film.
        for (format, encoding) in [
            (ImageFormat::Exr, DisplayEncoding::Srgb),
            (ImageFormat::Ppm, DisplayEncoding::Srgb),
            (ImageFormat::Png, DisplayEncoding::RayTracerChallenge),
        ] {
            assert!(matches!(ImageAssembly::for_output(format, encoding, 70, 40), ImageAssembly::Film(_)));
        }
    }

    #[test]
    fn resumed_tiles_and_the_hatching_give_the_codes_they_give_a_film() {
        let (loaded, settings) = whitted();
        let scene = &loaded.built.scene;
        let all = tiles(70, 40, 16);
        // Tiles 0 and 4 come from a "checkpoint", 2 and 7 are unfinished, the rest rendered.
        let skip = |index: usize| [0, 2, 4, 7].contains(&index);
        let mut film = ImageAssembly::for_output(ImageFormat::Exr, DisplayEncoding::Srgb, 70, 40);
        let mut srgb8 = ImageAssembly::for_output(ImageFormat::Png, DisplayEncoding::Srgb, 70, 40);
        let full = render_tiles(scene, &settings, &Unobserved, &|_| false).unwrap().film;
        let finished: Vec<bool> = (0..all.len()).map(|index| ![2, 7].contains(&index)).collect();
        for assembly in [&mut film, &mut srgb8] {
            assembly.render(scene, &settings, &Unobserved, &skip).unwrap();
            for index in [0, 4] {
                let tile = &all[index];
                let pixels: Vec<Color> = (tile.y0..tile.y1)
                    .flat_map(|y| (tile.x0..tile.x1).map(move |x| (x, y)))
                    .map(|(x, y)| full.pixel(x, y))
                    .collect();
                assembly.write_tile(tile, &pixels);
            }
            assembly.mark_unfinished(ImageFormat::Png, &all, &finished);
        }
        let ImageAssembly::Film(film) = film else { panic!("OpenEXR keeps the film") };
        let expected = Rgb8Image::from_film(&film).pixels;
        assert_eq!(codes(&srgb8), expected);
        // The resumed tile is the full render's; the unfinished one is hatched, stripes two pixels wide of code 63.
        assert_eq!(expected[0], Rgb8Image::from_film(&full).pixels[0]);
        assert_eq!(expected[32], [63; 3]);
        assert_eq!((expected[33], expected[34]), ([63; 3], [0; 3]));
    }
}
