use crate::math::Color;

/// Metals by name, with their measured complex refractive index `n + i k` at three
/// wavelengths standing for the red, green and blue channels: 630 nm, 532 nm and 465 nm.
///
/// Every value is from a published table of measurements (as the refractiveindex.info
/// database transcribes it, which [`Metal::source`] names), interpolated linearly in
/// wavelength between the two tabulated wavelengths either side; the comment at each entry
/// of [`Metal::complex_ior`] names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Metal {
    Gold,
    Silver,
    Copper,
    Aluminium,
    Chrome,
    Iron,
    Nickel,
    Titanium,
}

impl Metal {
    /// Every metal: the noble metals, then aluminium, then the transition metals.
    pub const ALL: [Metal; 8] = [
        Metal::Gold,
        Metal::Silver,
        Metal::Copper,
        Metal::Aluminium,
        Metal::Chrome,
        Metal::Iron,
        Metal::Nickel,
        Metal::Titanium,
    ];

    /// The name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Metal::Gold => "gold",
            Metal::Silver => "silver",
            Metal::Copper => "copper",
            Metal::Aluminium => "aluminium",
            Metal::Chrome => "chrome",
            Metal::Iron => "iron",
            Metal::Nickel => "nickel",
            Metal::Titanium => "titanium",
        }
    }

    /// What the metal is, for listings.
    pub fn description(self) -> &'static str {
        match self {
            Metal::Gold => "Gold (Au)",
            Metal::Silver => "Silver (Ag)",
            Metal::Copper => "Copper (Cu)",
            Metal::Aluminium => "Aluminium (Al)",
            Metal::Chrome => "Chromium (Cr)",
            Metal::Iron => "Iron (Fe)",
            Metal::Nickel => "Nickel (Ni)",
            Metal::Titanium => "Titanium (Ti)",
        }
    }

    pub fn from_name(name: &str) -> Option<Metal> {
        Metal::ALL.into_iter().find(|metal| metal.name() == name)
    }

    /// The measurements the values of [`Metal::complex_ior`] come from.
    pub fn source(self) -> &'static str {
        match self {
            Metal::Gold | Metal::Silver | Metal::Copper => {
                "Johnson and Christy 1972, Optical constants of the noble metals, \
                 Phys. Rev. B 6, 4370, via refractiveindex.info"
            }
            Metal::Aluminium => {
                "Rakic 1995, Algorithm for the determination of intrinsic optical constants \
                 of metal films: application to aluminum, Appl. Opt. 34, 4755, \
                 via refractiveindex.info"
            }
            Metal::Chrome | Metal::Iron | Metal::Nickel | Metal::Titanium => {
                "Johnson and Christy 1974, Optical constants of transition metals, \
                 Phys. Rev. B 9, 5056, via refractiveindex.info"
            }
        }
    }

    /// The complex refractive index `(n, k)` per channel, red at 630 nm, green at 532 nm and
    /// blue at 465 nm, absolute (relative to vacuum), at room temperature.
    pub fn complex_ior(self) -> (Color, Color) {
        let (n, k) = match self {
            // Johnson and Christy 1972 table, between 616.8 and 659.5 nm (red),
            // 520.9 and 548.6 nm (green), 450.9 and 471.4 nm (blue).
            Metal::Gold => ([0.1884, 0.5439, 1.3319], [3.4034, 2.2309, 1.8693]),
            Metal::Silver => ([0.0569, 0.0540, 0.0469], [4.2543, 3.4290, 2.8028]),
            Metal::Copper => ([0.2753, 1.1159, 1.2469], [3.3726, 2.5956, 2.4562]),
            // Rakic 1995 table, between 619.93 and 652.25 nm (red), 516.60 and 563.57 nm
            // (green), 442.80 and 476.87 nm (blue).
            Metal::Aluminium => ([1.4303, 0.9388, 0.6860], [7.5081, 6.4195, 5.6351]),
            // Johnson and Christy 1974 table, between 617 and 659 nm (red), 521 and 549 nm
            // (green), 451 and 471 nm (blue).
            Metal::Chrome => ([3.1452, 3.0343, 2.4560], [3.3124, 3.3300, 3.2100]),
            Metal::Iron => ([2.8924, 2.8954, 2.6460], [3.0655, 2.9179, 2.8050]),
            Metal::Nickel => ([1.9900, 1.8775, 1.7650], [4.0943, 3.4946, 3.0480]),
            Metal::Titanium => ([2.6979, 2.4793, 2.3050], [3.7571, 3.3511, 3.0820]),
        };
        (Color::from_array(n), Color::from_array(k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fresnel::{conductor_reflectance, conductor_reflectance_rgb};

    fn normal_reflectance(metal: Metal) -> Color {
        let (n, k) = metal.complex_ior();
        conductor_reflectance_rgb(1.0, n, k, 1.0)
    }

    #[test]
    fn every_name_round_trips() {
        for metal in Metal::ALL {
            assert_eq!(Metal::from_name(metal.name()), Some(metal));
            assert_eq!(metal.name(), metal.name().to_lowercase());
            assert!(!metal.description().is_empty());
            assert!(metal.source().contains("via refractiveindex.info"));
        }
        assert_eq!(Metal::from_name("aluminum"), None);
        assert_eq!(Metal::from_name("Gold"), None);
    }

    #[test]
    fn values_are_plausible() {
        for metal in Metal::ALL {
            let (n, k) = metal.complex_ior();
            for (n, k) in n.to_array().into_iter().zip(k.to_array()) {
                assert!(n > 0.0 && n < 5.0, "{}: n = {n}", metal.name());
                assert!(k > 1.0 && k < 10.0, "{}: k = {k}", metal.name());
            }
        }
    }

    #[test]
    fn gold_and_copper_reflect_more_red_than_blue() {
        for metal in [Metal::Gold, Metal::Copper] {
            let reflectance = normal_reflectance(metal);
            assert!(reflectance.red() > reflectance.green(), "{reflectance:?}");
            assert!(reflectance.green() > reflectance.blue(), "{reflectance:?}");
        }
        // Gold at 630 nm by hand: ((0.1884 - 1)^2 + 3.4034^2) / ((1.1884)^2 + 3.4034^2) = 0.942.
        assert!((normal_reflectance(Metal::Gold).red() - 0.942).abs() < 1e-3);
    }

    #[test]
    fn silver_and_aluminium_are_bright_in_every_channel() {
        for channel in normal_reflectance(Metal::Silver).to_array() {
            assert!(channel > 0.9, "silver: {channel}");
        }
        for channel in normal_reflectance(Metal::Aluminium).to_array() {
            assert!(channel > 0.9, "aluminium: {channel}");
        }
    }

    #[test]
    fn transition_metals_are_grey() {
        for metal in [Metal::Chrome, Metal::Iron, Metal::Nickel, Metal::Titanium] {
            let reflectance = normal_reflectance(metal).to_array();
            for channel in reflectance {
                assert!((0.45..0.75).contains(&channel), "{}: {reflectance:?}", metal.name());
            }
        }
    }

    #[test]
    fn reflectance_rises_towards_grazing() {
        let (n, k) = Metal::Gold.complex_ior();
        let blue_normal = conductor_reflectance(1.0, n.blue(), k.blue());
        let blue_grazing = conductor_reflectance(0.05, n.blue(), k.blue());
        assert!(blue_grazing > blue_normal + 0.3, "{blue_normal} -> {blue_grazing}");
    }
}
