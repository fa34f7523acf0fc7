//! PLY (Turk's Polygon File Format, Stanford 1994), ascii and binary, through ply-rs-bw
//! with glint's own vertex and face structs, so a million-vertex file is read straight into
//! place without a property map per vertex. ply-rs-bw reads the header and every payload
//! but a binary little-endian one, which `ply_binary` reads in place; a file that path gives
//! back goes to ply-rs-bw too, which finds its errors and their places.

use super::{Failure, fan, ply_binary};
use glint_core::geometry::MeshData;
use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{
    DefaultElement, Encoding, Header, PropertyAccess, PropertyAccessResult, PropertyType, ScalarType,
};

#[derive(Debug, Default)]
pub(super) struct PlyVertex {
    position: [f32; 3],
    normal: [f32; 3],
    uv: [f32; 2],
}

/// Where a vertex property goes, by the names files use for it.
#[derive(Clone, Copy, Debug)]
pub(super) enum VertexSlot {
    Position(usize),
    Normal(usize),
    Uv(usize),
    Ignored,
}

pub(super) fn vertex_slot(name: &str) -> VertexSlot {
    match name {
        "x" => VertexSlot::Position(0),
        "y" => VertexSlot::Position(1),
        "z" => VertexSlot::Position(2),
        "nx" => VertexSlot::Normal(0),
        "ny" => VertexSlot::Normal(1),
        "nz" => VertexSlot::Normal(2),
        "u" | "s" | "texture_u" | "texture_s" => VertexSlot::Uv(0),
        "v" | "t" | "texture_v" | "texture_t" => VertexSlot::Uv(1),
        _ => VertexSlot::Ignored,
    }
}

impl PlyVertex {
    /// Sets one value; false where the slot is ignored.
    #[inline]
    pub(super) fn set_slot(&mut self, slot: VertexSlot, value: f32) -> bool {
        let place = match slot {
            VertexSlot::Position(axis) => &mut self.position[axis],
            VertexSlot::Normal(axis) => &mut self.normal[axis],
            VertexSlot::Uv(axis) => &mut self.uv[axis],
            VertexSlot::Ignored => return false,
        };
        *place = value;
        true
    }

    fn set(&mut self, name: &str, value: f32) -> PropertyAccessResult {
        if self.set_slot(vertex_slot(name), value) { PropertyAccessResult::Set } else { PropertyAccessResult::Ignored }
    }
}

/// The mesh of the vertices and triangles a reader found.
pub(super) fn assemble(vertices: &[PlyVertex], triangles: Vec<[u32; 3]>, has_normals: bool, has_uvs: bool) -> MeshData {
    MeshData {
        positions: vertices.iter().map(|vertex| vertex.position).collect(),
        normals: has_normals.then(|| vertices.iter().map(|vertex| vertex.normal).collect()),
        uvs: has_uvs.then(|| vertices.iter().map(|vertex| vertex.uv).collect()),
        triangles,
        face_slots: None,
    }
}

impl PropertyAccess for PlyVertex {
    fn new() -> Self {
        Self::default()
    }
    fn set_float(&mut self, name: &str, value: f32) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_double(&mut self, name: &str, value: f64) -> PropertyAccessResult {
        self.set(name, value as f32)
    }
    fn set_int(&mut self, name: &str, value: i32) -> PropertyAccessResult {
        self.set(name, value as f32)
    }
    fn set_uint(&mut self, name: &str, value: u32) -> PropertyAccessResult {
        self.set(name, value as f32)
    }
    fn set_short(&mut self, name: &str, value: i16) -> PropertyAccessResult {
        self.set(name, f32::from(value))
    }
    fn set_ushort(&mut self, name: &str, value: u16) -> PropertyAccessResult {
        self.set(name, f32::from(value))
    }
    fn set_char(&mut self, name: &str, value: i8) -> PropertyAccessResult {
        self.set(name, f32::from(value))
    }
    fn set_uchar(&mut self, name: &str, value: u8) -> PropertyAccessResult {
        self.set(name, f32::from(value))
    }
}

/// A face's corner indices. A negative index is kept as `u32::MAX`, which validation then
/// reports as out of range.
#[derive(Debug, Default)]
struct PlyFace {
    corners: Vec<u32>,
    /// The indices as the file wrote them, for the message about a negative one.
    signed: Vec<i64>,
}

pub(super) fn is_index_list(name: &str) -> bool {
    name == "vertex_indices" || name == "vertex_index"
}

impl PlyFace {
    fn set<T: TryInto<u32> + Into<i64> + Copy>(&mut self, name: &str, values: Vec<T>) -> PropertyAccessResult {
        if !is_index_list(name) {
            return PropertyAccessResult::Ignored;
        }
        self.corners = values.iter().map(|value| (*value).try_into().unwrap_or(u32::MAX)).collect();
        if self.corners.contains(&u32::MAX) {
            self.signed = values.into_iter().map(Into::into).collect();
        }
        PropertyAccessResult::Set
    }
}

impl PropertyAccess for PlyFace {
    fn new() -> Self {
        Self::default()
    }
    fn set_list_int(&mut self, name: &str, value: Vec<i32>) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_list_uint(&mut self, name: &str, value: Vec<u32>) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_list_short(&mut self, name: &str, value: Vec<i16>) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_list_ushort(&mut self, name: &str, value: Vec<u16>) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_list_char(&mut self, name: &str, value: Vec<i8>) -> PropertyAccessResult {
        self.set(name, value)
    }
    fn set_list_uchar(&mut self, name: &str, value: Vec<u8>) -> PropertyAccessResult {
        self.set(name, value)
    }
}

fn failure(element: &str, error: impl std::fmt::Display, line: Option<usize>) -> Failure {
    let place = match line {
        Some(line) if line > 0 => format!("line {line} (element `{element}`)"),
        _ => format!("element `{element}`"),
    };
    Failure::new(Some(place), one_line(&error.to_string()))
}

/// ply-rs-bw's messages start with their own "Line N:" and span lines; the place is given
/// separately, so keep one line of what went wrong.
fn one_line(message: &str) -> String {
    let message = match message.strip_prefix("Line ").and_then(|rest| rest.split_once(": ")) {
        Some((number, rest)) if number.chars().all(|c| c.is_ascii_digit()) => rest,
        _ => message,
    };
    // ply-rs appends its parser's internal state (`Error: ParseError { ... }`); the first
    // sentence and the offending text are what a person needs.
    let message = message.split_whitespace().collect::<Vec<_>>().join(" ");
    message.split_once(" Error: ").map_or(message.clone(), |(first, _)| first.to_string())
}

/// How a binary little-endian payload is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LittleEndianPayload {
    /// In place (`ply_binary`), falling back to ply-rs-bw where that path gives up.
    InPlace,
    /// By ply-rs-bw, as every other encoding is: for the tests that compare the two.
    #[cfg(test)]
    General,
}

pub(super) fn parse(bytes: &[u8]) -> Result<MeshData, Failure> {
    parse_reading(bytes, LittleEndianPayload::InPlace)
}

fn parse_reading(bytes: &[u8], little_endian: LittleEndianPayload) -> Result<MeshData, Failure> {
    let mut reader = Reader::new(bytes);
    let vertex_parser = Parser::<PlyVertex>::new();
    let header = vertex_parser.read_header(&mut reader).map_err(|error| {
        Failure::new(error.line().map(|line| format!("line {line} (header)")), one_line(&error.to_string()))
    })?;
    let has = |element: &str, property: &str| {
        header.elements.get(element).is_some_and(|definition| definition.properties.contains_key(property))
    };
    let has_normals = has("vertex", "nx") && has("vertex", "ny") && has("vertex", "nz");
    let has_uvs = ["u", "s", "texture_u", "texture_s"].iter().any(|name| has("vertex", name));
    if !header.elements.contains_key("vertex") {
        return Err(Failure::new(Some("header".into()), "there is no `vertex` element"));
    }
    check_counts_fit(&header, bytes.len())?;
    if header.encoding == Encoding::BinaryLittleEndian
        && little_endian == LittleEndianPayload::InPlace
        && let Some(mesh) = ply_binary::read(&header, reader.get_ref(), has_normals, has_uvs)
    {
        return Ok(mesh);
    }
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    // Elements must be read in the order the header lists them, unknown ones included.
    for (name, definition) in &header.elements {
        match name.as_str() {
            "vertex" => {
                vertices = vertex_parser
                    .read_payload_for_element(&mut reader, definition, &header)
                    .map_err(|error| failure(name, &error, error.line()))?;
            }
            "face" => {
                faces = Parser::<PlyFace>::new()
                    .read_payload_for_element(&mut reader, definition, &header)
                    .map_err(|error| failure(name, &error, error.line()))?;
            }
            _ => {
                Parser::<DefaultElement>::new()
                    .read_payload_for_element(&mut reader, definition, &header)
                    .map_err(|error| failure(name, &error, error.line()))?;
            }
        }
    }
    if let Some((number, face)) = faces.iter().enumerate().find(|(_, face)| face.corners.contains(&u32::MAX)) {
        let place = format!("element `face`, face {number}");
        return Err(Failure::new(
            Some(place),
            format!("a vertex index is negative or too large (the face is {:?})", face.signed),
        ));
    }
    let mut triangles = Vec::with_capacity(faces.len());
    for face in &faces {
        fan(&face.corners, &mut triangles);
    }
    Ok(assemble(&vertices, triangles, has_normals, has_uvs))
}

pub(super) fn scalar_bytes(scalar: &ScalarType) -> usize {
    match scalar {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The header's element counts are the file's word, not the truth: `element vertex
/// 2147483648` in a 200-byte file would have the reader loop (and allocate) two billion
/// times. Every record takes at least one byte (an ascii line, or in binary its scalars and
/// list counts), so the records must fit in the file; this is checked before any is read.
fn check_counts_fit(header: &Header, file_bytes: usize) -> Result<(), Failure> {
    let mut needed = 0usize;
    for (name, definition) in &header.elements {
        let record_bytes = match header.encoding {
            Encoding::Ascii => 1,
            Encoding::BinaryBigEndian | Encoding::BinaryLittleEndian => definition
                .properties
                .values()
                .map(|property| match &property.data_type {
                    PropertyType::Scalar(scalar) => scalar_bytes(scalar),
                    PropertyType::List(count, _) => scalar_bytes(count),
                })
                .sum::<usize>()
                .max(1),
        };
        needed = definition
            .count
            .checked_mul(record_bytes)
            .and_then(|bytes| needed.checked_add(bytes))
            .ok_or_else(|| too_many(name, definition.count, file_bytes))?;
        if needed > file_bytes {
            return Err(too_many(name, definition.count, file_bytes));
        }
    }
    Ok(())
}

fn too_many(element: &str, count: usize, file_bytes: usize) -> Failure {
    Failure::new(
        Some("header".into()),
        format!("element `{element}` declares {count} entries, more than a {file_bytes}-byte file can hold"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: &str = "ply\nformat ascii 1.0\ncomment a unit square as one quad\nelement vertex 4\n\
        property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n\
        element face 1\nproperty list uchar int vertex_indices\nend_header\n\
        0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3\n";

    #[test]
    fn an_ascii_quad_becomes_two_triangles_with_normals() {
        let mesh = parse(SQUARE.as_bytes()).unwrap();
        assert_eq!(mesh.positions.len(), 4);
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(mesh.normals.unwrap()[2], [0.0, 0.0, 1.0]);
        assert!(mesh.uvs.is_none());
    }

    #[test]
    fn binary_little_endian_with_double_coordinates() {
        let mut bytes =
            b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n\
            property double z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                .to_vec();
        for vertex in [[0.0f64, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]] {
            for coordinate in vertex {
                bytes.extend(coordinate.to_le_bytes());
            }
        }
        bytes.push(3);
        for index in [0u32, 1, 2] {
            bytes.extend(index.to_le_bytes());
        }
        let mesh = parse(&bytes).unwrap();
        assert_eq!(mesh.positions[2], [0.0, 2.0, 0.0]);
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
    }

    /// A binary little-endian file of every kind of property the in-place path reads:
    /// double coordinates, float normals, uchar texture coordinates by their `s` and `t`
    /// names, an unused element with a list before the faces, a face flag before the index
    /// list, a quad, and a pentagon of the corners `pentagon`.
    fn varied_binary(pentagon: [i32; 5]) -> Vec<u8> {
        let mut bytes = b"ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty double x\n\
            property double y\nproperty double z\nproperty float nx\nproperty float ny\nproperty float nz\n\
            property uchar s\nproperty uchar t\nproperty short unused\n\
            element material 1\nproperty list uchar float tints\nproperty int id\n\
            element face 2\nproperty uchar flags\nproperty list uchar int vertex_indices\nend_header\n"
            .to_vec();
        for vertex in 0..6u8 {
            for coordinate in [f64::from(vertex) * 0.1, 1.0 / 3.0, -2.5e-7 * f64::from(vertex)] {
                bytes.extend(coordinate.to_le_bytes());
            }
            for normal in [0.0f32, 1.0, f32::from(vertex) * 0.25] {
                bytes.extend(normal.to_le_bytes());
            }
            bytes.extend([vertex, 255 - vertex]);
            bytes.extend((-7i16).to_le_bytes());
        }
        bytes.push(2);
        bytes.extend(0.5f32.to_le_bytes());
        bytes.extend(0.25f32.to_le_bytes());
        bytes.extend(42i32.to_le_bytes());
        bytes.extend([9, 4]);
        for index in [0i32, 1, 2, 3] {
            bytes.extend(index.to_le_bytes());
        }
        bytes.extend([0, 5]);
        for index in pentagon {
            bytes.extend(index.to_le_bytes());
        }
        bytes
    }

    /// The in-place path alone, without the fallback.
    fn in_place_only(bytes: &[u8], has_normals: bool, has_uvs: bool) -> Option<MeshData> {
        let mut reader = Reader::new(bytes);
        let header = Parser::<PlyVertex>::new().read_header(&mut reader).unwrap();
        ply_binary::read(&header, reader.get_ref(), has_normals, has_uvs)
    }

    #[test]
    fn binary_little_endian_read_in_place_is_what_the_general_reader_gives() {
        let varied = varied_binary([1, 2, 3, 4, 5]);
        let in_place = in_place_only(&varied, true, true).unwrap();
        assert_eq!(in_place, parse_reading(&varied, LittleEndianPayload::General).unwrap());
        assert_eq!(in_place, parse(&varied).unwrap());
        assert_eq!(in_place.triangles, vec![[0, 1, 2], [0, 2, 3], [1, 2, 3], [1, 3, 4], [1, 4, 5]]);
        assert_eq!(in_place.positions[5], [0.5, 1.0 / 3.0, -1.25e-6]);
        assert_eq!(in_place.uvs.as_ref().unwrap()[2], [2.0, 253.0]);
        let bunny = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/meshes/bunny.ply")).unwrap();
        let in_place = in_place_only(&bunny, false, false).unwrap();
        assert_eq!(in_place, parse_reading(&bunny, LittleEndianPayload::General).unwrap());
        assert_eq!((in_place.positions.len(), in_place.triangles.len()), (1839, 3674));
        // A negative index and a short file: the general reader's errors, with their places.
        for broken in [varied_binary([1, 2, -3, 4, 5]), varied[..varied.len() - 3].to_vec()] {
            assert!(in_place_only(&broken, true, true).is_none());
            let error = parse_reading(&broken, LittleEndianPayload::InPlace).unwrap_err();
            let general = parse_reading(&broken, LittleEndianPayload::General).unwrap_err();
            assert_eq!((&error.place, &error.message), (&general.place, &general.message));
            assert!(error.place.as_deref().unwrap_or("").contains("face"), "{error:?}");
        }
    }

    #[test]
    fn payloads_with_bytes_changed_or_cut_read_alike_both_ways() {
        // Differential: a payload byte set to a pseudo-random value, or the file cut short, in
        // 3,000 variants; the in-place path must give the general reader's mesh or its error.
        let varied = varied_binary([1, 2, 3, 4, 5]);
        let payload_start = varied.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let (mut read, mut refused) = (0, 0);
        for _ in 0..3000 {
            let mut bytes = varied.clone();
            let at = payload_start + (next() as usize) % (varied.len() - payload_start);
            if next() % 4 == 0 {
                bytes.truncate(at);
            } else {
                bytes[at] = next() as u8;
            }
            let general = parse_reading(&bytes, LittleEndianPayload::General);
            match (parse(&bytes), general) {
                (Ok(fast), Ok(general)) => {
                    assert_eq!(fast, general);
                    read += 1;
                }
                (Err(fast), Err(general)) => {
                    assert_eq!((fast.place, fast.message), (general.place, general.message));
                    refused += 1;
                }
                (fast, general) => panic!("in place {fast:?}, general {general:?}"),
            }
        }
        assert!(read > 1000 && refused > 300, "{read} read, {refused} refused");
    }

    #[test]
    fn a_truncated_file_and_a_bad_line_are_errors_with_a_place() {
        let truncated = &SQUARE.as_bytes()[..SQUARE.len() - 12];
        let error = parse(truncated).unwrap_err();
        assert_eq!(error.place.as_deref(), Some("line 17 (element `vertex`)"), "{}", error.message);
        assert!(!error.message.contains('\n') && !error.message.starts_with("Line"), "{}", error.message);
        let no_faces = &SQUARE.as_bytes()[..SQUARE.len() - 10];
        assert!(parse(no_faces).unwrap_err().place.unwrap().contains("face"));
        let bad = SQUARE.replace("1 1 0 0 0 1", "1 x 0 0 0 1");
        let error = parse(bad.as_bytes()).unwrap_err();
        assert!(error.place.as_deref().unwrap_or("").contains("line"), "{:?}", error.place);
    }
}
