//! `--resume FILE`: reading a checkpoint and making sure it is one of this very render.

use crate::Failure;
use crate::checkpoint::Checkpoint;
use crate::render_identity::RenderIdentity;
use glint_core::film::Tile;
use std::path::Path;

/// The checkpoint at `path`, if it was made by the render `identity` names, cut into `tiles`.
pub fn load(path: &Path, identity: &RenderIdentity, tiles: &[Tile]) -> Result<Checkpoint, Failure> {
    let refuse =
        |reason: String| Failure::Input(format!("glint: error: cannot resume from `{}`: {reason}", path.display()));
    let bytes = std::fs::read(path).map_err(|error| refuse(error.to_string()))?;
    let checkpoint = Checkpoint::decode(&bytes).map_err(|error| refuse(error.to_string()))?;
    let differences = checkpoint.identity.differences(identity);
    if !differences.is_empty() {
        let listed: String = differences.iter().map(|difference| format!("\n  {difference}")).collect();
        return Err(refuse(format!(
            "it was saved by a different render:{listed}\nrender with the same scene file and options, or start afresh without --resume"
        )));
    }
    // The identity fixes the tile layout, so only a damaged file could disagree; it is
    // refused rather than trusted, since writing a tile of the wrong size would panic.
    let fits = checkpoint.tiles.len() == tiles.len()
        && checkpoint
            .tiles
            .iter()
            .zip(tiles)
            .all(|(pixels, tile)| pixels.as_ref().is_none_or(|pixels| pixels.len() == tile.pixel_count()));
    if !fits {
        return Err(refuse("its tiles do not fit the image".to_string()));
    }
    Ok(checkpoint)
}
