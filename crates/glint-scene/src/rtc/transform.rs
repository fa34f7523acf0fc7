//! `transform:` lists: `[translate, x, y, z]`, `[scale, x, y, z]`, `[rotate-x, r]` (and `-y`,
//! `-z`, in radians), `[shear, xy, xz, yx, yz, zx, zy]`, and names of transform defines,
//! expanded where they stand. The first entry is applied to the object first.

use super::defines::Defines;
use crate::decode::values::number;
use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use crate::suggest;
use glint_core::math::{Affine3A, Mat3A, Transform, TransformError, Vec3A};

/// The steps a transform list may hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Operation {
    Translate,
    Scale,
    RotateX,
    RotateY,
    RotateZ,
    Shear,
}

const OPERATIONS: [Operation; 6] = [
    Operation::Translate,
    Operation::Scale,
    Operation::RotateX,
    Operation::RotateY,
    Operation::RotateZ,
    Operation::Shear,
];

impl Operation {
    fn name(self) -> &'static str {
        match self {
            Operation::Translate => "translate",
            Operation::Scale => "scale",
            Operation::RotateX => "rotate-x",
            Operation::RotateY => "rotate-y",
            Operation::RotateZ => "rotate-z",
            Operation::Shear => "shear",
        }
    }

    /// What each number means, for "takes 3 numbers (x, y, z)".
    fn arguments(self) -> &'static str {
        match self {
            Operation::Translate | Operation::Scale => "x, y, z",
            Operation::RotateX | Operation::RotateY | Operation::RotateZ => "radians",
            Operation::Shear => "xy, xz, yx, yz, zx, zy",
        }
    }

    fn argument_count(self) -> usize {
        self.arguments().split(", ").count()
    }

    /// The step's map. Rotations are right-handed, as the book's `rotation_x` (chapter 4:
    /// a quarter turn about x takes +y to +z), which glint's rotations are too.
    fn transform(self, values: &[f32]) -> Result<Transform, TransformError> {
        let vector = || Vec3A::new(values[0], values[1], values[2]);
        match self {
            Operation::Translate => Ok(Transform::translation(vector())),
            Operation::Scale => Transform::scale(vector()),
            Operation::RotateX => Ok(Transform::rotation_x(values[0])),
            Operation::RotateY => Ok(Transform::rotation_y(values[0])),
            Operation::RotateZ => Ok(Transform::rotation_z(values[0])),
            Operation::Shear => Transform::from_affine(Affine3A::from_mat3(shearing(values).into())),
        }
    }
}

/// The book's `shearing(xy, xz, yx, yz, zx, zy)` (chapter 4, "Shearing"): each coordinate
/// moves in proportion to the other two, `x' = x + xy y + xz z` and so on. Its rows are
/// `[1, xy, xz]`, `[yx, 1, yz]`, `[zx, zy, 1]`; glam builds matrices from columns.
fn shearing(values: &[f32]) -> Mat3A {
    let [xy, xz, yx, yz, zx, zy] = [values[0], values[1], values[2], values[3], values[4], values[5]];
    Mat3A::from_cols(Vec3A::new(1.0, yx, zx), Vec3A::new(xy, 1.0, zy), Vec3A::new(xz, yz, 1.0))
}

/// A transform list (or the name of one define), composed in order.
pub fn decode(node: &Node, defines: &mut Defines, diagnostics: &mut Diagnostics) -> Option<Transform> {
    let entries = match &node.value {
        Value::Array(entries) => entries.as_slice(),
        Value::String(_) => std::slice::from_ref(node),
        other => {
            diagnostics
                .error(node.span.clone(), format!("a transform is a list of steps, not {}", other.kind()))
                .set_help("write it as [[translate, 1, 2, 3], [scale, 2, 2, 2]], one step per entry");
            return None;
        }
    };
    let mut total = Some(Transform::IDENTITY);
    for entry in entries {
        let step = match &entry.value {
            Value::String(name) => defines.transform(name, &entry.span, diagnostics),
            Value::Array(items) => step(entry, items, diagnostics),
            other => {
                diagnostics
                    .error(entry.span.clone(), format!("expected a transform step, found {}", other.kind()))
                    .set_help("a step is a list such as [translate, 1, 2, 3], or the name of a transform define");
                None
            }
        };
        total = total.zip(step).map(|(before, step)| before.then(&step));
    }
    total
}

/// One `[operation, numbers...]` entry.
fn step(entry: &Node, items: &[Node], diagnostics: &mut Diagnostics) -> Option<Transform> {
    let Some((head, arguments)) = items.split_first() else {
        diagnostics.error(entry.span.clone(), "an empty transform step").set_help("write [translate, x, y, z]");
        return None;
    };
    let Value::String(name) = &head.value else {
        diagnostics
            .error(head.span.clone(), format!("a transform step starts with its name, not {}", head.value.kind()))
            .set_help("write [translate, x, y, z], [scale, x, y, z], [rotate-x, radians] ...");
        return None;
    };
    let Some(operation) = OPERATIONS.iter().copied().find(|operation| operation.name() == name) else {
        let names: Vec<&str> = OPERATIONS.iter().map(|operation| operation.name()).collect();
        diagnostics
            .error(head.span.clone(), format!("unknown transform step `{name}`"))
            .set_help(suggest::hint(name, &names));
        return None;
    };
    if arguments.len() != operation.argument_count() {
        diagnostics
            .error(
                entry.span.clone(),
                format!("`{name}` takes {} ({}), not {}", count(operation), operation.arguments(), arguments.len()),
            )
            .set_label(format!("{} number{}", arguments.len(), if arguments.len() == 1 { "" } else { "s" }));
        return None;
    }
    let values: Vec<Option<f64>> = arguments.iter().map(|argument| number(argument, diagnostics)).collect();
    let values: Vec<f32> = values.into_iter().collect::<Option<Vec<f64>>>()?.into_iter().map(|v| v as f32).collect();
    match operation.transform(&values) {
        Ok(transform) => Some(transform),
        Err(error) => {
            diagnostics.error(entry.span.clone(), format!("invalid `{name}`: {error}"));
            None
        }
    }
}

fn count(operation: Operation) -> String {
    match operation.argument_count() {
        1 => "1 number".to_string(),
        many => format!("{many} numbers"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f32::consts::{FRAC_1_SQRT_2, FRAC_PI_4};

    fn assert_maps(transform: Transform, from: Vec3A, to: Vec3A) {
        let mapped = transform.point(from);
        assert_relative_eq!(mapped.x, to.x, epsilon = 1e-6);
        assert_relative_eq!(mapped.y, to.y, epsilon = 1e-6);
        assert_relative_eq!(mapped.z, to.z, epsilon = 1e-6);
    }

    #[test]
    fn rotations_turn_the_way_the_book_s_tests_do() {
        // The Ray Tracer Challenge, chapter 4, "Rotation": the half-quarter turns.
        let x = Operation::RotateX.transform(&[FRAC_PI_4]).unwrap();
        assert_maps(x, Vec3A::Y, Vec3A::new(0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2));
        let y = Operation::RotateY.transform(&[FRAC_PI_4]).unwrap();
        assert_maps(y, Vec3A::Z, Vec3A::new(FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2));
        let z = Operation::RotateZ.transform(&[FRAC_PI_4]).unwrap();
        assert_maps(z, Vec3A::Y, Vec3A::new(-FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0));
    }

    #[test]
    fn shearing_moves_each_coordinate_in_proportion_to_the_others() {
        // Chapter 4, "Shearing": the six cases of the book's tests, each on (2, 3, 4).
        let cases = [
            ([1.0, 0.0, 0.0, 0.0, 0.0, 0.0], Vec3A::new(5.0, 3.0, 4.0)),
            ([0.0, 1.0, 0.0, 0.0, 0.0, 0.0], Vec3A::new(6.0, 3.0, 4.0)),
            ([0.0, 0.0, 1.0, 0.0, 0.0, 0.0], Vec3A::new(2.0, 5.0, 4.0)),
            ([0.0, 0.0, 0.0, 1.0, 0.0, 0.0], Vec3A::new(2.0, 7.0, 4.0)),
            ([0.0, 0.0, 0.0, 0.0, 1.0, 0.0], Vec3A::new(2.0, 3.0, 6.0)),
            ([0.0, 0.0, 0.0, 0.0, 0.0, 1.0], Vec3A::new(2.0, 3.0, 7.0)),
        ];
        for (values, expected) in cases {
            assert_maps(Operation::Shear.transform(&values).unwrap(), Vec3A::new(2.0, 3.0, 4.0), expected);
        }
    }

    #[test]
    fn every_operation_s_argument_count() {
        let counts: Vec<usize> = OPERATIONS.iter().map(|operation| operation.argument_count()).collect();
        assert_eq!(counts, [3, 3, 1, 1, 1, 6]);
    }
}
