//! Every TOML, JSON and YAML snippet in docs/ and the README parses (DESIGN.md principle 10).
//! A TOML or YAML snippet without a camera is checked inside a minimal scene that has one;
//! mesh paths are found from examples/, as the examples write them.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_scene::{LoadError, SceneFormat, SourceFile, load_str};
use std::path::PathBuf;

const CAMERA: &str = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n";
const YAML_CAMERA: &str = "- add: camera\n  width: 40\n  height: 20\n  field-of-view: 1.0\n  from: [0, 1.5, -5]\n  to: [0, 1, 0]\n  up: [0, 1, 0]\n";

/// The fenced code blocks of a Markdown file: (language, first line number, text).
fn code_blocks(markdown: &str) -> Vec<(String, usize, String)> {
    let mut blocks = Vec::new();
    let mut current: Option<(String, usize, String)> = None;
    for (number, line) in markdown.lines().enumerate() {
        match (&mut current, line.trim_start().strip_prefix("```")) {
            (None, Some(language)) => current = Some((language.trim().to_string(), number + 2, String::new())),
            (Some(_), Some(_)) => blocks.extend(current.take()),
            (Some((_, _, text)), None) => {
                text.push_str(line);
                text.push('\n');
            }
            (None, None) => {}
        }
    }
    blocks
}

#[test]
fn every_scene_snippet_in_the_docs_parses() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root.join("docs")).unwrap().map(|e| e.unwrap().path()).collect();
    pages.push(root.join("README.md"));
    let mut checked = 0;
    for path in pages {
        if path.extension().and_then(|e| e.to_str()) != Some("md") {
            continue;
        }
        let markdown = std::fs::read_to_string(&path).unwrap();
        for (language, line, text) in code_blocks(&markdown) {
            let (format, text) = match language.as_str() {
                "toml" if text.contains("[camera]") => (SceneFormat::Toml, text),
                // The camera goes last: a snippet may begin with top-level keys.
                "toml" => (SceneFormat::Toml, format!("{text}\n{CAMERA}")),
                "json" => (SceneFormat::Json, text),
                "yaml" if text.contains("add: camera") => (SceneFormat::RtcYaml, text),
                "yaml" => (SceneFormat::RtcYaml, format!("{YAML_CAMERA}{text}")),
                _ => continue,
            };
            let name = format!("{}:{line}", path.display());
            // Paths in snippets are as the examples would write them.
            let source = SourceFile::new(name.clone(), text).in_directory(root.join("examples"));
            match load_str(source, format) {
                Ok(_) => checked += 1,
                Err(LoadError::Invalid(report)) => panic!("snippet at {name} does not parse:\n{report}"),
                Err(other) => panic!("{name}: {other}"),
            }
        }
    }
    assert!(checked >= 15, "only {checked} snippets found: is the extractor broken?");
}
