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
use crate::matching::MatchError;
use crate::modal::ModalError;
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
}
