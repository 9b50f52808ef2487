//! The geometry core: the half-wedge strip, forward design (S3), 3D editing (S4), unfolding
//! (S5), angle sums (S6) and blank / overlap regions (S7) of `shared/design/geometry.md`.
//!
//! Nothing here knows about files, sheets or plotters.

pub mod angles;
pub mod circle;
pub mod edit;
pub mod error;
pub mod fold;
pub mod forward;
pub mod frame;
pub mod orientation;
pub mod regions;
pub mod step;
pub mod strip;
pub mod triangle;
pub mod unfold;

pub use angles::{VertexClass, angle_sums, classify};
pub use edit::{Edit, EditMode, EditWarning, apply_edit};
pub use error::{GeometryError, NoRootReason};
pub use forward::{ForwardSpec, forward, forward_traced};
pub use frame::{Frame, Parity};
pub use regions::{Region, RegionKind, find_regions};
pub use strip::Strip;
pub use unfold::unfold;
