//! The groups distributed ray tracing (Cook, Porter and Carpenter 1984) makes of a hit's
//! records: an area light's samples, one group a light, and the glossy rays a rough surface
//! spreads one reflected or refracted ray into. Every view of a tree (text, JSON, DOT, SVG)
//! summarises a group the same way, from these.

use super::tree::{HitNode, RayNode};
use crate::integrator::{FeelerOutcome, LightContribution, RayKind};
use crate::math::Color;
use std::ops::Range;

/// A hit's glossy rays of one kind: children `first_child..first_child + count` of the ray
/// that made the hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlossyGroup {
    pub kind: RayKind,
    pub count: u32,
    /// The roughness of the Phong lobe they were drawn from ([`crate::math::lobe`]).
    pub roughness: f32,
    pub first_child: usize,
}

impl GlossyGroup {
    /// The group's rays, as indices into [`RayNode::children`].
    pub fn children(&self) -> Range<usize> {
        self.first_child..self.first_child + self.count as usize
    }

    /// The group's rays, taken from `parent`'s children.
    pub fn rays<'a>(&self, parent: &'a RayNode) -> &'a [RayNode] {
        parent.children.get(self.children()).unwrap_or(&[])
    }

    /// What the rays found together: how many hit, the mean of what they returned, and what
    /// their subtrees add to the sample.
    pub fn tally(&self, parent: &RayNode) -> GlossyTally {
        let rays = self.rays(parent);
        let mut tally = GlossyTally { hits: 0, misses: 0, mean_returned: Color::BLACK, contribution: Color::BLACK };
        for ray in rays {
            if ray.hit().is_some() {
                tally.hits += 1;
            } else {
                tally.misses += 1;
            }
            tally.mean_returned += ray.color;
            tally.contribution += ray.walk().fold(Color::BLACK, |sum, node| sum + node.own_contribution());
        }
        if !rays.is_empty() {
            tally.mean_returned = tally.mean_returned * (1.0 / rays.len() as f32);
        }
        tally
    }
}

/// A [`GlossyGroup`] summed up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlossyTally {
    pub hits: u32,
    pub misses: u32,
    /// The mean of the colours the rays returned (the group's colour before its coefficient).
    pub mean_returned: Color,
    /// The sum of the own contributions of every ray of the group's subtrees.
    pub contribution: Color,
}

/// One light's records at a hit: a delta light's one sample, or an area light's strata.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightGroup<'a> {
    pub light: usize,
    pub samples: &'a [LightContribution],
}

impl LightGroup<'_> {
    /// Whether the light was sampled by more than one feeler (an area light).
    pub fn is_sampled(&self) -> bool {
        self.samples.first().is_some_and(|sample| sample.samples > 1)
    }

    /// The samples' outcomes counted and their terms summed.
    pub fn tally(&self) -> SampleTally {
        let mut tally = SampleTally::default();
        for sample in self.samples {
            match sample.feeler {
                None => tally.not_sent += 1,
                Some(FeelerOutcome::Free) => {
                    tally.visible += 1;
                    tally.through += Color::WHITE;
                    tally.through_largest += 1.0;
                }
                Some(FeelerOutcome::Attenuated(through)) => {
                    tally.attenuated += 1;
                    tally.through += through;
                    tally.through_largest += through.max_channel();
                }
                Some(FeelerOutcome::Blocked) => tally.blocked += 1,
            }
            if sample.blended && sample.feeler.is_some() {
                tally.blended += 1;
            }
            tally.ambient += sample.ambient;
            tally.diffuse += sample.diffuse;
            tally.specular += sample.specular;
        }
        tally
    }
}

/// An area light's samples at one hit, counted: the summary line "16 samples, 9 visible,
/// 3 attenuated, 4 blocked, mean 0.61".
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampleTally {
    pub visible: u32,
    pub attenuated: u32,
    pub blocked: u32,
    /// Samples that sent no feeler: the light was behind the surface and had no ambient.
    pub not_sent: u32,
    /// Samples of an adaptive light that took their corners' blend (counted in the three
    /// outcomes above too), with no feeler of their own.
    pub blended: u32,
    /// The sum of what got through, over the samples with an outcome.
    pub through: Color,
    /// The sum of the largest channel of what got through, over the same samples.
    pub through_largest: f32,
    /// The sums of the samples' terms: the light's whole share of the hit's local colour.
    pub ambient: Color,
    pub diffuse: Color,
    pub specular: Color,
}

impl SampleTally {
    /// Samples with an outcome: a feeler of their own, or a blend.
    pub fn sent(&self) -> u32 {
        self.visible + self.attenuated + self.blocked
    }

    /// The mean transmittance over the samples with an outcome (black when none has one).
    pub fn mean_transmittance(&self) -> Color {
        if self.sent() == 0 { Color::BLACK } else { self.through * (1.0 / self.sent() as f32) }
    }

    /// The mean of what got through, each sample's largest channel: the summary line's
    /// "mean" (zero when no sample has an outcome).
    pub fn mean(&self) -> f32 {
        if self.sent() == 0 { 0.0 } else { self.through_largest / self.sent() as f32 }
    }

    /// The light's whole share: ambient, diffuse and specular together.
    pub fn total(&self) -> Color {
        self.ambient + self.diffuse + self.specular
    }
}

impl HitNode {
    /// The hit's light records, one group a light, in the order of the lights.
    pub fn light_groups(&self) -> impl Iterator<Item = LightGroup<'_>> {
        let mut rest = self.lights.as_slice();
        std::iter::from_fn(move || {
            let first = rest.first()?;
            let count = rest.iter().take_while(|sample| sample.light == first.light).count();
            let (samples, after) = rest.split_at(count);
            rest = after;
            Some(LightGroup { light: first.light, samples })
        })
    }

    /// The glossy group whose first ray is child `index`, if one starts there.
    pub fn glossy_group_at(&self, index: usize) -> Option<&GlossyGroup> {
        self.glossy.iter().find(|group| group.first_child == index)
    }

    /// The glossy group child `index` belongs to, if any.
    pub fn glossy_group_of(&self, index: usize) -> Option<&GlossyGroup> {
        self.glossy.iter().find(|group| group.children().contains(&index))
    }
}
