//! Place the pattern on the sheet, and mirror the back job about the sheet's flip axis.

use crate::job::{FlipAxis, Job};
use glam::DVec2;
use thiserror::Error;

/// The sheet cannot hold the pattern (even tiled) or the margins leave no room.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlaceError {
    /// Margins larger than the sheet.
    #[error("the sheet {w} x {h} mm is smaller than twice the {margin} mm margin")]
    SheetTooSmall {
        /// Width.
        w: f64,
        /// Height.
        h: f64,
        /// Margin.
        margin: f64,
    },
}

/// The translation that centres the CP bounding box `(lo, hi)` on the sheet.
pub fn centring(lo: DVec2, hi: DVec2, sheet: DVec2) -> DVec2 {
    sheet / 2.0 - (lo + hi) / 2.0
}

/// Move a job from the CP frame to the sheet frame by `offset`.
pub fn place(job: Job, offset: DVec2) -> Job {
    job.map_points(|p| p + offset)
}

/// Mirror a job about its sheet's declared flip axis (never about the drawing's bounding box),
/// so each point lands on itself after the sheet is turned over. Applying it twice is the
/// identity.
pub fn mirror(job: Job) -> Job {
    let (w, h) = (job.sheet_mm.x, job.sheet_mm.y);
    match job.flip_axis {
        FlipAxis::Vertical => job.map_points(|p| DVec2::new(w - p.x, p.y)),
        FlipAxis::Horizontal => job.map_points(|p| DVec2::new(p.x, h - p.y)),
    }
}
