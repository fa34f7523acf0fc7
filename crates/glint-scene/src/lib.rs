//! glint's scene format: TOML, or JSON with the same schema; and The Ray Tracer Challenge's
//! YAML scenes.
//!
//! Loading runs three passes (DESIGN.md principle 7): parse the text into a tree that keeps
//! every value's place; a reader decodes and validates it against its format, collecting
//! every mistake, and lowers it into the one [`description::SceneDescription`]; the one
//! builder (`build/`) makes the immutable [`glint_core::scene::Scene`]. Errors come back as
//! a [`Report`] that prints like a compiler's: file:line:column, the line, a caret, a hint.
//! The readers: glint's format (`schema/`, TOML or JSON) and the book's YAML (`rtc/`), both
//! parsed into the same spanned tree (`document/`).
//!
//! The formats are documented in `docs/scene-format.md`.

pub mod assets;
mod build;
mod decode;
pub mod description;
pub mod diagnostic;
mod document;
mod rtc;
mod schema;
pub mod source;
mod suggest;

pub use assets::InputDigest;
pub use build::BuiltScene;
pub use diagnostic::{Diagnostic, Diagnostics, Report};
pub use source::{FileId, Place, SourceFile, Sources};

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

    /// How its images are written for display. The Ray Tracer Challenge's scenes are
    /// written as the book writes its canvas (8-bit codes without gamma, ASCII PPM), so a
    /// student's own tracer and glint give the same files.
    pub fn display_encoding(self) -> glint_io::DisplayEncoding {
        match self {
            SceneFormat::RtcYaml => glint_io::DisplayEncoding::RayTracerChallenge,
            SceneFormat::Toml | SceneFormat::Json => glint_io::DisplayEncoding::Srgb,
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

/// Reads a file a scene names (a mesh, an OBJ's MTL) by its path: the scene's directory
/// joined with the name as written. [`read_from_disk`] reads the disk; a scene sent to another
/// machine carries its files in memory instead.
pub type ReadFile<'a> = dyn Fn(&Path) -> std::io::Result<Vec<u8>> + 'a;

/// Reads a file from the disk, refusing directories and files too large to be meshes.
pub fn read_from_disk(path: &Path) -> std::io::Result<Vec<u8>> {
    glint_io::mesh::read_mesh_file(path)
}

/// How to load: where the files a scene names come from, and which frame to build.
#[derive(Clone, Copy)]
pub struct LoadOptions<'a> {
    pub read: &'a ReadFile<'a>,
    /// The frame of an animated scene, from 1; a still has frame 1 only.
    pub frame: u32,
}

impl std::fmt::Debug for LoadOptions<'_> {
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        out.debug_struct("LoadOptions").field("frame", &self.frame).finish_non_exhaustive()
    }
}

impl Default for LoadOptions<'_> {
    fn default() -> Self {
        Self { read: &read_from_disk, frame: 1 }
    }
}

/// A loaded scene file.
#[derive(Clone, Debug)]
pub struct LoadedScene {
    pub built: BuiltScene,
    pub format: SceneFormat,
    /// The frame count of an animated scene (`[animation] frames`); `None` for a still.
    pub frames: Option<u32>,
    /// Every input the scene was made of, with a digest of its bytes: the scene's own text
    /// first (under its name), then each file it named, in the order first read.
    pub inputs: Vec<InputDigest>,
    /// The files places point into (`built.object_places`).
    pub sources: Sources,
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
    #[error("{}", no_such_frame(*frame, *frames))]
    NoSuchFrame { frame: u32, frames: Option<u32> },
}

fn no_such_frame(frame: u32, frames: Option<u32>) -> String {
    match frames {
        Some(frames) => format!("frame {frame} does not exist: the scene has {frames} frames (1 to {frames})"),
        None => format!("frame {frame} does not exist: the scene has no [animation], so it is frame 1 only"),
    }
}

/// The largest scene file read, so a wrong path (a video, a disk image) fails fast.
pub const MAX_SCENE_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Loads a scene file; its name in messages is the path as given.
pub fn load_file(path: &Path) -> Result<LoadedScene, LoadError> {
    load_file_with(path, &LoadOptions::default())
}

/// [`load_file`] with `options`.
pub fn load_file_with(path: &Path, options: &LoadOptions) -> Result<LoadedScene, LoadError> {
    let (source, format) = read_scene_file(path)?;
    load_str_with(source, format, options)
}

/// A scene file's text, named by the path as given and with its directory for the files it
/// names, and its format.
pub fn read_scene_file(path: &Path) -> Result<(SourceFile, SceneFormat), LoadError> {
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
    Ok((SourceFile::new(path.display().to_string(), text).in_directory(directory), format))
}

/// Loads a scene from text.
pub fn load_str(source: SourceFile, format: SceneFormat) -> Result<LoadedScene, LoadError> {
    load_str_with(source, format, &LoadOptions::default())
}

/// [`load_str`] with `options`: frame `options.frame` of an animated scene.
pub fn load_str_with(source: SourceFile, format: SceneFormat, options: &LoadOptions) -> Result<LoadedScene, LoadError> {
    let mut diagnostics = Diagnostics::default();
    let description = match format {
        SceneFormat::Toml => document::parse_toml(&source.text, &mut diagnostics)
            .map(|root| schema::read(&root, &source.directory, options.frame, &mut diagnostics)),
        SceneFormat::Json => document::parse_json(&source.text, &mut diagnostics)
            .map(|root| schema::read(&root, &source.directory, options.frame, &mut diagnostics)),
        SceneFormat::RtcYaml => {
            document::parse_yaml(&source.text, &mut diagnostics).map(|root| rtc::read(&root, &source, &mut diagnostics))
        }
    };
    let frames = description.as_ref().and_then(|description| description.frames);
    let reader = assets::DigestingReader::new(options.read);
    let built = description.and_then(|description| build::build(description, &reader, &mut diagnostics));
    let sources = Sources::new(source);
    match built {
        Some(built) if diagnostics.is_empty() => {
            if options.frame == 0 || options.frame > frames.unwrap_or(1) {
                return Err(LoadError::NoSuchFrame { frame: options.frame, frames });
            }
            let main = sources.main();
            let mut inputs = vec![InputDigest::of(main.name.clone(), main.text.as_bytes())];
            inputs.extend(reader.into_digests());
            Ok(LoadedScene { built, format, frames, inputs, sources })
        }
        _ => Err(LoadError::Invalid(Box::new(Report { sources, diagnostics: diagnostics.sorted() }))),
    }
}
