//! Typed readers for single values. Each reports a mismatch at the value's place and
//! returns `None`, so decoding goes on and collects further errors.

use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use crate::suggest;
use glint_core::material::Medium;
use glint_core::math::{Color, Vec2, Vec3A};
use glint_io::srgb::linear_from_srgb;

fn mismatch(node: &Node, expected: &str, diagnostics: &mut Diagnostics) {
    diagnostics
        .error(node.span.clone(), format!("expected {expected}, found {}", node.value.kind()))
        .set_label(format!("expected {expected}"));
}

/// A finite number; integers are accepted.
pub fn number(node: &Node, diagnostics: &mut Diagnostics) -> Option<f64> {
    let value = match node.value {
        Value::Integer(integer) => integer as f64,
        Value::Float(float) => float,
        _ => {
            mismatch(node, "a number", diagnostics);
            return None;
        }
    };
    if !value.is_finite() {
        diagnostics.error(node.span.clone(), "numbers must be finite").set_label("not a finite number");
        return None;
    }
    if value.abs() > f64::from(f32::MAX) {
        diagnostics.error(node.span.clone(), "number out of range").set_label("too large for a scene");
        return None;
    }
    Some(value)
}

/// A number within `min ..= max` (a bound of `None` is open), as `f32`.
pub fn number_in(node: &Node, min: Bound, max: Bound, diagnostics: &mut Diagnostics) -> Option<f32> {
    let value = number(node, diagnostics)?;
    let low_ok = match min {
        Bound::None => true,
        Bound::Inclusive(low) => value >= low,
        Bound::Exclusive(low) => value > low,
    };
    let high_ok = match max {
        Bound::None => true,
        Bound::Inclusive(high) => value <= high,
        Bound::Exclusive(high) => value < high,
    };
    if low_ok && high_ok {
        Some(value as f32)
    } else {
        diagnostics
            .error(node.span.clone(), format!("{value} is out of range"))
            .set_label(format!("must be {}", describe_range(min, max)));
        None
    }
}

/// One end of an allowed range.
#[derive(Clone, Copy, Debug)]
pub enum Bound {
    None,
    Inclusive(f64),
    Exclusive(f64),
}

fn describe_range(min: Bound, max: Bound) -> String {
    match (min, max) {
        (Bound::Exclusive(0.0), Bound::None) => "greater than 0".to_string(),
        (Bound::Inclusive(0.0), Bound::None) => "at least 0".to_string(),
        (Bound::Inclusive(low), Bound::None) => format!("at least {low}"),
        (Bound::Exclusive(low), Bound::None) => format!("greater than {low}"),
        (Bound::None, Bound::Inclusive(high)) => format!("at most {high}"),
        (Bound::None, Bound::Exclusive(high)) => format!("less than {high}"),
        (Bound::Inclusive(low), Bound::Inclusive(high)) => format!("between {low} and {high}"),
        (Bound::Exclusive(low), Bound::Exclusive(high)) => format!("strictly between {low} and {high}"),
        (Bound::Exclusive(low), Bound::Inclusive(high)) => format!("greater than {low} and at most {high}"),
        (Bound::Inclusive(low), Bound::Exclusive(high)) => format!("at least {low} and less than {high}"),
        (Bound::None, Bound::None) => "a number".to_string(),
    }
}

/// A whole number within `min ..= max`.
pub fn integer_in(node: &Node, min: i64, max: i64, diagnostics: &mut Diagnostics) -> Option<i64> {
    let Value::Integer(value) = node.value else {
        mismatch(node, "an integer", diagnostics);
        return None;
    };
    if (min..=max).contains(&value) {
        Some(value)
    } else {
        diagnostics
            .error(node.span.clone(), format!("{value} is out of range"))
            .set_label(format!("must be between {min} and {max}"));
        None
    }
}

pub fn boolean(node: &Node, diagnostics: &mut Diagnostics) -> Option<bool> {
    match node.value {
        Value::Bool(value) => Some(value),
        _ => {
            mismatch(node, "true or false", diagnostics);
            None
        }
    }
}

pub fn string<'doc>(node: &'doc Node, diagnostics: &mut Diagnostics) -> Option<&'doc str> {
    match &node.value {
        Value::String(text) => Some(text),
        _ => {
            mismatch(node, "a string", diagnostics);
            None
        }
    }
}

/// One of a fixed set of names, with "did you mean" for a misspelling.
pub fn choice<T: Copy>(node: &Node, options: &[(&'static str, T)], diagnostics: &mut Diagnostics) -> Option<T> {
    let name = string(node, diagnostics)?;
    if let Some((_, value)) = options.iter().find(|(option, _)| *option == name) {
        return Some(*value);
    }
    let names: Vec<&str> = options.iter().map(|(option, _)| *option).collect();
    diagnostics.error(node.span.clone(), format!("unknown value `{name}`")).set_help(suggest::hint(name, &names));
    None
}

/// An array of exactly `N` finite numbers.
pub fn numbers<const N: usize>(node: &Node, diagnostics: &mut Diagnostics) -> Option<[f32; N]> {
    let Value::Array(items) = &node.value else {
        mismatch(node, &format!("an array of {N} numbers"), diagnostics);
        return None;
    };
    if items.len() != N {
        diagnostics
            .error(node.span.clone(), format!("expected {N} numbers, found {}", items.len()))
            .set_label(format!("expected {N} numbers"));
        return None;
    }
    let mut values = [0.0f32; N];
    let mut ok = true;
    for (slot, item) in values.iter_mut().zip(items) {
        match number(item, diagnostics) {
            Some(value) => *slot = value as f32,
            None => ok = false,
        }
    }
    ok.then_some(values)
}

/// A point or vector `[x, y, z]`.
pub fn vec3(node: &Node, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    numbers::<3>(node, diagnostics).map(Vec3A::from_array)
}

/// A direction `[x, y, z]` that is not zero, normalised.
pub fn direction(node: &Node, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    let vector = vec3(node, diagnostics)?;
    let unit = vector.try_normalize();
    if unit.is_none() {
        diagnostics.error(node.span.clone(), "a direction cannot be zero").set_label("zero vector");
    }
    unit
}

/// Texture coordinates `[u, v]`.
pub fn vec2(node: &Node, diagnostics: &mut Diagnostics) -> Option<Vec2> {
    numbers::<2>(node, diagnostics).map(Vec2::from_array)
}

/// A linear RGB colour: `[r, g, b]`, a single number (grey), or `"#rrggbb"` (sRGB, as
/// colour pickers give it, decoded to linear). Channels must not be negative.
/// A pattern's two colours, `[a, b]`; anything else is an error labelled `expected` (each
/// format spells the shape its own way).
pub fn two_colors(node: &Node, expected: &str, diagnostics: &mut Diagnostics) -> Option<[Color; 2]> {
    match &node.value {
        Value::Array(items) if items.len() == 2 => {
            let first = color(&items[0], diagnostics);
            let second = color(&items[1], diagnostics);
            Some([first?, second?])
        }
        _ => {
            diagnostics.error(node.span.clone(), "a pattern has exactly two colours").set_label(expected);
            None
        }
    }
}

pub fn color(node: &Node, diagnostics: &mut Diagnostics) -> Option<Color> {
    let color = match &node.value {
        Value::Integer(_) | Value::Float(_) => Color::gray(number(node, diagnostics)? as f32),
        Value::Array(_) => Color::from_array(numbers::<3>(node, diagnostics)?),
        Value::String(text) => match hex_color(text) {
            Some(color) => color,
            None => {
                diagnostics
                    .error(node.span.clone(), format!("`{text}` is not a colour"))
                    .set_help("write a colour as [r, g, b] (linear, 0 to 1), a single number, or \"#rrggbb\"");
                return None;
            }
        },
        _ => {
            mismatch(node, "a colour", diagnostics);
            return None;
        }
    };
    if color.to_array().iter().any(|channel| *channel < 0.0) {
        diagnostics.error(node.span.clone(), "colours cannot be negative").set_label("negative channel");
        return None;
    }
    Some(color)
}

fn hex_color(text: &str) -> Option<Color> {
    let digits = text.strip_prefix('#')?;
    if digits.len() != 6 || !digits.is_ascii() {
        return None;
    }
    let channel = |index: usize| -> Option<f32> {
        let code = u8::from_str_radix(&digits[index..index + 2], 16).ok()?;
        Some(linear_from_srgb(f32::from(code) / 255.0))
    };
    Some(Color::new(channel(0)?, channel(2)?, channel(4)?))
}

/// A refractive index: a number of at least 1, or the name of a medium of the seed's table.
pub fn ior(node: &Node, diagnostics: &mut Diagnostics) -> Option<f32> {
    if let Value::String(name) = &node.value {
        if let Some(medium) = Medium::from_name(name) {
            return Some(medium.ior());
        }
        let names: Vec<&str> = Medium::ALL.iter().map(|medium| medium.name()).collect();
        diagnostics.error(node.span.clone(), format!("unknown medium `{name}`")).set_help(suggest::hint(name, &names));
        return None;
    }
    number_in(node, Bound::Inclusive(1.0), Bound::None, diagnostics)
}
