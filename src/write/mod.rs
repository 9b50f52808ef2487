//! Writers: a [`Job`](crate::job::Job) to DXF, HPGL, PDF or SVG bytes, one [`Writer`] each
//! (`format.rs`: the seam and the registry [`Format`]); the PDF writer draws [`page::Page`]s,
//! a job as the page of itself, the fold guide's pages as they are. They import `job` (and the
//! device profile) and nothing above it; output is deterministic (no clock, fixed number
//! formats).

pub mod dxf;
mod format;
pub mod hpgl;
pub mod knife;
pub mod page;
pub mod pdf;
pub mod svg;

pub use format::{Before, Format, JobFile, LayerForce, Writer};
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crease::CreaseKind;
    use crate::job::{Job, Path, Role, Segment};
    use crate::test_support::{TestJob, tool};
    use glam::DVec2;

    fn job_with(p: DVec2) -> Job {
        let path = Path::open(vec![DVec2::new(10.0, 10.0), p, DVec2::new(30.0, 40.0)]);
        TestJob::new("nan", DVec2::new(100.0, 100.0))
            .layer(Role::Mountain, tool(1, 100.0), vec![path])
            .build()
    }

    /// Every job writer refuses a non-finite coordinate (and accepts the same job when finite,
    /// so the refusal is about the number).
    #[test]
    fn every_writer_rejects_non_finite_numbers() {
        let device = crate::profile::device("generic-hpgl").unwrap();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let j = job_with(DVec2::new(20.0, bad));
            let not_finite = |e: WriteError| matches!(e, WriteError::NotFinite { .. });
            assert!(not_finite(dxf::write_cutting(&j).unwrap_err()));
            assert!(not_finite(hpgl::write(&j, &device).unwrap_err()));
            assert!(not_finite(
                pdf::write(&[&page::Page::of_job(&j)], "t").unwrap_err()
            ));
            assert!(not_finite(svg::cutter(&j).unwrap_err()));
            let lines = [Segment {
                a: DVec2::new(bad, 0.0),
                b: DVec2::ZERO,
                kind: CreaseKind::Mountain,
                fold: 0.0,
            }];
            assert!(not_finite(dxf::write_interchange(&lines, "t").unwrap_err()));
        }
        let j = job_with(DVec2::new(20.0, 20.0));
        assert!(dxf::write_cutting(&j).is_ok());
        assert!(hpgl::write(&j, &device).is_ok());
        assert!(pdf::write(&[&page::Page::of_job(&j)], "t").is_ok());
        assert!(svg::cutter(&j).is_ok());
    }
}
