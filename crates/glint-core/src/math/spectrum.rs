//! Dispersion (temporary; replaced by the full module).
use crate::math::Color;

pub const D_LINE_NM: f32 = 587.56;
pub const F_LINE_NM: f32 = 486.13;
pub const C_LINE_NM: f32 = 656.27;

pub fn abbe_from_dispersion(dispersion: f32) -> f32 {
    20.0 / dispersion
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cauchy {
    pub a: f32,
    pub b: f32,
}

impl Cauchy {
    pub fn from_abbe(ior_d: f32, abbe: f32) -> Cauchy {
        if !abbe.is_finite() || abbe <= 0.0 {
            return Cauchy { a: ior_d, b: 0.0 };
        }
        let span = 1.0 / (F_LINE_NM * F_LINE_NM) - 1.0 / (C_LINE_NM * C_LINE_NM);
        let b = (ior_d - 1.0) / (abbe * span);
        Cauchy { a: ior_d - b / (D_LINE_NM * D_LINE_NM), b }
    }

    pub fn index_at(&self, wavelength_nm: f32) -> f32 {
        self.a + self.b / (wavelength_nm * wavelength_nm)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralBand {
    pub low_nm: f32,
    pub high_nm: f32,
    pub weight: Color,
}

impl SpectralBand {
    pub fn wavelength_at(&self, offset: f32) -> f32 {
        self.low_nm + (self.high_nm - self.low_nm) * offset
    }
}

pub fn spectral_bands(count: u32) -> Vec<SpectralBand> {
    let count = count.max(1);
    let (low, high) = (400.0f32, 700.0f32);
    let width = (high - low) / count as f32;
    let mut bands: Vec<SpectralBand> = (0..count)
        .map(|i| {
            let centre = low + width * (i as f32 + 0.5);
            let t = (centre - low) / (high - low);
            let weight = Color::new(t.max(0.0), 1.0 - (2.0 * t - 1.0).abs(), (1.0 - t).max(0.0));
            SpectralBand { low_nm: low + width * i as f32, high_nm: low + width * (i + 1) as f32, weight }
        })
        .collect();
    let mut sum = Color::BLACK;
    for band in &bands {
        sum += band.weight;
    }
    let s = sum.to_array();
    for band in &mut bands {
        let w = band.weight.to_array();
        band.weight = Color::new(w[0] / s[0], w[1] / s[1], w[2] / s[2]);
    }
    bands
}
