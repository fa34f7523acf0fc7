//! The forms `Scene.explain` gives a ray tree in, named as `glint explain --format` and
//! `--view` name them; each is glint-report's document, so Python and the command agree.

use crate::errors::value_error;
use glint_report::explain::{Explained, View, dot, json, svg, text};
use pyo3::PyErr;

/// One of `glint explain`'s formats; an SVG with its view.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExplainFormat {
    Json,
    Text,
    Dot,
    Svg(View),
}

impl ExplainFormat {
    /// The format called `format`, and for `svg` the view called `view`.
    pub fn from_names(format: &str, view: &str) -> Result<Self, PyErr> {
        let view = View::from_name(view).ok_or_else(|| {
            let names: Vec<&str> = View::ALL.iter().map(|view| view.name()).collect();
            value_error(format!("unknown view `{view}`: the views are {}", names.join(", ")))
        })?;
        match format {
            "json" => Ok(Self::Json),
            "text" => Ok(Self::Text),
            "dot" => Ok(Self::Dot),
            "svg" => Ok(Self::Svg(view)),
            other => Err(value_error(format!("unknown format `{other}`: the formats are json, text, dot, svg"))),
        }
    }

    /// The document, as the command writes it (the JSON without its final line break).
    pub fn document(self, explained: &Explained) -> String {
        match self {
            Self::Json => format!("{:#}", json(explained)),
            Self::Text => text(explained),
            Self::Dot => dot(explained),
            Self::Svg(view) => svg(explained, view),
        }
    }
}
