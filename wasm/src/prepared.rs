//! The worker's prepared shapes (issue #23): every model and modes the page asks for comes
//! from one [`PreparedShapes`], so that loading, matching, running again, the mode view and the
//! exports solve no unchanged shape twice.

use physmorph::modal::PreparedShapes;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// Memory the prepared shapes may hold (docs/limits.md): 352 MiB, three 1000-node shapes
/// (112 MB each: the element's coefficients, M's factor, M, K and the modes) or hundreds of
/// 200-node ones, within a tab's 4 GiB of wasm memory beside a morph's result and frames.
const PREPARED_BYTES: usize = 352 << 20;

thread_local! {
    static KEPT: RefCell<Option<PreparedShapes>> = const { RefCell::new(None) };
}

/// Runs `f` on the worker's prepared shapes. A call made from inside `f` (a progress callback
/// that calls back into the module) gets a set of its own for its duration, never a panic.
pub(crate) fn with_prepared<T>(f: impl FnOnce(&mut PreparedShapes) -> T) -> T {
    let mut kept = KEPT
        .with(|k| k.borrow_mut().take())
        .unwrap_or_else(|| PreparedShapes::new(PREPARED_BYTES));
    let out = f(&mut kept);
    KEPT.with(|k| *k.borrow_mut() = Some(kept));
    out
}

/// Modal solves the module has made since it was loaded (the core's counter): what the page's
/// test reads to show that no unchanged shape is solved twice.
#[wasm_bindgen(js_name = solveCount)]
pub fn solve_count() -> usize {
    physmorph::modal::solves()
}
