//! Thin wasm-bindgen layer over the `physmorph` core: translates types and errors, nothing else.
//!
//! The page runs this module inside a Web Worker. Values cross the boundary as the JSON of
//! shared/cli.md (shapes, modes, matches, results) or as plain bytes (images, pictures,
//! exports). Each exported function wraps a plain-Rust function (tested natively) so that its
//! error becomes a JavaScript `Error` carrying the one-line message of the core.

mod analysis;
mod error;
mod morph;
mod prepared;
mod shapes;

pub use analysis::{affinity_heatmap, match_shapes, ModalShape};
pub use error::BindingError;
pub use morph::{run as run_morph, Morph};
pub use prepared::solve_count;
pub use shapes::{
    contour_rgba, defaults, draw_example_pair, example_canvas_side, example_pair, example_pairs,
    ExampleInfo,
};

pub(crate) use physmorph::export::straight_rgba;
