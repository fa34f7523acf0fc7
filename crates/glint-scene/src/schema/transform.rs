//! `transform = [{ scale = 2 }, { rotate_y = 30 }, { translate = [0, 1, 0] }]`: steps
//! applied in the order written, the first to the object first. Angles are in degrees.

use crate::decode::Fields;
use crate::decode::values::{number, numbers, vec3};
use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use crate::suggest;
use glint_core::math::{Affine3A, Transform, Vec3A};

const STEPS: [&str; 7] = ["translate", "scale", "rotate_x", "rotate_y", "rotate_z", "rotate", "matrix"];

/// The composed transform of a step list.
pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> Option<Transform> {
    let Value::Array(steps) = &node.value else {
        diagnostics
            .error(node.span.clone(), format!("expected a list of transform steps, found {}", node.value.kind()))
            .set_help("write transform = [{ translate = [x, y, z] }, { rotate_y = 30 }]");
        return None;
    };
    let mut composed = Some(Transform::IDENTITY);
    for step in steps {
        let next = decode_step(step, diagnostics);
        composed = match (composed, next) {
            (Some(so_far), Some(next)) => Some(so_far.then(&next)),
            _ => None,
        };
    }
    composed
}

fn decode_step(step: &Node, diagnostics: &mut Diagnostics) -> Option<Transform> {
    let Value::Table(entries) = &step.value else {
        diagnostics.error(
            step.span.clone(),
            format!("a transform step must be a table like {{ translate = [0, 1, 0] }}, not {}", step.value.kind()),
        );
        return None;
    };
    let [entry] = entries.as_slice() else {
        diagnostics
            .error(step.span.clone(), format!("a transform step has exactly one key, this one has {}", entries.len()))
            .set_help("split it into one step per operation; they apply in the order written");
        return None;
    };
    let value = &entry.value;
    let transform = match entry.key.as_str() {
        "translate" => Transform::translation(vec3(value, diagnostics)?),
        "scale" => {
            let factors = match value.value {
                Value::Integer(_) | Value::Float(_) => Vec3A::splat(number(value, diagnostics)? as f32),
                _ => vec3(value, diagnostics)?,
            };
            return checked(Transform::scale(factors), value, diagnostics);
        }
        "rotate_x" => Transform::rotation_x(degrees(value, diagnostics)?),
        "rotate_y" => Transform::rotation_y(degrees(value, diagnostics)?),
        "rotate_z" => Transform::rotation_z(degrees(value, diagnostics)?),
        "rotate" => {
            let mut fields = Fields::of(value, "a rotate step", diagnostics)?;
            let axis =
                fields.required("axis", diagnostics).and_then(|n| crate::decode::values::direction(n, diagnostics));
            let angle = fields.required("angle", diagnostics).and_then(|n| degrees(n, diagnostics));
            fields.finish(diagnostics);
            Transform::rotation_axis(axis?, angle?)
        }
        "matrix" => return matrix(value, diagnostics),
        other => {
            diagnostics
                .error(entry.key_span.clone(), format!("unknown transform step `{other}`"))
                .set_help(suggest::hint(other, &STEPS));
            return None;
        }
    };
    Some(transform)
}

fn degrees(node: &Node, diagnostics: &mut Diagnostics) -> Option<f32> {
    number(node, diagnostics).map(|angle| (angle as f32).to_radians())
}

/// A row-major matrix: three rows `[a, b, c, translation]`, or four with `[0, 0, 0, 1]` last.
fn matrix(node: &Node, diagnostics: &mut Diagnostics) -> Option<Transform> {
    let rows = match &node.value {
        Value::Array(rows) if rows.len() == 3 || rows.len() == 4 => rows,
        _ => {
            diagnostics
                .error(node.span.clone(), "a matrix is 3 or 4 rows of 4 numbers")
                .set_help("row-major: [[a, b, c, tx], [d, e, f, ty], [g, h, i, tz]]");
            return None;
        }
    };
    let mut values = Vec::with_capacity(4);
    for row in rows {
        values.push(numbers::<4>(row, diagnostics));
    }
    let values: Option<Vec<[f32; 4]>> = values.into_iter().collect();
    let values = values?;
    if let Some(last) = values.get(3)
        && *last != [0.0, 0.0, 0.0, 1.0]
    {
        diagnostics
            .error(rows[3].span.clone(), "the last row of an affine matrix must be [0, 0, 0, 1]")
            .set_label("projective matrices are not supported");
        return None;
    }
    let column = |c: usize| Vec3A::new(values[0][c], values[1][c], values[2][c]);
    let affine = Affine3A::from_cols(column(0), column(1), column(2), column(3));
    checked(Transform::from_affine(affine), node, diagnostics)
}

fn checked(
    transform: Result<Transform, glint_core::math::TransformError>,
    node: &Node,
    diagnostics: &mut Diagnostics,
) -> Option<Transform> {
    transform
        .map_err(|error| {
            diagnostics.error(node.span.clone(), error.to_string()).set_label("not invertible");
        })
        .ok()
}
