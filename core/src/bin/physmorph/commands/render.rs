//! `physmorph render RESULT`: the pictures of a result file, written by `physmorph morph` or
//! downloaded from the page.

use crate::args::RenderCommand;
use crate::failure::Failure;
use crate::progress::Progress;
use crate::{input, pictures};
use physmorph::morph::{MorphResult, FORMAT};

/// Reads the result and writes the pictures asked for.
pub fn run(cmd: &RenderCommand, quiet: bool) -> Result<(), Failure> {
    let e = &cmd.export;
    if !pictures::wanted(e) {
        return Err(Failure::usage(
            "nothing to draw (give --gif FILE, --frames DIR or --svg FILE)",
        ));
    }
    let result = read_result(&cmd.result)?;
    let _spinner = Progress::spinner(&format!("drawing {} steps", result.steps.len()), quiet);
    pictures::write_exports(&result, e)
}

/// A physmorph-result/1 file.
pub fn read_result(path: &std::path::Path) -> Result<MorphResult, Failure> {
    let bytes = input::read(path)?;
    let name = path.display();
    let value: serde_json::Value = serde_json::from_slice(&bytes).map_err(|e| {
        Failure::about(
            &name,
            format!("not valid JSON: {e} (give a physmorph-result/1 file)"),
        )
    })?;
    match value.get("format").and_then(|f| f.as_str()) {
        Some(FORMAT) => {}
        Some(other) => {
            return Err(Failure::about(
                &name,
                format!("the file's format is \"{other}\", not {FORMAT} (give a result written by `physmorph morph`)"),
            ))
        }
        None => {
            return Err(Failure::about(
                &name,
                format!("the file has no \"format\" (give a {FORMAT} file)"),
            ))
        }
    }
    let result: MorphResult = serde_json::from_value(value).map_err(|e| {
        Failure::about(
            &name,
            format!("not a valid {FORMAT} file: {e} (give a result written by `physmorph morph`)"),
        )
    })?;
    if result.steps.is_empty() {
        return Err(Failure::about(
            &name,
            "the result has no steps (morph again)",
        ));
    }
    Ok(result)
}
