//! The sample stream: every number a render draws, as a pure function of where it is drawn.
//!
//! A number's key is the pixel `(x, y)`, the sample's index in the pixel, the ray's path down
//! the tree (the R and T edges from the camera ray) and its dimension, which is fixed by what
//! the number is for ([`SamplePurpose`]). Nothing else goes in: not the thread, the tile, the
//! order of the work or the part of a split render, so any thread count, tile size, resume or
//! Dask split draws the same numbers (DESIGN.md principle 9). This is the counter-based
//! design of pbrt-v4's `IndependentSampler` (section 8.3, a hash of pixel, sample index and
//! dimension), with the dimension named by purpose instead of counted, so that a feature that
//! starts drawing numbers moves no other feature's numbers.
//!
//! Each number is the SplitMix64 finaliser (Steele, Lea and Flood 2014) of a 64-bit word.
//! The finaliser is a bijection of 64-bit words, so two keys whose words differ get different
//! bits. The words are:
//!
//! - the sample's own dimensions (the camera's: [`SamplePurpose::PixelPosition`],
//!   [`SamplePurpose::Lens`], [`SamplePurpose::Time`], [`SamplePurpose::Wavelength`]):
//!   `x << 40 ^ y << 16 ^ index << 4 ^ dimension`, with the dimension below 15. That packs
//!   every key of a render exactly (x and y below 2^24, the index below 2^12), so these
//!   numbers are distinct for distinct keys. Dimensions 0 and 1 are the pixel jitter glint has
//!   drawn since its first stratified samples, bit for bit.
//! - a hit's dimensions (a light's point, a lobe): the path's seed is the finaliser of the
//!   finaliser of the sample's word with dimension 15, exclusive-or the path; the number is
//!   the finaliser of that seed exclusive-or the dimension, a 64-bit word of its own
//!   (`4 + 2 (light + 2^31 feeler)` and the next for feeler `feeler` to light `light`). Within
//!   one path distinct dimensions give distinct bits; across paths and samples the seeds are
//!   64-bit hashes.
//!
//! ## Samplers
//!
//! Those are the independent sampler's numbers ([`Sampler::Independent`]). With
//! [`Sampler::Sobol`] (`[render] sampler = "sobol"`) the sample's own purposes but the pixel
//! position (the lens, the time, the wavelength) draw instead a point of an Owen-scrambled
//! Sobol sequence (Burley 2020, "Practical Hash-based Owen
//! Scrambling", JCGT 9(4); the `sobol_burley` crate): the point's index in the sequence is
//! the sample's index in its pixel (0 to N x N - 1), and the sequence's seed, which both
//! shuffles the index and scrambles the digits (Burley's section 4, "padding"), is a hash of
//! the pixel and the purpose's first dimension. So across a pixel's samples the lens points,
//! the times and the wavelengths are stratified together rather than independent, while
//! distinct purposes and pixels get independently shuffled sequences, uncorrelated with each
//! other and with the pixel's strata. A hit's purposes (each area-light feeler's point, each
//! glossy ray's) keep the independent numbers: they are stratified over the hit's own
//! feelers and rays already, and Sobol points across the pixel's samples bought them under
//! 1 dB at 16 samples for 18 to 44 % more instructions (docs/performance.md, "Low-discrepancy
//! sampling"). Each purpose's offsets are the sequence's first dimensions:
//!
//! | purpose                     | seed                              | Sobol dimensions |
//! |-----------------------------|-----------------------------------|------------------|
//! | `PixelPosition`             | (independent, as above)           | none             |
//! | `Lens`                      | pixel, 2                          | 0, 1             |
//! | `Time`                      | pixel, 4                          | 0                |
//! | `Wavelength`                | pixel, 5                          | 0                |
//! | `Lobe { sample }`           | (independent, as above)           | none             |
//! | `Light { light, feeler }`   | (independent, as above)           | none             |
//!
//! For `2^m` samples a pixel the first two dimensions are a (0, m, 2)-net in base 2 (every
//! elementary interval of area `2^-m` holds one point) and each dimension alone has one point
//! in each interval `[k / 2^m, (k + 1) / 2^m)`. Other counts (9, 25, ... samples) take the
//! sequence's first `N x N` points: a prefix of a (0, 2)-sequence, each power-of-two run
//! within it still a net, so it is as well spread as a prefix can be, though not a net of its
//! own. A render of one sample a pixel has no pixel's set to spread and draws the
//! independent numbers whatever the setting ([`crate::render::PixelRenderer`]), bit for bit
//! as before. The sampler is carried in the stream itself (a flag bit above the pixel's `x`),
//! so no caller chooses: every `get_1d` and `get_2d` follows the render's setting.

use super::RayKind;

/// Which numbers a sample's distributed dimensions (lens, time, wavelength)
/// draw: `[render] sampler` and `--sampler`. The pixel position is the independent jitter in
/// both.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Sampler {
    /// Each number a hash of its key alone (pbrt-v4's `IndependentSampler`).
    Independent,
    /// Owen-scrambled Sobol points across a pixel's samples (Burley 2020): lower error for
    /// the same samples (docs/performance.md, "Low-discrepancy sampling").
    #[default]
    Sobol,
}

/// What a drawn number is for, which fixes its dimensions. The camera's purposes are the
/// sample's, whatever ray asks for them; the others are the hit's at the end of the ray
/// that asks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SamplePurpose {
    /// Where in the pixel the camera ray goes: the stratified jitter (sample dimensions 0
    /// and 1).
    PixelPosition,
    /// Where on a thin lens the camera ray starts (sample dimensions 2 and 3).
    Lens,
    /// When in the shutter interval the sample is taken (sample dimension 4).
    Time,
    /// Which wavelength the sample carries (sample dimension 5).
    Wavelength,
    /// Which of the material's lobes a secondary ray at the hit follows, and where in it, for
    /// glossy ray `sample` of those the hit sends (hit dimensions 0 to 2 for sample 0: the
    /// choice first, then a 2-D direction; `2^63 + 4 sample` and the next two for the
    /// others, above every light's).
    Lobe { sample: u32 },
    /// The point on light `light` (its index in the scene) that shadow feeler `feeler` of
    /// those the hit sends it goes to: hit dimensions `4 + 2 (light + 2^31 feeler)` and the
    /// next, distinct for every light and feeler below 2^31.
    Light { light: u32, feeler: u32 },
}

/// The word's dimension reserved for a path's seed: never a sample dimension itself.
const PATH_SEED_DIMENSION: u64 = 15;

/// The word's dimension reserved for a pixel's Sobol seed (with the index bits clear): never
/// a sample dimension itself.
const PIXEL_SEED_DIMENSION: u64 = 14;

/// The flag bit of the sample word that says the stream draws Sobol points: above `x`'s bits
/// (`x` below [`crate::render::MAX_IMAGE_SIDE`] = 2^14 reaches bit 53), and masked out of
/// every hashed word.
const SOBOL_FLAG: u64 = 1 << 63;

/// The sample index's bits in the sample word.
const INDEX_BITS: u64 = 0xFFF << 4;

/// The first hit dimension of [`SamplePurpose::Light`]; those below are the lobe's.
const FIRST_LIGHT_DIMENSION: u64 = 4;

/// The hit dimensions of glossy rays after the first: above every light's, which stay
/// below `4 + 2 (2^31 + 2^62) < 2^63`.
const FIRST_LOBE_SAMPLE_DIMENSION: u64 = 1 << 63;

impl SamplePurpose {
    /// The purpose's first dimension, and whether it is a dimension of the sample (rather
    /// than of a hit).
    #[inline]
    fn first_dimension(self) -> (u64, bool) {
        match self {
            SamplePurpose::PixelPosition => (0, true),
            SamplePurpose::Lens => (2, true),
            SamplePurpose::Time => (4, true),
            SamplePurpose::Wavelength => (5, true),
            SamplePurpose::Lobe { sample: 0 } => (0, false),
            SamplePurpose::Lobe { sample } => (FIRST_LOBE_SAMPLE_DIMENSION + 4 * u64::from(sample), false),
            SamplePurpose::Light { light, feeler } => {
                (FIRST_LIGHT_DIMENSION + 2 * (u64::from(light) + (u64::from(feeler) << 31)), false)
            }
        }
    }
}

/// The numbers of one ray: the key of its sample and its path. Copied down the tree with
/// the ray ([`super::RayState::stream`]): 16 bytes, and nothing is hashed until a number is
/// drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SampleStream {
    /// `x << 40 ^ y << 16 ^ index << 4`: the sample's key, its low four bits clear for the
    /// dimension; bit 63 set where the stream draws Sobol points ([`SOBOL_FLAG`]).
    sample_word: u64,
    /// The path from the camera ray: a leading 1, then two bits an edge (R 01, T 10).
    path: u64,
}

impl SampleStream {
    /// The stream of sample `index` of pixel `(x, y)`, at its camera ray, drawing the
    /// independent numbers ([`Self::with_sampler`] chooses). Keys are exact for
    /// `x` and `y` below 2^24 and `index` below 2^12, more than a render allows
    /// ([`crate::render::MAX_IMAGE_SIDE`], [`crate::render::MAX_SAMPLES_PER_AXIS`]).
    #[inline]
    pub fn new(x: u32, y: u32, index: u32) -> Self {
        Self { sample_word: (u64::from(x) << 40) ^ (u64::from(y) << 16) ^ (u64::from(index) << 4), path: 1 }
    }

    /// This stream drawing its distributed dimensions with `sampler` (the pixel position and
    /// the path are unchanged).
    #[inline]
    pub fn with_sampler(self, sampler: Sampler) -> Self {
        let sample_word = match sampler {
            Sampler::Independent => self.sample_word & !SOBOL_FLAG,
            Sampler::Sobol => self.sample_word | SOBOL_FLAG,
        };
        Self { sample_word, ..self }
    }

    /// The sampler the stream's distributed dimensions draw from.
    #[inline]
    pub fn sampler(&self) -> Sampler {
        if self.sample_word & SOBOL_FLAG == 0 { Sampler::Independent } else { Sampler::Sobol }
    }

    /// The stream of this ray's child along an edge of `kind` (a camera kind names no edge
    /// and is taken as a third). Up to 31 edges deep each path has its own bits; deeper, the
    /// oldest edges wrap round onto the newest.
    #[inline]
    pub fn child(self, kind: RayKind) -> Self {
        let edge = match kind {
            RayKind::Reflected => 1,
            RayKind::Refracted => 2,
            RayKind::Camera => 3,
        };
        Self { path: self.path.rotate_left(2) ^ edge, ..self }
    }

    /// The stream of glossy ray `sample` of a hit's rays along an edge of `kind`: the
    /// child's path, exclusive-or the sample index times an odd constant (the golden
    /// ratio's, a bijection) shifted past the newest edge, so every glossy ray of a hit has
    /// its own path and its subtree its own numbers. Sample 0 is the plain child.
    #[inline]
    pub fn glossy_child(self, kind: RayKind, sample: u32) -> Self {
        let child = self.child(kind);
        Self { path: child.path ^ (u64::from(sample).wrapping_mul(0x9E37_79B9_7F4A_7C15) << 2), ..child }
    }

    /// The path from the camera ray, as a number: 1 for the camera ray, then two bits an
    /// edge, R `01` and T `10`, the newest lowest.
    pub fn path(&self) -> u64 {
        self.path
    }

    /// The first number of `purpose`, in `[0, 1)`.
    #[inline]
    pub fn get_1d(&self, purpose: SamplePurpose) -> f32 {
        if self.draws_sobol(purpose) {
            let [number] = self.sobol_numbers(purpose);
            return number;
        }
        unit_float(self.bits(purpose, 0))
    }

    /// The first two numbers of `purpose`, in `[0, 1)^2`.
    #[inline]
    pub fn get_2d(&self, purpose: SamplePurpose) -> [f32; 2] {
        if self.draws_sobol(purpose) {
            return self.sobol_numbers(purpose);
        }
        [unit_float(self.bits(purpose, 0)), unit_float(self.bits(purpose, 1))]
    }

    /// The independent sampler's 64 bits of dimension `offset` of `purpose`, which its
    /// numbers are made from.
    #[inline]
    pub fn bits(&self, purpose: SamplePurpose, offset: u64) -> u64 {
        let (first, of_sample) = purpose.first_dimension();
        let dimension = first + offset;
        if of_sample { split_mix(self.key_word() ^ dimension) } else { split_mix(self.path_seed() ^ dimension) }
    }

    /// Whether `purpose`'s numbers are Sobol points: the sample's lens, time and wavelength,
    /// where the stream draws them. A constant `false` for the hit's purposes and the pixel
    /// position, so their callers keep no Sobol branch.
    #[inline]
    fn draws_sobol(&self, purpose: SamplePurpose) -> bool {
        matches!(purpose, SamplePurpose::Lens | SamplePurpose::Time | SamplePurpose::Wavelength)
            && self.sample_word & SOBOL_FLAG != 0
    }

    /// The sample word without the sampler's flag: the key the independent numbers hash.
    #[inline]
    fn key_word(&self) -> u64 {
        self.sample_word & !SOBOL_FLAG
    }

    /// The seed of this ray's hit dimensions.
    #[inline]
    fn path_seed(&self) -> u64 {
        split_mix(split_mix(self.key_word() ^ PATH_SEED_DIMENSION) ^ self.path)
    }

    /// The first `N` Sobol dimensions of `purpose`'s point for this sample. Out of line: the
    /// callers that draw numbers (the camera, every hit's lights and lobes) stay as small as
    /// they were for renders that never take this path.
    #[inline(never)]
    fn sobol_numbers<const N: usize>(&self, purpose: SamplePurpose) -> [f32; N] {
        let (index, seed) = (self.sobol_index(), self.sobol_seed(purpose));
        std::array::from_fn(|dimension| sobol_burley::sample(index, dimension as u32, seed))
    }

    /// The sample's index in its pixel: the index of its point in each Sobol sequence.
    #[inline]
    fn sobol_index(&self) -> u32 {
        ((self.sample_word & INDEX_BITS) >> 4) as u32
    }

    /// The seed of `purpose`'s Sobol sequence: a hash of the pixel (the sample word without
    /// its index) and the purpose's first dimension, the same for every sample of the pixel.
    #[inline]
    fn sobol_seed(&self, purpose: SamplePurpose) -> u32 {
        let (first, _) = purpose.first_dimension();
        let pixel = split_mix((self.key_word() & !INDEX_BITS) ^ PIXEL_SEED_DIMENSION);
        (split_mix(pixel ^ first) >> 32) as u32
    }
}

/// SplitMix64's step and finaliser (Steele, Lea and Flood 2014, "Fast splittable pseudorandom
/// number generators", OOPSLA): the golden-ratio increment, then two xor-shift-multiplies. A
/// bijection of 64-bit words.
#[inline]
fn split_mix(word: u64) -> u64 {
    let mut z = word.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The top 24 bits as a float in `[0, 1)`: every value is exact.
#[inline]
fn unit_float(bits: u64) -> f32 {
    (bits >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::HashSet;

    #[test]
    fn split_mix_of_zero_is_split_mix64s_first_output_from_seed_zero() {
        // The published first value of SplitMix64 seeded with 0.
        assert_eq!(split_mix(0), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn the_pixel_position_is_the_jitter_of_before_bit_for_bit() {
        // Hand-computed from `x << 40 ^ y << 16 ^ index << 4 ^ dimension` and the finaliser.
        let stream = SampleStream::new(3, 7, 2);
        assert_eq!(stream.bits(SamplePurpose::PixelPosition, 0), 0x825E_8E9C_91C5_4007);
        assert_eq!(stream.bits(SamplePurpose::PixelPosition, 1), 0x67FA_3313_3337_C31B);
        assert_eq!(
            stream.get_2d(SamplePurpose::PixelPosition),
            [8_543_886.0 / 16_777_216.0, 6_814_259.0 / 16_777_216.0]
        );
        let corner = SampleStream::new(479, 269, 8);
        assert_eq!(
            corner.get_2d(SamplePurpose::PixelPosition),
            [6_640_603.0 / 16_777_216.0, 14_461_644.0 / 16_777_216.0]
        );
        // The path does not move the sample's own dimensions.
        let deep = stream.child(RayKind::Reflected).child(RayKind::Refracted);
        assert_eq!(deep.get_2d(SamplePurpose::PixelPosition), stream.get_2d(SamplePurpose::PixelPosition));
        assert_eq!(deep.get_1d(SamplePurpose::Time), stream.get_1d(SamplePurpose::Time));
    }

    #[test]
    fn paths_are_two_bits_an_edge_under_a_leading_one() {
        let root = SampleStream::new(0, 0, 0);
        assert_eq!(root.path(), 1);
        let reflected_then_refracted = root.child(RayKind::Reflected).child(RayKind::Refracted);
        assert_eq!(reflected_then_refracted.path(), 0b1_01_10);
        assert_eq!(root.child(RayKind::Refracted).child(RayKind::Reflected).path(), 0b1_10_01);
        let mut deep = root;
        for _ in 0..31 {
            deep = deep.child(RayKind::Refracted);
        }
        // A leading 1 at bit 62, then 31 times `10`.
        assert_eq!(deep.path(), 0x6AAA_AAAA_AAAA_AAAA);
        // The 32nd edge wraps the leading 1 round to the bottom.
        assert_eq!(deep.child(RayKind::Reflected).path(), 0xAAAA_AAAA_AAAA_AAA8);
    }

    #[test]
    fn a_hit_number_has_its_hand_computed_bits() {
        let stream = SampleStream::new(3, 7, 2).child(RayKind::Reflected);
        let seed = split_mix(split_mix(((3u64 << 40) ^ (7 << 16) ^ (2 << 4)) ^ 15) ^ 0b1_01);
        assert_eq!(stream.bits(SamplePurpose::Light { light: 2, feeler: 0 }, 1), split_mix(seed ^ (4 + 2 * 2 + 1)));
        let third_feeler = 4 + 2 * (2 + (2u64 << 31));
        assert_eq!(stream.bits(SamplePurpose::Light { light: 2, feeler: 2 }, 0), split_mix(seed ^ third_feeler));
        assert_eq!(stream.bits(SamplePurpose::Lobe { sample: 0 }, 2), split_mix(seed ^ 2));
    }

    #[test]
    fn every_dimension_of_a_key_gets_its_own_bits() {
        // The sample's own dimensions, every hit dimension up to 20 lights, on three paths.
        let root = SampleStream::new(11, 5, 3);
        let mut seen = HashSet::new();
        for purpose in [SamplePurpose::PixelPosition, SamplePurpose::Lens] {
            for offset in 0..2 {
                assert!(seen.insert(root.bits(purpose, offset)));
            }
        }
        assert!(seen.insert(root.bits(SamplePurpose::Time, 0)));
        assert!(seen.insert(root.bits(SamplePurpose::Wavelength, 0)));
        for path in [root, root.child(RayKind::Reflected), root.child(RayKind::Refracted)] {
            for offset in 0..3 {
                assert!(seen.insert(path.bits(SamplePurpose::Lobe { sample: 0 }, offset)));
            }
            for sample in 1..16 {
                for offset in 0..3 {
                    assert!(seen.insert(path.bits(SamplePurpose::Lobe { sample }, offset)));
                }
            }
            for light in 0..20 {
                for feeler in 0..4 {
                    for offset in 0..2 {
                        assert!(seen.insert(path.bits(SamplePurpose::Light { light, feeler }, offset)));
                    }
                }
            }
        }
        assert_eq!(seen.len(), 6 + 3 * (3 + 15 * 3 + 20 * 4 * 2));
    }

    #[test]
    fn glossy_rays_of_a_hit_have_their_own_paths_and_numbers() {
        let hit = SampleStream::new(4, 9, 1).child(RayKind::Reflected);
        assert_eq!(hit.glossy_child(RayKind::Reflected, 0), hit.child(RayKind::Reflected));
        let hand = hit.child(RayKind::Refracted).path() ^ (3u64.wrapping_mul(0x9E37_79B9_7F4A_7C15) << 2);
        assert_eq!(hit.glossy_child(RayKind::Refracted, 3).path(), hand);
        let mut paths = HashSet::new();
        let mut numbers = HashSet::new();
        for sample in 0..256 {
            for kind in [RayKind::Reflected, RayKind::Refracted] {
                let child = hit.glossy_child(kind, sample);
                assert!(paths.insert(child.path()));
                assert!(numbers.insert(child.bits(SamplePurpose::Lobe { sample: 0 }, 1)));
            }
            assert!(numbers.insert(hit.bits(SamplePurpose::Lobe { sample }, 1)));
        }
        // Sample 0's numbers are the lobe's of before.
        assert_eq!(hit.bits(SamplePurpose::Lobe { sample: 0 }, 1), split_mix(hit.path_seed() ^ 1));
        let sample_five = hit.bits(SamplePurpose::Lobe { sample: 5 }, 2);
        assert_eq!(sample_five, split_mix(hit.path_seed() ^ ((1u64 << 63) + 20 + 2)));
    }

    /// A path of up to 31 edges from its choices: false for R, true for T.
    fn path_of(root: SampleStream, edges: &[bool]) -> SampleStream {
        edges.iter().fold(root, |stream, &refracted| {
            stream.child(if refracted { RayKind::Refracted } else { RayKind::Reflected })
        })
    }

    fn key() -> impl Strategy<Value = (u32, u32, u32, Vec<bool>)> {
        (0u32..16_384, 0u32..16_384, 0u32..4_096, prop::collection::vec(any::<bool>(), 0..31))
    }

    proptest! {
        /// The same key gives the same bits, however the stream got there: built afresh, or
        /// copied, and whatever was drawn before.
        #[test]
        fn the_same_key_gives_the_same_bits((x, y, index, edges) in key(), light in 0u32..64, feeler in 0u32..16) {
            let first = path_of(SampleStream::new(x, y, index), &edges);
            let _ = SampleStream::new(y, x, index ^ 1).get_2d(SamplePurpose::Light { light, feeler });
            let again = path_of(SampleStream::new(x, y, index), &edges);
            prop_assert_eq!(first, again);
            prop_assert_eq!(
                first.bits(SamplePurpose::Light { light, feeler }, 1),
                again.bits(SamplePurpose::Light { light, feeler }, 1)
            );
            prop_assert_eq!(first.get_2d(SamplePurpose::Lobe { sample: 0 }), again.get_2d(SamplePurpose::Lobe { sample: 0 }));
        }

        /// Keys that differ in the pixel, the sample, the path or the dimension give
        /// different bits.
        #[test]
        fn different_keys_give_different_bits(
            (x, y, index, edges) in key(),
            (other_x, other_y, other_index, other_edges) in key(),
            light in 0u32..64,
            other_light in 0u32..64,
            feeler in 0u32..16,
            other_feeler in 0u32..16,
        ) {
            let one = path_of(SampleStream::new(x, y, index), &edges);
            let other = path_of(SampleStream::new(other_x, other_y, other_index), &other_edges);
            let same_sample = (x, y, index) == (other_x, other_y, other_index);
            if !same_sample {
                prop_assert_ne!(
                    one.bits(SamplePurpose::PixelPosition, 0),
                    other.bits(SamplePurpose::PixelPosition, 0)
                );
            }
            if !same_sample || edges != other_edges || (light, feeler) != (other_light, other_feeler) {
                prop_assert_ne!(
                    one.bits(SamplePurpose::Light { light, feeler }, 0),
                    other.bits(SamplePurpose::Light { light: other_light, feeler: other_feeler }, 0)
                );
            }
            prop_assert_ne!(one.bits(SamplePurpose::Light { light, feeler }, 0), one.bits(SamplePurpose::Light { light, feeler }, 1));
        }

        /// The numbers of any 4,096 neighbouring keys look uniform: the mean of each
        /// dimension within 6 standard errors of 1/2 (a uniform variable's variance is 1/12,
        /// so the error of a mean of n is `sqrt(1 / (12 n))`), and the mean of the product of
        /// two dimensions within 6 of 1/4 (its variance is 7/144).
        #[test]
        fn numbers_look_uniform_and_independent(x0 in 0u32..16_000, y0 in 0u32..16_000, path_edges in prop::collection::vec(any::<bool>(), 0..8)) {
            let n = 4096.0_f64;
            let (mut sum_u, mut sum_v, mut sum_uv, mut sum_jitter) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
            for index in 0..4096u32 {
                let stream = path_of(SampleStream::new(x0 + index % 64, y0 + index / 64, 5), &path_edges);
                let [u, v] = stream.get_2d(SamplePurpose::Light { light: 1, feeler: 0 });
                prop_assert!((0.0..1.0).contains(&u) && (0.0..1.0).contains(&v));
                sum_u += f64::from(u);
                sum_v += f64::from(v);
                sum_uv += f64::from(u) * f64::from(v);
                sum_jitter += f64::from(stream.get_1d(SamplePurpose::PixelPosition));
            }
            let bound = 6.0 * (1.0 / (12.0 * n)).sqrt();
            prop_assert!((sum_u / n - 0.5).abs() < bound, "{}", sum_u / n);
            prop_assert!((sum_v / n - 0.5).abs() < bound, "{}", sum_v / n);
            prop_assert!((sum_jitter / n - 0.5).abs() < bound, "{}", sum_jitter / n);
            prop_assert!((sum_uv / n - 0.25).abs() < 6.0 * (7.0 / 144.0 / n).sqrt(), "{}", sum_uv / n);
        }
    }

    #[test]
    fn numbers_do_not_depend_on_the_thread_or_the_order_they_are_drawn_in() {
        use rayon::prelude::*;
        let keys: Vec<(u32, u32, u32)> = (0..2_000).map(|k| (k % 37, k / 37, k % 9)).collect();
        let draw = |&(x, y, index): &(u32, u32, u32)| {
            let stream = SampleStream::new(x, y, index).child(RayKind::Refracted);
            (stream.get_2d(SamplePurpose::Light { light: 3, feeler: 1 }), stream.get_2d(SamplePurpose::PixelPosition))
        };
        let in_order: Vec<_> = keys.iter().map(draw).collect();
        // On every thread of the pool, in chunks as a tile or a Dask part would take them,
        // and backwards.
        let on_threads: Vec<_> = keys.par_iter().with_max_len(7).map(draw).collect();
        let mut backwards: Vec<_> = keys.iter().rev().map(draw).collect();
        backwards.reverse();
        assert_eq!(in_order, on_threads);
        assert_eq!(in_order, backwards);
    }
}
