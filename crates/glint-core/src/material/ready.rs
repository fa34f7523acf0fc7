use super::{Conductor, FresnelMode, Material, Medium, Metal, SpecularModel};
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
    /// A polished metal by its measured complex index ([`Metal`]); `chrome` stays the
    /// seed-style [`ReadyMaterial::Chrome`], and a measured chrome is `metal = "chrome"`.
    Polished(Metal),
}

impl ReadyMaterial {
    pub const ALL: [ReadyMaterial; 14] = [
        ReadyMaterial::Glass,
        ReadyMaterial::Water,
        ReadyMaterial::Diamond,
        ReadyMaterial::Mirror,
        ReadyMaterial::Chrome,
        ReadyMaterial::Plastic,
        ReadyMaterial::Matte,
        ReadyMaterial::Polished(Metal::Gold),
        ReadyMaterial::Polished(Metal::Silver),
        ReadyMaterial::Polished(Metal::Copper),
        ReadyMaterial::Polished(Metal::Aluminium),
        ReadyMaterial::Polished(Metal::Iron),
        ReadyMaterial::Polished(Metal::Nickel),
        ReadyMaterial::Polished(Metal::Titanium),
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
            ReadyMaterial::Polished(metal) => metal.name(),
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
            ReadyMaterial::Polished(metal) => metal.description(),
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
            ReadyMaterial::Polished(metal) => polished(metal),
        }
    }

    /// Whether its reflected and refracted weights follow Fresnel's equations (a clear
    /// dielectric) or a metal's: what `glint presets` marks.
    pub fn uses_fresnel(self) -> bool {
        self.material().has_angular_weights()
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

/// A polished metal: no diffuse colour, and its reflection and highlight both tinted by
/// the conductor's Fresnel reflectance (the integrator applies it to `reflective` and
/// `specular`, both white here).
fn polished(metal: Metal) -> Material {
    let (n, k) = metal.complex_ior();
    Material {
        color: Texture::Solid(Color::BLACK),
        ambient: Color::BLACK,
        diffuse: 0.0,
        specular: Color::WHITE,
        shininess: 400.0,
        specular_model: SpecularModel::BlinnPhong,
        reflective: Color::WHITE,
        conductor: Some(Conductor { n, k }),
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

    #[test]
    fn the_polished_metals_carry_their_measured_index_and_only_chrome_keeps_its_old_look() {
        let gold = ReadyMaterial::from_name("gold").map(ReadyMaterial::material);
        assert_eq!(gold.and_then(|gold| gold.conductor).map(|c| (c.n, c.k)), Some(Metal::Gold.complex_ior()));
        assert_eq!(ReadyMaterial::from_name("chrome"), Some(ReadyMaterial::Chrome));
        assert!(ReadyMaterial::Chrome.material().conductor.is_none());
        let names: std::collections::HashSet<&str> = ReadyMaterial::ALL.iter().map(|ready| ready.name()).collect();
        assert_eq!(names.len(), ReadyMaterial::ALL.len());
    }
}
