//! Any text as a scene in RtcYaml must load or fail with diagnostics, never crash.
#![no_main]

use glint_scene::{SceneFormat, SourceFile};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|text: &str| {
    // A directory holding no files: mesh paths in the input are simply not found.
    let source = SourceFile::new("fuzz", text).in_directory("/nonexistent-glint-fuzz");
    let _ = glint_scene::load_str(source, SceneFormat::RtcYaml);
});
