//! Closed forms of the seed's optics: reflection, Snell's law, the critical angle and total
//! internal reflection, for every medium of the seed's table.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::material::Medium;
use glint_core::math::Vec3A;
use glint_core::math::optics::{critical_angle, normal_incidence_reflectance, reflect, refract};

/// The unit incoming direction at `theta` from the normal `+y`, travelling down in the x-y plane.
fn incoming(theta: f64) -> Vec3A {
    Vec3A::new(theta.sin() as f32, -(theta.cos() as f32), 0.0)
}

const UP: Vec3A = Vec3A::Y;

#[test]
fn reflection_mirrors_the_angle_and_stays_in_the_plane() {
    // R = I - 2 (I . N) N: I = (1, -1, 0)/sqrt 2 off the floor gives (1, 1, 0)/sqrt 2.
    let i = Vec3A::new(1.0, -1.0, 0.0).normalize();
    let r = reflect(i, UP);
    assert_relative_eq!(r.x, i.x, epsilon = 1e-7);
    assert_relative_eq!(r.y, -i.y, epsilon = 1e-7);
    // Coplanar with I and N, unit length, equal angles to the normal.
    let tilted_normal = Vec3A::new(0.3, 1.0, -0.2).normalize();
    let i = Vec3A::new(0.5, -0.7, 0.1).normalize();
    let r = reflect(i, tilted_normal);
    assert_relative_eq!(r.length(), 1.0, epsilon = 1e-6);
    assert_relative_eq!(r.dot(tilted_normal), -i.dot(tilted_normal), epsilon = 1e-6);
    assert_relative_eq!(i.cross(tilted_normal).dot(r), 0.0, epsilon = 1e-6);
}

#[test]
fn snell_holds_from_vacuum_into_every_medium_of_the_table() {
    for medium in Medium::ALL {
        let n2 = f64::from(medium.ior());
        for degrees in [0.0f64, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0] {
            let theta = degrees.to_radians();
            let t = refract(incoming(theta), UP, (1.0 / n2) as f32).expect("no TIR going into a denser medium");
            assert_relative_eq!(t.length(), 1.0, epsilon = 1e-5);
            // mu1 sin(theta) = mu2 sin(phi), with sin(phi) the tangential part of T.
            assert_relative_eq!(theta.sin(), n2 * f64::from(t.x), epsilon = 1e-5);
            // Seed: into a slower medium the ray bends towards the normal.
            assert!(f64::from(t.x) <= theta.sin() + 1e-7, "{} at {degrees} degrees", medium.name());
            assert!(t.y < 0.0, "the refracted ray goes on into the medium");
        }
    }
}

#[test]
fn the_critical_angle_of_every_medium_into_air_is_asin_mu2_over_mu1() {
    let air = f64::from(Medium::Air.ior());
    for medium in Medium::ALL {
        let n1 = f64::from(medium.ior());
        let expected = if n1 > air { Some((air / n1).asin()) } else { None };
        let got = critical_angle(medium.ior(), Medium::Air.ior()).map(f64::from);
        match (expected, got) {
            (Some(expected), Some(got)) => assert_relative_eq!(expected, got, epsilon = 1e-6),
            (None, None) => {}
            other => panic!("{}: {other:?}", medium.name()),
        }
    }
    // Two values a student can check by hand: glass 41.47 degrees, diamond 24.42 degrees.
    assert_relative_eq!(critical_angle(1.51, 1.0).unwrap().to_degrees(), 41.47, epsilon = 0.01);
    assert_relative_eq!(critical_angle(2.417, 1.0).unwrap().to_degrees(), 24.44, epsilon = 0.01);
}

#[test]
fn total_internal_reflection_begins_exactly_past_the_critical_angle() {
    let air = Medium::Air.ior();
    for medium in Medium::ALL.into_iter().filter(|medium| medium.ior() > air) {
        let mu = medium.ior() / air;
        let critical = f64::from(critical_angle(medium.ior(), air).unwrap());
        let just_below = refract(incoming(critical - 1e-4), UP, mu);
        let just_above = refract(incoming(critical + 1e-4), UP, mu);
        let t = just_below.unwrap_or_else(|| panic!("{} refracts below the critical angle", medium.name()));
        // Just below, the ray leaves almost grazing the surface (phi near 90 degrees).
        assert!(t.y.abs() < 0.05, "{}: {t:?}", medium.name());
        assert!(just_above.is_none(), "{} reflects totally above the critical angle", medium.name());
    }
}

#[test]
fn out_of_a_medium_below_the_critical_angle_snell_holds_the_other_way() {
    // Water to air at 30 degrees: sin(phi) = 1.333 sin(30) = 0.6665.
    let t = refract(incoming(30f64.to_radians()), UP, 1.333).unwrap();
    assert_relative_eq!(t.x, 0.6665, epsilon = 1e-5);
}

#[test]
fn normal_incidence_reflectance_of_glass_is_four_percent() {
    assert_relative_eq!(normal_incidence_reflectance(1.0, 1.5), 0.04, epsilon = 1e-7);
    assert_relative_eq!(normal_incidence_reflectance(1.5, 1.0), 0.04, epsilon = 1e-7);
}
