/// The refractive indices of the seed's table ("Index of Refraction", from various sources
/// including Wikipedia), usable by name wherever an index is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Medium {
    Vacuum,
    Air,
    Ice,
    Water,
    Ethanol,
    Glass,
    Quartz,
    Polycarbonate,
    DenseGlass,
    Ruby,
    Garnet,
    Diamond,
}

impl Medium {
    /// Every medium, in the seed's order (rising index).
    pub const ALL: [Medium; 12] = [
        Medium::Vacuum,
        Medium::Air,
        Medium::Ice,
        Medium::Water,
        Medium::Ethanol,
        Medium::Glass,
        Medium::Quartz,
        Medium::Polycarbonate,
        Medium::DenseGlass,
        Medium::Ruby,
        Medium::Garnet,
        Medium::Diamond,
    ];

    /// Absolute refractive index: the speed of light in vacuum over its speed in the medium.
    pub fn ior(self) -> f32 {
        match self {
            Medium::Vacuum => 1.0,
            Medium::Air => 1.0003,
            Medium::Ice => 1.31,
            Medium::Water => 1.333,
            Medium::Ethanol => 1.36,
            Medium::Glass => 1.51,
            Medium::Quartz => 1.54,
            Medium::Polycarbonate => 1.59,
            Medium::DenseGlass => 1.66,
            Medium::Ruby => 1.76,
            Medium::Garnet => 1.80,
            Medium::Diamond => 2.417,
        }
    }

    /// The name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Medium::Vacuum => "vacuum",
            Medium::Air => "air",
            Medium::Ice => "ice",
            Medium::Water => "water",
            Medium::Ethanol => "ethanol",
            Medium::Glass => "glass",
            Medium::Quartz => "quartz",
            Medium::Polycarbonate => "polycarbonate",
            Medium::DenseGlass => "dense_glass",
            Medium::Ruby => "ruby",
            Medium::Garnet => "garnet",
            Medium::Diamond => "diamond",
        }
    }

    /// The seed's wording of the medium.
    pub fn description(self) -> &'static str {
        match self {
            Medium::Vacuum => "Vacuum",
            Medium::Air => "Air",
            Medium::Ice => "Water - ice",
            Medium::Water => "Water - liquid",
            Medium::Ethanol => "Ethyl alcohol",
            Medium::Glass => "Glass",
            Medium::Quartz => "Quartz",
            Medium::Polycarbonate => "Polycarbonate",
            Medium::DenseGlass => "Dense glass",
            Medium::Ruby => "Ruby",
            Medium::Garnet => "Garnet",
            Medium::Diamond => "Diamond",
        }
    }

    pub fn from_name(name: &str) -> Option<Medium> {
        Medium::ALL.into_iter().find(|medium| medium.name() == name)
    }
}
