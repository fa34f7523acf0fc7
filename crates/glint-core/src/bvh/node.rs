use crate::math::{Bounds3, Ray, Vec3A};

/// One node of the hierarchy, 32 bytes so two fit a cache line (DESIGN.md principle 5).
///
/// Nodes are stored depth first: an interior node's first child is the next node, and its
/// second child is `offset` nodes after it (relative, so that subtrees built apart can be
/// joined without renumbering). A leaf's `offset` is the first of its `count` entries in the
/// item order.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct BvhNode {
    min: [f32; 3],
    offset: u32,
    max: [f32; 3],
    /// Primitives in a leaf; zero for an interior node.
    count: u16,
    /// The axis an interior node was split on, for visiting the nearer child first.
    axis: u16,
}

const _: () = assert!(std::mem::size_of::<BvhNode>() == 32);
const _: () = assert!(std::mem::align_of::<BvhNode>() == 32);

impl BvhNode {
    pub fn leaf(bounds: Bounds3, first: u32, count: u16) -> Self {
        Self { min: bounds.min.to_array(), offset: first, max: bounds.max.to_array(), count, axis: 0 }
    }

    pub fn interior(bounds: Bounds3, axis: usize) -> Self {
        Self { min: bounds.min.to_array(), offset: 0, max: bounds.max.to_array(), count: 0, axis: axis as u16 }
    }

    /// Sets the second child to be `distance` nodes after this one.
    pub fn set_second_child(&mut self, distance: u32) {
        self.offset = distance;
    }

    pub fn bounds(&self) -> Bounds3 {
        Bounds3 { min: Vec3A::from_array(self.min), max: Vec3A::from_array(self.max) }
    }

    #[inline]
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }

    #[inline]
    pub fn offset(&self) -> u32 {
        self.offset
    }

    #[inline]
    pub fn count(&self) -> u32 {
        u32::from(self.count)
    }

    #[inline]
    pub fn axis(&self) -> usize {
        self.axis as usize
    }

    /// Whether the ray enters the box before `t_max` (and after 0).
    ///
    /// The slab test of Kay and Kajiya 1986 with the ray's reciprocal direction, all three
    /// axes at once. An axis where `(min - o) * inv_d` is NaN (the origin on a slab plane of
    /// a ray parallel to it) constrains nothing (pbrt-v4, section 6.1.2). The far distance is widened by
    /// `1 + 2 gamma(3)` so rounding never culls a box the ray touches (pbrt-v4, 6.8.2).
    #[inline]
    pub fn hit_by(&self, ray: &RayBoxTest, t_max: f32) -> bool {
        let min = Vec3A::new(self.min[0], self.min[1], self.min[2]);
        let max = Vec3A::new(self.max[0], self.max[1], self.max[2]);
        let t0 = (min - ray.origin) * ray.inverse_direction;
        let t1 = (max - ray.origin) * ray.inverse_direction;
        // SSE's min and max pass NaN through depending on operand order, so an axis with a
        // NaN is opened on both sides explicitly.
        let unconstrained = t0.is_nan_mask() | t1.is_nan_mask();
        let near = Vec3A::select(unconstrained, Vec3A::NEG_INFINITY, t0.min(t1));
        let far = Vec3A::select(unconstrained, Vec3A::INFINITY, t0.max(t1) * ROUNDING_WIDENING);
        near.max_element().max(0.0) <= far.min_element().min(t_max)
    }
}

/// `1 + 2 gamma(3)`, computed at compile time.
const ROUNDING_WIDENING: f32 = 1.0 + 2.0 * (3.0 * f32::EPSILON * 0.5) / (1.0 - 3.0 * f32::EPSILON * 0.5);

/// A ray prepared for many box tests.
#[derive(Clone, Copy, Debug)]
pub struct RayBoxTest {
    pub origin: Vec3A,
    pub inverse_direction: Vec3A,
    /// Per axis, whether the direction is negative: the second child is then nearer.
    pub negative: [bool; 3],
}

impl RayBoxTest {
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        let inverse_direction = Vec3A::ONE / ray.direction;
        Self {
            origin: ray.origin,
            inverse_direction,
            negative: [ray.direction.x < 0.0, ray.direction.y < 0.0, ray.direction.z < 0.0],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_node() -> BvhNode {
        BvhNode::leaf(Bounds3::new(Vec3A::ZERO, Vec3A::ONE), 0, 1)
    }

    #[test]
    fn axis_parallel_rays_on_a_slab_plane_still_hit() {
        // Origin on the plane y = 0 with direction.y = 0: (0 - 0) * inf is NaN.
        let ray = RayBoxTest::new(&Ray::new(Vec3A::new(-1.0, 0.0, 0.5), Vec3A::X));
        assert!(unit_node().hit_by(&ray, f32::INFINITY));
        let beside = RayBoxTest::new(&Ray::new(Vec3A::new(-1.0, 1.5, 0.5), Vec3A::X));
        assert!(!unit_node().hit_by(&beside, f32::INFINITY));
    }

    #[test]
    fn t_max_and_rays_going_away_cull() {
        let ray = RayBoxTest::new(&Ray::new(Vec3A::new(-2.0, 0.5, 0.5), Vec3A::X));
        assert!(unit_node().hit_by(&ray, 2.5));
        assert!(!unit_node().hit_by(&ray, 1.5));
        let away = RayBoxTest::new(&Ray::new(Vec3A::new(-2.0, 0.5, 0.5), -Vec3A::X));
        assert!(!away.negative[1] && away.negative[0]);
        assert!(!unit_node().hit_by(&away, f32::INFINITY));
    }
}
