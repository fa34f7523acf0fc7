//! `glint._glint`: the Rust half of the `glint` Python module. The Python half
//! (`python/glint/`) holds the public API, the scene builder and `glint.dask`; this half
//! loads scenes with glint-scene, renders with glint-core, writes images with glint-io and
//! describes pixels and statistics with glint-report, so that Python and the `glint` command
//! give the same pixels and the same messages.
//!
//! PyO3's macros expand to `unsafe` calls into the C API; the crate denies unsafe code and
//! allows it on the items they expand, and nowhere else.

mod compiled;
mod errors;
mod explain_format;
mod image;
mod interrupt;
mod settings;

use pyo3::prelude::*;

#[allow(unsafe_code)] // PyO3's module initialisation.
#[pymodule]
fn _glint(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_class::<compiled::CompiledScene>()?;
    module.add_function(wrap_pyfunction!(compiled::load_path, module)?)?;
    module.add_function(wrap_pyfunction!(compiled::load_text, module)?)?;
    module.add_function(wrap_pyfunction!(image::write_image, module)?)?;
    module.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
