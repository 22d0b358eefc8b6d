//! `physmorph contour IMAGE`: the object's outer contour, resampled to N nodes.

use crate::args::ContourCommand;
use crate::failure::Failure;
use crate::{input, output};

/// Traces the image and writes the physmorph-shape/1 file.
pub fn run(cmd: &ContourCommand) -> Result<(), Failure> {
    let bytes = input::read(&cmd.image)?;
    if input::kind(&cmd.image, &bytes) == input::Kind::Json {
        return Err(Failure::about(
            cmd.image.display(),
            "this is a JSON file, not an image (give a PNG, JPEG, GIF or BMP image)",
        ));
    }
    let file = input::trace(&cmd.image, &bytes, &cmd.contour.params())?;
    let mut text = file.to_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}
