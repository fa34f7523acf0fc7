//! glint's scene format: TOML, or JSON with the same schema; and The Ray Tracer Challenge's
//! YAML scenes.
//!
//! Loading runs three passes (DESIGN.md principle 7): parse the text into a tree that keeps
//! every value's place; decode and validate it against the schema, collecting every
//! mistake; build the immutable [`glint_core::scene::Scene`]. Errors come back as a
//! [`Report`] that prints like a compiler's: file:line:column, the line, a caret, a hint.
//! The book's YAML is parsed into the same tree and decoded by its own schema (`rtc/`).
//!
//! The formats are documented in `docs/scene-format.md`.

mod build;
mod decode;
pub mod diagnostic;
mod document;
mod rtc;
mod schema;
pub mod source;
mod suggest;

pub use build::BuiltScene;
pub use diagnostic::{Diagnostic, Diagnostics, Report};
pub use source::SourceFile;

use std::path::{Path, PathBuf};

/// The syntaxes a scene file may be written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneFormat {
    Toml,
    Json,
    /// The YAML scenes of Jamis Buck's "The Ray Tracer Challenge" (2019).
    RtcYaml,
}

impl SceneFormat {
    pub fn name(self) -> &'static str {
        match self {
            SceneFormat::Toml => "TOML",
            SceneFormat::Json => "JSON",
            SceneFormat::RtcYaml => "Ray Tracer Challenge YAML",
        }
    }

    /// The format of a file: by extension, else by its text: `{` first is JSON, a first line
    /// (past blank lines, comments and a `---`) that starts a YAML list (`- `) is the book's
    /// YAML, anything else TOML.
    pub fn detect(path: &Path, text: &str) -> SceneFormat {
        match path.extension().and_then(|extension| extension.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("json" | "jsonc") => SceneFormat::Json,
            Some("toml") => SceneFormat::Toml,
            Some("yml" | "yaml") => SceneFormat::RtcYaml,
            _ if text.trim_start().starts_with('{') => SceneFormat::Json,
            _ if starts_a_yaml_list(text) => SceneFormat::RtcYaml,
            _ => SceneFormat::Toml,
        }
    }
}

/// Whether the first line that says anything starts a YAML sequence. No TOML line starts
/// with `- `: a key, a `[table]` header or a comment starts every line of TOML.
fn starts_a_yaml_list(text: &str) -> bool {
    let mut lines = text.lines().map(str::trim).filter(|line| !line.is_empty() && !line.starts_with('#'));
    let first = lines.next().filter(|line| *line != "---").or_else(|| lines.next());
    first.is_some_and(|line| line.starts_with("- ") || line == "-")
}

/// A loaded scene file.
#[derive(Clone, Debug)]
pub struct LoadedScene {
    pub built: BuiltScene,
    pub format: SceneFormat,
}

/// Why a scene could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("cannot read `{}`: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("`{}` is not a text file (it is not valid UTF-8)", path.display())]
    NotText { path: PathBuf },
    #[error("{0}")]
    Invalid(Box<Report>),
}

/// The largest scene file read, so a wrong path (a video, a disk image) fails fast.
pub const MAX_SCENE_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Loads a scene file; its name in messages is the path as given.
pub fn load_file(path: &Path) -> Result<LoadedScene, LoadError> {
    let io_error = |source| LoadError::Io { path: path.to_path_buf(), source };
    let metadata = std::fs::metadata(path).map_err(io_error)?;
    if metadata.is_dir() {
        return Err(io_error(std::io::Error::new(std::io::ErrorKind::IsADirectory, "it is a directory")));
    }
    if metadata.len() > MAX_SCENE_FILE_BYTES {
        let message = format!("it is {} bytes; scene files are at most {MAX_SCENE_FILE_BYTES}", metadata.len());
        return Err(io_error(std::io::Error::new(std::io::ErrorKind::InvalidData, message)));
    }
    let bytes = std::fs::read(path).map_err(io_error)?;
    let text = String::from_utf8(bytes).map_err(|_| LoadError::NotText { path: path.to_path_buf() })?;
    let format = SceneFormat::detect(path, &text);
    let directory = path.parent().map_or_else(
        || ".".into(),
        |parent| if parent.as_os_str().is_empty() { ".".into() } else { parent.to_path_buf() },
    );
    load_str(SourceFile::new(path.display().to_string(), text).in_directory(directory), format)
}

/// Loads a scene from text.
pub fn load_str(source: SourceFile, format: SceneFormat) -> Result<LoadedScene, LoadError> {
    let mut diagnostics = Diagnostics::default();
    let glint_format = |root: document::Node, diagnostics: &mut Diagnostics| {
        let dto = schema::decode_scene(&root, diagnostics);
        build::build(&dto, &source.directory, diagnostics)
    };
    let built =
        match format {
            SceneFormat::Toml => document::parse_toml(&source.text, &mut diagnostics)
                .and_then(|root| glint_format(root, &mut diagnostics)),
            SceneFormat::Json => document::parse_json(&source.text, &mut diagnostics)
                .and_then(|root| glint_format(root, &mut diagnostics)),
            SceneFormat::RtcYaml => document::parse_yaml(&source.text, &mut diagnostics)
                .and_then(|root| rtc::load(&root, &source, &mut diagnostics)),
        };
    match built {
        Some(built) if diagnostics.is_empty() => Ok(LoadedScene { built, format }),
        _ => Err(LoadError::Invalid(Box::new(Report { source, diagnostics: diagnostics.sorted() }))),
    }
}
