//! `- add: camera`: the image size, the field of view across the longer side of the image in
//! radians, and the view from `from` towards `to` (chapter 7, "Making a Scene").

use super::BookCamera;
use crate::decode::Fields;
use crate::decode::values::{Bound, integer_in, number_in, vec3};
use crate::diagnostic::{Diagnostics, Span};
use glint_core::camera::{Camera, FieldOfView};
use glint_core::render::MAX_IMAGE_SIDE;
use std::f64::consts::PI;

pub const KEYS: [&str; 6] = ["width", "height", "field-of-view", "from", "to", "up"];

/// The camera of an item whose fields are `fields`; `anchor` is its `add`.
pub fn decode(fields: &mut Fields, anchor: &Span, diagnostics: &mut Diagnostics) -> Option<BookCamera> {
    let side = i64::from(MAX_IMAGE_SIDE);
    let width = fields.required("width", diagnostics).and_then(|n| integer_in(n, 1, side, diagnostics));
    let height = fields.required("height", diagnostics).and_then(|n| integer_in(n, 1, side, diagnostics));
    let field_of_view = fields
        .required("field-of-view", diagnostics)
        .and_then(|n| number_in(n, Bound::Exclusive(0.0), Bound::Exclusive(PI), diagnostics));
    let from = fields.required("from", diagnostics).and_then(|n| vec3(n, diagnostics));
    let to = fields.required("to", diagnostics).and_then(|n| vec3(n, diagnostics));
    let up = fields.required("up", diagnostics).and_then(|n| vec3(n, diagnostics));
    let (width, height, field_of_view, from, to, up) = (width?, height?, field_of_view?, from?, to?, up?);
    match Camera::looking(from, to, up, FieldOfView::LongerSideRadians(field_of_view)) {
        Ok(camera) => Some(BookCamera { camera, width: width as u32, height: height as u32 }),
        Err(error) => {
            diagnostics.error(anchor.clone(), format!("invalid camera: {error}"));
            None
        }
    }
}
