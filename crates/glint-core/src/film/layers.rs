//! A film with a render's layers: the beauty image split into additive parts by what the
//! camera ray's first hit did, and the first hit's geometry.

use crate::math::{Color, Vec3A};
use crate::scene::ObjectId;

/// One pixel of every layer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerPixel {
    /// The rendered pixel.
    pub beauty: Color,
    /// The additive layers; they sum to `beauty` within float rounding. Each is the mean
    /// over the pixel's samples of that part of the camera ray's colour:
    /// the seed's emissive and ambient terms, with each light's own ambient;
    pub emissive_and_ambient: Color,
    /// Lambert diffuse from the lights;
    pub diffuse: Color,
    /// the highlights;
    pub specular: Color,
    /// the reflected ray's colour times the reflective coefficient (and, under total
    /// internal reflection, the transparency that joined it);
    pub reflected: Color,
    /// the refracted ray's colour times the transparency;
    pub refracted: Color,
    /// and the background, where the camera ray hit nothing.
    pub background: Color,
    /// Distance from the camera to the first hit of the pixel's first sample; infinite where
    /// it hit nothing.
    pub depth: f32,
    /// The first hit's shading normal facing the camera, averaged over the samples that hit
    /// (zero where none did). Not renormalised, so edges show their mix.
    pub normal: Vec3A,
    /// The first hit's surface colour (the material's texture), averaged over all samples.
    pub albedo: Color,
    /// The object the first sample hit.
    pub object: Option<ObjectId>,
    /// The deepest tree level any of the pixel's samples reached (camera rays are 0).
    pub tree_depth: u32,
    /// Every ray the pixel's samples traced, shadow feelers included.
    pub rays: u64,
}

impl Default for LayerPixel {
    fn default() -> Self {
        Self {
            beauty: Color::BLACK,
            emissive_and_ambient: Color::BLACK,
            diffuse: Color::BLACK,
            specular: Color::BLACK,
            reflected: Color::BLACK,
            refracted: Color::BLACK,
            background: Color::BLACK,
            depth: f32::INFINITY,
            normal: Vec3A::ZERO,
            albedo: Color::BLACK,
            object: None,
            tree_depth: 0,
            rays: 0,
        }
    }
}

impl LayerPixel {
    /// The additive layers summed: `beauty` again, up to float rounding.
    pub fn sum_of_parts(&self) -> Color {
        self.emissive_and_ambient + self.diffuse + self.specular + self.reflected + self.refracted + self.background
    }
}

/// Every layer of an image, row by row from the top-left corner.
#[derive(Clone, Debug, PartialEq)]
pub struct LayeredFilm {
    width: u32,
    height: u32,
    pixels: Vec<LayerPixel>,
}

impl LayeredFilm {
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, pixels: vec![LayerPixel::default(); width as usize * height as usize] }
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn pixels(&self) -> &[LayerPixel] {
        &self.pixels
    }

    pub fn pixel(&self, x: u32, y: u32) -> &LayerPixel {
        &self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Copies a tile's pixels (row by row within the tile) into place.
    pub fn write_tile(&mut self, tile: &super::Tile, pixels: &[LayerPixel]) {
        super::tile::copy_into(&mut self.pixels, self.width, tile, pixels);
    }

    /// The pixels to fill, row by row from the top-left corner.
    pub(crate) fn pixels_mut(&mut self) -> &mut [LayerPixel] {
        &mut self.pixels
    }

    /// One colour layer as a film of its own.
    pub fn film_of(&self, layer: impl Fn(&LayerPixel) -> Color) -> super::Film {
        let mut film = super::Film::new(self.width, self.height);
        for (index, pixel) in self.pixels.iter().enumerate() {
            let (x, y) = (index as u32 % self.width, index as u32 / self.width);
            film.set_pixel(x, y, layer(pixel));
        }
        film
    }
}
