//! `shutter = [open, close]` in `[camera]`: motion blur's exposure, in frames from the
//! frame rendered. The shutter opens `open` frames after the frame (0: at the frame) and
//! closes `close` frames after it, as Blender's "shutter" of a fraction of a frame starting
//! at the frame; `[-0.25, 0.25]` centres the exposure on the frame.

use crate::decode::values::numbers;
use crate::diagnostic::{Diagnostics, Span};
use crate::document::Node;

/// The most frames the shutter may open before or close after the frame rendered.
pub const MAX_SHUTTER_FRAMES: f32 = 1000.0;

/// `shutter`, decoded: `open <= close`, both within [`MAX_SHUTTER_FRAMES`] of the frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ShutterDto {
    pub open: f32,
    pub close: f32,
    pub span: Span,
}

const HELP: &str =
    "`shutter = [open, close]` in frames from the frame rendered: [0, 0.5] opens at the frame for half a frame";

pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> Option<ShutterDto> {
    let [open, close] = numbers::<2>(node, diagnostics)?;
    if open.abs() > MAX_SHUTTER_FRAMES || close.abs() > MAX_SHUTTER_FRAMES {
        diagnostics
            .error(
                node.span.clone(),
                format!("a shutter of [{open}, {close}] is more than {MAX_SHUTTER_FRAMES} frames from its frame"),
            )
            .set_label(format!("must be within {MAX_SHUTTER_FRAMES} frames"))
            .set_help(HELP);
        return None;
    }
    if close < open {
        diagnostics
            .error(node.span.clone(), format!("the shutter closes (at {close}) before it opens (at {open})"))
            .set_label("`close` must be at least `open`")
            .set_help(HELP);
        return None;
    }
    Some(ShutterDto { open, close, span: node.span.clone() })
}
