//! Reading and writing images and the JSON formats of shared/cli.md.

pub mod image;
pub mod shape_json;
