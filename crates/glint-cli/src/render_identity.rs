//! What identifies a render for a checkpoint: the content of the scene file and of every
//! file it names (meshes), and every setting that changes a pixel or the tile layout. A
//! resume refuses a checkpoint whose identity differs, naming what changed.

use glint_core::integrator::Sampler;
use glint_core::render::{PixelSampling, RenderSettings};
use glint_scene::InputDigest;

/// `key = value` pairs, in a fixed order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderIdentity {
    entries: Vec<(String, String)>,
}

impl RenderIdentity {
    /// The identity of rendering the scene made of `inputs` (the scene's own text first, then
    /// each file it named, as [`glint_scene::LoadedScene::inputs`]) with `settings`.
    /// Threads and statistics are left out: they never change a pixel (principle 9).
    pub fn new(inputs: &[InputDigest], settings: &RenderSettings) -> Self {
        let entry = |key: &str, value: String| (key.to_string(), value);
        let digest = |input: &InputDigest| format!("{:016x}", input.fnv1a64);
        let (scene, assets) = inputs.split_first().map_or((None, &[][..]), |(scene, assets)| (Some(scene), assets));
        let mut entries = vec![
            // A newer glint may compute different pixels.
            entry("glint", env!("CARGO_PKG_VERSION").to_string()),
            entry("scene_fnv1a64", scene.map_or_else(String::new, digest)),
        ];
        // Every file the scene named, by the path it was read from: an edited mesh is not
        // resumed as if it were the one the tiles were made of.
        entries.extend(assets.iter().map(|asset| entry(&format!("asset {}", asset.name), digest(asset))));
        Self {
            entries: [
                entries,
                vec![
                    entry("width", settings.width.to_string()),
                    entry("height", settings.height.to_string()),
                    entry("tile_size", settings.tile_size.to_string()),
                    entry("samples_per_axis", settings.samples_per_axis.to_string()),
                    // Debug prints every field, so an option added later is covered; it writes an
                    // f32 as the shortest text that reads back to the same bits.
                    entry("tracer", format!("{:?}", settings.tracer)),
                ],
                // Named only where it is not the stratified grid, so that a checkpoint made
                // before adaptive sampling existed still resumes.
                match settings.sampling {
                    PixelSampling::Stratified => vec![],
                    adaptive => vec![entry("sampling", format!("{adaptive:?}"))],
                },
                // Named only where it draws other numbers than the independent sampler (which
                // one sample a pixel always draws), so that a checkpoint made before the
                // samplers existed still resumes where its pixels are the same.
                match (settings.sampler, settings.samples_per_axis > 1) {
                    (Sampler::Sobol, true) => vec![entry("sampler", "Sobol".to_string())],
                    _ => vec![],
                },
            ]
            .concat(),
        }
    }

    /// One `key = value` line per entry.
    pub fn to_text(&self) -> String {
        self.entries.iter().map(|(key, value)| format!("{key} = {value}\n")).collect()
    }

    /// Reads [`Self::to_text`]'s lines; `None` for a line that is not `key = value`. The
    /// value is after the last ` = `: an asset's path, in the key, may hold one.
    pub fn from_text(text: &str) -> Option<Self> {
        let entries = text
            .lines()
            .map(|line| line.rsplit_once(" = ").map(|(key, value)| (key.to_string(), value.to_string())))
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
                    "scene_fnv1a64" => "the scene file's content".to_string(),
                    other => match other.strip_prefix("asset ") {
                        Some(path) => format!("the content of `{path}`"),
                        None => other.to_string(),
                    },
                };
                format!("{name}: was {}, is {}", value(self, key), value(current, key))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_reads_back_and_a_changed_setting_is_named() {
        let settings = RenderSettings::default();
        let scene = [InputDigest::of("scene.toml", b"[render]\n")];
        let identity = RenderIdentity::new(&scene, &settings);
        assert_eq!(RenderIdentity::from_text(&identity.to_text()), Some(identity.clone()));
        assert!(identity.differences(&identity).is_empty());
        let wider = RenderIdentity::new(&scene, &RenderSettings { width: 801, ..settings.clone() });
        assert_eq!(identity.differences(&wider), vec!["width: was 800, is 801".to_string()]);
        let threads = RenderIdentity::new(&scene, &RenderSettings { threads: Some(3), ..settings });
        assert!(identity.differences(&threads).is_empty(), "threads never change a pixel");
    }

    #[test]
    fn a_sobol_render_of_several_samples_names_its_sampler() {
        let scene = [InputDigest::of("scene.toml", b"[render]\n")];
        let of = |samples_per_axis, sampler| {
            RenderIdentity::new(&scene, &RenderSettings { samples_per_axis, sampler, ..RenderSettings::default() })
        };
        // One sample a pixel draws the independent numbers with either sampler: the same
        // pixels, the same identity (and the one a checkpoint from before the samplers has).
        assert!(of(1, Sampler::Sobol).differences(&of(1, Sampler::Independent)).is_empty());
        assert!(!of(1, Sampler::Sobol).to_text().contains("sampler"));
        assert_eq!(
            of(2, Sampler::Independent).differences(&of(2, Sampler::Sobol)),
            vec!["sampler: was (absent), is Sobol".to_string()]
        );
    }

    #[test]
    fn an_edited_mesh_is_named_by_its_path() {
        let settings = RenderSettings::default();
        let scene = InputDigest::of("scene.toml", b"[[object]]\nmesh = \"a = b.obj\"\n");
        let before = RenderIdentity::new(&[scene.clone(), InputDigest::of("./a = b.obj", b"v 0 0 0\n")], &settings);
        let after = RenderIdentity::new(&[scene, InputDigest::of("./a = b.obj", b"v 0 0 1\n")], &settings);
        assert_eq!(RenderIdentity::from_text(&before.to_text()), Some(before.clone()));
        let changed = before.differences(&after);
        assert_eq!(changed.len(), 1, "{changed:?}");
        assert!(changed[0].starts_with("the content of `./a = b.obj`: was "), "{changed:?}");
    }
}
