//! Writers: a [`Job`](crate::job::Job) to DXF, HPGL or PDF bytes. They import `job` (and the
//! device profile for HPGL) and nothing above it; output is deterministic (no clock, fixed
//! number formats).

pub mod dxf;
pub mod hpgl;
pub mod pdf;
pub mod svg;

use thiserror::Error;

/// A job a writer cannot write.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum WriteError {
    /// A point lies outside the device's range (never clipped or clamped).
    #[error("{job}: point ({x:.3}, {y:.3}) mm is outside the device range {w} x {h} mm")]
    OutOfRange {
        /// Job stem.
        job: String,
        /// x, mm.
        x: f64,
        /// y, mm.
        y: f64,
        /// Range width.
        w: f64,
        /// Range height.
        h: f64,
    },
    /// A coordinate is not a finite number (a bug upstream; never written).
    #[error("{job}: a coordinate is not finite")]
    NotFinite {
        /// Job stem.
        job: String,
    },
    /// The DXF library failed.
    #[error("{job}: DXF: {message}")]
    Dxf {
        /// Job stem.
        job: String,
        /// The library's message.
        message: String,
    },
}

/// Check every coordinate of a job is finite.
pub fn check_finite(job: &crate::job::Job) -> Result<(), WriteError> {
    if job.points().all(|p| p.is_finite()) && job.sheet_mm.is_finite() {
        Ok(())
    } else {
        Err(WriteError::NotFinite { job: job.stem() })
    }
}
