//! Dispersion and the colours of wavelength samples: an index that varies with wavelength
//! (Cauchy's two-term formula fitted to an Abbe number) and the bands a dispersive ray is
//! split into, each weighted by the colour its wavelengths add up to.

use crate::math::Color;

/// The Fraunhofer d line (helium, 587.56 nm), where the Abbe number's index `n_d` is read.
pub const D_LINE_NM: f32 = 587.56;
/// The Fraunhofer F line (hydrogen, 486.13 nm), the blue end of the Abbe number.
pub const F_LINE_NM: f32 = 486.13;
/// The Fraunhofer C line (hydrogen, 656.27 nm), the red end of the Abbe number.
pub const C_LINE_NM: f32 = 656.27;

/// The Abbe number of a glTF `KHR_materials_dispersion` material: the extension defines
/// `dispersion = 20 / V_d`, so `V_d = 20 / dispersion`. A dispersion of 0 gives an infinite
/// Abbe number, which is no dispersion at all.
pub fn abbe_from_dispersion(dispersion: f32) -> f32 {
    20.0 / dispersion
}

/// Cauchy's two-term dispersion formula, `n(lambda) = a + b / lambda^2` with `lambda` in
/// nanometres and `b` in square nanometres (Hecht, Optics, section 3.5.1, dispersion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cauchy {
    pub a: f32,
    pub b: f32,
}

impl Cauchy {
    /// The two-term fit through `n_d` at the d line with Abbe number
    /// `V_d = (n_d - 1) / (n_F - n_C)`: since `n_F - n_C = b (1/lambda_F^2 - 1/lambda_C^2)`,
    /// `b = (n_d - 1) / (V_d (1/lambda_F^2 - 1/lambda_C^2))` and `a = n_d - b / lambda_d^2`.
    ///
    /// An infinite Abbe number gives `b = 0`, a constant index. One that is zero, negative or
    /// NaN is no physical glass; it is read as no dispersion too (callers validate it).
    pub fn from_abbe(ior_d: f32, abbe: f32) -> Cauchy {
        if abbe.is_nan() || abbe <= 0.0 || abbe.is_infinite() {
            return Cauchy { a: ior_d, b: 0.0 };
        }
        let inverse_square = |wavelength: f32| 1.0 / (f64::from(wavelength) * f64::from(wavelength));
        let spread = inverse_square(F_LINE_NM) - inverse_square(C_LINE_NM);
        let b = (f64::from(ior_d) - 1.0) / (f64::from(abbe) * spread);
        let a = f64::from(ior_d) - b * inverse_square(D_LINE_NM);
        Cauchy { a: a as f32, b: b as f32 }
    }

    /// The index at a wavelength in nanometres. Worked in `f64` and rounded once, so the
    /// small differences between indices (an Abbe number's `n_F - n_C`) keep their digits.
    pub fn index_at(&self, wavelength_nm: f32) -> f32 {
        let wavelength = f64::from(wavelength_nm);
        (f64::from(self.a) + f64::from(self.b) / (wavelength * wavelength)) as f32
    }
}

/// The visible range the bands cover, in nanometres. 400 to 700 nm holds more than 99 % of
/// the integral of each CIE 1931 colour matching function over the CIE's full 360 to 830 nm
/// (the test `visible_range_holds_nearly_all_of_each_function` measures it with the fit
/// below), while the tails outside it would give bands of almost no weight.
const VISIBLE_LOW_NM: f32 = 400.0;
const VISIBLE_HIGH_NM: f32 = 700.0;

/// One band of wavelengths a dispersive ray is traced at, and the colour it carries: the
/// weights of all bands sum to white, so an undispersed scene renders unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralBand {
    pub low_nm: f32,
    pub high_nm: f32,
    pub weight: Color,
}

impl SpectralBand {
    /// The wavelength a fraction `offset` in `[0, 1)` of the way across the band. The band
    /// is half open: an offset below 1 never rounds up to `high_nm`.
    pub fn wavelength_at(&self, offset: f32) -> f32 {
        let offset = offset.clamp(0.0, 1.0);
        let wavelength = self.low_nm + offset * (self.high_nm - self.low_nm);
        if offset < 1.0 && wavelength >= self.high_nm && self.high_nm > self.low_nm {
            self.high_nm.next_down()
        } else {
            wavelength
        }
    }
}

/// `count` bands of equal width over 400 to 700 nm, each weighted by the linear sRGB colour
/// of its wavelengths.
///
/// A band's weight is the integral over it of the CIE 1931 2-degree colour matching
/// functions (Wyman, Sloan and Shirley 2013, the multi-lobe fit), converted to linear sRGB by the
/// XYZ-to-sRGB matrix of IEC 61966-2-1, with a negative channel (wavelengths outside the
/// sRGB gamut) clamped to 0. Each channel is then divided by its sum over all bands, so the
/// weights add up to white, and the last band takes what the earlier ones leave so the sum
/// in `f32` is white to rounding. `count` is at least 1 (callers validate 1 to 64; 0 is read
/// as 1); one band is white.
pub fn spectral_bands(count: u32) -> Vec<SpectralBand> {
    let count = count.max(1);
    let width = (f64::from(VISIBLE_HIGH_NM) - f64::from(VISIBLE_LOW_NM)) / f64::from(count);
    let edge = |index: u32| f64::from(VISIBLE_LOW_NM) + width * f64::from(index);
    let raw: Vec<[f64; 3]> = (0..count)
        .map(|index| {
            let xyz = integrate_colour_matching(edge(index), edge(index + 1));
            srgb_from_xyz(xyz).map(|channel| channel.max(0.0))
        })
        .collect();
    let mut totals = [0.0f64; 3];
    for weight in &raw {
        for channel in 0..3 {
            totals[channel] += weight[channel];
        }
    }
    let mut bands: Vec<SpectralBand> = raw
        .iter()
        .enumerate()
        .map(|(index, weight)| {
            let normalised = std::array::from_fn(|channel| {
                if totals[channel] > 0.0 { (weight[channel] / totals[channel]) as f32 } else { 0.0 }
            });
            let index = index as u32;
            SpectralBand {
                low_nm: edge(index) as f32,
                high_nm: if index + 1 == count { VISIBLE_HIGH_NM } else { edge(index + 1) as f32 },
                weight: Color::from_array(normalised),
            }
        })
        .collect();
    let (last, earlier) = match bands.split_last_mut() {
        Some(split) => split,
        None => return bands,
    };
    let mut sum_before_last = [0.0f32; 3];
    for band in earlier.iter() {
        let weight = band.weight.to_array();
        for channel in 0..3 {
            sum_before_last[channel] += weight[channel];
        }
    }
    last.weight = Color::from_array(sum_before_last.map(|sum| (1.0 - sum).max(0.0)));
    bands
}

/// One lobe of the fit: a Gaussian with different widths either side of its peak,
/// `g(x; mu, sigma1, sigma2) = exp(-(x - mu)^2 / (2 sigma^2))` with `sigma = sigma1` below
/// `mu` and `sigma2` above (Wyman, Sloan and Shirley 2013, the piecewise Gaussian).
fn lobe(wavelength: f64, peak: f64, width_below: f64, width_above: f64) -> f64 {
    let width = if wavelength < peak { width_below } else { width_above };
    let t = (wavelength - peak) / width;
    (-0.5 * t * t).exp()
}

/// The CIE 1931 2-degree colour matching functions `(x, y, z)` at a wavelength in nm, by the
/// multi-lobe piecewise Gaussian fit of Wyman, Sloan and Shirley 2013, "Simple Analytic
/// Approximations to the CIE XYZ Color Matching Functions", JCGT 2(2); each term reads
/// amplitude, then the lobe's peak, width below and width above in nm.
fn colour_matching(wavelength: f64) -> [f64; 3] {
    let x = 1.056 * lobe(wavelength, 599.8, 37.9, 31.0) + 0.362 * lobe(wavelength, 442.0, 16.0, 26.7)
        - 0.065 * lobe(wavelength, 501.1, 20.4, 26.2);
    let y = 0.821 * lobe(wavelength, 568.8, 46.9, 40.5) + 0.286 * lobe(wavelength, 530.9, 16.3, 31.1);
    let z = 1.217 * lobe(wavelength, 437.0, 11.8, 36.0) + 0.681 * lobe(wavelength, 459.0, 26.0, 13.8);
    [x, y, z]
}

/// The integral of the colour matching functions over `[low, high]` nm by the midpoint
/// rule with steps of at most 1 nm (the lobes are 12 nm wide or more, so the error is far
/// below `f32` precision of the normalised weights).
fn integrate_colour_matching(low: f64, high: f64) -> [f64; 3] {
    let steps = (high - low).ceil().max(1.0);
    let step = (high - low) / steps;
    let mut sum = [0.0f64; 3];
    let mut index = 0.0;
    while index < steps {
        let value = colour_matching(low + (index + 0.5) * step);
        for channel in 0..3 {
            sum[channel] += value[channel] * step;
        }
        index += 1.0;
    }
    sum
}

/// Linear sRGB from CIE XYZ by the matrix of IEC 61966-2-1:1999 (sRGB).
fn srgb_from_xyz([x, y, z]: [f64; 3]) -> [f64; 3] {
    [3.2406 * x - 1.5372 * y - 0.4986 * z, -0.9689 * x + 1.8758 * y + 0.0415 * z, 0.0557 * x - 0.2040 * y + 1.0570 * z]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn measured_abbe(cauchy: Cauchy) -> f32 {
        (cauchy.index_at(D_LINE_NM) - 1.0) / (cauchy.index_at(F_LINE_NM) - cauchy.index_at(C_LINE_NM))
    }

    #[test]
    fn cauchy_reproduces_index_and_abbe_number() {
        // Schott N-BK7 (n_d 1.5168, V_d 64.17) and diamond (2.417, 55.3).
        for (ior_d, abbe) in [(1.5168f32, 64.17f32), (2.417, 55.3)] {
            let cauchy = Cauchy::from_abbe(ior_d, abbe);
            assert!((cauchy.index_at(D_LINE_NM) - ior_d).abs() < 1e-6);
            let relative = (measured_abbe(cauchy) - abbe).abs() / abbe;
            assert!(relative < 1e-4, "{ior_d}: V_d {} vs {abbe}", measured_abbe(cauchy));
        }
    }

    #[test]
    fn bk7_cauchy_coefficients_by_hand() {
        // b = 0.5168 / (64.17 (486.13^-2 - 656.27^-2)) = 4217.31 nm^2,
        // a = 1.5168 - b / 587.56^2 = 1.504584.
        let cauchy = Cauchy::from_abbe(1.5168, 64.17);
        assert!((cauchy.b - 4217.31).abs() < 0.05, "{}", cauchy.b);
        assert!((cauchy.a - 1.504584).abs() < 1e-6, "{}", cauchy.a);
    }

    #[test]
    fn index_falls_with_wavelength() {
        let cauchy = Cauchy::from_abbe(1.5168, 64.17);
        let mut previous = f32::INFINITY;
        for wavelength in (400..=700).step_by(10) {
            let index = cauchy.index_at(wavelength as f32);
            assert!(index < previous, "normal dispersion at {wavelength} nm");
            previous = index;
        }
    }

    #[test]
    fn infinite_abbe_is_no_dispersion() {
        let cauchy = Cauchy::from_abbe(1.5, abbe_from_dispersion(0.0));
        assert_eq!(cauchy, Cauchy { a: 1.5, b: 0.0 });
        assert_eq!(cauchy.index_at(F_LINE_NM), cauchy.index_at(C_LINE_NM));
        assert_eq!(abbe_from_dispersion(0.0), f32::INFINITY);
        assert_eq!(abbe_from_dispersion(1.0), 20.0);
        assert_eq!(Cauchy::from_abbe(1.5, 0.0).b, 0.0);
        assert_eq!(Cauchy::from_abbe(1.5, f32::NAN).b, 0.0);
    }

    #[test]
    fn band_weights_sum_to_white_and_are_non_negative() {
        for count in 1..=16 {
            let bands = spectral_bands(count);
            assert_eq!(bands.len(), count as usize);
            let mut sum = [0.0f32; 3];
            for band in &bands {
                for (channel, value) in band.weight.to_array().into_iter().enumerate() {
                    assert!(value >= 0.0, "{count} bands: {value}");
                    sum[channel] += value;
                }
            }
            for value in sum {
                assert!((value - 1.0).abs() < 1e-5, "{count} bands sum to {sum:?}");
            }
        }
    }

    #[test]
    fn one_band_is_white_over_the_whole_range() {
        let bands = spectral_bands(1);
        assert_eq!(bands[0].weight, Color::WHITE);
        assert_eq!((bands[0].low_nm, bands[0].high_nm), (400.0, 700.0));
        assert_eq!(spectral_bands(0), bands);
    }

    #[test]
    fn bands_tile_the_range_without_gaps() {
        let bands = spectral_bands(7);
        assert_eq!(bands[0].low_nm, 400.0);
        assert_eq!(bands[6].high_nm, 700.0);
        for pair in bands.windows(2) {
            assert_eq!(pair[0].high_nm, pair[1].low_nm);
        }
        assert!((bands[1].low_nm - (400.0 + 300.0 / 7.0)).abs() < 1e-4);
    }

    #[test]
    fn red_band_is_red_and_blue_band_is_blue() {
        let bands = spectral_bands(7);
        let bluest = bands[0].weight;
        let reddest = bands[6].weight;
        assert!(bluest.blue() > bluest.red(), "{bluest:?}");
        assert!(reddest.red() > reddest.blue(), "{reddest:?}");
        // The middle band (529 to 571 nm) is mostly green.
        let middle = bands[3].weight;
        assert!(middle.green() > middle.red() && middle.green() > middle.blue(), "{middle:?}");
    }

    #[test]
    fn wavelength_at_stays_inside_the_band() {
        for band in spectral_bands(7) {
            assert_eq!(band.wavelength_at(0.0), band.low_nm);
            assert!(band.wavelength_at(1.0 - f32::EPSILON) < band.high_nm);
            let middle = band.wavelength_at(0.5);
            assert!((middle - 0.5 * (band.low_nm + band.high_nm)).abs() < 1e-4);
        }
    }

    #[test]
    fn colour_matching_fit_has_its_published_peaks() {
        // CIE 1931: y peaks near 555 nm at 1.0; x near 600 nm at 1.06; z near 445 nm at 1.78.
        let [_, y, _] = colour_matching(555.0);
        assert!((y - 1.0).abs() < 0.01, "{y}");
        let [x, _, _] = colour_matching(600.0);
        assert!((x - 1.06).abs() < 0.02, "{x}");
        let [_, _, z] = colour_matching(445.0);
        assert!((z - 1.78).abs() < 0.05, "{z}");
    }

    #[test]
    fn visible_range_holds_nearly_all_of_each_function() {
        let inside = integrate_colour_matching(f64::from(VISIBLE_LOW_NM), f64::from(VISIBLE_HIGH_NM));
        let full = integrate_colour_matching(360.0, 830.0);
        for channel in 0..3 {
            assert!(inside[channel] / full[channel] > 0.99, "{inside:?} of {full:?}");
        }
    }

    #[test]
    fn equal_energy_white_has_equal_xyz_integrals() {
        // The CIE normalises the three functions to equal integrals (illuminant E is white);
        // the fit keeps that to within 1 %.
        let [x, y, z] = integrate_colour_matching(360.0, 830.0);
        assert!((x / y - 1.0).abs() < 0.01 && (z / y - 1.0).abs() < 0.01, "{x} {y} {z}");
    }

    proptest! {
        #[test]
        fn wavelength_at_is_within_the_band(count in 1u32..=64, offset in 0.0f32..1.0) {
            for band in spectral_bands(count) {
                let wavelength = band.wavelength_at(offset);
                prop_assert!(wavelength >= band.low_nm && wavelength < band.high_nm);
            }
        }
    }
}
