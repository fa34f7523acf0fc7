/// A scene file's text, the name it is reported under, and the directory its relative
/// paths (mesh files) start from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    pub directory: std::path::PathBuf,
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
        Self { name: name.into(), text: text.into(), directory: ".".into() }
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
}
