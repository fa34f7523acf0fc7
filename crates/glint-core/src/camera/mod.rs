//! The camera: where rays start and which way they go for each point of the film. A
//! pinhole by default; with a thin lens (thin_lens.rs) its rays start over an aperture
//! (aperture.rs) and the scene has a depth of field.

mod aperture;
mod motion;
mod thin_lens;

pub use aperture::{Aperture, MAX_APERTURE_BLADES, MIN_APERTURE_BLADES, concentric_disk, polygon_point};
pub use motion::{CameraMotion, CameraPose};
pub use thin_lens::ThinLens;

use crate::math::{Ray, Vec3A};
use thin_lens::LensRays;

/// Why a camera cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CameraError {
    #[error("the camera looks at its own position")]
    LooksAtItself,
    #[error("the up vector is parallel to the viewing direction")]
    UpParallelToView,
    #[error("the field of view must be between 0 and 180 degrees, not {0}")]
    FieldOfView(f32),
    #[error("the aperture's radius must be 0 or more, not {0}")]
    ApertureRadius(f32),
    #[error("the focus distance must be greater than 0, not {0}")]
    FocusDistance(f32),
    #[error("a polygonal aperture has 3 to 32 blades, not {0}")]
    ApertureBlades(u32),
    #[error("the aperture's rotation must be finite, not {0}")]
    ApertureRotation(f32),
}

/// How wide a camera sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FieldOfView {
    /// The angle from the top edge of the image to the bottom (glint's and POV-Ray's `fov`
    /// is horizontal; glint's scene format gives the vertical one).
    VerticalDegrees(f32),
    /// The angle across the longer side of the image, as The Ray Tracer Challenge's camera
    /// (chapter 7) defines `field_of_view`: `half_view = tan(fov / 2)` is half the width of a
    /// landscape image at distance 1, half the height of a portrait one.
    LongerSideRadians(f32),
}

/// A camera: a pinhole, or a thin lens ([`Camera::with_thin_lens`]).
///
/// The view is left-handed, as in POV-Ray and The Ray Tracer Challenge, so their scenes
/// look the same here: with `up` along +y and the camera looking along +z, +x is to the
/// right of the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    position: Vec3A,
    forward: Vec3A,
    right: Vec3A,
    up: Vec3A,
    field_of_view: FieldOfView,
    /// `None` for a pinhole, and for a lens of radius 0, which is one.
    lens: Option<ThinLens>,
}

impl Camera {
    /// A camera at `position` looking at `target`, `vertical_fov_degrees` from the top of
    /// the image to the bottom.
    pub fn look_at(position: Vec3A, target: Vec3A, up: Vec3A, vertical_fov_degrees: f32) -> Result<Self, CameraError> {
        Self::looking(position, target, up, FieldOfView::VerticalDegrees(vertical_fov_degrees))
    }

    /// A camera at `position` looking at `target` that sees `field_of_view`.
    pub fn looking(position: Vec3A, target: Vec3A, up: Vec3A, field_of_view: FieldOfView) -> Result<Self, CameraError> {
        let degrees = match field_of_view {
            FieldOfView::VerticalDegrees(degrees) => degrees,
            FieldOfView::LongerSideRadians(radians) => radians.to_degrees(),
        };
        if !(degrees > 0.0 && degrees < 180.0) {
            return Err(CameraError::FieldOfView(degrees));
        }
        let forward = (target - position).try_normalize().ok_or(CameraError::LooksAtItself)?;
        let right = up.cross(forward).try_normalize().ok_or(CameraError::UpParallelToView)?;
        Ok(Self { position, forward, right, up: forward.cross(right), field_of_view, lens: None })
    }

    /// This camera with a thin lens in place of its pinhole. A lens of radius 0 is the
    /// pinhole, and the camera stays one: its rays are the pinhole's bit for bit.
    pub fn with_thin_lens(self, lens: ThinLens) -> Result<Self, CameraError> {
        lens.check()?;
        Ok(Self { lens: (lens.radius > 0.0).then_some(lens), ..self })
    }

    /// The thin lens, if the camera has one of radius above 0.
    pub fn lens(&self) -> Option<ThinLens> {
        self.lens
    }

    /// The unit view direction.
    pub fn forward(&self) -> Vec3A {
        self.forward
    }

    /// How far ahead of the camera `point` is, along the view direction: the focus
    /// distance that puts `point` in the plane of focus (negative behind the camera).
    pub fn view_distance(&self, point: Vec3A) -> f32 {
        (point - self.position).dot(self.forward)
    }

    pub fn field_of_view(&self) -> FieldOfView {
        self.field_of_view
    }

    pub fn position(&self) -> Vec3A {
        self.position
    }

    /// The rays of a film `width` x `height` pixels.
    pub fn film_rays(&self, width: u32, height: u32) -> FilmRays {
        let aspect = width as f32 / height as f32;
        let (half_width, half_height) = match self.field_of_view {
            FieldOfView::VerticalDegrees(degrees) => {
                let half_height = (degrees.to_radians() * 0.5).tan();
                (half_height * width as f32 / height as f32, half_height)
            }
            FieldOfView::LongerSideRadians(radians) => {
                let half_view = (radians * 0.5).tan();
                if aspect >= 1.0 { (half_view, half_view / aspect) } else { (half_view * aspect, half_view) }
            }
        };
        FilmRays {
            origin: self.position,
            top_left: self.forward - half_width * self.right + half_height * self.up,
            step_right: self.right * (2.0 * half_width / width as f32),
            step_down: -self.up * (2.0 * half_height / height as f32),
            lens: self.lens.map(|lens| LensRays::new(&lens, self.right, self.up)),
        }
    }
}

/// Camera rays for one film size.
#[derive(Clone, Copy, Debug)]
pub struct FilmRays {
    origin: Vec3A,
    top_left: Vec3A,
    step_right: Vec3A,
    step_down: Vec3A,
    lens: Option<LensRays>,
}

impl FilmRays {
    /// The ray through film position `(x, y)`, in pixels from the top-left corner; the
    /// centre of pixel `(i, j)` is `(i + 0.5, j + 0.5)`.
    #[inline]
    pub fn ray(&self, x: f32, y: f32) -> Ray {
        let direction = self.top_left + x * self.step_right + y * self.step_down;
        Ray::new(self.origin, direction.normalize())
    }

    /// Whether the camera has a lens, whose rays [`Self::lens_ray`] gives; without one
    /// every ray is [`Self::ray`]'s.
    #[inline]
    pub fn has_lens(&self) -> bool {
        self.lens.is_some()
    }

    /// The ray through film position `(x, y)` from the point of the lens that `lens_sample`
    /// (in `[0, 1)^2`, uniform) picks, through the point of the plane of focus that the
    /// pinhole ray [`Self::ray`] meets. Without a lens, [`Self::ray`]. Not inlined: the
    /// lens's arithmetic stays out of the render's per-sample function, whose inlining of
    /// the tracer a pinhole's renders depend on.
    #[inline(never)]
    pub fn lens_ray(&self, x: f32, y: f32, lens_sample: [f32; 2]) -> Ray {
        match &self.lens {
            None => self.ray(x, y),
            Some(lens) => lens.ray(self.origin, self.top_left + x * self.step_right + y * self.step_down, lens_sample),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_centre_of_the_film_looks_at_the_target() {
        let camera = Camera::look_at(Vec3A::ZERO, Vec3A::new(0.0, 0.0, 5.0), Vec3A::Y, 90.0).unwrap();
        let ray = camera.film_rays(100, 50).ray(50.0, 25.0);
        assert_relative_eq!(ray.direction.z, 1.0);
    }

    #[test]
    fn the_top_edge_is_half_the_vertical_field_of_view_up_and_x_grows_to_the_right() {
        let camera = Camera::look_at(Vec3A::ZERO, Vec3A::new(0.0, 0.0, -1.0), Vec3A::Y, 90.0).unwrap();
        let rays = camera.film_rays(200, 100);
        let top = rays.ray(100.0, 0.0).direction;
        assert_relative_eq!(top.y, -top.z, epsilon = 1e-6);
        // Left-handed view: looking down -z with y up, +x is to the left...
        assert!(rays.ray(200.0, 50.0).direction.x < 0.0);
        // ...and looking down +z it is to the right.
        let forward = Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 90.0).unwrap().film_rays(200, 100);
        assert!(forward.ray(200.0, 50.0).direction.x > 0.0);
    }

    #[test]
    fn degenerate_cameras_are_rejected() {
        assert_eq!(Camera::look_at(Vec3A::ONE, Vec3A::ONE, Vec3A::Y, 45.0), Err(CameraError::LooksAtItself));
        assert_eq!(Camera::look_at(Vec3A::ZERO, Vec3A::Y, Vec3A::Y, 45.0), Err(CameraError::UpParallelToView));
        assert_eq!(Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 180.0), Err(CameraError::FieldOfView(180.0)));
    }

    #[test]
    fn the_book_s_field_of_view_spans_the_longer_side() {
        // The Ray Tracer Challenge, chapter 7: a 200 x 125 camera with a field of view of
        // pi / 2 has pixels 0.01 wide, so its corner pixel (0, 0) looks 0.995 left and 0.62
        // up at distance 1 (half width 1, half height 0.625, minus half a pixel).
        let book = FieldOfView::LongerSideRadians(std::f32::consts::FRAC_PI_2);
        for (width, height) in [(200, 125), (125, 200)] {
            let camera = Camera::looking(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, book).unwrap();
            let corner = camera.film_rays(width, height).ray(0.5, 0.5).direction;
            let (across, up) = if width > height { (0.995, 0.62) } else { (0.62, 0.995) };
            assert_relative_eq!(corner.x / corner.z, -across, epsilon = 1e-5);
            assert_relative_eq!(corner.y / corner.z, up, epsilon = 1e-5);
        }
        // The book's "ray through the center of the canvas" of a 201 x 101 camera.
        let camera = Camera::looking(Vec3A::ZERO, -Vec3A::Z, Vec3A::Y, book).unwrap();
        let centre = camera.film_rays(201, 101).ray(100.5, 50.5);
        assert_relative_eq!(centre.direction.z, -1.0);
    }
}
