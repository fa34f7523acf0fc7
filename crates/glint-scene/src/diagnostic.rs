//! Errors in a scene file, reported the way compilers report them: file:line:column, the
//! source line, a caret under the offending text, and a hint where one helps.

use crate::source::{FileId, Place, SourceKind, Sources};
use std::fmt;
use std::ops::Range;

/// Byte range in a source file.
pub type Span = Range<usize>;

/// One problem found in a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub message: String,
    /// Where it is: a file of the load and a byte range in it.
    pub place: Option<Place>,
    /// Shown after the caret.
    pub label: Option<String>,
    /// Shown on its own line below ("did you mean ...").
    pub help: Option<String>,
}

/// Every problem found so far. Parsing and validation go on after an error, so a user sees
/// all of them at once.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Diagnostics {
    items: Vec<Diagnostic>,
    /// The file that [`Self::error`]'s spans are in: the one a reader is reading now.
    file: FileId,
}

impl Diagnostics {
    /// Records an error at `span` of the file being read; the returned reference adds a
    /// label or help.
    pub fn error(&mut self, span: Span, message: impl Into<String>) -> &mut Diagnostic {
        let place = Place::new(self.file, span);
        self.error_at(place, message)
    }

    /// Records an error at `place`, in any file of the load.
    pub fn error_at(&mut self, place: Place, message: impl Into<String>) -> &mut Diagnostic {
        self.push(Diagnostic { message: message.into(), place: Some(place), label: None, help: None })
    }

    /// Records an error that belongs to no place in the file.
    pub fn error_without_span(&mut self, message: impl Into<String>) -> &mut Diagnostic {
        self.push(Diagnostic { message: message.into(), place: None, label: None, help: None })
    }

    /// `span` of the file being read, as a place of the load.
    pub fn place(&self, span: Span) -> Place {
        Place::new(self.file, span)
    }

    /// From now on, [`Self::error`]'s spans are in `file`; returns the file they were in, for
    /// a reader to come back to when it finishes an included file.
    pub fn reading(&mut self, file: FileId) -> FileId {
        std::mem::replace(&mut self.file, file)
    }

    fn push(&mut self, diagnostic: Diagnostic) -> &mut Diagnostic {
        self.items.push(diagnostic);
        let last = self.items.len() - 1;
        &mut self.items[last]
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn items(&self) -> &[Diagnostic] {
        &self.items
    }

    /// In file order (the main file first, then the others as the load read them), those
    /// without a place last.
    pub fn sorted(mut self) -> Self {
        self.items.sort_by_key(|diagnostic| {
            diagnostic.place.as_ref().map_or((FileId(u32::MAX), usize::MAX), |place| (place.file, place.span.start))
        });
        self
    }
}

impl Diagnostic {
    pub fn set_label(&mut self, label: impl Into<String>) -> &mut Self {
        self.label = Some(label.into());
        self
    }

    pub fn set_help(&mut self, help: impl Into<String>) -> &mut Self {
        self.help = Some(help.into());
        self
    }
}

/// A load's diagnostics with the files they point into, ready to print.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    pub sources: Sources,
    pub diagnostics: Diagnostics,
}

impl Report {
    /// The file, line and column (1-based) where `diagnostic` starts; line and column are
    /// `None` for a diagnostic without a place or in a binary file.
    pub fn location(&self, diagnostic: &Diagnostic) -> (&str, Option<crate::source::LineColumn>) {
        let Some(place) = &diagnostic.place else { return (&self.sources.main().name, None) };
        let source = self.sources.get(place.file);
        let line_column = match source.kind {
            SourceKind::Text => Some(source.line_column(place.span.start)),
            SourceKind::Binary { .. } => None,
        };
        (&source.name, line_column)
    }
}

impl fmt::Display for Report {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        for diagnostic in self.diagnostics.items() {
            write_diagnostic(out, &self.sources, diagnostic)?;
            writeln!(out)?;
        }
        let count = self.diagnostics.len();
        write!(out, "error: `{}` has {count} error{}", self.sources.main().name, if count == 1 { "" } else { "s" })
    }
}

impl std::error::Error for Report {}

fn write_diagnostic(out: &mut fmt::Formatter<'_>, sources: &Sources, diagnostic: &Diagnostic) -> fmt::Result {
    writeln!(out, "error: {}", diagnostic.message)?;
    let place = diagnostic.place.as_ref();
    let file = place.map_or(FileId::MAIN, |place| place.file);
    let source = sources.get(file);
    let Some(span) = place.filter(|_| source.kind == SourceKind::Text).map(|place| &place.span) else {
        match place {
            Some(place) => writeln!(out, "  --> {}, byte {}", source.name, place.span.start)?,
            None => writeln!(out, "  --> {}", source.name)?,
        }
        write_inclusion_chain(out, sources, file, " ")?;
        if let Some(help) = &diagnostic.help {
            writeln!(out, "  = help: {help}")?;
        }
        return Ok(());
    };
    let start = source.line_column(span.start);
    let line_text = source.line_text(start.line);
    let gutter = " ".repeat(start.line.to_string().len());
    writeln!(out, "{gutter}--> {}:{}:{}", source.name, start.line, start.column)?;
    writeln!(out, "{gutter} |")?;
    writeln!(out, "{} | {}", start.line, line_text.replace('\t', " "))?;
    // The caret runs to the end of the span or of the line, whichever comes first.
    let end = source.line_column(span.end.max(span.start));
    let line_length = line_text.chars().count();
    let last_column = if end.line == start.line { end.column } else { line_length + 1 };
    let width = last_column.saturating_sub(start.column).max(1);
    let label = diagnostic.label.as_deref().map(|label| format!(" {label}")).unwrap_or_default();
    writeln!(out, "{gutter} | {}{}{label}", " ".repeat(start.column - 1), "^".repeat(width))?;
    write_inclusion_chain(out, sources, file, &gutter)?;
    if let Some(help) = &diagnostic.help {
        writeln!(out, "{gutter} = help: {help}")?;
    }
    Ok(())
}

/// "= note: in a file included from scene.pov:12:1", one line for each file on the way
/// from `file` back to the main one, as compilers print an include stack.
fn write_inclusion_chain(out: &mut fmt::Formatter<'_>, sources: &Sources, file: FileId, gutter: &str) -> fmt::Result {
    for place in sources.inclusion_chain(file) {
        let including = sources.get(place.file);
        match including.kind {
            SourceKind::Text => {
                let at = including.line_column(place.span.start);
                writeln!(out, "{gutter} = note: in a file included from {}:{}:{}", including.name, at.line, at.column)?;
            }
            SourceKind::Binary { .. } => {
                writeln!(out, "{gutter} = note: in a file named by {}, byte {}", including.name, place.span.start)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::SourceFile;

    #[test]
    fn an_error_in_an_included_file_names_that_file_and_the_chain_back_to_the_main_one() {
        let mut sources = Sources::new(SourceFile::new("scene.pov", "// scene\n#include \"colors.inc\"\n"));
        let included = sources.add(
            SourceFile::new("colors.inc", "#declare Red = rgb <1, 0, 0\n")
                .included_from(Place::new(FileId::MAIN, 9..30)),
        );
        let mut diagnostics = Diagnostics::default();
        let outer = diagnostics.reading(included);
        diagnostics.error(14..17, "unfinished vector").set_help("close it with `>`");
        diagnostics.reading(outer);
        diagnostics.error(0..2, "in the main file");
        let report = Report { sources, diagnostics: diagnostics.sorted() };
        assert_eq!(
            report.to_string(),
            "error: in the main file\n --> scene.pov:1:1\n  |\n1 | // scene\n  | ^^\n\n\
             error: unfinished vector\n --> colors.inc:1:15\n  |\n1 | #declare Red = rgb <1, 0, 0\n  |               ^^^\n  \
             = note: in a file included from scene.pov:2:1\n  = help: close it with `>`\n\n\
             error: `scene.pov` has 2 errors"
        );
    }

    #[test]
    fn a_place_in_a_binary_input_is_its_byte_offset() {
        let mut sources = Sources::new(SourceFile::new("scene.toml", "file = \"box.glb\"\n"));
        let glb = sources.add(SourceFile::binary("box.glb", 1_664).included_from(Place::new(FileId::MAIN, 7..16)));
        let mut diagnostics = Diagnostics::default();
        diagnostics.error_at(Place::new(glb, 20..24), "the JSON chunk's length runs past the file");
        let report = Report { sources, diagnostics };
        assert_eq!(report.location(&report.diagnostics.items()[0]), ("box.glb", None));
        assert_eq!(
            report.to_string(),
            "error: the JSON chunk's length runs past the file\n  --> box.glb, byte 20\n  \
             = note: in a file included from scene.toml:1:8\n\nerror: `scene.toml` has 1 error"
        );
    }
}
