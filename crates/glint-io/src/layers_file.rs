//! A render's layers written out: one multi-layer OpenEXR file for compositing, or one PNG
//! per layer for looking at.
//!
//! The EXR is a single part of 32-bit float channels, grouped into layers by OpenEXR's
//! naming convention, "channel C in layer L is called L.C" (`ImfChannelList.h`, and the
//! "Layers" section of "Reading and Writing OpenEXR Image Files"), which Nuke, Blender and
//! the OpenEXR viewers split on. The beauty image is the unprefixed `R`, `G`, `B`, so any
//! viewer shows the picture; the other layers are
//! `emissive_ambient`, `diffuse`, `specular`, `reflected`, `refracted`, `background` and
//! `albedo` (each `.R .G .B`), `normal.X .Y .Z`, `depth.Z`, `object_id.id`, `tree_depth.Y`
//! and `rays.Y`. The header lists channels sorted by name, as the format requires
//! (`AnyChannels::sort`).
//!
//! - `depth.Z` is the camera distance to the first hit; where nothing was hit it is
//!   [`NO_HIT_DEPTH`] (1e10), the value Blender writes for an empty Z pass, rather than
//!   infinity: compositors' depth filters multiply and blur depth, and an infinity turns into
//!   NaN there.
//! - `object_id.id` is the object's index as a float, [`NO_OBJECT_ID`] (-1) where nothing was
//!   hit. The exr crate could write a `U32` channel, but float id passes are what
//!   compositors read (Blender's `IndexOB` is float) and -1 needs a sign; floats hold every
//!   index exactly below 2^24.
//! - `tree_depth.Y` and `rays.Y` are counts as floats (exact below 2^24 rays a pixel).

use crate::heat_map::{HeatScale, heat_map_with_legend};
use crate::png_file::{Rgb8Image, encode_rgb8};
use crate::{ImageFormat, WriteError, atomic};
use exr::prelude::{
    AnyChannel, AnyChannels, Encoding, FlatSamples, Image, Layer, LayerAttributes, SmallVec, Text, WritableImage,
};
use glint_core::film::{LayerPixel, LayeredFilm};
use glint_core::math::Color;
use glint_core::scene::ObjectId;
use std::ffi::OsString;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// `depth.Z` where the camera ray hit nothing.
pub const NO_HIT_DEPTH: f32 = 1.0e10;
/// `object_id.id` where the camera ray hit nothing.
pub const NO_OBJECT_ID: f32 = -1.0;

type ColorLayer = (&'static str, fn(&LayerPixel) -> Color);

/// The colour layers by name, the beauty image first. In the EXR every one but the beauty is
/// a channel prefix; as PNGs each is a file suffix.
const COLOR_LAYERS: [ColorLayer; 8] = [
    ("beauty", |pixel| pixel.beauty),
    ("emissive_ambient", |pixel| pixel.emissive_and_ambient),
    ("diffuse", |pixel| pixel.diffuse),
    ("specular", |pixel| pixel.specular),
    ("reflected", |pixel| pixel.reflected),
    ("refracted", |pixel| pixel.refracted),
    ("background", |pixel| pixel.background),
    ("albedo", |pixel| pixel.albedo),
];

/// Every layer as one multi-layer OpenEXR file, in memory (see the module comment for the
/// channel names and conventions).
pub fn encode_layers_exr(layers: &LayeredFilm) -> Result<Vec<u8>, WriteError> {
    encode_exr(layers).map_err(|reason| WriteError::Encode { format: ImageFormat::Exr, reason })
}

/// Writes [`encode_layers_exr`] to `path`, atomically.
pub fn write_layers_exr(path: &Path, layers: &LayeredFilm) -> Result<(), WriteError> {
    let bytes = encode_layers_exr(layers)?;
    atomic::write_atomically(path, &bytes).map_err(|source| WriteError::Io { path: path.to_path_buf(), source })
}

/// Writes one PNG per layer beside `base`: for `out/whitted.png`, `out/whitted.beauty.png`,
/// `.emissive_ambient`, `.diffuse`, `.specular`, `.reflected`, `.refracted`, `.background`,
/// `.albedo` (8-bit sRGB), `.normal` (`normal * 0.5 + 0.5` as plain codes, black where
/// nothing was hit), `.depth` (grey, nearest hit white to farthest black, nothing hit
/// black), `.object_id` (a stable colour per object, nothing hit black), and `.tree_depth`
/// and `.rays` (heat maps with a legend). Every image is encoded before the first is
/// written, and each is written atomically. Returns the paths written, in that order.
pub fn write_layer_pngs(base: &Path, layers: &LayeredFilm) -> Result<Vec<PathBuf>, WriteError> {
    let mut encoded = Vec::new();
    for (name, image) in layer_images(layers) {
        let path = layer_path(base, name)?;
        let bytes = encode_rgb8(&image).map_err(|reason| WriteError::Encode { format: ImageFormat::Png, reason })?;
        encoded.push((path, bytes));
    }
    for (path, bytes) in &encoded {
        atomic::write_atomically(path, bytes).map_err(|source| WriteError::Io { path: path.clone(), source })?;
    }
    Ok(encoded.into_iter().map(|(path, _)| path).collect())
}

fn encode_exr(layers: &LayeredFilm) -> Result<Vec<u8>, String> {
    let mut channels = SmallVec::new();
    for (name, samples) in exr_channels(layers) {
        let text = Text::new_or_none(&name).ok_or_else(|| format!("`{name}` cannot be an OpenEXR channel name"))?;
        channels.push(AnyChannel::new(text, FlatSamples::F32(samples)));
    }
    let size = (layers.width() as usize, layers.height() as usize);
    let layer = Layer::new(size, LayerAttributes::default(), Encoding::FAST_LOSSLESS, AnyChannels::sort(channels));
    let mut out = Cursor::new(Vec::new());
    Image::from_layer(layer).write().to_buffered(&mut out).map_err(|error| error.to_string())?;
    Ok(out.into_inner())
}

/// Every EXR channel's name and samples (row by row), unsorted.
fn exr_channels(layers: &LayeredFilm) -> Vec<(String, Vec<f32>)> {
    let samples = |sample: &dyn Fn(&LayerPixel) -> f32| layers.pixels().iter().map(sample).collect::<Vec<f32>>();
    let mut channels = Vec::new();
    for (name, layer) in COLOR_LAYERS {
        let prefix = if name == "beauty" { String::new() } else { format!("{name}.") };
        for (channel, index) in [("R", 0), ("G", 1), ("B", 2)] {
            channels.push((format!("{prefix}{channel}"), samples(&|pixel| layer(pixel).to_array()[index])));
        }
    }
    for (channel, index) in [("X", 0), ("Y", 1), ("Z", 2)] {
        channels.push((format!("normal.{channel}"), samples(&|pixel| pixel.normal.to_array()[index])));
    }
    let depth = |pixel: &LayerPixel| if pixel.depth.is_finite() { pixel.depth } else { NO_HIT_DEPTH };
    channels.push(("depth.Z".to_string(), samples(&depth)));
    channels.push(("object_id.id".to_string(), samples(&|pixel| exr_object_id(pixel.object))));
    channels.push(("tree_depth.Y".to_string(), samples(&|pixel| pixel.tree_depth as f32)));
    channels.push(("rays.Y".to_string(), samples(&|pixel| pixel.rays as f32)));
    channels
}

fn exr_object_id(object: Option<ObjectId>) -> f32 {
    object.map_or(NO_OBJECT_ID, |ObjectId(index)| index as f32)
}

/// Every PNG layer's name and image, in the order they are written.
fn layer_images(layers: &LayeredFilm) -> Vec<(&'static str, Rgb8Image)> {
    let (width, height) = (layers.width(), layers.height());
    let mut images: Vec<(&'static str, Rgb8Image)> =
        COLOR_LAYERS.into_iter().map(|(name, layer)| (name, Rgb8Image::from_film(&layers.film_of(layer)))).collect();
    let codes = |code: &dyn Fn(&LayerPixel) -> [u8; 3]| Rgb8Image {
        width,
        height,
        pixels: layers.pixels().iter().map(code).collect(),
    };
    images.push(("normal", codes(&normal_code)));
    let depth_range = finite_depth_range(layers);
    images.push(("depth", codes(&|pixel| depth_code(pixel.depth, depth_range))));
    images.push(("object_id", codes(&|pixel| pixel.object.map_or([0; 3], object_color))));
    let tree_depths: Vec<f64> = layers.pixels().iter().map(|pixel| f64::from(pixel.tree_depth)).collect();
    images
        .push(("tree_depth", heat_map_with_legend(width, height, &tree_depths, "ray tree depth", HeatScale::Integer)));
    let rays: Vec<f64> = layers.pixels().iter().map(|pixel| pixel.rays as f64).collect();
    images.push(("rays", heat_map_with_legend(width, height, &rays, "rays per pixel", HeatScale::Linear)));
    images
}

/// `dir/stem.layer.png` for `base = dir/stem.ext`.
fn layer_path(base: &Path, layer: &str) -> Result<PathBuf, WriteError> {
    let stem = base.file_stem().ok_or_else(|| WriteError::Io {
        path: base.to_path_buf(),
        source: std::io::Error::new(std::io::ErrorKind::InvalidInput, "the output path names no file"),
    })?;
    let mut name = OsString::from(stem);
    name.push(format!(".{layer}.png"));
    Ok(base.with_file_name(name))
}

/// The normal's components from `[-1, 1]` to codes `0..=255`; black where nothing was hit
/// (the film's normal is zero there, which would otherwise be mid grey).
fn normal_code(pixel: &LayerPixel) -> [u8; 3] {
    if pixel.normal == glint_core::math::Vec3A::ZERO {
        return [0; 3];
    }
    pixel.normal.to_array().map(|component| ((component * 0.5 + 0.5).clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// The nearest and farthest finite depths, or `None` where nothing was hit.
fn finite_depth_range(layers: &LayeredFilm) -> Option<(f32, f32)> {
    layers.pixels().iter().map(|pixel| pixel.depth).filter(|depth| depth.is_finite()).fold(None, |range, depth| {
        Some(match range {
            None => (depth, depth),
            Some((near, far)) => (near.min(depth), far.max(depth)),
        })
    })
}

/// Grey: the nearest hit 255, the farthest 0 (all hits 255 when they share one depth);
/// black where nothing was hit.
fn depth_code(depth: f32, range: Option<(f32, f32)>) -> [u8; 3] {
    let Some((near, far)) = range.filter(|_| depth.is_finite()) else { return [0; 3] };
    let nearness = if far > near { (far - depth) / (far - near) } else { 1.0 };
    [(nearness.clamp(0.0, 1.0) * 255.0).round() as u8; 3]
}

/// A colour per object that stays the same from render to render: the id hashed by
/// Wellons' `lowbias32` (github.com/skeeto/hash-prospector), each byte lifted into
/// `64..=255` so no object is mistaken for the black background.
fn object_color(ObjectId(index): ObjectId) -> [u8; 3] {
    let mut hash = index;
    hash ^= hash >> 16;
    hash = hash.wrapping_mul(0x7feb_352d);
    hash ^= hash >> 15;
    hash = hash.wrapping_mul(0x846c_a68b);
    hash ^= hash >> 16;
    let bytes = hash.to_le_bytes();
    std::array::from_fn(|channel| 64 + (u32::from(bytes[channel]) * 191 / 255) as u8)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::srgb::srgb8_from_linear;
    use exr::prelude::{ReadChannels, ReadLayers, read};
    use glint_core::film::Tile;
    use glint_core::math::Vec3A;

    const WIDTH: u32 = 3;
    const HEIGHT: u32 = 2;

    /// Pixel `index` of a 3 x 2 film: every value distinct, and pixel 2 a miss (nothing hit).
    fn layer_pixel(index: usize) -> LayerPixel {
        let base = index as f32;
        let color = |offset: f32| Color::new(base + offset, base + offset + 0.125, base + offset + 0.25);
        let hit = index != 2;
        LayerPixel {
            beauty: color(0.5),
            emissive_and_ambient: color(1.0),
            diffuse: color(2.0),
            specular: color(3.0),
            reflected: color(4.0),
            refracted: color(5.0),
            background: color(6.0),
            depth: if hit { 1.5 + base } else { f32::INFINITY },
            normal: if hit { Vec3A::new(0.0, 1.0, -1.0) } else { Vec3A::ZERO },
            albedo: Color::new(0.25, 0.5, base / 10.0),
            object: hit.then_some(ObjectId(index as u32 % 2 + 7)),
            tree_depth: index as u32 % 4,
            rays: 10 * index as u64 + 3,
        }
    }

    fn film() -> LayeredFilm {
        let mut film = LayeredFilm::new(WIDTH, HEIGHT);
        let pixels: Vec<LayerPixel> = (0..(WIDTH * HEIGHT) as usize).map(layer_pixel).collect();
        film.write_tile(&Tile { x0: 0, y0: 0, x1: WIDTH, y1: HEIGHT }, &pixels);
        film
    }

    fn scratch_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("glint-layers-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn the_exr_round_trips_every_channel() {
        let bytes = encode_layers_exr(&film()).unwrap();
        let image = read()
            .no_deep_data()
            .largest_resolution_level()
            .all_channels()
            .all_layers()
            .all_attributes()
            .from_buffered(Cursor::new(bytes))
            .unwrap();
        assert_eq!(image.layer_data.len(), 1);
        let layer = &image.layer_data[0];
        assert_eq!((layer.size.0, layer.size.1), (3, 2));
        let names: Vec<String> = layer.channel_data.list.iter().map(|channel| channel.name.to_string()).collect();
        let mut expected = vec!["R", "G", "B", "normal.X", "normal.Y", "normal.Z", "depth.Z", "object_id.id"];
        expected.extend(["tree_depth.Y", "rays.Y"]);
        let prefixed = ["emissive_ambient", "diffuse", "specular", "reflected", "refracted", "background", "albedo"];
        let prefixed: Vec<String> =
            prefixed.iter().flat_map(|layer| ["R", "G", "B"].map(|channel| format!("{layer}.{channel}"))).collect();
        let mut expected: Vec<String> =
            expected.into_iter().map(str::to_string).chain(prefixed).collect::<Vec<String>>();
        expected.sort();
        // Byte order puts the unprefixed beauty channels first: capitals sort before lower case.
        assert_eq!(names, expected);
        assert_eq!(&names[..3], ["B", "G", "R"]);

        let sample = |name: &str, index: usize| -> f32 {
            let channel = layer.channel_data.list.iter().find(|channel| channel.name.to_string() == name).unwrap();
            channel.sample_data.value_by_flat_index(index).to_f32()
        };
        // Pixel 4 is (x 1, y 1); pixel 2 is the miss.
        assert_eq!(sample("R", 4), 4.5);
        assert_eq!(sample("B", 0), 0.75);
        assert_eq!(sample("emissive_ambient.G", 3), 4.125);
        assert_eq!(sample("diffuse.G", 4), 6.125);
        assert_eq!(sample("specular.R", 1), 4.0);
        assert_eq!(sample("reflected.B", 5), 9.25);
        assert_eq!(sample("refracted.R", 0), 5.0);
        assert_eq!(sample("background.G", 2), 8.125);
        assert_eq!(sample("albedo.B", 5), 0.5);
        assert_eq!([sample("normal.X", 1), sample("normal.Y", 1), sample("normal.Z", 1)], [0.0, 1.0, -1.0]);
        assert_eq!(sample("normal.Y", 2), 0.0);
        assert_eq!(sample("depth.Z", 3), 4.5);
        assert_eq!(sample("depth.Z", 2), NO_HIT_DEPTH);
        assert_eq!(sample("object_id.id", 0), 7.0);
        assert_eq!(sample("object_id.id", 1), 8.0);
        assert_eq!(sample("object_id.id", 2), NO_OBJECT_ID);
        assert_eq!(sample("tree_depth.Y", 5), 1.0);
        assert_eq!(sample("rays.Y", 5), 53.0);
    }

    #[test]
    fn write_layers_exr_leaves_one_readable_file() {
        let dir = scratch_dir("exr");
        let path = dir.join("whitted.exr");
        write_layers_exr(&path, &film()).unwrap();
        let read_back = exr::prelude::read_all_flat_layers_from_file(&path).unwrap();
        assert_eq!(read_back.layer_data[0].channel_data.list.len(), 8 * 3 + 3 + 4);
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn write_layer_pngs_writes_every_layer_beside_the_base_name() {
        let dir = scratch_dir("png");
        let written = write_layer_pngs(&dir.join("whitted.png"), &film()).unwrap();
        let suffixes = [
            "beauty",
            "emissive_ambient",
            "diffuse",
            "specular",
            "reflected",
            "refracted",
            "background",
            "albedo",
            "normal",
            "depth",
            "object_id",
            "tree_depth",
            "rays",
        ];
        let expected: Vec<PathBuf> = suffixes.iter().map(|suffix| dir.join(format!("whitted.{suffix}.png"))).collect();
        assert_eq!(written, expected);
        let mut on_disk: Vec<PathBuf> = std::fs::read_dir(&dir).unwrap().map(|entry| entry.unwrap().path()).collect();
        on_disk.sort();
        let mut sorted = expected.clone();
        sorted.sort();
        assert_eq!(on_disk, sorted);

        let decoded: Vec<Rgb8Image> = written.iter().map(|path| crate::read_png(path).unwrap()).collect();
        for image in &decoded[..11] {
            assert_eq!((image.width, image.height), (WIDTH, HEIGHT));
        }
        for image in &decoded[11..] {
            assert_eq!((image.width, image.height), (160, HEIGHT + crate::heat_map::legend_height()));
        }
        let at = |image: &Rgb8Image, index: usize| image.pixels[index];
        // Albedo (0.25, 0.5, 0.0) as sRGB codes.
        assert_eq!(at(&decoded[7], 0), [srgb8_from_linear(0.25), srgb8_from_linear(0.5), 0]);
        assert_eq!(at(&decoded[7], 0), [137, 188, 0]);
        // Normal (0, 1, -1) -> (0.5, 1, 0) -> codes (128, 255, 0); the miss is black.
        assert_eq!(at(&decoded[8], 0), [128, 255, 0]);
        assert_eq!(at(&decoded[8], 2), [0, 0, 0]);
        // Depths 1.5, 2.5, miss, 4.5, 5.5, 6.5: nearest white, farthest black, 4.5 at 2/5.
        assert_eq!(at(&decoded[9], 0), [255; 3]);
        assert_eq!(at(&decoded[9], 5), [0; 3]);
        assert_eq!(at(&decoded[9], 3), [102; 3]);
        assert_eq!(at(&decoded[9], 2), [0; 3]);
        // Objects 7 and 8 alternate; the miss is black.
        assert_eq!(at(&decoded[10], 0), object_color(ObjectId(7)));
        assert_eq!(at(&decoded[10], 1), object_color(ObjectId(8)));
        assert_ne!(at(&decoded[10], 0), at(&decoded[10], 1));
        assert_eq!(at(&decoded[10], 2), [0, 0, 0]);
        // Tree depths 0 1 2 / 3 0 1 and rays 3 13 23 / 33 43 53 on the ramp; the heat maps are
        // padded to 160 pixels wide, so (x, y) is at y * 160 + x.
        let (first, last) = (crate::heat_map::ramp_color(0.0), crate::heat_map::ramp_color(1.0));
        assert_eq!([at(&decoded[11], 0), at(&decoded[11], 160)], [first, last]);
        assert_eq!(at(&decoded[11], 1), crate::heat_map::ramp_color(1.0 / 3.0));
        assert_eq!([at(&decoded[12], 0), at(&decoded[12], 160 + 2)], [first, last]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn layer_paths_replace_the_extension() {
        let path = layer_path(Path::new("out/whitted.png"), "depth").unwrap();
        assert_eq!(path, Path::new("out/whitted.depth.png"));
        assert_eq!(layer_path(Path::new("whitted"), "rays").unwrap(), Path::new("whitted.rays.png"));
        assert!(matches!(layer_path(Path::new("/"), "rays"), Err(WriteError::Io { .. })));
    }

    #[test]
    fn object_colours_are_stable_distinct_and_never_dark() {
        let colors: Vec<[u8; 3]> = (0..256).map(|index| object_color(ObjectId(index))).collect();
        assert_eq!(colors[0], object_color(ObjectId(0)));
        for (index, color) in colors.iter().enumerate() {
            assert!(color.iter().all(|channel| *channel >= 64), "{color:?}");
            assert!(!colors[..index].contains(color), "object {index} repeats a colour");
        }
    }

    #[test]
    fn depth_codes_span_the_finite_range() {
        assert_eq!(depth_code(2.0, Some((2.0, 4.0))), [255; 3]);
        assert_eq!(depth_code(3.0, Some((2.0, 4.0))), [128; 3]);
        assert_eq!(depth_code(4.0, Some((2.0, 4.0))), [0; 3]);
        assert_eq!(depth_code(5.0, Some((5.0, 5.0))), [255; 3]);
        assert_eq!(depth_code(f32::INFINITY, Some((2.0, 4.0))), [0; 3]);
        assert_eq!(depth_code(f32::INFINITY, None), [0; 3]);
    }
}
