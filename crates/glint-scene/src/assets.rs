//! Assets: the files a scene names besides its own text (meshes and the MTL files beside
//! them; images and glTF buffers next), each named in the scene description by an
//! [`AssetId`] and read once, whether it comes from a path on the disk, from bytes a caller
//! holds (Python, Dask) or from inside another file (a `.glb`'s binary chunk).
//!
//! Everything a load reads is digested ([`InputDigest`]), so a render's identity can tell
//! an edited mesh from the one a checkpoint was made of, not only an edited scene file.

use crate::source::Place;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// An asset of one scene description: an index into its [`Assets`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct AssetId(pub u32);

/// One asset: how the scene names it, where its bytes come from, and the place that named
/// it first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Asset {
    /// The name as the scene wrote it, for messages ("`bunny.ply`: 3,674 triangles").
    pub name: String,
    /// Where it is read: the scene's directory joined with the name. Its extension says
    /// what it is; an OBJ's MTL files are found beside it.
    pub path: PathBuf,
    /// Its bytes when the reader already holds them (a `.glb`'s buffer, bytes handed in by
    /// a caller); `None` when they are read from `path`.
    pub bytes: Option<Arc<[u8]>>,
    pub place: Option<Place>,
}

/// The assets of one scene description, and the directory the names of its files start
/// from (the scene file's).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Assets {
    directory: PathBuf,
    assets: Vec<Asset>,
}

impl Assets {
    /// No assets yet; files named later are found from `directory`.
    pub fn in_directory(directory: impl Into<PathBuf>) -> Self {
        Self { directory: directory.into(), assets: Vec::new() }
    }

    /// The asset read from the directory joined with `name`: the one already named so, or
    /// a new one. Two names for the same path are one asset, read once.
    pub fn file(&mut self, name: &str, place: Option<Place>) -> AssetId {
        let path = self.directory.join(name);
        if let Some(index) = self.assets.iter().position(|asset| asset.path == path && asset.bytes.is_none()) {
            return AssetId(index as u32);
        }
        self.push(Asset { name: name.to_string(), path, bytes: None, place })
    }

    /// An asset whose bytes the reader holds, named `name` (its extension says what it is).
    pub fn bytes(&mut self, name: &str, bytes: Arc<[u8]>, place: Option<Place>) -> AssetId {
        self.push(Asset { name: name.to_string(), path: PathBuf::from(name), bytes: Some(bytes), place })
    }

    fn push(&mut self, asset: Asset) -> AssetId {
        self.assets.push(asset);
        AssetId((self.assets.len() - 1) as u32)
    }

    /// The asset `id`.
    ///
    /// # Panics
    /// For an id of another description: ids are made by [`Self::file`] and
    /// [`Self::bytes`] only.
    pub fn get(&self, id: AssetId) -> &Asset {
        &self.assets[id.0 as usize]
    }

    pub fn len(&self) -> usize {
        self.assets.len()
    }

    pub fn is_empty(&self) -> bool {
        self.assets.is_empty()
    }
}

/// What one input of a load was: its name and a digest of its bytes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputDigest {
    /// The scene's name for the scene itself; the path read for a file it names.
    pub name: String,
    pub fnv1a64: u64,
}

impl InputDigest {
    pub fn of(name: impl Into<String>, bytes: &[u8]) -> Self {
        Self { name: name.into(), fnv1a64: fnv1a64(bytes) }
    }
}

/// Reads files for a load through the caller's [`crate::ReadFile`], and keeps a digest of
/// each one read (once for each path, in the order first read).
pub struct DigestingReader<'a> {
    read: &'a crate::ReadFile<'a>,
    digests: RefCell<Vec<(PathBuf, u64)>>,
}

impl std::fmt::Debug for DigestingReader<'_> {
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        out.debug_struct("DigestingReader").field("digests", &self.digests).finish_non_exhaustive()
    }
}

impl<'a> DigestingReader<'a> {
    pub fn new(read: &'a crate::ReadFile<'a>) -> Self {
        Self { read, digests: RefCell::new(Vec::new()) }
    }

    /// The bytes at `path`, digested.
    pub fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        let bytes = (self.read)(path)?;
        self.record(path, &bytes);
        Ok(bytes)
    }

    /// Keeps the digest of bytes that came from elsewhere than `read` (an asset's own).
    pub fn record(&self, path: &Path, bytes: &[u8]) {
        let mut digests = self.digests.borrow_mut();
        if !digests.iter().any(|(seen, _)| seen == path) {
            digests.push((path.to_path_buf(), fnv1a64(bytes)));
        }
    }

    /// Every file read, in the order first read.
    pub fn into_digests(self) -> Vec<InputDigest> {
        let digests = self.digests.into_inner();
        digests.into_iter().map(|(path, fnv1a64)| InputDigest { name: path.display().to_string(), fnv1a64 }).collect()
    }
}

/// 64-bit FNV-1a (Fowler, Noll and Vo; the offset basis and prime of the published
/// parameters): enough to tell an edited input from the one a checkpoint was made of, which
/// is not an adversary's forgery.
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
    fn a_path_named_twice_is_one_asset_and_held_bytes_are_always_their_own() {
        let mut assets = Assets::in_directory("models");
        let first = assets.file("bunny.ply", None);
        assert_eq!(assets.file("./bunny.ply", None), first, "the same path, written another way");
        assert_ne!(assets.file("teapot.obj", None), first);
        let held = assets.bytes("bunny.ply", Arc::from(&b"ply"[..]), None);
        assert_ne!(held, first);
        assert_eq!(assets.len(), 3);
        assert_eq!(assets.get(first).path, Path::new("models/bunny.ply"));
    }

    #[test]
    fn a_digesting_reader_keeps_each_path_once_in_the_order_first_read() {
        let read = |path: &Path| Ok(path.display().to_string().into_bytes());
        let reader = DigestingReader::new(&read);
        for name in ["b.obj", "a.mtl", "b.obj"] {
            assert_eq!(reader.read(Path::new(name)).unwrap(), name.as_bytes());
        }
        let digests = reader.into_digests();
        assert_eq!(digests, vec![InputDigest::of("b.obj", b"b.obj"), InputDigest::of("a.mtl", b"a.mtl")]);
    }
}
