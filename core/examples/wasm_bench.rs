//! The modal solve compiled to WebAssembly, for timing it in a JavaScript engine
//! (`scripts/bench_eigen_wasm.mjs` loads it in node and prints the figures).
//!
//! Build: `RUSTFLAGS="-C target-feature=+simd128" cargo build -p physmorph --release
//! --no-default-features --target wasm32-unknown-unknown --example wasm_bench`
//!
//! Exports plain C-ABI functions (no wasm-bindgen, so the module needs no imports):
//! `prepare(m)` builds the model of an m-node rounded square and keeps it, returning its order
//! 2m (0 on error); `solve()` solves its modal problem and returns the sum of the eigenvalues
//! (NaN on error), so the work cannot be optimised away.

use physmorph::examples;
use physmorph::fem::{Model, ModelParams};
use physmorph::geometry::{Point, Shape};
use physmorph::modal;
use std::sync::Mutex;

static MODEL: Mutex<Option<Model>> = Mutex::new(None);

/// Builds and keeps the model of an `m`-node rounded square; returns its order 2m, or 0.
#[no_mangle]
pub extern "C" fn prepare(m: u32) -> u32 {
    let nodes = examples::rounded_square(Point::new(200.0, 200.0), 100.0, m as usize);
    let model = Shape::new(nodes)
        .ok()
        .and_then(|s| Model::build(&s, &ModelParams::default()).ok());
    let order = model.as_ref().map_or(0, |m| m.dof() as u32);
    if let Ok(mut slot) = MODEL.lock() {
        *slot = model;
    }
    order
}

/// Solves the kept model's modal problem; returns the sum of its eigenvalues, or NaN.
#[no_mangle]
pub extern "C" fn solve() -> f64 {
    let Ok(slot) = MODEL.lock() else {
        return f64::NAN;
    };
    slot.as_ref()
        .and_then(|m| modal::solve(&m.mass, &m.stiffness).ok())
        .map_or(f64::NAN, |modes| modes.eigenvalues.iter().sum())
}
