//! The figures of a job: strokes, scored and cut lengths, pen-up travel, tool lifts, the force
//! sent per layer, estimated time.

use crate::job::{Job, Role};
use glam::DVec2;
use serde::Serialize;

/// Figures of one job (all passes counted).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JobSummary {
    /// Strokes the device runs (paths x passes).
    pub strokes: usize,
    /// Length of the scores (mountain, valley, light), all passes, mm.
    pub scored_mm: f64,
    /// Length of the through-cuts (outline and pin holes: the cut tool), all passes, mm.
    pub cut_mm: f64,
    /// Length of drawn marks (check marks, the orientation glyph), all passes, mm.
    pub marked_mm: f64,
    /// Length of pen-up travel from the origin through all strokes and back, mm.
    pub travel_mm: f64,
    /// Tool lifts (one per stroke).
    pub tool_lifts: usize,
    /// Estimated time, seconds: tool-down length / layer speed + travel / travel speed + the
    /// device's time per tool lift.
    pub estimated_s: f64,
}

/// What a summary needs of the device.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Pen-up speed, mm/s.
    pub travel_speed: f64,
    /// Where the pen starts.
    pub origin: DVec2,
    /// Where it parks.
    pub park: DVec2,
    /// Seconds per tool lift and plunge.
    pub lift_s: f64,
}

/// Summarise a job for a device with pen-up speed `travel_speed` (mm/s), the pen starting and
/// parking at the origin, lifts taking no time.
pub fn summarize(job: &Job, travel_speed: f64) -> JobSummary {
    summarize_with(
        job,
        &Motion {
            travel_speed,
            origin: DVec2::ZERO,
            park: DVec2::ZERO,
            lift_s: 0.0,
        },
    )
}

/// [`summarize`] with the device's origin, park position (both legs count as travel) and lift
/// time.
pub fn summarize_with(job: &Job, motion: &Motion) -> JobSummary {
    let (mut strokes, mut travel, mut time) = (0usize, 0.0, 0.0);
    let (mut scored, mut cut, mut marked) = (0.0, 0.0, 0.0);
    let mut at = motion.origin;
    for layer in job.layers.iter().filter(|l| l.cut_by_device) {
        let length = match layer.role {
            Role::Mountain | Role::Valley | Role::Flat => &mut scored,
            Role::Cut | Role::Pins => &mut cut,
            Role::Registration | Role::Orientation | Role::Reference => &mut marked,
        };
        for p in &layer.paths {
            for _ in 0..layer.tool.passes {
                let (s, e) = p.ends();
                travel += (s - at).length();
                let l = p.length();
                *length += l;
                time += l / layer.tool.speed_mm_s;
                strokes += 1;
                at = e;
            }
        }
    }
    travel += at.distance(motion.park);
    time += travel / motion.travel_speed + strokes as f64 * motion.lift_s;
    let r = |x: f64| (x * 1000.0).round() / 1000.0;
    JobSummary {
        strokes,
        scored_mm: r(scored),
        cut_mm: r(cut),
        marked_mm: r(marked),
        travel_mm: r(travel),
        tool_lifts: strokes,
        estimated_s: r(time),
    }
}
