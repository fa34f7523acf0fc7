//! The scene `glint` renders when given none: examples/whitted.toml, compiled in.

/// Its name in messages.
pub const NAME: &str = "<built-in>/whitted.toml";

pub const TEXT: &str = include_str!("../../../examples/whitted.toml");

/// The image it is written to by default.
pub const OUTPUT: &str = "glint.png";
