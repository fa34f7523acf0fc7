//! glint's errors as Python exceptions. A scene's mistakes raise `glint.SceneError` (a
//! `ValueError`, defined in `python/glint/_errors.py`) whose text is the report the `glint`
//! command prints, file:line:column and all, and whose `diagnostics` list each one.

use glint_scene::{LoadError, Report};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The Python exception for a failed load.
pub fn load_error(py: Python<'_>, error: LoadError) -> PyErr {
    match error {
        LoadError::Invalid(report) => match scene_error(py, &report) {
            Ok(error) | Err(error) => error,
        },
        LoadError::Io { ref source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(error.to_string())
        }
        LoadError::Io { .. } => PyOSError::new_err(error.to_string()),
        LoadError::NotText { .. } | LoadError::NoSuchFrame { .. } => PyValueError::new_err(error.to_string()),
    }
}

/// `glint.SceneError(report text, diagnostics)`.
fn scene_error(py: Python<'_>, report: &Report) -> PyResult<PyErr> {
    let diagnostics = PyList::empty(py);
    for diagnostic in report.diagnostics.items() {
        let item = PyDict::new(py);
        item.set_item("message", &diagnostic.message)?;
        let (file, place) = report.location(diagnostic);
        item.set_item("file", file)?;
        item.set_item("line", place.map(|place| place.line))?;
        item.set_item("column", place.map(|place| place.column))?;
        item.set_item("label", &diagnostic.label)?;
        item.set_item("help", &diagnostic.help)?;
        diagnostics.append(item)?;
    }
    let class = py.import("glint._errors")?.getattr("SceneError")?;
    Ok(PyErr::from_value(class.call1((report.to_string(), diagnostics))?))
}

/// A `ValueError` with `error`'s message: settings that cannot be rendered.
pub fn value_error(error: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(error.to_string())
}
