use exr::prelude::{Image, SpecificChannels, Vec2, WritableImage};
use glint_core::film::Film;
use std::io::Cursor;

/// Linear float RGB, unclamped: the film as the tracer computed it.
pub(crate) fn encode(film: &Film) -> Result<Vec<u8>, String> {
    let width = film.width() as usize;
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let color = film.pixels()[y * width + x];
        (color.red(), color.green(), color.blue())
    });
    let image = Image::from_channels((width, film.height() as usize), channels);
    let mut out = Cursor::new(Vec::new());
    image.write().to_buffered(&mut out).map_err(|error| error.to_string())?;
    Ok(out.into_inner())
}
