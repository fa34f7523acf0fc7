//! Reading the document tree into typed values, reporting every mistake with its place.
//!
//! [`Fields`] walks one table: each key the schema asks for is marked as known, and when the
//! walk is done every key nobody asked for is reported, with the closest known key as a
//! suggestion. The value readers in [`values`] check type and range.

pub mod values;

use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Entry, Node, Value};
use crate::suggest;

/// The top-level sections of a scene file.
pub const SECTIONS: [&str; 6] = ["render", "camera", "materials", "light", "object", "animation"];

/// The keys of one table, as the schema reads them.
pub struct Fields<'doc> {
    entries: &'doc [Entry],
    taken: Vec<bool>,
    known: Vec<&'static str>,
    /// How the table is named in messages: "[camera]", "object 3 (sphere)".
    context: String,
    /// Where a missing key is reported: the table's header or key.
    anchor: Span,
}

impl<'doc> Fields<'doc> {
    /// The fields of `node`, or `None` (with an error) if it is not a table.
    pub fn of(node: &'doc Node, context: impl Into<String>, diagnostics: &mut Diagnostics) -> Option<Self> {
        let context = context.into();
        match &node.value {
            Value::Table(entries) => Some(Self {
                entries,
                taken: vec![false; entries.len()],
                known: Vec::new(),
                context,
                anchor: node.span.clone(),
            }),
            other => {
                diagnostics.error(node.span.clone(), format!("{context} must be a table, not {}", other.kind()));
                None
            }
        }
    }

    pub fn context(&self) -> &str {
        &self.context
    }

    pub fn anchor(&self) -> Span {
        self.anchor.clone()
    }

    /// The value of `key`, if present.
    pub fn optional(&mut self, key: &'static str) -> Option<&'doc Node> {
        self.known.push(key);
        let index = self.entries.iter().position(|entry| entry.key == key)?;
        self.taken[index] = true;
        Some(&self.entries[index].value)
    }

    /// The value of `key`, or an error that it is missing.
    pub fn required(&mut self, key: &'static str, diagnostics: &mut Diagnostics) -> Option<&'doc Node> {
        let node = self.optional(key);
        if node.is_none() {
            diagnostics.error(self.anchor.clone(), format!("{} is missing `{key}`", self.context));
        }
        node
    }

    /// Marks keys as known without reading them (they belong to another variant and are
    /// reported by it), so they get no "unknown key" error of their own.
    pub fn ignore(&mut self, keys: &[&'static str]) {
        // What reading each key would do (its first entry taken, every key known), by one
        // pass over the table's few entries instead of a search of them for each of `keys`:
        // an object's table is ignored the keys of every other kind of object, about 70.
        self.known.extend_from_slice(keys);
        for index in 0..self.entries.len() {
            let key = self.entries[index].key.as_str();
            if keys.contains(&key) && !self.entries[..index].iter().any(|earlier| earlier.key == key) {
                self.taken[index] = true;
            }
        }
    }

    /// Reports every key the schema did not ask for.
    pub fn finish(self, diagnostics: &mut Diagnostics) {
        for (entry, taken) in self.entries.iter().zip(&self.taken) {
            if *taken {
                continue;
            }
            let help = if SECTIONS.contains(&entry.key.as_str()) && self.context != "the scene" {
                // The classic TOML trap: a top-level key written after a [table] header.
                format!(
                    "in TOML a key after a [table] header belongs to that table: move `{}` above the first [header] of the file",
                    entry.key
                )
            } else {
                suggest::hint(&entry.key, &self.known)
            };
            diagnostics
                .error(entry.key_span.clone(), format!("unknown key `{}` in {}", entry.key, self.context))
                .set_help(help);
        }
    }
}
