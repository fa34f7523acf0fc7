//! A scene loaded and built for one frame, ready to render and explain; and the loaders,
//! which also hand back every file the scene read (meshes, MTL files) so that the Python
//! `Scene` can carry them to machines without the files (`glint.dask`).

use crate::errors::{load_error, value_error};
use crate::explain_format::ExplainFormat;
use crate::image::film_bytes;
use crate::interrupt::run_interruptibly;
use crate::settings::{Overrides, settings};
use glint_core::explain::explain_pixel;
use glint_core::film::Tile;
use glint_core::render::{RenderOutput, RenderPart, render, render_part};
use glint_report::explain::Explained;
use glint_scene::{LoadOptions, LoadedScene, SceneFormat, SourceFile, load_str_with, read_from_disk, read_scene_file};
use pyo3::prelude::*;
use pyo3::types::PyByteArray;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The files a load read, by the path it read them under.
type Files = Vec<(String, Vec<u8>)>;

/// One frame of a scene, built.
#[allow(unsafe_code)] // PyO3's class machinery.
#[pyclass(frozen, module = "glint._glint")]
#[derive(Debug)]
pub struct CompiledScene {
    loaded: LoadedScene,
    /// The name messages and explanations give the scene (its path, as given).
    name: String,
}

/// The name of a format, as `glint.loads` takes it.
fn format_name(format: SceneFormat) -> &'static str {
    match format {
        SceneFormat::Toml => "toml",
        SceneFormat::Json => "json",
        SceneFormat::RtcYaml => "rtc-yaml",
    }
}

fn format_named(name: &str) -> PyResult<SceneFormat> {
    match name.to_ascii_lowercase().as_str() {
        "toml" => Ok(SceneFormat::Toml),
        "json" => Ok(SceneFormat::Json),
        "rtc-yaml" | "yaml" | "yml" => Ok(SceneFormat::RtcYaml),
        other => Err(value_error(format!("unknown scene format `{other}`: use \"toml\", \"json\" or \"rtc-yaml\""))),
    }
}

/// Loads frame `frame` of the scene file at `path`. Returns the scene, its text, format and
/// directory (as the loader joins mesh names to it), and the files it read.
#[allow(unsafe_code)] // PyO3's function wrapper.
#[pyfunction]
#[pyo3(signature = (path, frame=1))]
pub fn load_path(
    py: Python<'_>,
    path: PathBuf,
    frame: u32,
) -> PyResult<(CompiledScene, String, &'static str, String, Files)> {
    let (source, format) = read_scene_file(&path).map_err(|error| load_error(py, error))?;
    let text = source.text.clone();
    let directory = source.directory.display().to_string();
    let (compiled, files) = compile(py, source, format, None, frame)?;
    Ok((compiled, text, format_name(format), directory, files))
}

/// Loads frame `frame` of a scene from its text. Mesh files come from `files` (path to
/// bytes, as [`load_path`] returned them) when given, else from the disk, relative to
/// `directory`. Returns the scene and the files it read.
#[allow(unsafe_code)] // PyO3's function wrapper.
#[pyfunction]
#[pyo3(signature = (text, format, name, directory=".".to_string(), files=None, frame=1))]
pub fn load_text(
    py: Python<'_>,
    text: String,
    format: &str,
    name: String,
    directory: String,
    files: Option<HashMap<String, Vec<u8>>>,
    frame: u32,
) -> PyResult<(CompiledScene, Files)> {
    let source = SourceFile::new(name, text).in_directory(directory);
    compile(py, source, format_named(format)?, files, frame)
}

fn compile(
    py: Python<'_>,
    source: SourceFile,
    format: SceneFormat,
    files: Option<HashMap<String, Vec<u8>>>,
    frame: u32,
) -> PyResult<(CompiledScene, Files)> {
    let name = source.name.clone();
    let loaded = py.detach(|| {
        let read_files = RefCell::new(Files::new());
        let read = |path: &Path| {
            let key = path.display().to_string();
            let bytes = match &files {
                Some(files) => files.get(&key).cloned().ok_or_else(|| {
                    std::io::Error::new(std::io::ErrorKind::NotFound, "it is not among the files sent with the scene")
                })?,
                None => read_from_disk(path)?,
            };
            read_files.borrow_mut().push((key, bytes.clone()));
            Ok(bytes)
        };
        let loaded = load_str_with(source, format, &LoadOptions { read: &read, frame });
        loaded.map(|loaded| (loaded, read_files.into_inner()))
    });
    let (loaded, read) = loaded.map_err(|error| load_error(py, error))?;
    Ok((CompiledScene { loaded, name }, read))
}

#[allow(unsafe_code)] // PyO3's method wrappers.
#[pymethods]
impl CompiledScene {
    /// The frame count of an animated scene, or `None` for a still.
    #[getter]
    fn frames(&self) -> Option<u32> {
        self.loaded.frames
    }

    #[getter]
    fn format(&self) -> &'static str {
        format_name(self.loaded.format)
    }

    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The scene's own `[render]` width, height and samples per axis.
    #[getter]
    fn size(&self) -> (u32, u32, u32) {
        let settings = &self.loaded.built.settings;
        (settings.width, settings.height, settings.samples_per_axis)
    }

    /// What loading found worth telling (mesh sizes, dropped triangles).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.loaded.built.notes.clone()
    }

    /// Renders; returns the pixels (float32 RGB, row by row), their width and height, and
    /// the statistics as `glint render --stats=json` prints them.
    #[pyo3(signature = (width=None, height=None, samples=None, max_depth=None, min_weight=None,
        threads=None, region=None, sample_range=None, count_traversal=false))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments.
    fn render<'py>(
        &self,
        py: Python<'py>,
        width: Option<u32>,
        height: Option<u32>,
        samples: Option<u32>,
        max_depth: Option<u32>,
        min_weight: Option<f32>,
        threads: Option<usize>,
        region: Option<(u32, u32, u32, u32)>,
        sample_range: Option<(u32, u32)>,
        count_traversal: bool,
    ) -> PyResult<(Bound<'py, PyByteArray>, u32, u32, String)> {
        let overrides = Overrides { width, height, samples, max_depth, min_weight, threads };
        let mut settings = settings(&self.loaded.built.settings, &overrides)?;
        settings.count_traversal = count_traversal;
        let scene = &self.loaded.built.scene;
        let whole = region.is_none() && sample_range.is_none();
        let mut part = RenderPart::whole(&settings);
        if let Some((x0, y0, x1, y1)) = region {
            part.region = Tile { x0, y0, x1, y1 };
        }
        if let Some((first, count)) = sample_range {
            (part.first_sample, part.sample_count) = (first, count);
        }
        let rendered = run_interruptibly(py, |stop| -> Result<(RenderOutput, Vec<u8>), String> {
            // The whole image goes through `render`, as `glint render` does.
            let output = if whole {
                render(scene, &settings, stop).map_err(|error| error.to_string())?
            } else {
                render_part(scene, &settings, &part, stop).map_err(|error| error.to_string())?
            };
            let bytes = film_bytes(&output.film);
            Ok((output, bytes))
        })?;
        let (output, bytes) = rendered.map_err(value_error)?;
        let bound = glint_report::spawn_bound::SpawnBound::of(scene);
        let stats = glint_report::stats::json(
            &output.stats,
            self.loaded.format,
            &bound,
            &glint_report::stats::StartupTimes::default(),
        );
        Ok((PyByteArray::new(py, &bytes), output.film.width(), output.film.height(), stats))
    }

    /// The ray tree of sample `sample` of pixel `(x, y)`, as `glint explain --format
    /// <format> --view <view>` writes it: json (docs/explain-schema.md), text, dot or svg.
    #[pyo3(signature = (x, y, sample=0, width=None, height=None, samples=None, max_depth=None, min_weight=None, format="json", view="top"))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments.
    fn explain(
        &self,
        py: Python<'_>,
        x: u32,
        y: u32,
        sample: usize,
        width: Option<u32>,
        height: Option<u32>,
        samples: Option<u32>,
        max_depth: Option<u32>,
        min_weight: Option<f32>,
        format: &str,
        view: &str,
    ) -> PyResult<String> {
        let format = ExplainFormat::from_names(format, view)?;
        let overrides = Overrides { width, height, samples, max_depth, min_weight, threads: None };
        let settings = settings(&self.loaded.built.settings, &overrides)?;
        let scene = &self.loaded.built.scene;
        let explanation = py.detach(|| explain_pixel(scene, &settings, x, y)).map_err(value_error)?;
        let count = explanation.trees.len();
        if sample >= count {
            return Err(value_error(format!(
                "sample {sample} does not exist: the pixel has {count} samples (0 to {})",
                count.saturating_sub(1)
            )));
        }
        let explained = Explained {
            scene_name: &self.name,
            scene,
            settings: &settings,
            explanation: &explanation,
            sample,
            all_samples: false,
        };
        Ok(format.document(&explained))
    }
}
