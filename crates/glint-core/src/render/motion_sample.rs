//! A sample of a scene with motion blur: its time in the shutter, the camera there, and a
//! camera ray that carries the time down its tree.

use super::{PixelRenderer, shutter_fraction};
use crate::integrator::{RayCounters, RayState, SamplePurpose, SampleStream, TraceRecorder};
use crate::math::Color;
use crate::math::motion::Shutter;

impl PixelRenderer<'_> {
    /// [`PixelRenderer::sample_recorded`] in a scene with motion blur: the sample's time in
    /// the shutter interval from its stream ([`shutter_fraction`]), the camera's rays there,
    /// and a camera ray that carries the time down its tree. Kept out of line, so a still's
    /// samples keep their code.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub(super) fn sample_in_motion<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        index: u32,
        (film_x, film_y): (f32, f32),
        stream: &SampleStream,
        shutter: Shutter,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let count = self.samples_per_axis * self.samples_per_axis;
        let time = shutter.time_at(shutter_fraction(x, y, index, count, stream));
        let scene = self.tracer.scene();
        let moved_rays;
        let rays = match scene.motion().and_then(|motion| motion.camera.as_ref()) {
            Some(camera) => {
                moved_rays = camera.at(time).film_rays(self.width, self.height);
                &moved_rays
            }
            None => &self.rays,
        };
        let ray = if rays.has_lens() {
            rays.lens_ray(film_x, film_y, stream.get_2d(SamplePurpose::Lens))
        } else {
            rays.ray(film_x, film_y)
        };
        counters.camera += 1;
        let state = RayState::camera(self.camera_media, *stream).at_time(time);
        recorder.sample_time(time);
        let color = self.tracer.trace(&ray, &state, counters, recorder);
        if color.is_finite() {
            color
        } else {
            counters.non_finite_samples += 1;
            Color::BLACK
        }
    }
}
