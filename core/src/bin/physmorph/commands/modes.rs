//! `physmorph modes SHAPE`: the element, its matrices and its vibration modes (method.md §1, §3).

use crate::args::ModesCommand;
use crate::failure::Failure;
use crate::progress::Progress;
use crate::{input, output};
use physmorph::export;
use physmorph::modal::ModesReport;

/// Builds the model, solves K Φ = M Φ Ω and writes the physmorph-modes/1 file.
pub fn run(cmd: &ModesCommand, quiet: bool) -> Result<(), Failure> {
    let shape = input::load(&cmd.shape, &cmd.contour.params()?)?;
    let spinner = Progress::spinner(
        &format!(
            "solving the {} modes of {}",
            2 * shape.shape().len(),
            shape.name
        ),
        quiet,
    );
    let report = ModesReport::build(shape.shape(), &cmd.model.params(), cmd.dump_matrices)
        .map_err(|e| Failure::about(&shape.name, e))?;
    drop(spinner);
    let text = export::json(&report).map_err(|e| Failure::new(e.to_string()))?;
    output::write(cmd.output.as_deref(), text.as_bytes())
}
