//! Why a call from JavaScript could not be served; converted once into a JavaScript `Error`.

use wasm_bindgen::JsError;

/// Why a call from JavaScript could not be served.
#[derive(Debug, thiserror::Error)]
pub enum BindingError {
    /// No built-in example pair has this name.
    #[error("there is no example pair named \"{name}\" (choose one of: {known})")]
    UnknownExample {
        /// The name asked for.
        name: String,
        /// The names that exist, comma-separated.
        known: String,
    },
    /// The colour buffer is not a whole number of RGBA quadruples.
    #[error("{len} colour bytes cannot be split into RGBA colours (pass 4 bytes per shape)")]
    Colors {
        /// Length of the buffer given.
        len: usize,
    },
    /// A JSON argument could not be read.
    #[error("the {what} are not valid: {message} (check the {what})")]
    Json {
        /// What the argument is, e.g. "contour parameters".
        what: &'static str,
        /// serde_json's explanation.
        message: String,
    },
    /// A mode index beyond the modes of the shape.
    #[error("there is no mode {index}, the shape has {count} (pick a mode from 0 to {count} - 1)")]
    ModeOutOfRange {
        /// The index asked for.
        index: usize,
        /// Number of modes.
        count: usize,
    },
    /// Matches without the affinity matrix.
    #[error("these matches carry no affinity matrix (match the shapes by modal matching first)")]
    NoAffinity,
    /// Image warping asked for before the images were given.
    #[error("the morph has no images to warp (give both images first)")]
    NoImages,
    /// A GIF frame or end asked for with no GIF begun.
    #[error("no GIF is being encoded (begin one with gifBegin or warpGifBegin)")]
    NoGif,
    /// Outline coordinates that are not whole (x, y) pairs.
    #[error(
        "{len} outline coordinates cannot be split into (x, y) points (pass x and y for each)"
    )]
    Coordinates {
        /// Length of the buffer given.
        len: usize,
    },
    /// The core refused the request.
    #[error(transparent)]
    Core(#[from] physmorph::Error),
}

macro_rules! from_core {
    ($($t:ty),*) => {$(
        impl From<$t> for BindingError {
            fn from(e: $t) -> Self {
                BindingError::Core(e.into())
            }
        }
    )*};
}

from_core!(
    physmorph::render::RenderError,
    physmorph::contour::ContourError,
    physmorph::fem::FemError,
    physmorph::modal::ModalError,
    physmorph::matching::MatchError,
    physmorph::io::shape_json::ShapeJsonError,
    physmorph::export::ExportError,
    physmorph::ShapeError,
    physmorph::io::outline::OutlineError
);

impl BindingError {
    /// A JSON argument that could not be read as `what`.
    pub(crate) fn json(what: &'static str, e: serde_json::Error) -> BindingError {
        BindingError::Json {
            what,
            message: e.to_string(),
        }
    }
}

/// The JavaScript `Error` of a binding error: its message is the one-line `Display`.
pub(crate) fn js(e: BindingError) -> JsError {
    JsError::new(&e.to_string())
}
