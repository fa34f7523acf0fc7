//! Temporary stand-in; replaced by the measured table.
use crate::math::Color;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Metal {
    Gold,
    Silver,
}

impl Metal {
    pub const ALL: [Metal; 2] = [Metal::Gold, Metal::Silver];
    pub fn name(self) -> &'static str {
        match self {
            Metal::Gold => "gold",
            Metal::Silver => "silver",
        }
    }
    pub fn description(self) -> &'static str {
        self.name()
    }
    pub fn from_name(name: &str) -> Option<Metal> {
        Metal::ALL.into_iter().find(|metal| metal.name() == name)
    }
    pub fn complex_ior(self) -> (Color, Color) {
        match self {
            Metal::Gold => (Color::new(0.19, 0.55, 1.33), Color::new(3.4, 2.23, 1.87)),
            Metal::Silver => (Color::new(0.06, 0.05, 0.05), Color::new(4.2, 3.4, 2.7)),
        }
    }
    pub fn source(self) -> &'static str {
        "stand-in"
    }
}
