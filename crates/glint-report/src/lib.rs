//! glint-report: what glint tells about a render, in the forms the `glint` command, the
//! Python module and a web page give it, so they cannot disagree: one pixel's ray tree as
//! the JSON of docs/explain-schema.md, as text, as Graphviz DOT or drawn into an SVG view of
//! the scene ([`explain`]), and the render statistics as a table or JSON ([`stats`]), against the most rays a hit may
//! spawn ([`spawn_bound`]).

pub mod explain;
pub mod spawn_bound;
pub mod stats;
