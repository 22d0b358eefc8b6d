//! One module per subcommand; each takes its parsed arguments and returns what went wrong.

pub mod batch;
pub mod bench;
pub mod contour;
pub mod examples;
pub mod matching;
pub mod modes;
pub mod morph;
pub mod params;
pub mod render;
