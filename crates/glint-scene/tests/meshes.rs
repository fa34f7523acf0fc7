//! Mesh objects in scene files: sharing, materials from MTL files, and errors.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::geometry::Shape;
use glint_scene::{LoadError, SceneFormat, SourceFile, load_str};
use std::path::{Path, PathBuf};
use std::sync::Arc;

const CAMERA: &str = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n";

fn meshes_directory() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn load(text: &str, directory: &Path) -> Result<glint_scene::LoadedScene, LoadError> {
    load_str(SourceFile::new("scene.toml", format!("{CAMERA}\n{text}")).in_directory(directory), SceneFormat::Toml)
}

fn report(text: &str, directory: &Path) -> String {
    match load(text, directory) {
        Err(LoadError::Invalid(report)) => report.to_string(),
        Err(other) => panic!("{other}"),
        Ok(_) => panic!("the scene loaded"),
    }
}

#[test]
fn two_objects_of_one_file_share_one_mesh_and_one_object_owns_its_own() {
    let text = "[[object]]\ntype = \"mesh\"\nfile = \"meshes/bunny.ply\"\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"meshes/bunny.ply\"\ntransform = [{ translate = [3, 0, 0] }]\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"meshes/teapot.ply\"\ntransform = [{ scale = 0.1 }]\n";
    let loaded = load(text, &meshes_directory()).unwrap();
    let meshes: Vec<_> = loaded
        .built
        .scene
        .primitives()
        .iter()
        .map(|p| match &p.shape {
            Shape::Mesh(mesh) => mesh.clone(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert!(Arc::ptr_eq(&meshes[0], &meshes[1]), "one file, one mesh in memory");
    // Used once, the teapot was moved into world space: its object has no transform left.
    assert!(loaded.built.scene.primitives()[2].world_from_object().is_identity());
    assert!(!loaded.built.scene.primitives()[1].world_from_object().is_identity());
    assert_eq!(meshes[2].triangle_count(), 992);
    assert!(
        loaded.built.notes.iter().any(|note| note.contains("teapot.ply: 992 triangles, open")),
        "{:?}",
        loaded.built.notes
    );
}

#[test]
fn an_obj_with_two_materials_keeps_them_unless_the_scene_names_one() {
    let directory = std::env::temp_dir().join(format!("glint-scene-obj-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    std::fs::write(directory.join("pair.mtl"), "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n").unwrap();
    std::fs::write(
        directory.join("pair.obj"),
        "mtllib pair.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n",
    )
    .unwrap();
    let own = load("[[object]]\ntype = \"mesh\"\nfile = \"pair.obj\"\n", &directory).unwrap();
    assert_eq!(own.built.scene.objects()[0].more_materials.len(), 1, "two slots: red, then blue");
    let named = load("[[object]]\ntype = \"mesh\"\nfile = \"pair.obj\"\nmaterial = \"mirror\"\n", &directory).unwrap();
    assert!(named.built.scene.objects()[0].more_materials.is_empty());
    std::fs::remove_dir_all(&directory).unwrap();
}

#[test]
fn missing_broken_and_open_mesh_files_are_errors_in_place() {
    let directory = std::env::temp_dir().join(format!("glint-scene-broken-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    std::fs::write(directory.join("broken.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    std::fs::write(directory.join("flat.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let missing = report("[[object]]\ntype = \"mesh\"\nfile = \"nowhere.ply\"\n", &directory);
    assert!(
        missing.contains("cannot read") && missing.contains("nowhere.ply") && missing.contains("scene.toml:7:8"),
        "{missing}"
    );
    let broken = report("[[object]]\ntype = \"mesh\"\nfile = \"broken.obj\"\n", &directory);
    assert!(broken.contains("broken.obj`, line 4: face corner `9` refers to vertex 9, but 3 are defined"), "{broken}");
    let open_in_csg = report(
        "[[object]]\ntype = \"csg\"\noperation = \"union\"\nobjects = [{ type = \"mesh\", file = \"flat.obj\" }, { type = \"sphere\" }]\n",
        &directory,
    );
    assert!(open_in_csg.contains("child 0 of the CSG is not a closed shape (a mesh)"), "{open_in_csg}");
    let directory_as_mesh = report("[[object]]\ntype = \"mesh\"\nfile = \".\"\n", &directory);
    assert!(directory_as_mesh.contains("it is a directory"), "{directory_as_mesh}");
    std::fs::remove_dir_all(&directory).unwrap();
}

#[test]
fn the_brilliant_of_the_examples_is_convex_and_the_bunny_is_not() {
    // examples/generate/brilliant-cut.py cuts each pavilion main as one flat kite.
    let text = "[[object]]\ntype = \"mesh\"\nfile = \"meshes/brilliant.obj\"\n\n\
                [[object]]\ntype = \"mesh\"\nfile = \"meshes/bunny.ply\"\ntransform = [{ translate = [3, 0, 0] }]\n";
    let loaded = load(text, &meshes_directory()).unwrap();
    let notes = &loaded.built.notes;
    assert!(notes.iter().any(|note| note.contains("brilliant.obj: 110 triangles, closed, convex")), "{notes:?}");
    assert!(
        notes.iter().any(|note| note.contains("bunny.ply: 3674 triangles, closed") && !note.contains("convex")),
        "{notes:?}"
    );
}
