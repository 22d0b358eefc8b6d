//! Dynamic equilibrium by mode superposition and Newmark integration (eq. 10-22, method.md §4-6, issue #5).

pub mod newmark;

pub use newmark::{Newmark, NewmarkError};
