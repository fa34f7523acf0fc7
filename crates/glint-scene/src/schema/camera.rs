//! `[camera]`: a pinhole camera, or with `aperture` (or `f_number` and `focal_length`) a
//! thin lens focused at `focus_distance` or on the point `focus_on`, its aperture round or
//! a polygon of `aperture_blades` sides.

use super::shutter::ShutterDto;
use crate::decode::Fields;
use crate::decode::values::{Bound, integer_in, number, number_in, vec3};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use glint_core::camera::{Aperture, Camera, MAX_APERTURE_BLADES, MIN_APERTURE_BLADES, ThinLens};
use glint_core::math::Vec3A;

/// `[camera]`: a pinhole camera, with a thin lens where the lens keys ask for one.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraDto {
    pub position: Vec3A,
    pub look_at: Vec3A,
    pub up: Vec3A,
    /// Vertical field of view in degrees.
    pub fov: f32,
    /// The thin lens, where `aperture` or `f_number` is given (a radius of 0 is kept: the
    /// camera is then the pinhole).
    pub lens: Option<LensDto>,
    /// The shutter interval of motion blur, where `shutter` is given.
    pub shutter: Option<ShutterDto>,
    /// Where to point at if the camera as a whole is invalid.
    pub anchor: Span,
}

/// The lens keys of `[camera]`, decoded.
#[derive(Clone, Debug, PartialEq)]
pub struct LensDto {
    /// The aperture's radius in scene units, from `aperture` or `focal_length / (2 f_number)`.
    pub radius: f32,
    pub focus: Focus,
    pub aperture: Aperture,
}

/// Where a lens focuses.
#[derive(Clone, Debug, PartialEq)]
pub enum Focus {
    /// `focus_distance`: along the view direction.
    Distance(f32),
    /// `focus_on`: the plane through this point, square to the view.
    On { point: Vec3A, span: Span },
    /// Neither key: the plane through `look_at`.
    LookAt,
}

const LENS_HELP: &str =
    "`aperture` is the lens's radius; `f_number` with `focal_length` give the radius focal_length / (2 f_number)";

pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> Option<CameraDto> {
    let mut fields = Fields::of(node, "[camera]", diagnostics)?;
    let position = fields.required("position", diagnostics).and_then(|n| vec3(n, diagnostics));
    let look_at = fields.required("look_at", diagnostics).and_then(|n| vec3(n, diagnostics));
    let up = fields.optional("up").map_or(Some(Vec3A::Y), |n| vec3(n, diagnostics));
    let fov = fields
        .optional("fov")
        .map_or(Some(45.0), |n| number_in(n, Bound::Exclusive(0.0), Bound::Exclusive(180.0), diagnostics));
    let lens = lens(&mut fields, diagnostics);
    let shutter = fields.optional("shutter").map(|node| super::shutter::decode(node, diagnostics));
    let anchor = fields.anchor();
    fields.finish(diagnostics);
    let shutter = match shutter {
        Some(shutter) => Some(shutter?),
        None => None,
    };
    Some(CameraDto { position: position?, look_at: look_at?, up: up?, fov: fov?, lens: lens?, shutter, anchor })
}

/// The lens keys: `None` if any is wrong, `Some(None)` for a pinhole.
fn lens(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<Option<LensDto>> {
    let positive =
        |node: &Node, diagnostics: &mut Diagnostics| number_in(node, Bound::Exclusive(0.0), Bound::None, diagnostics);
    let errors = diagnostics.len();
    let aperture_node = fields.optional("aperture");
    let f_number_node = fields.optional("f_number");
    let focal_length_node = fields.optional("focal_length");
    let aperture = aperture_node.and_then(|node| {
        let radius = number(node, diagnostics)?;
        if radius < 0.0 {
            diagnostics
                .error(node.span.clone(), format!("an aperture of {radius} is negative"))
                .set_label("must be at least 0")
                .set_help("`aperture` is the lens's radius in scene units; 0 is the pinhole");
            return None;
        }
        Some(radius as f32)
    });
    let f_number = f_number_node.and_then(|n| positive(n, diagnostics));
    let focal_length = focal_length_node.and_then(|n| positive(n, diagnostics));
    let radius = match (aperture_node, f_number_node, focal_length_node) {
        (Some(_), None, None) => aperture,
        (None, Some(_), Some(_)) => f_number
            .zip(focal_length)
            .map(|(f_number, focal_length)| ThinLens::radius_from_f_number(focal_length, f_number)),
        (None, None, None) => None,
        (Some(_), Some(other), _) | (Some(_), None, Some(other)) => {
            diagnostics
                .error(other.span.clone(), "a camera gives `aperture`, or `f_number` with `focal_length`, not both")
                .set_help(LENS_HELP);
            None
        }
        (None, Some(alone), None) => {
            diagnostics.error(alone.span.clone(), "`f_number` needs `focal_length`").set_help(LENS_HELP);
            None
        }
        (None, None, Some(alone)) => {
            diagnostics.error(alone.span.clone(), "`focal_length` needs `f_number`").set_help(LENS_HELP);
            None
        }
    };
    let focus = match (fields.optional("focus_distance"), fields.optional("focus_on")) {
        (None, None) => Some(Focus::LookAt),
        (Some(distance), None) => {
            let value = number(distance, diagnostics)?;
            if value <= 0.0 {
                diagnostics
                    .error(distance.span.clone(), format!("a focus distance of {value} is not in front of the camera"))
                    .set_label("must be greater than 0")
                    .set_help("`focus_distance` is how far ahead of the lens, along the view, the plane in focus is");
                None
            } else {
                Some(Focus::Distance(value as f32))
            }
        }
        (None, Some(point)) => vec3(point, diagnostics).map(|at| Focus::On { point: at, span: point.span.clone() }),
        (Some(_), Some(point)) => {
            diagnostics
                .error(point.span.clone(), "a camera gives `focus_distance` or `focus_on`, not both")
                .set_help("`focus_distance` is the distance along the view; `focus_on` a point whose distance along the view sets it");
            None
        }
    };
    let blades = fields.optional("aperture_blades").and_then(|node| match node.value {
        Value::Integer(few) if few < i64::from(MIN_APERTURE_BLADES) => {
            diagnostics
                .error(node.span.clone(), format!("an aperture of {few} blades is no polygon"))
                .set_label(format!("must be between {MIN_APERTURE_BLADES} and {MAX_APERTURE_BLADES}"))
                .set_help("a polygonal aperture has at least 3 blades; leave `aperture_blades` out for a round one");
            None
        }
        _ => integer_in(node, i64::from(MIN_APERTURE_BLADES), i64::from(MAX_APERTURE_BLADES), diagnostics)
            .map(|blades| blades as u32),
    });
    let rotation_node = fields.optional("aperture_rotation");
    let rotation = rotation_node.and_then(|n| number(n, diagnostics));
    if diagnostics.len() > errors {
        return None;
    }
    let aperture = match blades {
        Some(blades) => {
            Aperture::Polygon { blades, rotation_radians: rotation.map_or(0.0, |degrees| degrees.to_radians() as f32) }
        }
        None => {
            if let Some(node) = rotation_node {
                diagnostics
                    .error(node.span.clone(), "`aperture_rotation` turns a polygonal aperture")
                    .set_help("give `aperture_blades` too, or leave `aperture_rotation` out");
                return None;
            }
            Aperture::Disk
        }
    };
    Some(radius.map(|radius| LensDto { radius, focus: focus.unwrap_or(Focus::LookAt), aperture }))
}

/// The camera `dto` describes, or the place and message of why it cannot be made.
pub fn camera_of(dto: &CameraDto) -> Result<Camera, (Span, String)> {
    let camera = Camera::look_at(dto.position, dto.look_at, dto.up, dto.fov)
        .map_err(|error| (dto.anchor.clone(), format!("invalid camera: {error}")))?;
    let Some(lens) = &dto.lens else { return Ok(camera) };
    let (focus_distance, span) = match &lens.focus {
        Focus::Distance(distance) => (*distance, &dto.anchor),
        Focus::On { point, span } => (camera.view_distance(*point), span),
        Focus::LookAt => (camera.view_distance(dto.look_at), &dto.anchor),
    };
    if lens.radius > 0.0 && focus_distance <= 0.0 {
        return Err((
            span.clone(),
            format!("the camera cannot focus on a point {focus_distance} along its view: it must be in front"),
        ));
    }
    // A pinhole ignores its focus; a lens of radius 0 is one.
    let focus_distance = if focus_distance > 0.0 { focus_distance } else { 1.0 };
    camera
        .with_thin_lens(ThinLens { radius: lens.radius, focus_distance, aperture: lens.aperture })
        .map_err(|error| (dto.anchor.clone(), format!("invalid camera: {error}")))
}
