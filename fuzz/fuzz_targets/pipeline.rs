//! Arbitrary small shapes → model → modes → modal matching → morph dynamics: every stage gives
//! finite values (a morph: a stop status and finite steps) or an error whose message is one
//! line ending in advice; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use physmorph::fem::{Model, ModelParams, Sigma};
use physmorph::matching::{self, MatchParams, Method};
use physmorph::modal::Modes;
use physmorph::morph::{self, MorphConfig};
use physmorph::{Point, Shape};

/// Nodes from bytes: 4 bytes a node, two signed 16-bit coordinates scaled to pixels.
fn nodes(bytes: &[u8], scale: f64) -> Vec<Point> {
    bytes
        .chunks_exact(4)
        .map(|c| {
            let x = i16::from_le_bytes([c[0], c[1]]);
            let y = i16::from_le_bytes([c[2], c[3]]);
            Point::new(f64::from(x) * scale, f64::from(y) * scale)
        })
        .collect()
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 4 {
        return;
    }
    let (head, rest) = data.split_at(4);
    // Header: nodes of A (3..=34), σ factor (0.1..=3.2), node scale (low 2 bits) and explicit
    // or implicit loads (bit 2), matching method (mod 5) and k of the morph (the rest).
    let m = 3 + usize::from(head[0] % 32);
    let sigma = Sigma::Factor(0.1 + f64::from(head[1] % 32) * 0.1);
    let scale = [1e-3, 0.1, 1.0, 37.5][usize::from(head[2] % 4)];
    let implicit_loads = head[2] & 4 != 0;
    let method = Method::ALL[usize::from(head[3]) % Method::ALL.len()];
    // k = 50 is past the explicit loads' stability limit: the divergence path is exercised too.
    let k = [0.25, 1.0, 4.0, 50.0][usize::from(head[3]) / Method::ALL.len() % 4];
    let split = (4 * m).min(rest.len());
    let (a, b) = (nodes(&rest[..split], scale), nodes(&rest[split..], scale));
    let params = ModelParams {
        sigma,
        ..ModelParams::default()
    };
    let Some((a, modes_a)) = stage(&a, &params) else {
        return;
    };
    let Some((b, modes_b)) = stage(&b, &params) else {
        return;
    };
    let match_params = MatchParams {
        method,
        ..MatchParams::default()
    };
    let found = match matching::match_modes(&a, &modes_a, &b, &modes_b, &match_params) {
        Ok(found) => found,
        Err(e) => return check(&e.to_string()),
    };
    assert!(found.costs.iter().all(|c| c.is_finite()));
    assert!(found.pairs.iter().all(|&(i, j)| i < a.len() && j < b.len()));
    let config = MorphConfig {
        sigma,
        k,
        implicit_loads,
        max_steps: 12,
        ..MorphConfig::default()
    };
    match morph::morph(&a, &b, Some(&found), &config) {
        Ok(result) => {
            assert!(!result.steps.is_empty() && result.steps.len() <= 13);
            for step in &result.steps {
                assert!(step.t.is_finite() && step.energy_global.is_finite());
                assert!(step.nodes.iter().all(|p| p.is_finite()));
                assert!(step
                    .energy_local
                    .iter()
                    .chain(&step.charges)
                    .all(|v| v.is_finite()));
                assert!(step.total_distance.is_finite() && step.mean_distance.is_finite());
            }
        }
        Err(e) => check(&e.to_string()),
    }
});

/// Shape, model and modes of some nodes, or None after checking the error.
fn stage(nodes: &[Point], params: &ModelParams) -> Option<(Shape, Modes)> {
    let shape = Shape::new(nodes.to_vec())
        .map_err(|e| check(&e.to_string()))
        .ok()?;
    let model = Model::build(&shape, params)
        .map_err(|e| check(&e.to_string()))
        .ok()?;
    assert!(model
        .mass
        .iter()
        .chain(model.stiffness.iter())
        .all(|v| v.is_finite()));
    let modes = Modes::of(&model).map_err(|e| check(&e.to_string())).ok()?;
    assert!(modes.eigenvalues.iter().all(|w| w.is_finite() && *w >= 0.0));
    assert!(modes.vectors.iter().all(|v| v.is_finite()));
    Some((shape, modes))
}

fn check(message: &str) {
    assert!(
        !message.contains('\n') && message.ends_with(')'),
        "{message}"
    );
}
