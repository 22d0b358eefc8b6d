//! `physmorph contour IMAGE`: the object's outer contour, resampled to N nodes; of an SVG
//! file (`FILE.svg#ID` for one path), its first closed path.

use crate::args::ContourCommand;
use crate::failure::Failure;
use crate::{input, output};
use std::path::Path;

/// Traces the image (or samples the SVG) and writes the physmorph-shape/1 file.
pub fn run(cmd: &ContourCommand) -> Result<(), Failure> {
    let given = cmd.image.to_string_lossy();
    let (name, id) = input::svg_id(&given);
    let image = Path::new(name);
    let bytes = input::read(image)?;
    let params = cmd.contour.params()?;
    let file =
        match input::kind(image, &bytes) {
            input::Kind::Json => return Err(Failure::about(
                image.display(),
                "this is a JSON file, not an image (give a PNG, JPEG, GIF or BMP image, or an SVG)",
            )),
            input::Kind::Svg => input::outline(image, &bytes, id, params.nodes)?,
            input::Kind::Image => input::trace(image, &bytes, &params)?,
        };
    let mut text = file.to_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}
