//! `physmorph match A B`: modal matching (eq. 6-9, method.md §3).

use crate::args::MatchCommand;
use crate::failure::Failure;
use crate::input::Loaded;
use crate::progress::Progress;
use crate::{input, output};
use physmorph::fem::{Model, ModelParams};
use physmorph::matching::{self, MatchParams, Matches, ModalShape};
use physmorph::modal::Modes;

/// Matches the two shapes and writes the physmorph-matches/1 file.
pub fn run(cmd: &MatchCommand, quiet: bool) -> Result<(), Failure> {
    let contour = cmd.contour.params();
    let a = input::load(&cmd.a, &contour)?;
    let b = input::load(&cmd.b, &contour)?;
    let spinner = Progress::spinner(&format!("matching {} to {}", a.name, b.name), quiet);
    let mut matches = modal_match(
        &a,
        &b,
        &cmd.model.params(),
        &cmd.matching.params(cmd.method),
    )?;
    drop(spinner);
    if !cmd.affinity {
        matches.affinity = None;
    }
    let mut text = matches.to_json();
    text.push('\n');
    output::write(cmd.output.as_deref(), text.as_bytes())
}

/// Each shape's model and modes in its own normalised frame (method.md §0), then the band,
/// signatures, affinity and criterion of `params`.
pub fn modal_match(
    a: &Loaded,
    b: &Loaded,
    model: &ModelParams,
    params: &MatchParams,
) -> Result<Matches, Failure> {
    let solve = |s: &Loaded| -> Result<(Model, Modes), Failure> {
        let m = Model::build(s.shape(), model).map_err(|e| Failure::about(&s.name, e))?;
        let modes = Modes::of(&m).map_err(|e| Failure::about(&s.name, e))?;
        Ok((m, modes))
    };
    let (ma, pa) = solve(a)?;
    let (mb, pb) = solve(b)?;
    matching::match_modal(
        side(&ma, &pa, a.shape().closed),
        side(&mb, &pb, b.shape().closed),
        params,
    )
    .map_err(|e| Failure::new(e.to_string()))
}

/// A model's normalised nodes and its modes, as matching takes them.
fn side<'a>(model: &'a Model, modes: &'a Modes, closed: bool) -> ModalShape<'a> {
    ModalShape {
        nodes: &model.nodes,
        closed,
        eigenvalues: &modes.eigenvalues,
        vectors: &modes.vectors,
    }
}
