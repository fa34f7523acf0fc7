//! The files a load reads, and places in them: a scene file, the files it includes (POV-Ray's
//! `#include`), the files it names (an OBJ and its MTL, a glTF's buffers), text or binary.
//! A diagnostic's [`Place`] names its file, and [`Sources::inclusion_chain`] says how the
//! load came to read it ("in a file included from scene.pov:12:1").

use crate::diagnostic::Span;

/// A scene file's text, the name it is reported under, the directory its relative paths
/// (mesh files) start from, and where it was included from, if another file included it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceFile {
    pub name: String,
    /// The text; empty for a binary input (`kind` is [`SourceKind::Binary`]), whose places
    /// are byte ranges with no line to show.
    pub text: String,
    pub directory: std::path::PathBuf,
    pub kind: SourceKind,
    /// The place in another file of the load that brought this one in.
    pub included_from: Option<Place>,
}

/// What a source's places count in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SourceKind {
    /// Lines and columns of UTF-8 text.
    Text,
    /// Byte offsets of a binary file (a `.glb`) of this length.
    Binary { length: usize },
}

/// Which file of a load a place is in: an index into the load's [`Sources`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct FileId(pub u32);

impl FileId {
    /// The file the load started from.
    pub const MAIN: FileId = FileId(0);
}

/// A byte range in one file of a load.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Place {
    pub file: FileId,
    pub span: Span,
}

impl Place {
    pub fn new(file: FileId, span: Span) -> Self {
        Self { file, span }
    }
}

/// Every file a load read its scene from, the main file first ([`FileId::MAIN`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sources {
    files: Vec<SourceFile>,
}

impl Sources {
    /// A load of `main` alone, so far.
    pub fn new(main: SourceFile) -> Self {
        Self { files: vec![main] }
    }

    /// Adds a file the load reads, and returns its id.
    pub fn add(&mut self, file: SourceFile) -> FileId {
        self.files.push(file);
        FileId((self.files.len() - 1) as u32)
    }

    pub fn main(&self) -> &SourceFile {
        &self.files[0]
    }

    /// The file `id`; the main file for an id of another load.
    pub fn get(&self, id: FileId) -> &SourceFile {
        self.files.get(id.0 as usize).unwrap_or(&self.files[0])
    }

    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    /// The places that brought file `id` into the load, nearest first: for a file included
    /// by a file that `scene.pov` included, the include line in that file, then the one in
    /// `scene.pov`. A chain that comes back on itself is cut where it does.
    pub fn inclusion_chain(&self, id: FileId) -> Vec<&Place> {
        let mut chain: Vec<&Place> = Vec::new();
        let mut current = self.get(id).included_from.as_ref();
        while let Some(place) = current {
            if chain.iter().any(|seen| seen.file == place.file) || chain.len() >= self.files.len() {
                break;
            }
            chain.push(place);
            current = self.get(place.file).included_from.as_ref();
        }
        chain
    }
}

/// A 1-based line and column (in characters), as editors count them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineColumn {
    pub line: usize,
    pub column: usize,
}

impl SourceFile {
    /// A source whose relative paths start from the current directory.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            text: text.into(),
            directory: ".".into(),
            kind: SourceKind::Text,
            included_from: None,
        }
    }

    /// A binary input of `length` bytes (a `.glb`): places in it are byte ranges.
    pub fn binary(name: impl Into<String>, length: usize) -> Self {
        Self { kind: SourceKind::Binary { length }, ..Self::new(name, String::new()) }
    }

    /// The same source, brought into the load by the text at `place`.
    pub fn included_from(self, place: Place) -> Self {
        Self { included_from: Some(place), ..self }
    }

    /// The same source with relative paths starting from `directory`.
    pub fn in_directory(self, directory: impl Into<std::path::PathBuf>) -> Self {
        Self { directory: directory.into(), ..self }
    }

    /// Where byte `offset` is. Offsets past the end are clamped to the end.
    pub fn line_column(&self, offset: usize) -> LineColumn {
        let offset = self.floor_char_boundary(offset);
        let before = &self.text[..offset];
        let line_start = before.rfind('\n').map_or(0, |newline| newline + 1);
        LineColumn { line: before.matches('\n').count() + 1, column: before[line_start..].chars().count() + 1 }
    }

    /// The text of 1-based `line`, without its line ending.
    pub fn line_text(&self, line: usize) -> &str {
        self.text.split('\n').nth(line.saturating_sub(1)).map_or("", |text| text.strip_suffix('\r').unwrap_or(text))
    }

    fn floor_char_boundary(&self, offset: usize) -> usize {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns_are_one_based_and_count_characters() {
        let source = SourceFile::new("s.toml", "a = 1\nbé = 2\r\nc");
        assert_eq!(source.line_column(0), LineColumn { line: 1, column: 1 });
        assert_eq!(source.line_column(6), LineColumn { line: 2, column: 1 });
        // 'é' is two bytes: the '=' at byte 10 is the 4th character of line 2.
        assert_eq!(source.line_column(10), LineColumn { line: 2, column: 4 });
        assert_eq!(source.line_text(2), "bé = 2");
        assert_eq!(source.line_column(999), LineColumn { line: 3, column: 2 });
    }

    #[test]
    fn an_inclusion_chain_runs_from_the_nearest_include_to_the_main_file_and_stops_at_a_cycle() {
        let mut sources = Sources::new(SourceFile::new("scene.pov", "#include \"a.inc\"\n"));
        let a =
            sources.add(SourceFile::new("a.inc", "#include \"b.inc\"").included_from(Place::new(FileId::MAIN, 0..18)));
        let b = sources.add(SourceFile::new("b.inc", "").included_from(Place::new(a, 0..18)));
        assert_eq!(sources.inclusion_chain(FileId::MAIN), Vec::<&Place>::new());
        assert_eq!(sources.inclusion_chain(b), vec![&Place::new(a, 0..18), &Place::new(FileId::MAIN, 0..18)]);
        let mut looped = Sources::new(SourceFile::new("x.inc", "").included_from(Place::new(FileId(1), 0..1)));
        looped.add(SourceFile::new("y.inc", "").included_from(Place::new(FileId::MAIN, 0..1)));
        assert_eq!(looped.inclusion_chain(FileId::MAIN).len(), 2, "each file once, then the chain is cut");
    }
}
