//! The crate-wide error: every module's error, converted once at the boundary (CLI message,
//! JavaScript `Error`).

use crate::contour::ContourError;
use crate::dynamics::DynamicsError;
use crate::energy::EnergyError;
use crate::export::ExportError;
use crate::fem::FemError;
use crate::geometry::ShapeError;
use crate::io::image::ImageError;
use crate::io::shape_json::ShapeJsonError;
#[cfg(feature = "svg")]
use crate::io::svg::SvgError;
use crate::matching::MatchError;
use crate::modal::{ModalError, PrepareError};
use crate::render::RenderError;
use crate::rigid::RigidError;
use crate::warp::WarpError;

/// Any error physmorph reports. Its `Display` is one line: what was wrong, then in parentheses
/// what to do.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// Invalid nodes.
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// The morph dynamics cannot run with these parameters or matches.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A strain energy could not be computed.
    #[error(transparent)]
    Energy(#[from] EnergyError),
    /// The finite-element model could not be built.
    #[error(transparent)]
    Fem(#[from] FemError),
    /// The modal problem could not be solved.
    #[error(transparent)]
    Modal(#[from] ModalError),
    /// A picture could not be drawn.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// An image file could not be decoded.
    #[error(transparent)]
    Image(#[from] ImageError),
    /// No contour could be traced from an image.
    #[error(transparent)]
    Contour(#[from] ContourError),
    /// A shape file could not be read.
    #[error(transparent)]
    ShapeJson(#[from] ShapeJsonError),
    /// An outline given point by point that gives no shape.
    #[error(transparent)]
    Outline(#[from] crate::io::outline::OutlineError),
    /// An SVG outline that gives no shape.
    #[cfg(feature = "svg")]
    #[error(transparent)]
    Svg(#[from] SvgError),
    /// Matching failed or matches were refused.
    #[error(transparent)]
    Match(#[from] MatchError),
    /// No similarity transform could be estimated from the matches.
    #[error(transparent)]
    Rigid(#[from] RigidError),
    /// An image could not be warped.
    #[error(transparent)]
    Warp(#[from] WarpError),
    /// An export could not be written.
    #[error(transparent)]
    Export(#[from] ExportError),
    /// A shape to morph whose outline crosses itself: no elastic body has such a boundary, and
    /// its in-betweens would cross themselves from the first.
    #[error("shape {which}'s outline crosses itself, and a body's outline must not (redraw it without the crossing, or resample it with more nodes)")]
    NotSimple {
        /// "A" or "B".
        which: &'static str,
    },
}

impl From<PrepareError> for Error {
    fn from(e: PrepareError) -> Error {
        match e {
            PrepareError::Fem(e) => Error::Fem(e),
            PrepareError::Modal(e) => Error::Modal(e),
        }
    }
}

/// Longest piece of outside text (a decoder's message, a name from a file) quoted in an error,
/// in characters.
const MAX_QUOTED: usize = 200;

/// Outside text made fit to quote in a one-line error message: control characters (a newline
/// in a JSON key, a decoder's multi-line message) are written as escapes such as `\n`, and text
/// past [`MAX_QUOTED`] characters is cut with "…". Every error that quotes text it did not
/// write itself passes it through here, so that `Display` stays one line.
pub(crate) fn one_line(text: &str) -> String {
    let text = text.trim();
    let mut out = String::with_capacity(text.len().min(4 * MAX_QUOTED));
    for (count, c) in text.chars().enumerate() {
        if count == MAX_QUOTED {
            out.push('…');
            break;
        }
        if c.is_control() || matches!(c, '\u{2028}' | '\u{2029}') {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_escapes_line_breaks_and_control_characters() {
        // The JSON key of fuzz finding json_parse/crash-ef8bc10c: `10\` then a real newline.
        assert_eq!(one_line("field `10\\\n{`"), r"field `10\\n{`");
        assert_eq!(one_line("a\r\tb\u{2028}c\u{1b}"), r"a\r\tb\u{2028}c\u{1b}");
        assert_eq!(
            one_line("  expected 1 but found 0\n"),
            "expected 1 but found 0"
        );
    }

    #[test]
    fn one_line_cuts_long_text() {
        let long = "x".repeat(10 * MAX_QUOTED);
        let quoted = one_line(&long);
        assert_eq!(quoted.chars().count(), MAX_QUOTED + 1);
        assert!(quoted.ends_with('…'));
        assert_eq!(one_line(&long[..MAX_QUOTED]), long[..MAX_QUOTED]);
    }
}
