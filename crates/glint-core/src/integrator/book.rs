//! The Ray Tracer Challenge's shading, exactly as Jamis Buck's book (Pragmatic Bookshelf,
//! 2019) specifies it, for the book's YAML scenes. Chapter references are to the book; the
//! function names in quotes are its pseudo code's. docs/rtc-compat.md lists every rule that
//! differs from glint's own model.
//!
//! - "color_at" (ch. 7): the nearest hit, or black on a miss.
//! - "prepare_computations" (ch. 7, 8, 11): the point `origin + t * direction`, the eye
//!   vector, the normal flipped towards the eye when the hit is from inside, the over and
//!   under points one [`BOOK_EPSILON`] along and against the normal, and n1 and n2 by the
//!   containers rule.
//! - "shade_hit" (ch. 7, 8, 11): for each light, "lighting" with a full shadow test from the
//!   over point; plus the reflected and refracted colours, mixed by Schlick's approximation
//!   when the material is both reflective and transparent.
//! - "lighting" (ch. 6): `effective = colour * intensity`; ambient `effective * ambient`
//!   (per light, even in shadow); diffuse `effective * diffuse * (L . N)`; specular
//!   `intensity * specular * (R . E)^shininess` with `R = reflect(-L, N)`, not tinted by the
//!   surface colour.
//! - "refracted_color" (ch. 11): black at the depth limit, for an opaque material, and under
//!   total internal reflection; else Snell's law in the book's form, traced from the under
//!   point and times the transparency.

use super::counters::RayCounters;
use super::recorder::{FeelerOutcome, HitRecord, Interface, LightContribution, RayKind, TraceRecorder};
use super::{Found, RayState, Tracer, at_depth_limit};
use crate::bvh::Uncounted;
use crate::geometry::Shape;
use crate::light::{DELTA_SAMPLE, LightTarget};
use crate::material::Material;
use crate::math::fresnel::schlick_reflectance;
use crate::math::optics::reflect;
use crate::math::{Color, Ray, Vec3A};
use crate::scene::ObjectId;
use crate::texture::TextureContext;

/// How far the over and under points sit from the surface. The book's EPSILON is 0.00001
/// for its f64 arithmetic; glint traces in f32, where a point 10 units from the origin is
/// only good to about 1e-6, so the offset is ten times larger. The book's own test of the
/// offset (`over_point.z < -EPSILON / 2`) holds for either.
pub const BOOK_EPSILON: f32 = 1.0e-4;

/// The book's "comps": what shading needs of a hit.
struct Computations {
    over_point: Vec3A,
    under_point: Vec3A,
    eye: Vec3A,
    normal: Vec3A,
    n1: f32,
    n2: f32,
}

impl Tracer<'_> {
    /// The book's "color_at(world, ray, remaining)", with `remaining = max_depth - depth`.
    pub(super) fn trace_book<R: TraceRecorder>(
        &self,
        ray: &Ray,
        state: &RayState,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        // "If there is no such intersection, return the color black."
        let find = |counters: &mut RayCounters| {
            let hit = self.closest_hit::<R>(ray, state.kind, state.time, None, counters)?;
            Some(Found { hit, media: state.media, transition: None, false_hits: 0 })
        };
        let Found { hit, .. } = match self.arrive(ray, state, Color::BLACK, counters, recorder, find) {
            Ok(found) => found,
            Err(miss) => return miss,
        };
        let (object, material_id, material) = self.material_of(&hit);

        // "prepare_computations": the point as the ray's position at t, the eye vector, and
        // the normal turned towards the eye ("inside") when it points away.
        let point = ray.origin + ray.direction * hit.t;
        let eye = -ray.direction;
        let mut normal = hit.shading_normal;
        let inside = normal.dot(eye) < 0.0;
        if inside {
            normal = -normal;
        }
        let (n1, n2) = if material.is_transparent() {
            self.book_refractive_indices(ray, hit.t, object, hit.part)
        } else {
            (1.0, 1.0)
        };
        let comps = Computations {
            over_point: point + normal * BOOK_EPSILON,
            under_point: point - normal * BOOK_EPSILON,
            eye,
            normal,
            n1,
            n2,
        };
        recorder.hit(&HitRecord { surface: &hit, object, material: material_id, inside, normal, false_hits: 0 });

        // "shade_hit": the surface colour from every light. The book evaluates the pattern at
        // the over point, in the object's space.
        let object_point =
            self.scene.primitives()[object.0 as usize].world_from_object().inverse_point(comps.over_point);
        let surface_color = material.color.evaluate(&TextureContext { object_point, ..TextureContext::at(&hit) });
        recorder.local(true, surface_color, Color::BLACK);
        let mut color = self.book_lighting(material, surface_color, &comps, counters, recorder);

        let transmits = material.is_transparent();
        let refraction = if transmits { self.book_refraction_direction(&comps) } else { None };
        let total_internal_reflection = transmits && refraction.is_none();
        if transmits {
            recorder.interface(if total_internal_reflection {
                Interface::TotalInternalReflection { mu1: n1, mu2: n2 }
            } else {
                Interface::Refraction { mu1: n1, mu2: n2 }
            });
        }
        // "if remaining <= 0 return color(0, 0, 0)", for the reflected and refracted colours.
        if state.depth >= self.options.max_depth {
            return at_depth_limit(color, recorder);
        }
        if total_internal_reflection {
            counters.total_internal_reflections += 1;
        }

        // "if material.reflective > 0 and material.transparency > 0": Schlick's reflectance
        // mixes the two; otherwise both are added at full weight.
        let (reflected_share, refracted_share) = if !material.reflective.is_black() && transmits {
            let reflectance = schlick(&comps);
            (reflectance, 1.0 - reflectance)
        } else {
            (1.0, 1.0)
        };
        // "reflected_color": from the over point, times reflective.
        let reflected_weight = material.reflective * reflected_share;
        if let Some(child) = self.child(state, RayKind::Reflected, reflected_weight, state.media, counters, recorder) {
            let reflected = Ray::new(comps.over_point, reflect(ray.direction, comps.normal));
            counters.reflected += 1;
            color += reflected_weight * self.trace_book(&reflected, &child, counters, recorder);
        }
        // "refracted_color": from the under point, times transparency; black under TIR.
        if let Some(direction) = refraction {
            let refracted_weight = material.transparency * refracted_share;
            if let Some(child) =
                self.child(state, RayKind::Refracted, refracted_weight, state.media, counters, recorder)
            {
                let refracted = Ray::new(comps.under_point, direction);
                counters.refracted += 1;
                color += refracted_weight * self.trace_book(&refracted, &child, counters, recorder);
            }
        }
        recorder.done(color);
        color
    }

    /// "lighting" summed over the lights, each with "is_shadowed" from the over point.
    fn book_lighting<R: TraceRecorder>(
        &self,
        material: &Material,
        surface_color: Color,
        comps: &Computations,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let mut color = Color::BLACK;
        for (index, light) in self.scene.lights().iter().enumerate() {
            // The book's lights are points: one certain sample each.
            let Some(sample) = light.sample_incident(comps.over_point, DELTA_SAMPLE) else { continue };
            let intensity = sample.radiance;
            let effective = surface_color * intensity;
            let mut contribution = LightContribution {
                light: index,
                sample: 0,
                samples: 1,
                target: sample.target,
                feeler: Some(FeelerOutcome::Free),
                blended: false,
                ambient: effective * material.ambient,
                diffuse: Color::BLACK,
                specular: Color::BLACK,
            };
            // "is_shadowed": anything that casts shadows between the over point and the light.
            let (direction, distance) = match sample.target {
                LightTarget::Point(position) => {
                    let to_light = position - comps.over_point;
                    (to_light.normalize(), to_light.length())
                }
                LightTarget::Direction(direction) => (direction, f32::INFINITY),
            };
            counters.shadow += 1;
            let feeler = Ray::new(comps.over_point, direction);
            let shadowed = if R::COUNT_TRAVERSAL {
                self.scene.occluded(&feeler, distance, &mut counters.shadow_traversal)
            } else {
                self.scene.occluded(&feeler, distance, &mut Uncounted)
            };
            if shadowed {
                counters.shadow_blocked += 1;
                contribution.feeler = Some(FeelerOutcome::Blocked);
            } else {
                counters.shadow_free += 1;
                let light_dot_normal = direction.dot(comps.normal);
                if light_dot_normal >= 0.0 {
                    contribution.diffuse = effective * (material.diffuse * light_dot_normal);
                    let reflect_dot_eye = reflect(-direction, comps.normal).dot(comps.eye);
                    if reflect_dot_eye > 0.0 {
                        contribution.specular =
                            intensity * material.specular * reflect_dot_eye.powf(material.shininess);
                    }
                }
            }
            color += contribution.ambient;
            color += contribution.diffuse;
            color += contribution.specular;
            recorder.light(&contribution);
        }
        color
    }

    /// The refracted direction by the book's Snell's law (ch. 11): with `n = n1 / n2`,
    /// `cos_i = E . N`, `sin2_t = n^2 (1 - cos_i^2)`, `T = N (n cos_i - cos_t) - E n`; `None`
    /// under total internal reflection (`sin2_t > 1`).
    fn book_refraction_direction(&self, comps: &Computations) -> Option<Vec3A> {
        let ratio = comps.n1 / comps.n2;
        let cos_i = comps.eye.dot(comps.normal);
        let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i);
        if sin2_t > 1.0 {
            return None;
        }
        let cos_t = (1.0 - sin2_t).sqrt();
        Some(comps.normal * (ratio * cos_i - cos_t) - comps.eye * ratio)
    }

    /// n1 and n2 at the hit by the book's containers rule (ch. 11): walk every intersection
    /// of the ray's whole line in order of t, up to and including the hit, keeping a list of
    /// the objects entered and not yet left (an object is added at its first crossing and
    /// removed at the next); n1 is the refractive index of the last object in the list just
    /// before the hit, n2 just after it, 1 for an empty list. Every object counts, opaque or
    /// not, and each triangle of a mesh is its own object, as in the book's groups.
    fn book_refractive_indices(&self, ray: &Ray, t_hit: f32, object: ObjectId, part: u32) -> (f32, f32) {
        let mut crossings: Vec<(f32, (ObjectId, u32))> = Vec::new();
        let key = |object: ObjectId, part: u32| {
            let per_part = matches!(self.scene.primitives()[object.0 as usize].shape, Shape::Mesh(_));
            (object, if per_part { part } else { 0 })
        };
        // Behind the origin: the same line walked backwards, t negated.
        let backwards = Ray::new(ray.origin, -ray.direction);
        self.scene.for_each_crossing(&backwards, f32::INFINITY, |crossed, crossed_part, t| {
            crossings.push((-t, key(crossed, crossed_part)));
        });
        self.scene.for_each_crossing(ray, t_hit, |crossed, crossed_part, t| {
            crossings.push((t, key(crossed, crossed_part)));
        });
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut containers: Vec<(ObjectId, u32)> = Vec::new();
        for (_, crossed) in crossings {
            toggle(&mut containers, crossed);
        }
        let index_of = |containers: &[(ObjectId, u32)]| {
            containers.last().map_or(1.0, |(last, part)| self.scene.material_at(*last, *part).ior)
        };
        let n1 = index_of(&containers);
        toggle(&mut containers, key(object, part));
        (n1, index_of(&containers))
    }
}

/// "if containers includes i.object then remove it, else append it".
fn toggle(containers: &mut Vec<(ObjectId, u32)>, object: (ObjectId, u32)) {
    match containers.iter().position(|open| *open == object) {
        Some(position) => {
            containers.remove(position);
        }
        None => containers.push(object),
    }
}

/// The book's "schlick(comps)" (ch. 11): Schlick's approximation of the Fresnel reflectance,
/// `r0 + (1 - r0) (1 - cos)^5` with `r0 = ((n1 - n2) / (n1 + n2))^2`, using the transmitted
/// angle's cosine when n1 > n2, and 1 under total internal reflection: glint's
/// [`schlick_reflectance`], which follows the book.
fn schlick(comps: &Computations) -> f32 {
    schlick_reflectance(comps.eye.dot(comps.normal), comps.n1, comps.n2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn comps(eye: Vec3A, normal: Vec3A, n1: f32, n2: f32) -> Computations {
        Computations { over_point: Vec3A::ZERO, under_point: Vec3A::ZERO, eye, normal, n1, n2 }
    }

    #[test]
    fn schlick_as_in_the_book() {
        // Chapter 11's three cases on a glass sphere (ior 1.5) of radius 1 at the origin.
        let half = std::f32::consts::FRAC_1_SQRT_2;
        // "under total internal reflection": from (0, 0, sqrt2/2) up +y, the far hit is
        // (0, sqrt2/2, sqrt2/2), from inside: 1.
        let trapped = comps(-Vec3A::Y, -Vec3A::new(0.0, half, half), 1.5, 1.0);
        assert_eq!(schlick(&trapped), 1.0);
        // "with a perpendicular viewing angle": leaving at (0, 1, 0) along +y: 0.04.
        let straight = schlick(&comps(-Vec3A::Y, -Vec3A::Y, 1.5, 1.0));
        assert!((straight - 0.04).abs() < 1e-6, "{straight}");
        // "with small angle and n2 > n1": entering at (0, 0.99, -sqrt(1 - 0.99^2)) along
        // +z: 0.48873.
        let normal = Vec3A::new(0.0, 0.99, -(1.0_f32 - 0.99 * 0.99).sqrt());
        let grazing = schlick(&comps(-Vec3A::Z, normal, 1.0, 1.5));
        assert!((grazing - 0.48873).abs() < 1e-4, "{grazing}");
    }

    #[test]
    fn toggling_removes_the_open_object_and_keeps_the_order() {
        let (a, b, c) = ((ObjectId(0), 0), (ObjectId(1), 0), (ObjectId(2), 0));
        let mut containers = Vec::new();
        for object in [a, b, c, b] {
            toggle(&mut containers, object);
        }
        assert_eq!(containers, vec![a, c]);
    }
}
