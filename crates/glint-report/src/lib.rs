//! glint-report: what glint tells about a render, in the forms both the `glint` command and
//! the Python module give it, so the two cannot disagree: one pixel's ray tree as the JSON
//! of docs/explain-schema.md ([`explain`]), and the render statistics as a table or JSON
//! ([`stats`]).

pub mod explain;
pub mod stats;
