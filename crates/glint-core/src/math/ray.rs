use glam::Vec3A;

/// A ray `origin + t * direction`. Camera, reflected and refracted rays carry a unit
/// direction; shadow feelers to a point carry `light - origin`, so `t = 1` is the light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3A,
    pub direction: Vec3A,
}

impl Ray {
    #[inline]
    pub fn new(origin: Vec3A, direction: Vec3A) -> Self {
        Self { origin, direction }
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: f32) -> Vec3A {
        self.origin + self.direction * t
    }
}
