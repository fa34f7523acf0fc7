use super::{Entry, Node, Value};
use crate::diagnostic::Diagnostics;
use jsonc_parser::ast;
use jsonc_parser::{CollectOptions, ParseOptions, parse_to_ast};

/// Parses JSON into a [`Node`] tree. Comments (`//`, `/* */`) and trailing commas are
/// accepted, as in the JSON of editors' settings files; nothing else beyond strict JSON.
pub fn parse_json(text: &str, diagnostics: &mut Diagnostics) -> Option<Node> {
    let options = ParseOptions {
        allow_comments: true,
        allow_loose_object_property_names: false,
        allow_trailing_commas: true,
        allow_missing_commas: false,
        allow_single_quoted_strings: false,
        allow_hexadecimal_numbers: false,
        allow_unary_plus_numbers: false,
        allow_bare_decimal_point_numbers: false,
        allow_non_finite_numbers: false,
        allow_extended_string_escapes: false,
    };
    match parse_to_ast(text, &CollectOptions::default(), &options) {
        Ok(parsed) => match parsed.value {
            Some(value) => Some(node(value)),
            None => {
                diagnostics.error(0..0, "invalid JSON: the file is empty");
                None
            }
        },
        Err(error) => {
            let range = error.range();
            let message = error.kind().to_string();
            let mut characters = message.chars();
            let message: String = match characters.next() {
                Some(first) => first.to_lowercase().chain(characters).collect(),
                None => message,
            };
            diagnostics.error(range.start..range.end, format!("invalid JSON: {message}"));
            None
        }
    }
}

fn node(value: ast::Value<'_>) -> Node {
    let (value, range) = match value {
        ast::Value::StringLit(literal) => (Value::String(literal.value.into_owned()), literal.range),
        ast::Value::NumberLit(literal) => (number(literal.value), literal.range),
        ast::Value::BooleanLit(literal) => (Value::Bool(literal.value), literal.range),
        ast::Value::NullKeyword(literal) => (Value::Null, literal.range),
        ast::Value::Array(array) => (Value::Array(array.elements.into_iter().map(node).collect()), array.range),
        ast::Value::Object(object) => {
            let entries = object
                .properties
                .into_iter()
                .map(|property| {
                    let key_range = match &property.name {
                        ast::ObjectPropName::String(name) => name.range,
                        ast::ObjectPropName::Word(name) => name.range,
                    };
                    Entry {
                        key: property.name.into_string(),
                        key_span: key_range.start..key_range.end,
                        value: node(property.value),
                    }
                })
                .collect();
            (Value::Table(entries), object.range)
        }
    };
    Node { value, span: range.start..range.end }
}

/// JSON has one number type; integers that fit stay integers so that counts can be checked.
fn number(text: &str) -> Value {
    match text.parse::<i64>() {
        Ok(integer) => Value::Integer(integer),
        Err(_) => Value::Float(text.parse().unwrap_or(f64::NAN)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_trailing_commas_are_accepted_and_spans_kept() {
        let text = "{\n  // the size\n  \"width\": 64,\n  \"pos\": [1, 2.5,],\n}";
        let mut diagnostics = Diagnostics::default();
        let root = parse_json(text, &mut diagnostics).unwrap();
        let Value::Table(entries) = root.value else { panic!() };
        assert_eq!(entries[0].value.value, Value::Integer(64));
        assert_eq!(&text[entries[0].key_span.clone()], "\"width\"");
        assert_eq!(&text[entries[1].value.span.clone()], "[1, 2.5,]");
    }

    #[test]
    fn a_syntax_error_has_a_place() {
        let mut diagnostics = Diagnostics::default();
        assert!(parse_json("{\"a\": [1, 2}", &mut diagnostics).is_none());
        assert!(diagnostics.items()[0].place.is_some());
    }
}
