use super::{Entry, Node, Value};
use crate::diagnostic::Diagnostics;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// Parses TOML into a [`Node`] tree. Syntax errors go to `diagnostics`, one per line (the
/// first; later ones on the same line are usually echoes of it).
pub fn parse_toml(text: &str, diagnostics: &mut Diagnostics) -> Option<Node> {
    let (document, errors) = DeTable::parse_recoverable(text);
    if !errors.is_empty() {
        let mut reported_lines = Vec::new();
        let mut errors = errors;
        errors.sort_by_key(|error| error.span().map_or(0, |span| span.start));
        for error in errors {
            let span = error.span().unwrap_or(0..0);
            let line = text[..span.start.min(text.len())].matches('\n').count();
            if reported_lines.contains(&line) {
                continue;
            }
            reported_lines.push(line);
            diagnostics.error(span, format!("invalid TOML: {}", error.message()));
        }
        return None;
    }
    let span = 0..text.len();
    Some(Node { value: table(document.into_inner()), span })
}

fn table(table: DeTable<'_>) -> Value {
    Value::Table(
        table
            .into_iter()
            .map(|(key, value)| Entry { key_span: key.span(), key: key.into_inner().into_owned(), value: node(value) })
            .collect(),
    )
}

fn node(spanned: Spanned<DeValue<'_>>) -> Node {
    let span = spanned.span();
    let value = match spanned.into_inner() {
        DeValue::String(text) => Value::String(text.into_owned()),
        DeValue::Integer(integer) => match i64::from_str_radix(integer.as_str(), integer.radix()) {
            Ok(value) => Value::Integer(value),
            // Beyond i64: keep it as a (huge) number so range checks reject it by value.
            Err(_) => Value::Float(integer.as_str().parse().unwrap_or(f64::INFINITY)),
        },
        DeValue::Float(float) => Value::Float(parse_toml_float(float.as_str())),
        DeValue::Boolean(value) => Value::Bool(value),
        DeValue::Datetime(_) => Value::Datetime,
        DeValue::Array(array) => Value::Array(array.into_iter().map(node).collect()),
        DeValue::Table(inner) => table(inner),
    };
    Node { value, span }
}

/// TOML floats allow `_` separators and spell infinities `inf`; Rust's parser wants neither.
fn parse_toml_float(text: &str) -> f64 {
    let cleaned = text.replace('_', "");
    match cleaned.as_str() {
        "inf" | "+inf" => f64::INFINITY,
        "-inf" => f64::NEG_INFINITY,
        "nan" | "+nan" | "-nan" => f64::NAN,
        other => other.parse().unwrap_or(f64::NAN),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_keep_their_spans_and_order() {
        let text = "b = 1\na = [2.5, \"x\"]\n";
        let mut diagnostics = Diagnostics::default();
        let root = parse_toml(text, &mut diagnostics).unwrap();
        let Value::Table(entries) = root.value else { panic!() };
        assert_eq!(entries[0].key, "b");
        assert_eq!(&text[entries[1].value.span.clone()], "[2.5, \"x\"]");
        let Value::Array(items) = &entries[1].value.value else { panic!() };
        assert_eq!(items[0].value, Value::Float(2.5));
    }

    #[test]
    fn special_floats_are_read() {
        assert!(parse_toml_float("nan").is_nan());
        assert_eq!(parse_toml_float("-inf"), f64::NEG_INFINITY);
        assert_eq!(parse_toml_float("1_000.5"), 1000.5);
    }

    #[test]
    fn syntax_errors_are_reported_once_per_line() {
        let mut diagnostics = Diagnostics::default();
        assert!(parse_toml("a = [1,\nb = 2\n", &mut diagnostics).is_none());
        assert!(!diagnostics.is_empty());
        let lines: Vec<_> = diagnostics.items().iter().map(|d| d.place.clone().unwrap().span.start).collect();
        let mut unique = lines.clone();
        unique.dedup();
        assert_eq!(lines, unique);
    }
}
