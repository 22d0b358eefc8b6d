//! The morph pipeline compiled to WebAssembly, for timing it in a JavaScript engine
//! (`scripts/bench_morph_wasm.mjs` loads it in node and prints the figures).
//!
//! Build: `RUSTFLAGS="-C target-feature=+simd128" cargo build -p physmorph --release
//! --no-default-features --target wasm32-unknown-unknown --example wasm_morph_bench`
//!
//! Exports plain C-ABI functions (no wasm-bindgen, so the module needs no imports):
//! `prepare(m)` makes the m-node "square-to-flower" pair of `bench_morph` and keeps it,
//! returning m (0 on error); `run()` morphs it with the default `MorphConfig`, modal matching
//! included, and returns the number of steps (NaN on error), so the work cannot be optimised
//! away.

use physmorph::examples;
use physmorph::geometry::{Point, Shape};
use physmorph::morph::{morph, MorphConfig};
use std::sync::Mutex;

static PAIR: Mutex<Option<(Shape, Shape)>> = Mutex::new(None);

/// Makes and keeps the m-node pair; returns m, or 0.
#[no_mangle]
pub extern "C" fn prepare(m: u32) -> u32 {
    let c = Point::new(200.0, 200.0);
    let m = m as usize;
    let pair = Shape::new(examples::rounded_square(c, 100.0, m))
        .and_then(|a| Ok((a, Shape::new(examples::flower(c, 110.0, 5, 0.25, m))?)))
        .ok();
    let made = pair.as_ref().map_or(0, |(a, _)| a.len() as u32);
    if let Ok(mut slot) = PAIR.lock() {
        *slot = pair;
    }
    made
}

/// Morphs the kept pair; returns the number of steps taken, or NaN.
#[no_mangle]
pub extern "C" fn run() -> f64 {
    let Ok(slot) = PAIR.lock() else {
        return f64::NAN;
    };
    slot.as_ref()
        .and_then(|(a, b)| morph(a, b, None, &MorphConfig::default()).ok())
        .map_or(f64::NAN, |r| (r.steps.len() - 1) as f64)
}
