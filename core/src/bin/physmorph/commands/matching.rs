//! `physmorph match A B`: modal matching (eq. 6-9, method.md §3).

use crate::args::MatchCommand;
use crate::failure::Failure;
use crate::progress::Progress;
use crate::{input, output};
use physmorph::matching;

/// Matches the two shapes and writes the physmorph-matches/1 file.
pub fn run(cmd: &MatchCommand, quiet: bool) -> Result<(), Failure> {
    let (contour_a, contour_b) = cmd.contour.pair_params()?;
    let a = input::load(&cmd.a, &contour_a)?;
    let b = input::load(&cmd.b, &contour_b)?;
    let spinner = Progress::spinner(&format!("matching {} to {}", a.name, b.name), quiet);
    let mut matches = matching::match_shapes(
        a.shape(),
        b.shape(),
        &cmd.model.params(),
        &cmd.matching.params(cmd.method),
    )
    .map_err(|e| Failure::about(format!("matching {} to {}", a.name, b.name), e))?;
    drop(spinner);
    if !cmd.affinity {
        matches.affinity = None;
    }
    let mut text = matches.to_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}
