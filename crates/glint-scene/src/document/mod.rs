//! A parsed file as a tree of values that remember where they came from.
//!
//! TOML and JSON are parsed into this one tree, so the schema is decoded, and its errors
//! are reported, by one piece of code for both. The Ray Tracer Challenge's YAML is parsed
//! into it too, so its decoder reuses the same readers and messages.

mod from_json;
mod from_toml;
mod from_yaml;

pub use from_json::parse_json;
pub use from_toml::parse_toml;
pub use from_yaml::parse_yaml;

use crate::diagnostic::Span;

/// A value and the bytes it was written in.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    pub value: Value,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Bool(bool),
    Integer(i64),
    Float(f64),
    String(String),
    Array(Vec<Node>),
    Table(Vec<Entry>),
    /// TOML dates and times: never valid in a scene, kept so the error can say so.
    Datetime,
    /// JSON `null`, YAML `null`, `~` or a key without a value: never valid in a scene either.
    Null,
}

/// A key of a table, in source order.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub key: String,
    pub key_span: Span,
    pub value: Node,
}

impl Value {
    /// The kind of value, as error messages name it ("found a string").
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Bool(_) => "a boolean",
            Value::Integer(_) => "an integer",
            Value::Float(_) => "a number",
            Value::String(_) => "a string",
            Value::Array(_) => "an array",
            Value::Table(_) => "a table",
            Value::Datetime => "a date",
            Value::Null => "null",
        }
    }
}
