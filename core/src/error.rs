//! The crate-wide error: every module's error, converted once at the boundary (CLI message,
//! JavaScript `Error`).

use crate::export::ExportError;
use crate::fem::FemError;
use crate::geometry::ShapeError;
use crate::modal::ModalError;
use crate::render::RenderError;
use crate::warp::WarpError;

/// Any error physmorph reports. Its `Display` is one line: what was wrong, then in parentheses
/// what to do.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// Invalid nodes.
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// The finite-element model could not be built.
    #[error(transparent)]
    Fem(#[from] FemError),
    /// The modal problem could not be solved.
    #[error(transparent)]
    Modal(#[from] ModalError),
    /// A picture could not be drawn.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// An image could not be warped.
    #[error(transparent)]
    Warp(#[from] WarpError),
    /// An export could not be written.
    #[error(transparent)]
    Export(#[from] ExportError),
}
