//! Which media a ray is inside, and what index of refraction each surface it meets separates.
//!
//! Seed: "keep track of the medium through which the ray is passing"; for interpenetrating
//! objects, "track how many objects the ray is inside and keep an array of
//! objects/materials". Each ray carries that array by value: a small fixed-size stack of the
//! interiors it has entered and not yet left.
//!
//! With priorities this is the nested-dielectric scheme of Schmidt and Budge, "Simple Nested
//! Dielectrics in Ray Traced Images" (Journal of Graphics Tools 7(2), 2002): where media
//! overlap, the one with the highest priority fills the overlap (among equals, the one
//! entered last), and a surface of any other medium there is a *false hit*: no interface,
//! the ray goes on unchanged. Water modelled slightly into the wall of its glass therefore
//! meets glass, not water, at the wall.

use crate::scene::{Interior, ObjectId};

/// How many overlapping media a ray can be inside at once.
pub const MEDIA_STACK_CAPACITY: usize = 8;

/// The interiors a ray is inside, in the order it entered them, by their objects: a ray
/// carries its stack by value into every child, so it is kept small (36 bytes, not the 100
/// of whole [`Interior`]s, whose copies every render paid for: docs/performance.md), and
/// each object's medium is looked up in the scene (`interior_of`) where a surface is crossed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MediaStack {
    objects: [ObjectId; MEDIA_STACK_CAPACITY],
    len: u8,
}

/// The result of a ray meeting the surface of an interior.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transition {
    /// The surface separates nothing here (Schmidt and Budge's false hit).
    pub is_false_hit: bool,
    /// Index of the medium the ray comes from and of the one it goes into.
    pub mu1: f32,
    pub mu2: f32,
    /// The stack after crossing.
    pub after: MediaStack,
    /// The stack was full, so the medium entered could not be recorded.
    pub overflowed: bool,
}

const NO_OBJECT: ObjectId = ObjectId(u32::MAX);

impl Default for MediaStack {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl MediaStack {
    pub const EMPTY: Self = Self { objects: [NO_OBJECT; MEDIA_STACK_CAPACITY], len: 0 };

    /// A stack holding `interiors`, entered in the order given (lowest priority first).
    pub fn from_interiors(interiors: &[Interior]) -> Self {
        let mut stack = Self::EMPTY;
        for interior in interiors.iter().take(MEDIA_STACK_CAPACITY) {
            stack.push(interior.object);
        }
        stack
    }

    /// The objects whose interiors the ray is inside, in the order it entered them.
    pub fn objects(&self) -> &[ObjectId] {
        &self.objects[..self.len as usize]
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The medium the ray is in: the highest priority, the latest entered among equals.
    /// `interior_of` gives each object's medium (the scene's [`crate::scene::Scene::interior_of`]).
    #[inline]
    pub fn current(&self, interior_of: impl Fn(ObjectId) -> Option<Interior>) -> Option<Interior> {
        match self.len {
            // Outside everything, or inside one medium: most rays, answered without a search.
            0 => None,
            1 => interior_of(self.objects[0]),
            // `max_by_key` keeps the last of equal maxima: the latest entered.
            _ => {
                self.objects().iter().filter_map(|&object| interior_of(object)).max_by_key(|interior| interior.priority)
            }
        }
    }

    /// Index of the medium the ray is in.
    pub fn ior(&self, outside_ior: f32, interior_of: impl Fn(ObjectId) -> Option<Interior>) -> f32 {
        self.current(interior_of).map_or(outside_ior, |interior| interior.ior)
    }

    fn position(&self, object: ObjectId) -> Option<usize> {
        self.objects().iter().position(|&entry| entry == object)
    }

    fn push(&mut self, object: ObjectId) -> bool {
        if (self.len as usize) < MEDIA_STACK_CAPACITY {
            self.objects[self.len as usize] = object;
            self.len += 1;
            true
        } else {
            false
        }
    }

    fn remove(&mut self, index: usize) {
        let len = self.len as usize;
        // A loop of at most MEDIA_STACK_CAPACITY moves, not a call of `memmove`.
        for slot in index..len - 1 {
            self.objects[slot] = self.objects[slot + 1];
        }
        self.objects[len - 1] = NO_OBJECT;
        self.len -= 1;
    }

    /// A ray enters `interior` through its front face. Always inlined: once per hit on a
    /// medium, and out of line it cost whitted 1 % of its instructions (callgrind).
    #[inline(always)]
    pub fn enter(
        &self,
        interior: Interior,
        outside_ior: f32,
        interior_of: impl Fn(ObjectId) -> Option<Interior>,
    ) -> Transition {
        let mut after = *self;
        // Already inside by our count means an exit was missed (coincident surfaces);
        // forget the stale entry so the medium is not counted twice.
        if let Some(stale) = after.position(interior.object) {
            after.remove(stale);
        }
        let from = after.current(interior_of);
        let is_false_hit = from.is_some_and(|current| current.priority > interior.priority);
        let mu1 = from.map_or(outside_ior, |current| current.ior);
        let overflowed = !after.push(interior.object);
        Transition { is_false_hit, mu1, mu2: interior.ior, after, overflowed }
    }

    /// A ray leaves `interior` through its back face; always inlined, as [`Self::enter`].
    #[inline(always)]
    pub fn leave(
        &self,
        interior: Interior,
        outside_ior: f32,
        interior_of: impl Fn(ObjectId) -> Option<Interior>,
    ) -> Transition {
        let Some(index) = self.position(interior.object) else {
            // Leaving a medium the ray never entered (it started inside, or the entry was
            // lost to overflow): treat it as going from that medium into the current one.
            return Transition {
                is_false_hit: false,
                mu1: interior.ior,
                mu2: self.ior(outside_ior, interior_of),
                after: *self,
                overflowed: false,
            };
        };
        let mut after = *self;
        after.remove(index);
        if after.is_empty() {
            // Out of the only medium the ray was in, which was therefore current.
            return Transition { is_false_hit: false, mu1: interior.ior, mu2: outside_ior, after, overflowed: false };
        }
        let was_current = self.current(&interior_of).is_some_and(|current| current.object == interior.object);
        Transition {
            is_false_hit: !was_current,
            mu1: interior.ior,
            mu2: after.ior(outside_ior, interior_of),
            after,
            overflowed: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn medium(object: u32, ior: f32, priority: i32) -> Interior {
        Interior { object: ObjectId(object), ior, priority }
    }

    /// The media of a test's objects, by object, as a scene's `interior_of` gives them.
    fn lookup(media: &[Interior]) -> impl Fn(ObjectId) -> Option<Interior> + '_ {
        move |object| media.iter().find(|interior| interior.object == object).copied()
    }

    const GLASS: f32 = 1.51;
    const WATER: f32 = 1.333;

    #[test]
    fn entering_glass_then_water_then_leaving_both_gives_each_pair_in_order() {
        // Water (priority 2) fills a cavity of a glass (priority 1): glass, water, glass, air.
        let glass = medium(0, GLASS, 1);
        let water = medium(1, WATER, 2);
        let media = [glass, water];
        let into_glass = MediaStack::EMPTY.enter(glass, 1.0, lookup(&media));
        assert_eq!((into_glass.mu1, into_glass.mu2, into_glass.is_false_hit), (1.0, GLASS, false));
        let into_water = into_glass.after.enter(water, 1.0, lookup(&media));
        assert_eq!((into_water.mu1, into_water.mu2, into_water.is_false_hit), (GLASS, WATER, false));
        let out_of_water = into_water.after.leave(water, 1.0, lookup(&media));
        assert_eq!((out_of_water.mu1, out_of_water.mu2, out_of_water.is_false_hit), (WATER, GLASS, false));
        let out_of_glass = out_of_water.after.leave(glass, 1.0, lookup(&media));
        assert_eq!((out_of_glass.mu1, out_of_glass.mu2, out_of_glass.is_false_hit), (GLASS, 1.0, false));
        assert!(out_of_glass.after.is_empty());
    }

    #[test]
    fn a_lower_priority_surface_inside_a_higher_priority_medium_is_a_false_hit() {
        // Water (priority 1) modelled into the wall of a glass (priority 2).
        let glass = medium(0, GLASS, 2);
        let water = medium(1, WATER, 1);
        let media = [glass, water];
        let in_glass = MediaStack::EMPTY.enter(glass, 1.0, lookup(&media)).after;
        let water_surface_in_wall = in_glass.enter(water, 1.0, lookup(&media));
        assert!(water_surface_in_wall.is_false_hit);
        // Leaving the glass wall into the water: glass to water, a real interface.
        let into_water = water_surface_in_wall.after.leave(glass, 1.0, lookup(&media));
        assert_eq!((into_water.mu1, into_water.mu2, into_water.is_false_hit), (GLASS, WATER, false));
        assert_eq!(into_water.after.current(lookup(&media)), Some(water));
    }

    #[test]
    fn leaving_a_medium_that_is_not_current_is_a_false_hit() {
        // Two equal-priority spheres overlap: the overlap belongs to the one entered last.
        let first = medium(0, 1.5, 0);
        let second = medium(1, 2.0, 0);
        let media = [first, second];
        let both = MediaStack::EMPTY.enter(first, 1.0, lookup(&media)).after.enter(second, 1.0, lookup(&media));
        assert_eq!((both.mu1, both.mu2, both.is_false_hit), (1.5, 2.0, false));
        let leave_first = both.after.leave(first, 1.0, lookup(&media));
        assert!(leave_first.is_false_hit);
        let leave_second = leave_first.after.leave(second, 1.0, lookup(&media));
        assert_eq!((leave_second.mu1, leave_second.mu2), (2.0, 1.0));
    }

    #[test]
    fn leaving_a_medium_never_entered_goes_into_the_current_one() {
        let glass = medium(0, GLASS, 0);
        let out = MediaStack::EMPTY.leave(glass, 1.0003, lookup(&[glass]));
        assert_eq!((out.mu1, out.mu2, out.is_false_hit), (GLASS, 1.0003, false));
    }

    #[test]
    fn a_full_stack_reports_overflow_instead_of_losing_entries() {
        let mut media: Vec<Interior> = (0..MEDIA_STACK_CAPACITY as u32).map(|object| medium(object, 1.5, 0)).collect();
        media.push(medium(99, 1.7, 0));
        let mut stack = MediaStack::EMPTY;
        for interior in &media[..MEDIA_STACK_CAPACITY] {
            stack = stack.enter(*interior, 1.0, lookup(&media)).after;
        }
        let one_more = stack.enter(media[MEDIA_STACK_CAPACITY], 1.0, lookup(&media));
        assert!(one_more.overflowed);
        assert_eq!(one_more.after.objects().len(), MEDIA_STACK_CAPACITY);
        assert_eq!(one_more.after, stack);
    }
}
