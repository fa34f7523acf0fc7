//! Errors in a scene file, reported the way compilers report them: file:line:column, the
//! source line, a caret under the offending text, and a hint where one helps.

use crate::source::SourceFile;
use std::fmt;
use std::ops::Range;

/// Byte range in a source file.
pub type Span = Range<usize>;

/// One problem found in a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub message: String,
    pub span: Option<Span>,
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
}

impl Diagnostics {
    /// Records an error at `span`; the returned reference adds a label or help.
    pub fn error(&mut self, span: Span, message: impl Into<String>) -> &mut Diagnostic {
        self.push(Diagnostic { message: message.into(), span: Some(span), label: None, help: None })
    }

    /// Records an error that belongs to no place in the file.
    pub fn error_without_span(&mut self, message: impl Into<String>) -> &mut Diagnostic {
        self.push(Diagnostic { message: message.into(), span: None, label: None, help: None })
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

    /// In file order, those without a place last.
    pub fn sorted(mut self) -> Self {
        self.items.sort_by_key(|diagnostic| diagnostic.span.as_ref().map_or(usize::MAX, |span| span.start));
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

/// A file's diagnostics with the file, ready to print.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    pub source: SourceFile,
    pub diagnostics: Diagnostics,
}

impl fmt::Display for Report {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        for diagnostic in self.diagnostics.items() {
            write_diagnostic(out, &self.source, diagnostic)?;
            writeln!(out)?;
        }
        let count = self.diagnostics.len();
        write!(out, "error: `{}` has {count} error{}", self.source.name, if count == 1 { "" } else { "s" })
    }
}

impl std::error::Error for Report {}

fn write_diagnostic(out: &mut fmt::Formatter<'_>, source: &SourceFile, diagnostic: &Diagnostic) -> fmt::Result {
    writeln!(out, "error: {}", diagnostic.message)?;
    let Some(span) = &diagnostic.span else {
        writeln!(out, "  --> {}", source.name)?;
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
    if let Some(help) = &diagnostic.help {
        writeln!(out, "{gutter} = help: {help}")?;
    }
    Ok(())
}
