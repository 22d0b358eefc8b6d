//! Reading and writing images, SVG outlines and the JSON formats of shared/cli.md.

pub mod image;
pub mod outline;
pub mod shape_json;
#[cfg(feature = "svg")]
pub mod svg;
