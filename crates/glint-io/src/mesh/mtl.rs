//! MTL materials (Wavefront, "Material Library File") in glint's material model.
//!
//! | MTL | glint |
//! |---|---|
//! | `Kd` | `color` (with `diffuse = 1`) |
//! | `Ks` | `specular` |
//! | `Ns` | `shininess` |
//! | `Ni` | `ior` (at least 1) |
//! | `d`, or `Tr` = 1 - d | `transparency = 1 - d` for the glass illumination models |
//! | `Ke` | `emissive` |
//! | `illum` 0, 1 | no highlight |
//! | `illum` 3, 5, 8 | `reflective = Ks` |
//! | `illum` 4, 6, 7, 9 | `reflective = Ks` and `transparency = 1 - d` (glass) |
//!
//! `Ka` is not used: exporters write it inconsistently (Blender writes `Ka 1 1 1`, which
//! would make every surface glow at full brightness under glint's ambient light), so the
//! ambient coefficient stays glint's default. Texture maps are not read.

use glint_core::material::{Material, SpecularModel};
use glint_core::math::Color;
use glint_core::texture::Texture;

fn color(rgb: Option<[f32; 3]>) -> Option<Color> {
    rgb.map(|[r, g, b]| Color::new(r.max(0.0), g.max(0.0), b.max(0.0)))
}

/// glint's material for an MTL material.
pub(super) fn material(mtl: &tobj::Material) -> Material {
    let defaults = Material::default();
    let illumination = mtl.illumination_model.unwrap_or(2);
    let specular = color(mtl.specular).unwrap_or(Color::BLACK);
    let dissolve = mtl
        .dissolve
        .or_else(|| mtl.unknown_param.get("Tr").and_then(|tr| tr.trim().parse::<f32>().ok()).map(|tr| 1.0 - tr))
        .unwrap_or(1.0)
        .clamp(0.0, 1.0);
    let emissive = color(mtl.emissive).or_else(|| {
        let values: Vec<f32> = mtl.unknown_param.get("Ke")?.split_whitespace().filter_map(|v| v.parse().ok()).collect();
        (values.len() == 3).then(|| Color::new(values[0], values[1], values[2]))
    });
    let reflects = matches!(illumination, 3..=9);
    let glass = matches!(illumination, 4 | 6 | 7 | 9);
    Material {
        color: Texture::Solid(color(mtl.diffuse).unwrap_or(Color::gray(0.8))),
        diffuse: 1.0,
        specular: if illumination <= 1 { Color::BLACK } else { specular },
        shininess: mtl.shininess.unwrap_or(defaults.shininess).max(1.0),
        specular_model: SpecularModel::Phong,
        emissive: emissive.unwrap_or(Color::BLACK),
        reflective: if reflects { specular } else { Color::BLACK },
        transparency: if glass || dissolve < 1.0 { Color::gray(1.0 - dissolve) } else { Color::BLACK },
        ior: mtl.optical_density.unwrap_or(1.0).max(1.0),
        ..defaults
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_glass_material_and_a_plain_one() {
        let mut glass = tobj::Material {
            diffuse: Some([0.1, 0.1, 0.1]),
            specular: Some([0.9, 0.9, 0.9]),
            shininess: Some(500.0),
            optical_density: Some(1.5),
            dissolve: Some(0.1),
            illumination_model: Some(7),
            ..tobj::Material::default()
        };
        glass.unknown_param.insert("Ke".into(), "0 0 0".into());
        let converted = material(&glass);
        assert_eq!(converted.ior, 1.5);
        assert!((converted.transparency.red() - 0.9).abs() < 1e-6);
        assert_eq!(converted.reflective, Color::gray(0.9));
        let plain = material(&tobj::Material {
            diffuse: Some([0.5, 0.2, 0.1]),
            illumination_model: Some(1),
            ..Default::default()
        });
        assert_eq!(plain.color, Texture::Solid(Color::new(0.5, 0.2, 0.1)));
        assert!(plain.specular.is_black() && !plain.is_transparent() && !plain.is_reflective());
    }
}
