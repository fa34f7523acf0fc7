//! The checkpoint file: the finished tiles of a render, their pixels as exact f32 bits, and
//! the [`RenderIdentity`] they belong to.
//!
//! Version 1, every number little-endian:
//!
//! ```text
//! magic        8 bytes  "GLINTCKP"
//! version      u32      1
//! identity     u32 n, then n bytes of UTF-8 `key = value` lines
//! tile count   u32 t
//! finished     t bytes, 1 for a finished tile, 0 for one still to render
//! pixels       for each finished tile in order: u32 p, then p x (r, g, b) as f32
//! checksum     u64      FNV-1a of every byte before it
//! ```

use crate::render_identity::RenderIdentity;
use glint_core::math::Color;
use glint_scene::assets::fnv1a64;

const MAGIC: &[u8; 8] = b"GLINTCKP";
const VERSION: u32 = 1;

/// A render's finished tiles, by tile index (`None` for a tile still to render).
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    pub identity: RenderIdentity,
    pub tiles: Vec<Option<Vec<Color>>>,
}

/// Why a file is not a checkpoint this glint can read.
#[derive(Debug, PartialEq, Eq, thiserror::Error)]
pub enum CheckpointError {
    #[error("it is not a glint checkpoint")]
    NotACheckpoint,
    #[error("it is a version {0} checkpoint; this glint reads version {VERSION}")]
    Version(u32),
    #[error("it is damaged (its checksum does not match)")]
    Checksum,
    #[error("it is cut short or malformed")]
    Malformed,
}

impl Checkpoint {
    pub fn finished_tiles(&self) -> usize {
        self.tiles.iter().filter(|tile| tile.is_some()).count()
    }

    pub fn encode(&self) -> Vec<u8> {
        let identity = self.identity.to_text();
        let pixels: usize = self.tiles.iter().flatten().map(Vec::len).sum();
        let mut bytes = Vec::with_capacity(64 + identity.len() + self.tiles.len() * 5 + pixels * 12);
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&VERSION.to_le_bytes());
        push_length(&mut bytes, identity.len());
        bytes.extend_from_slice(identity.as_bytes());
        push_length(&mut bytes, self.tiles.len());
        bytes.extend(self.tiles.iter().map(|tile| u8::from(tile.is_some())));
        for pixels in self.tiles.iter().flatten() {
            push_length(&mut bytes, pixels.len());
            for channel in pixels.iter().flat_map(|pixel| pixel.to_array()) {
                bytes.extend_from_slice(&channel.to_bits().to_le_bytes());
            }
        }
        let checksum = fnv1a64(&bytes);
        bytes.extend_from_slice(&checksum.to_le_bytes());
        bytes
    }

    pub fn decode(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(CheckpointError::NotACheckpoint);
        }
        let mut reader = Reader { bytes, at: MAGIC.len() };
        let version = reader.u32()?;
        if version != VERSION {
            return Err(CheckpointError::Version(version));
        }
        let (body, checksum) =
            bytes.split_at_checked(bytes.len().saturating_sub(8)).ok_or(CheckpointError::Malformed)?;
        let checksum = u64::from_le_bytes(checksum.try_into().map_err(|_| CheckpointError::Malformed)?);
        if body.len() < reader.at || fnv1a64(body) != checksum {
            return Err(CheckpointError::Checksum);
        }
        let mut reader = Reader { bytes: body, at: reader.at };
        let identity_length = reader.length()?;
        let identity = std::str::from_utf8(reader.take(identity_length)?).map_err(|_| CheckpointError::Malformed)?;
        let identity = RenderIdentity::from_text(identity).ok_or(CheckpointError::Malformed)?;
        let tile_count = reader.length()?;
        let finished = reader.take(tile_count)?.to_vec();
        let mut tiles = Vec::with_capacity(tile_count);
        for flag in finished {
            tiles.push(match flag {
                0 => None,
                1 => Some(reader.pixels()?),
                _ => return Err(CheckpointError::Malformed),
            });
        }
        if reader.at != body.len() {
            return Err(CheckpointError::Malformed);
        }
        Ok(Checkpoint { identity, tiles })
    }
}

/// Lengths are stored as u32; no image glint renders comes near (16384^2 pixels per side
/// limit, tiles of at most that many pixels).
fn push_length(bytes: &mut Vec<u8>, length: usize) {
    bytes.extend_from_slice(&u32::try_from(length).unwrap_or(u32::MAX).to_le_bytes());
}

/// Reads the fields in order, failing instead of running past the end.
struct Reader<'bytes> {
    bytes: &'bytes [u8],
    at: usize,
}

impl<'bytes> Reader<'bytes> {
    fn take(&mut self, count: usize) -> Result<&'bytes [u8], CheckpointError> {
        let end = self.at.checked_add(count).ok_or(CheckpointError::Malformed)?;
        let taken = self.bytes.get(self.at..end).ok_or(CheckpointError::Malformed)?;
        self.at = end;
        Ok(taken)
    }

    fn u32(&mut self) -> Result<u32, CheckpointError> {
        let bytes = self.take(4)?;
        Ok(u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]))
    }

    fn length(&mut self) -> Result<usize, CheckpointError> {
        usize::try_from(self.u32()?).map_err(|_| CheckpointError::Malformed)
    }

    fn pixels(&mut self) -> Result<Vec<Color>, CheckpointError> {
        let count = self.length()?;
        let bytes = self.take(count.checked_mul(12).ok_or(CheckpointError::Malformed)?)?;
        Ok(bytes
            .chunks_exact(12)
            .map(|pixel| {
                let channel = |at: usize| {
                    f32::from_bits(u32::from_le_bytes([pixel[at], pixel[at + 1], pixel[at + 2], pixel[at + 3]]))
                };
                Color::new(channel(0), channel(4), channel(8))
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_core::render::RenderSettings;

    fn checkpoint() -> Checkpoint {
        let identity =
            RenderIdentity::new(&[glint_scene::InputDigest::of("scene", b"scene")], &RenderSettings::default());
        // Values whose bits a text round trip could lose: a subnormal, -0, the largest f32.
        let tile = vec![Color::new(1.0e-40, -0.0, f32::MAX), Color::new(0.1, 0.2, 0.3)];
        Checkpoint { identity, tiles: vec![Some(tile), None, Some(vec![Color::gray(0.5)])] }
    }

    fn bits(checkpoint: &Checkpoint) -> Vec<Option<Vec<[u32; 3]>>> {
        let pixel_bits = |pixels: &Vec<Color>| pixels.iter().map(|pixel| pixel.to_array().map(f32::to_bits)).collect();
        checkpoint.tiles.iter().map(|tile| tile.as_ref().map(pixel_bits)).collect()
    }

    #[test]
    fn a_checkpoint_round_trips_bit_for_bit() {
        let original = checkpoint();
        let decoded = Checkpoint::decode(&original.encode()).unwrap();
        assert_eq!(decoded.identity, original.identity);
        assert_eq!(bits(&decoded), bits(&original));
        assert_eq!(decoded.finished_tiles(), 2);
    }

    #[test]
    fn damaged_truncated_and_foreign_files_are_refused() {
        let bytes = checkpoint().encode();
        let mut flipped = bytes.clone();
        flipped[40] ^= 1;
        assert_eq!(Checkpoint::decode(&flipped), Err(CheckpointError::Checksum));
        for length in [0, 5, 12, bytes.len() - 1] {
            assert!(Checkpoint::decode(&bytes[..length]).is_err(), "cut at {length}");
        }
        assert_eq!(Checkpoint::decode(b"\x89PNG\r\n\x1a\n...."), Err(CheckpointError::NotACheckpoint));
        let mut newer = bytes;
        newer[8] = 2;
        assert_eq!(Checkpoint::decode(&newer), Err(CheckpointError::Version(2)));
    }
}
