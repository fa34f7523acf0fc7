//! What identifies a render for a checkpoint: the scene file's content and every setting
//! that changes a pixel or the tile layout. A resume refuses a checkpoint whose identity
//! differs, naming what changed.

use glint_core::render::RenderSettings;

/// `key = value` pairs, in a fixed order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderIdentity {
    entries: Vec<(String, String)>,
}

impl RenderIdentity {
    /// The identity of rendering the scene whose file holds `scene_text` with `settings`.
    /// Threads and statistics are left out: they never change a pixel (principle 9).
    pub fn new(scene_text: &[u8], settings: &RenderSettings) -> Self {
        let entry = |key: &str, value: String| (key.to_string(), value);
        Self {
            entries: vec![
                // A newer glint may compute different pixels.
                entry("glint", env!("CARGO_PKG_VERSION").to_string()),
                entry("scene_fnv1a64", format!("{:016x}", fnv1a64(scene_text))),
                entry("width", settings.width.to_string()),
                entry("height", settings.height.to_string()),
                entry("tile_size", settings.tile_size.to_string()),
                entry("samples_per_axis", settings.samples_per_axis.to_string()),
                // Debug prints every field, so an option added later is covered; it writes an
                // f32 as the shortest text that reads back to the same bits.
                entry("tracer", format!("{:?}", settings.tracer)),
            ],
        }
    }

    /// One `key = value` line per entry.
    pub fn to_text(&self) -> String {
        self.entries.iter().map(|(key, value)| format!("{key} = {value}\n")).collect()
    }

    /// Reads [`Self::to_text`]'s lines; `None` for a line that is not `key = value`.
    pub fn from_text(text: &str) -> Option<Self> {
        let entries = text
            .lines()
            .map(|line| line.split_once(" = ").map(|(key, value)| (key.to_string(), value.to_string())))
            .collect::<Option<Vec<_>>>()?;
        Some(Self { entries })
    }

    /// What differs, as `key: was OLD, is NEW` (this identity is the old one).
    pub fn differences(&self, current: &RenderIdentity) -> Vec<String> {
        let value = |identity: &RenderIdentity, key: &str| {
            identity.entries.iter().find(|(name, _)| name == key).map_or("(absent)".to_string(), |(_, v)| v.clone())
        };
        let mut keys: Vec<&str> = current.entries.iter().map(|(key, _)| key.as_str()).collect();
        for (key, _) in &self.entries {
            if !keys.contains(&key.as_str()) {
                keys.push(key);
            }
        }
        keys.into_iter()
            .filter(|key| value(self, key) != value(current, key))
            .map(|key| {
                let name = match key {
                    "scene_fnv1a64" => "the scene file's content",
                    other => other,
                };
                format!("{name}: was {}, is {}", value(self, key), value(current, key))
            })
            .collect()
    }
}

/// 64-bit FNV-1a (Fowler, Noll and Vo; the offset basis and prime of the published
/// parameters): enough to tell an edited scene file from the one a checkpoint was made of,
/// which is not an adversary's forgery.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes.iter().fold(OFFSET_BASIS, |hash, byte| (hash ^ u64::from(*byte)).wrapping_mul(PRIME))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_matches_the_published_test_vectors() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn the_text_reads_back_and_a_changed_setting_is_named() {
        let settings = RenderSettings::default();
        let identity = RenderIdentity::new(b"[render]\n", &settings);
        assert_eq!(RenderIdentity::from_text(&identity.to_text()), Some(identity.clone()));
        assert!(identity.differences(&identity).is_empty());
        let wider = RenderIdentity::new(b"[render]\n", &RenderSettings { width: 801, ..settings.clone() });
        assert_eq!(identity.differences(&wider), vec!["width: was 800, is 801".to_string()]);
        let threads = RenderIdentity::new(b"[render]\n", &RenderSettings { threads: Some(3), ..settings });
        assert!(identity.differences(&threads).is_empty(), "threads never change a pixel");
    }
}
