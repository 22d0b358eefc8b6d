//! physmorph: morphing of image-represented objects by physics.
//!
//! The data flows one way (method.md): image → [`contour`] → [`fem`] model → [`modal`] modes →
//! [`matching`] → [`dynamics`] trajectory → [`render`] frames. Each stage's output is a plain,
//! serialisable value that the next stage takes.

pub mod contour;
pub mod dynamics;
pub mod energy;
pub mod error;
pub mod examples;
pub mod export;
pub mod fem;
pub mod geometry;
pub mod io;
mod linalg;
pub mod matching;
pub mod modal;
pub mod morph;
pub mod quality;
mod record;
pub mod render;
pub mod rigid;
pub mod schema;
pub mod stretch;
pub mod synth;
pub mod synth_photo;
pub mod threads;
pub mod warp;

pub use error::Error;
pub use geometry::{Normalization, Point, Shape, ShapeError};
