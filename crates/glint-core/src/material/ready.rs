use super::{FresnelMode, Material, Medium, SpecularModel};
use crate::math::Color;
use crate::texture::Texture;

/// The ready materials, usable by name (`material = "glass"`) or as the base of a
/// material of one's own (`preset = "glass"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ReadyMaterial {
    Glass,
    Water,
    Diamond,
    Mirror,
    Chrome,
    Plastic,
    Matte,
}

impl ReadyMaterial {
    pub const ALL: [ReadyMaterial; 7] = [
        ReadyMaterial::Glass,
        ReadyMaterial::Water,
        ReadyMaterial::Diamond,
        ReadyMaterial::Mirror,
        ReadyMaterial::Chrome,
        ReadyMaterial::Plastic,
        ReadyMaterial::Matte,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ReadyMaterial::Glass => "glass",
            ReadyMaterial::Water => "water",
            ReadyMaterial::Diamond => "diamond",
            ReadyMaterial::Mirror => "mirror",
            ReadyMaterial::Chrome => "chrome",
            ReadyMaterial::Plastic => "plastic",
            ReadyMaterial::Matte => "matte",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            ReadyMaterial::Glass => "clear glass, ior 1.51, exact Fresnel",
            ReadyMaterial::Water => "clear water with a faint blue tint, ior 1.333, exact Fresnel",
            ReadyMaterial::Diamond => "diamond, ior 2.417, exact Fresnel, strong highlights",
            ReadyMaterial::Mirror => "a silvered mirror: 90% reflective, no colour of its own",
            ReadyMaterial::Chrome => "polished chrome: reflective, slightly blue-grey",
            ReadyMaterial::Plastic => "white plastic with a sharp white highlight",
            ReadyMaterial::Matte => "white diffuse surface, no highlight",
        }
    }

    pub fn from_name(name: &str) -> Option<ReadyMaterial> {
        ReadyMaterial::ALL.into_iter().find(|ready| ready.name() == name)
    }

    pub fn material(self) -> Material {
        match self {
            ReadyMaterial::Glass => dielectric(Medium::Glass, Color::WHITE, 300.0),
            ReadyMaterial::Water => dielectric(Medium::Water, Color::new(0.9, 0.96, 1.0), 200.0),
            ReadyMaterial::Diamond => dielectric(Medium::Diamond, Color::WHITE, 800.0),
            ReadyMaterial::Mirror => Material {
                color: Texture::Solid(Color::BLACK),
                ambient: Color::BLACK,
                diffuse: 0.0,
                specular: Color::WHITE,
                shininess: 1000.0,
                reflective: Color::gray(0.9),
                ..Material::default()
            },
            ReadyMaterial::Chrome => Material {
                color: Texture::Solid(Color::new(0.55, 0.56, 0.6)),
                ambient: Color::gray(0.05),
                diffuse: 0.15,
                specular: Color::gray(0.8),
                shininess: 250.0,
                reflective: Color::new(0.6, 0.62, 0.66),
                ..Material::default()
            },
            ReadyMaterial::Plastic => Material {
                color: Texture::Solid(Color::gray(0.8)),
                ambient: Color::gray(0.1),
                diffuse: 0.8,
                specular: Color::gray(0.6),
                shininess: 80.0,
                specular_model: SpecularModel::BlinnPhong,
                ..Material::default()
            },
            ReadyMaterial::Matte => Material {
                color: Texture::Solid(Color::gray(0.8)),
                ambient: Color::gray(0.1),
                diffuse: 0.9,
                specular: Color::BLACK,
                ..Material::default()
            },
        }
    }
}

/// A clear dielectric: no diffuse colour, a white highlight, and reflected and transmitted
/// weights split by the exact Fresnel equations at every hit: `F` reflected, `1 - F`
/// transmitted through the tint.
fn dielectric(medium: Medium, tint: Color, shininess: f32) -> Material {
    Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::BLACK,
        diffuse: 0.0,
        specular: Color::WHITE,
        shininess,
        reflective: Color::WHITE,
        transparency: tint,
        ior: medium.ior(),
        fresnel: FresnelMode::Exact,
        ..Material::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_are_distinct() {
        for ready in ReadyMaterial::ALL {
            assert_eq!(ReadyMaterial::from_name(ready.name()), Some(ready));
        }
        assert_eq!(ReadyMaterial::from_name("glas"), None);
    }

    #[test]
    fn the_clear_dielectrics_split_light_by_exact_fresnel() {
        for ready in [ReadyMaterial::Glass, ReadyMaterial::Water, ReadyMaterial::Diamond] {
            let material = ready.material();
            assert_eq!(material.fresnel, FresnelMode::Exact, "{}", ready.name());
            assert_eq!(material.reflective, Color::WHITE);
        }
        let glass = ReadyMaterial::Glass.material();
        assert_eq!((glass.ior, glass.transparency), (1.51, Color::WHITE));
    }
}
