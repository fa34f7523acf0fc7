use super::{Entry, Node, Value};
use crate::diagnostic::{Diagnostics, Span};
use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_saphyr::localizer::Localizer;
use serde_saphyr::{DuplicateKeyPolicy, Location, RenderOptions, SnippetMode, Spanned};
use std::borrow::Cow;
use std::fmt;

/// Parses YAML into a [`Node`] tree with serde-saphyr. Scalars are typed by the YAML 1.2
/// core schema (`true`/`false` only, `.inf` and `-.inf` are numbers, quoted text is always a
/// string); duplicate keys are an error; anchors and aliases are expanded, an alias taking
/// the place where it is written. A syntax error stops parsing, as YAML's structure after it
/// is unknown.
pub fn parse_yaml(text: &str, diagnostics: &mut Diagnostics) -> Option<Node> {
    let options = serde_saphyr::options! {
        strict_booleans: true,
        duplicate_keys: DuplicateKeyPolicy::Error,
        non_finite_float_policy: serde_saphyr::options::NonFiniteFloatPolicy::PassThrough,
        with_snippet: false,
    };
    match serde_saphyr::from_str_with_options::<YamlNode>(text, options) {
        Ok(YamlNode(mut root)) => {
            close_spans(&mut root, text);
            Some(root)
        }
        Err(error) => {
            let message = message(&error);
            let mut span = error.location().map_or(0..0, |location| span_of(location, text));
            // The scanner reports a tab at the start of the scalar or block it was reading;
            // YAML forbids tabs in indentation (YAML 1.2, section 6.1), so point at the tab.
            if message.contains("found a tab")
                && let Some(tab) = text.get(span.start..).and_then(|rest| rest.find('\t'))
            {
                span = span.start + tab..span.start + tab + 1;
            }
            diagnostics.error(span, format!("invalid YAML: {message}"));
            None
        }
    }
}

/// The library's message for users, without the "at line, column" it appends (the
/// diagnostic shows the place itself).
fn message(error: &serde_saphyr::Error) -> String {
    let formatter = serde_saphyr::UserMessageFormatter.with_localizer(&WithoutPlace);
    let mut options = RenderOptions::new(&formatter);
    options.snippets = SnippetMode::Off;
    error.render_with_options(options)
}

struct WithoutPlace;

impl Localizer for WithoutPlace {
    fn attach_location<'a>(&self, base: Cow<'a, str>, _location: Location) -> Cow<'a, str> {
        base
    }

    fn alias_used_at(&self, _used: Location) -> String {
        String::new()
    }

    fn alias_defined_at(&self, _defined: Location) -> String {
        String::new()
    }
}

/// The bytes a location covers. Values parsed from a string carry byte offsets; a syntax
/// error has only its line and column (1-based, in characters), converted here.
fn span_of(location: Location, text: &str) -> Span {
    let span = location.span();
    if let (Some(offset), Some(length)) = (span.byte_offset(), span.byte_len()) {
        let start = (offset as usize).min(text.len());
        return start..(start + length as usize).min(text.len());
    }
    let line_start: usize =
        text.split_inclusive('\n').take((location.line() as usize).saturating_sub(1)).map(str::len).sum();
    let line = &text[line_start.min(text.len())..];
    let column = (location.column() as usize).saturating_sub(1);
    let offset = line.char_indices().nth(column).map_or(line.len(), |(offset, _)| offset);
    let start = line_start + offset;
    start..start
}

/// A node as serde-saphyr gives it: the value and where it starts. The span of a sequence
/// or mapping is only its first character here; [`close_spans`] extends it to its end.
struct YamlNode(Node);

impl<'de> Deserialize<'de> for YamlNode {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let spanned = Spanned::<YamlValue>::deserialize(deserializer)?;
        let span = spanned.referenced.span();
        let start = span.byte_offset().unwrap_or(0) as usize;
        let length = span.byte_len().unwrap_or(0) as usize;
        Ok(YamlNode(Node { value: spanned.value.0, span: start..start + length }))
    }
}

struct YamlValue(Value);

impl<'de> Deserialize<'de> for YamlValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(ValueVisitor).map(YamlValue)
    }
}

struct ValueVisitor;

impl<'de> Visitor<'de> for ValueVisitor {
    type Value = Value;

    fn expecting(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str("a YAML value")
    }

    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_bool<E>(self, value: bool) -> Result<Value, E> {
        Ok(Value::Bool(value))
    }

    fn visit_i64<E>(self, value: i64) -> Result<Value, E> {
        Ok(Value::Integer(value))
    }

    // Integers beyond i64 stay numbers (huge ones), so range checks reject them by value.
    fn visit_u64<E>(self, value: u64) -> Result<Value, E> {
        Ok(i64::try_from(value).map_or(Value::Float(value as f64), Value::Integer))
    }

    fn visit_i128<E>(self, value: i128) -> Result<Value, E> {
        Ok(i64::try_from(value).map_or(Value::Float(value as f64), Value::Integer))
    }

    fn visit_u128<E>(self, value: u128) -> Result<Value, E> {
        Ok(i64::try_from(value).map_or(Value::Float(value as f64), Value::Integer))
    }

    fn visit_f64<E>(self, value: f64) -> Result<Value, E> {
        Ok(Value::Float(value))
    }

    fn visit_str<E>(self, value: &str) -> Result<Value, E> {
        Ok(Value::String(value.to_string()))
    }

    fn visit_string<E>(self, value: String) -> Result<Value, E> {
        Ok(Value::String(value))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut sequence: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(YamlNode(item)) = sequence.next_element()? {
            items.push(item);
        }
        Ok(Value::Array(items))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut entries = Vec::new();
        while let Some(YamlNode(key)) = map.next_key()? {
            let key_text = match key.value {
                Value::String(text) => text,
                Value::Bool(value) => value.to_string(),
                Value::Integer(value) => value.to_string(),
                Value::Float(value) => value.to_string(),
                Value::Null => "null".to_string(),
                other => {
                    return Err(de::Error::custom(format!("a key must be a name, not {}", other.kind())));
                }
            };
            let YamlNode(value) = map.next_value()?;
            entries.push(Entry { key: key_text, key_span: key.span, value });
        }
        Ok(Value::Table(entries))
    }
}

/// Extends each sequence's and mapping's span to its last item, and over the closing
/// bracket of a flow collection (`[1, 2]`, `{a: 1}`), so that carets underline all of it.
fn close_spans(node: &mut Node, text: &str) {
    let children_end = match &mut node.value {
        Value::Array(items) => items.iter_mut().fold(None, |end: Option<usize>, item| {
            close_spans(item, text);
            Some(end.map_or(item.span.end, |end| end.max(item.span.end)))
        }),
        Value::Table(entries) => entries.iter_mut().fold(None, |end: Option<usize>, entry| {
            close_spans(&mut entry.value, text);
            let entry_end = entry.value.span.end.max(entry.key_span.end);
            Some(end.map_or(entry_end, |end| end.max(entry_end)))
        }),
        _ => return,
    };
    // An alias's items lie where its anchor was written, before the alias itself.
    if let Some(end) = children_end.filter(|end| *end > node.span.end) {
        node.span.end = end;
    }
    let closer = match text.as_bytes().get(node.span.start) {
        Some(b'[') => b']',
        Some(b'{') => b'}',
        _ => return,
    };
    let rest = &text.as_bytes()[node.span.end.min(text.len())..];
    let skipped = rest.iter().take_while(|byte| byte.is_ascii_whitespace() || **byte == b',').count();
    if rest.get(skipped) == Some(&closer) {
        node.span.end += skipped + 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Node {
        let mut diagnostics = Diagnostics::default();
        let root = parse_yaml(text, &mut diagnostics);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        root.unwrap()
    }

    fn entries(node: &Node) -> &[Entry] {
        let Value::Table(entries) = &node.value else { panic!("not a mapping: {node:?}") };
        entries
    }

    #[test]
    fn scalars_follow_the_core_schema() {
        let text = "a: 1\nb: -2.5\nc: .inf\nd: -.inf\ne: true\nf: yes\ng: \"1\"\nh: ~\ni: 1e3\n";
        let root = parse(text);
        let values: Vec<&Value> = entries(&root).iter().map(|entry| &entry.value.value).collect();
        assert_eq!(values[0], &Value::Integer(1));
        assert_eq!(values[1], &Value::Float(-2.5));
        assert_eq!(values[2], &Value::Float(f64::INFINITY));
        assert_eq!(values[3], &Value::Float(f64::NEG_INFINITY));
        assert_eq!(values[4], &Value::Bool(true));
        // YAML 1.1's `yes` is a plain string in 1.2.
        assert_eq!(values[5], &Value::String("yes".into()));
        assert_eq!(values[6], &Value::String("1".into()));
        assert_eq!(values[7], &Value::Null);
        assert_eq!(values[8], &Value::Float(1000.0));
    }

    #[test]
    fn keys_values_and_collections_keep_their_spans() {
        let text = "- add: camera\n  from: [ 0, 1.5, -5 ]\n  up: {x: 1}\n- b\n";
        let root = parse(text);
        let Value::Array(items) = &root.value else { panic!() };
        let camera = entries(&items[0]);
        assert_eq!(&text[camera[0].key_span.clone()], "add");
        assert_eq!(&text[camera[0].value.span.clone()], "camera");
        assert_eq!(&text[camera[1].value.span.clone()], "[ 0, 1.5, -5 ]");
        assert_eq!(&text[camera[2].value.span.clone()], "{x: 1}");
        assert_eq!(&text[items[0].span.clone()], "add: camera\n  from: [ 0, 1.5, -5 ]\n  up: {x: 1}");
        assert_eq!(&text[items[1].span.clone()], "b");
    }

    #[test]
    fn an_alias_is_its_anchor_s_value_in_its_own_place() {
        let text = "a: &red [1, 0, 0]\nb: *red\n";
        let root = parse(text);
        let fields = entries(&root);
        let (Value::Array(anchored), Value::Array(aliased)) = (&fields[0].value.value, &fields[1].value.value) else {
            panic!("{root:?}")
        };
        let values = |items: &[Node]| items.iter().map(|item| item.value.clone()).collect::<Vec<_>>();
        assert_eq!(values(anchored), values(aliased));
        // Errors in an alias's value are reported where the alias is written.
        assert_eq!(&text[fields[1].value.span.clone()], "*red");
        assert!(aliased.iter().all(|item| &text[item.span.clone()] == "*red"));
    }

    #[test]
    fn a_syntax_error_has_its_place_and_no_place_in_its_message() {
        let text = "- add: camera\n  width: [1, 2\n";
        let mut diagnostics = Diagnostics::default();
        assert!(parse_yaml(text, &mut diagnostics).is_none());
        let error = &diagnostics.items()[0];
        assert_eq!(error.place.clone().unwrap().span.start, text.find('[').unwrap());
        assert!(!error.message.contains("line"), "{}", error.message);
    }

    #[test]
    fn duplicate_keys_are_an_error_at_the_second() {
        let text = "width: 1\nwidth: 2\n";
        let mut diagnostics = Diagnostics::default();
        assert!(parse_yaml(text, &mut diagnostics).is_none());
        assert_eq!(diagnostics.items()[0].place.as_ref().map(|place| place.span.clone()), Some(9..14));
    }
}
