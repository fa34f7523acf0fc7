//! Wavefront OBJ, through tobj, with the MTL files it names read beside it.

use super::{Failure, LoadedMesh, fan, mtl};
use glint_core::geometry::MeshData;
use glint_core::material::Material;
use std::io::BufReader;
use std::path::Path;

pub(super) fn parse(bytes: &[u8], mtl_lookup: &dyn Fn(&Path) -> Option<Vec<u8>>) -> Result<LoadedMesh, Failure> {
    // Every line is checked before tobj sees it: tobj 4.0.5 trusts face indices in its
    // arithmetic (`vt * 2 + 1` overflows for an index far out of range; found by the
    // `mesh_obj` fuzzer), and a problem found here also gets its line.
    if let Some(failure) = diagnose(bytes) {
        return Err(failure);
    }
    let options = tobj::LoadOptions { triangulate: false, single_index: true, ignore_points: true, ignore_lines: true };
    let loaded = tobj::load_obj_buf(&mut BufReader::new(bytes), &options, |mtl_path| {
        let mtl_bytes = mtl_lookup(mtl_path).ok_or(tobj::LoadError::OpenFileFailed)?;
        if has_short_colour(&mtl_bytes) {
            return Err(tobj::LoadError::MaterialParseError);
        }
        tobj::load_mtl_buf(&mut BufReader::new(mtl_bytes.as_slice()))
    });
    let (models, materials) = match loaded {
        Ok(loaded) => loaded,
        // tobj says what went wrong but not where; find the line ourselves.
        Err(error) => return Err(diagnose(bytes).unwrap_or_else(|| Failure::new(None, error.to_string()))),
    };
    // tobj reads `nan` and `inf` as numbers; they are no place to be, so name the line.
    if models.iter().any(|model| model.mesh.positions.iter().any(|value| !value.is_finite()))
        && let Some(failure) = diagnose(bytes)
    {
        return Err(failure);
    }
    // A missing or broken MTL file leaves the mesh usable, with default materials.
    let materials: Vec<tobj::Material> = materials.unwrap_or_default();
    // Face slots are u16 (glint_core's MeshData), and one more slot may be the default.
    if materials.len() >= usize::from(u16::MAX) {
        return Err(Failure::new(None, format!("{} materials, but a mesh may have at most 65534", materials.len())));
    }
    let mut data = MeshData::default();
    let every = |test: fn(&tobj::Mesh) -> bool| !models.is_empty() && models.iter().all(|model| test(&model.mesh));
    let has_normals = every(|mesh| mesh.normals.len() == mesh.positions.len());
    let has_uvs = every(|mesh| mesh.texcoords.len() / 2 == mesh.positions.len() / 3);
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut slots = Vec::new();
    // Slot i is MTL material i; a model without one uses an extra, default slot at the end.
    let default_slot = materials.len() as u16;
    let mut uses_default = false;
    for model in &models {
        let mesh = &model.mesh;
        let base = data.positions.len() as u32;
        data.positions.extend(mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        if has_normals {
            normals.extend(mesh.normals.chunks_exact(3).map(|n| [n[0], n[1], n[2]]));
        }
        if has_uvs {
            uvs.extend(mesh.texcoords.chunks_exact(2).map(|t| [t[0], t[1]]));
        }
        let slot = match mesh.material_id {
            Some(id) if id < materials.len() => id as u16,
            _ => {
                uses_default = true;
                default_slot
            }
        };
        let before = data.triangles.len();
        let mut start = 0usize;
        let arities: Vec<u32> =
            if mesh.face_arities.is_empty() { vec![3; mesh.indices.len() / 3] } else { mesh.face_arities.clone() };
        for arity in arities {
            let end = (start + arity as usize).min(mesh.indices.len());
            let corners: Vec<u32> = mesh.indices[start..end].iter().map(|index| base.saturating_add(*index)).collect();
            fan(&corners, &mut data.triangles);
            start = end;
        }
        slots.extend(std::iter::repeat_n(slot, data.triangles.len() - before));
    }
    data.normals = has_normals.then_some(normals);
    data.uvs = has_uvs.then_some(uvs);
    let mut slot_materials: Vec<(String, Material)> =
        materials.iter().map(|material| (material.name.clone(), mtl::material(material))).collect();
    if uses_default {
        slot_materials.push(("default".to_string(), Material::default()));
    }
    if slot_materials.len() > 1 {
        data.face_slots = Some(slots);
    } else {
        // One material or none: the object's own material applies, or this one.
        data.face_slots = None;
    }
    if slot_materials.len() == 1 && uses_default {
        slot_materials.clear();
    }
    Ok(LoadedMesh { data, materials: slot_materials })
}

/// Whether an MTL colour line (`Ka`, `Kd`, `Ks`, `Ke`) has fewer than three values: tobj
/// 4.0.5 unwraps a three-element conversion there and panics (its `parse_float3`; found by
/// the `mesh_obj` fuzzer), so such a file is refused as broken before tobj reads it.
fn has_short_colour(mtl: &[u8]) -> bool {
    String::from_utf8_lossy(mtl).lines().any(|line| {
        let mut words = line.split_whitespace();
        matches!(words.next(), Some("Ka" | "Kd" | "Ks" | "Ke")) && words.count() < 3
    })
}

/// The first line tobj would choke on, and why.
fn diagnose(bytes: &[u8]) -> Option<Failure> {
    if let Err(error) = std::str::from_utf8(bytes) {
        let line = bytes[..error.valid_up_to()].iter().filter(|byte| **byte == b'\n').count() + 1;
        let reason = "the file is not text (it is not valid UTF-8): is it an OBJ file?".to_string();
        return Some(Failure::new(Some(format!("line {line}")), reason));
    }
    let text = String::from_utf8_lossy(bytes);
    let (mut positions, mut texcoords, mut normals) = (0i64, 0i64, 0i64);
    for (number, line) in text.lines().enumerate() {
        let place = Some(format!("line {}", number + 1));
        let mut tokens = line.split_whitespace();
        let numbers = |tokens: std::str::SplitWhitespace, want: usize, what: &str| -> Result<(), Failure> {
            let values: Vec<&str> = tokens.collect();
            if values.len() < want || values.iter().take(want).any(|v| v.parse::<f32>().is_err()) {
                return Err(Failure::new(None, format!("a {what} needs {want} numbers, found `{}`", values.join(" "))));
            }
            if values.iter().take(want).any(|v| v.parse::<f32>().is_ok_and(|value| !value.is_finite())) {
                let found = values.join(" ");
                return Err(Failure::new(None, format!("a {what} needs {want} finite numbers, found `{found}`")));
            }
            Ok(())
        };
        let result = match tokens.next() {
            Some("v") => numbers(tokens, 3, "vertex `v`").map(|()| positions += 1),
            Some("vn") => numbers(tokens, 3, "normal `vn`").map(|()| normals += 1),
            Some("vt") => numbers(tokens, 1, "texture coordinate `vt`").map(|()| texcoords += 1),
            Some("f") => check_face(tokens, [positions, texcoords, normals]),
            _ => Ok(()),
        };
        if let Err(failure) = result {
            return Some(Failure { place, ..failure });
        }
    }
    None
}

/// A face's corners `v`, `v/vt`, `v//vn` or `v/vt/vn`, each index 1-based (or negative,
/// counting back from the last) and within what has been defined so far.
fn check_face(corners: std::str::SplitWhitespace, counts: [i64; 3]) -> Result<(), Failure> {
    let corners: Vec<&str> = corners.collect();
    if corners.len() < 3 {
        return Err(Failure::new(None, format!("a face needs at least 3 corners, found {}", corners.len())));
    }
    const WHAT: [&str; 3] = ["vertex", "texture coordinate", "normal"];
    for corner in corners {
        for (slot, field) in corner.split('/').enumerate().take(3) {
            if field.is_empty() && slot > 0 {
                continue;
            }
            let index: i64 =
                field.parse().map_err(|_| Failure::new(None, format!("`{corner}` is not a face corner")))?;
            let count = counts[slot];
            if index == 0 {
                return Err(Failure::new(
                    None,
                    format!("face corner `{corner}` has index 0, but OBJ counts from 1 (or back from -1)"),
                ));
            }
            if index > count || -index > count {
                return Err(Failure::new(
                    None,
                    format!("face corner `{corner}` refers to {} {index}, but {count} are defined", WHAT[slot]),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quad_with_two_materials_keeps_its_slots() {
        let directory = std::env::temp_dir().join(format!("glint-obj-{}", std::process::id()));
        std::fs::create_dir_all(&directory).unwrap();
        std::fs::write(
            directory.join("two.mtl"),
            "newmtl red\nKd 1 0 0\nillum 1\nnewmtl mirror\nKs 0.9 0.9 0.9\nillum 3\n",
        )
        .unwrap();
        let obj = "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3\nusemtl mirror\nf 1 3 4\n";
        let loaded = parse(obj.as_bytes(), &|mtl_path| std::fs::read(directory.join(mtl_path)).ok()).unwrap();
        assert_eq!(loaded.data.triangles.len(), 2);
        assert_eq!(loaded.materials.len(), 2);
        assert_eq!(loaded.data.face_slots, Some(vec![0, 1]));
        assert_eq!(loaded.materials[0].0, "red");
        assert_eq!(loaded.materials[1].0, "mirror");
        assert!(loaded.materials[1].1.is_reflective());
        std::fs::remove_dir_all(&directory).unwrap();
    }

    #[test]
    fn polygons_are_fanned_and_broken_lines_are_named() {
        let pentagon = "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nf 1 2 3 4 5\n";
        let loaded = parse(pentagon.as_bytes(), &|_| None).unwrap();
        assert_eq!(loaded.data.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        assert!(loaded.materials.is_empty() && loaded.data.face_slots.is_none());
        let bad_vertex = parse(b"v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", &|_| None).unwrap_err();
        assert_eq!(bad_vertex.place.as_deref(), Some("line 2"), "{}", bad_vertex.message);
        let bad_index = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", &|_| None).unwrap_err();
        assert_eq!(bad_index.place.as_deref(), Some("line 4"), "{}", bad_index.message);
        assert!(bad_index.message.contains("vertex 7, but 3 are defined"), "{}", bad_index.message);
    }
}
