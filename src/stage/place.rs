//! Place the pattern on the sheet, and mirror the back job about the sheet's flip axis.

use crate::job::{FlipAxis, Job};
use glam::DVec2;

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
    let (sheet, axis) = (job.sheet_mm, job.flip_axis);
    job.map_points(|p| mirror_point(p, sheet, axis))
}

/// Where the point `p` of a `sheet` lands after turning it over `axis`.
pub fn mirror_point(p: DVec2, sheet: DVec2, axis: FlipAxis) -> DVec2 {
    match axis {
        FlipAxis::Vertical => DVec2::new(sheet.x - p.x, p.y),
        FlipAxis::Horizontal => DVec2::new(p.x, sheet.y - p.y),
    }
}
