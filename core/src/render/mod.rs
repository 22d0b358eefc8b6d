//! Drawing of shapes and morph frames into RGBA pixmaps with tiny-skia.

mod outline;

pub use outline::{outline, RenderError};
