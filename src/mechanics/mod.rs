//! The sheet as a structure: the bar-and-hinge model of a crease pattern (Filipov, Liu, Tachi,
//! Schenk and Paulino 2017; Liu and Paulino 2017), solved by Newton's method, and the fold path
//! it gives: the states a person passes through folding the flat sheet into the design; and the
//! folded part under a load (`part`, `follow`, `load`), its path followed through limit points.
//!
//! Bars keep the edges' lengths, hinges on the scored creases hold their rest angles and hinges
//! on the almost flat creases stand for the facets' bending; a vertex-face penalty keeps faces
//! from passing through each other. Lengths are mm, forces N, angles radians.

pub mod contact;
pub mod dihedral;
pub mod energy;
pub mod follow;
pub mod load;
pub mod order;
pub mod part;
pub mod path;
pub mod solve;
pub mod strength;
pub mod structure;
#[cfg(test)]
mod tests;
mod walk;

pub use path::{
    DEFAULT_STATES, FOLDED_FORM_TOL_MM, FoldOrder, FoldPath, FoldState, MAX_STATES, STRAIN_GOAL,
    fold_path, fold_path_in,
};
pub use structure::{SheetStiffness, Structure};
use thiserror::Error;

/// A mechanics computation that could not be carried out.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MechanicsError {
    /// Newton's method did not settle.
    #[error("the structure did not settle in {steps} Newton steps")]
    NotConverged {
        /// Steps taken.
        steps: usize,
    },
    /// No step along Newton's direction lowers the energy.
    #[error("the solve stalled at Newton step {step} with {force_n:.3e} N left")]
    Stalled {
        /// The step.
        step: usize,
        /// The largest free force left, N.
        force_n: f64,
    },
    /// A force or position became infinite or NaN.
    #[error("the solve diverged at Newton step {step}")]
    Diverged {
        /// The step.
        step: usize,
    },
    /// The stiffness matrix could not be factored even with a shifted diagonal.
    #[error("the stiffness matrix is singular at Newton step {step}")]
    Singular {
        /// The step.
        step: usize,
    },
    /// A path with no states or too many.
    #[error("a fold path has 1 to {max} states ({asked} asked)")]
    States {
        /// States asked for.
        asked: usize,
        /// The most allowed.
        max: usize,
    },
}
