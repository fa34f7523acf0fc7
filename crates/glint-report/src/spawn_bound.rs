//! The most rays one hit may spawn: the seed's "n + 2" (a feeler to each of n lights, one R
//! and one T ray), with n counting feelers rather than lights (an area light sends a hit one a
//! stratum) and the 2 counting the rays a hit's reflection and refraction really send (a
//! rough surface spreads each into its glossy rays, a dispersive one its T ray into bands).
//! `glint render --stats` and `glint explain`'s summary both compare against it.

use glint_core::material::Material;
use glint_core::scene::Scene;

/// The bound and what it is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpawnBound {
    pub lights: usize,
    /// Shadow feelers a hit may send: one a delta light, `N * N` an area light.
    pub feelers: usize,
    /// Reflected and refracted rays a hit may send, for the scene's most prolific material:
    /// 2 where no material is rough or dispersive.
    pub secondary: usize,
}

impl SpawnBound {
    pub fn of(scene: &Scene) -> Self {
        let feelers = scene.lights().iter().map(|light| light.feelers() as usize).sum();
        let secondary = scene.materials().iter().map(secondary_rays).max().unwrap_or(2).max(2);
        Self { lights: scene.lights().len(), feelers, secondary }
    }

    /// A scene's lights and nothing else, for a caller without the scene (each light one
    /// feeler, no rough material): the seed's n + 2.
    pub fn of_lights(lights: usize) -> Self {
        Self { lights, feelers: lights, secondary: 2 }
    }

    pub fn per_hit(&self) -> usize {
        self.feelers + self.secondary
    }

    /// Whether this is the seed's own bound: a feeler a light, one R and one T ray.
    pub fn is_the_seeds(&self) -> bool {
        self.feelers == self.lights && self.secondary == 2
    }

    /// `the seed's bound n + 2 = 4 with n = 2 lights`, or for distributed rays `the bound
    /// 25 + 32 = 57 (25 feelers to 2 lights, 32 R and T rays)`.
    pub fn description(&self) -> String {
        if self.is_the_seeds() {
            format!("the seed's bound n + 2 = {} with n = {} lights", self.per_hit(), self.lights)
        } else {
            format!(
                "the bound {} + {} = {} ({} feelers to {} lights, {} R and T rays, glossy and dispersed ones counted)",
                self.feelers,
                self.secondary,
                self.per_hit(),
                self.feelers,
                self.lights,
                self.secondary
            )
        }
    }
}

/// The most reflected and refracted rays a hit on `material` sends (at depth 0, where a
/// rough surface sends all its `glossy_samples`: [`glint_core::material::glossy_rays_at_depth`]).
fn secondary_rays(material: &Material) -> usize {
    let glossy = |roughness: f32| if roughness > 0.0 { material.glossy_samples.max(1) as usize } else { 1 };
    let bands = material.dispersion.map_or(1, |dispersion| dispersion.samples.max(1) as usize);
    glossy(material.reflect_roughness) + bands * glossy(material.transmit_roughness)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rough_material_counts_its_glossy_rays_and_a_smooth_one_the_seeds_two() {
        let smooth = Material::default();
        assert_eq!(secondary_rays(&smooth), 2);
        let rough = Material { reflect_roughness: 0.2, transmit_roughness: 0.1, glossy_samples: 9, ..smooth.clone() };
        assert_eq!(secondary_rays(&rough), 18);
        let half = Material { reflect_roughness: 0.2, glossy_samples: 16, ..smooth };
        assert_eq!(secondary_rays(&half), 17);
        let seeds = SpawnBound::of_lights(2);
        assert_eq!((seeds.per_hit(), seeds.description()), (4, "the seed's bound n + 2 = 4 with n = 2 lights".into()));
        let distributed = SpawnBound { lights: 2, feelers: 26, secondary: 17 };
        assert_eq!(distributed.per_hit(), 43);
        assert!(distributed.description().starts_with("the bound 26 + 17 = 43 (26 feelers to 2 lights"));
    }
}
