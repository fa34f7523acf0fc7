//! What the three area lights share: how a feeler's sample is placed on the light.
//!
//! A light with `samples = N` sends a hit N x N feelers; feeler `f` takes stratum
//! `(f % N, f / N)` of the unit square, jittered inside it by the stream's two numbers for
//! [`crate::integrator::SamplePurpose::Light`] (stratified sampling, pbrt-v4 section 8.5),
//! and the light maps the square onto its area. Each sample stands for `1 / N^2` of the
//! light, as each point of POV-Ray's `area_light` grid does (POV-Ray 3.6 documentation,
//! section 2.4.7.5: "the intensity of each individual point light in the array is dimmed so
//! that the total amount of light emitted by the light is equal to the light color"): a light
//! of intensity `I` fully in view gives `I`, and partly hidden, `I` times the fraction of its
//! samples that see it.

/// How a light spread over an area is sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AreaSampling {
    /// `N`: the light is sampled in N x N strata, one feeler each.
    pub samples_per_axis: u32,
    /// Whether each sample is jittered inside its stratum (POV-Ray's `jitter`); without, it
    /// is the stratum's centre, so one sample is the light's centre.
    pub jitter: bool,
    /// POV-Ray's `adaptive`: `Some(level)` sends feelers to the corners of the grid first and
    /// subdivides where they disagree, always at least `level` times
    /// (`crate::integrator`'s `area.rs`).
    pub adaptive: Option<u32>,
}

/// The most samples a side an area light may ask for: 64 x 64 feelers a hit.
pub const MAX_AREA_SAMPLES_PER_AXIS: u32 = 64;

impl AreaSampling {
    /// Feelers a hit sends the light when each stratum has its own.
    #[inline]
    pub fn feelers(&self) -> u32 {
        self.samples_per_axis * self.samples_per_axis
    }

    /// The point of the unit square that feeler `feeler` samples, from the stream's
    /// `numbers` for it (ignored without jitter): in `[0, 1]^2`.
    #[inline]
    pub fn stratum(&self, feeler: u32, numbers: [f32; 2]) -> [f32; 2] {
        let n = self.samples_per_axis;
        let (column, row) = ((feeler % n) as f32, (feeler / n) as f32);
        let [jitter_u, jitter_v] = if self.jitter { numbers } else { [0.5, 0.5] };
        let scale = 1.0 / n as f32;
        [(column + jitter_u) * scale, (row + jitter_v) * scale]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feeler_f_samples_stratum_f_mod_n_f_div_n() {
        let sampling = AreaSampling { samples_per_axis: 4, jitter: true, adaptive: None };
        assert_eq!(sampling.feelers(), 16);
        assert_eq!(sampling.stratum(0, [0.0, 0.0]), [0.0, 0.0]);
        // Feeler 6 is column 2, row 1: [0.5, 0.75) x [0.25, 0.5).
        assert_eq!(sampling.stratum(6, [0.5, 0.25]), [0.625, 0.3125]);
        let centred = AreaSampling { jitter: false, ..sampling };
        assert_eq!(centred.stratum(6, [0.9, 0.9]), [0.625, 0.375]);
        let one = AreaSampling { samples_per_axis: 1, jitter: false, adaptive: None };
        assert_eq!(one.stratum(0, [0.1, 0.7]), [0.5, 0.5]);
    }
}
