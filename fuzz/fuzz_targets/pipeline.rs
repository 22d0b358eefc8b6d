//! Arbitrary small shapes → model → modes → modal matching: every stage gives finite values or
//! an error whose message is one line ending in advice; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use physmorph::fem::{Model, ModelParams, Sigma};
use physmorph::matching::{self, MatchParams, Method};
use physmorph::modal::Modes;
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
    // Header: nodes of A (3..=34), σ factor (0.1..=3.2), node scale, matching method.
    let m = 3 + usize::from(head[0] % 32);
    let sigma = Sigma::Factor(0.1 + f64::from(head[1] % 32) * 0.1);
    let scale = [1e-3, 0.1, 1.0, 37.5][usize::from(head[2] % 4)];
    let method = [Method::Mutual, Method::Optimal, Method::Ordered][usize::from(head[3] % 3)];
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
    match matching::match_modes(&a, &modes_a, &b, &modes_b, &match_params) {
        Ok(found) => {
            assert!(found.costs.iter().all(|c| c.is_finite()));
            assert!(found.pairs.iter().all(|&(i, j)| i < a.len() && j < b.len()));
        }
        Err(e) => check(&e.to_string()),
    }
});

/// Shape, model and modes of some nodes, or None after checking the error.
fn stage(nodes: &[Point], params: &ModelParams) -> Option<(Shape, Modes)> {
    let shape = Shape::new(nodes.to_vec()).map_err(|e| check(&e.to_string())).ok()?;
    let model = Model::build(&shape, params).map_err(|e| check(&e.to_string())).ok()?;
    assert!(model.mass.iter().chain(model.stiffness.iter()).all(|v| v.is_finite()));
    let modes = Modes::of(&model).map_err(|e| check(&e.to_string())).ok()?;
    assert!(modes.eigenvalues.iter().all(|w| w.is_finite() && *w >= 0.0));
    assert!(modes.vectors.iter().all(|v| v.is_finite()));
    Some((shape, modes))
}

fn check(message: &str) {
    assert!(!message.contains('\n') && message.ends_with(')'), "{message}");
}
