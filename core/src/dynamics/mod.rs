//! Dynamic equilibrium by mode superposition and Newmark integration (eq. 10-22,
//! method.md §4-6, issue #5).

pub mod initial;
pub mod loads;
pub mod newmark;
pub mod stop;

pub use loads::{LoadError, Targets};
pub use newmark::{Newmark, NewmarkError};
pub use stop::{Criteria, Distance, Monitor, Stop};

/// Why the dynamics cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Invalid Newmark parameters or time step.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// The node pairs cannot drive the morph.
    #[error(transparent)]
    Loads(#[from] LoadError),
    /// A numeric parameter out of its range.
    #[error("{name} = {value} is invalid (give {expected})")]
    Parameter {
        /// The parameter's name, as in the configuration.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is accepted.
        expected: &'static str,
    },
}
