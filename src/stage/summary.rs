//! The figures of a job: strokes, scored length, pen-up travel, tool lifts, estimated time.

use crate::job::Job;
use glam::DVec2;
use serde::Serialize;

/// Figures of one job (all passes counted).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JobSummary {
    /// Strokes the device runs (paths x passes).
    pub strokes: usize,
    /// Length of tool-down travel, mm.
    pub scored_mm: f64,
    /// Length of pen-up travel from the origin through all strokes and back, mm.
    pub travel_mm: f64,
    /// Tool lifts (one per stroke).
    pub tool_lifts: usize,
    /// Estimated time, seconds: tool-down length / layer speed + travel / travel speed.
    pub estimated_s: f64,
}

/// Summarise a job for a device with pen-up speed `travel_speed` (mm/s), the pen starting and
/// parking at the origin.
pub fn summarize(job: &Job, travel_speed: f64) -> JobSummary {
    summarize_with(job, travel_speed, DVec2::ZERO, DVec2::ZERO)
}

/// [`summarize`] with the device's origin and park position (both legs count as travel).
pub fn summarize_with(job: &Job, travel_speed: f64, origin: DVec2, park: DVec2) -> JobSummary {
    let (mut strokes, mut scored, mut travel, mut time) = (0usize, 0.0, 0.0, 0.0);
    let mut at = origin;
    for layer in job.layers.iter().filter(|l| l.cut_by_device) {
        for p in &layer.paths {
            for _ in 0..layer.tool.passes {
                let (s, e) = p.ends();
                travel += (s - at).length();
                let l = p.length();
                scored += l;
                time += l / layer.tool.speed_mm_s;
                strokes += 1;
                at = e;
            }
        }
    }
    travel += at.distance(park);
    time += travel / travel_speed;
    let r = |x: f64| (x * 1000.0).round() / 1000.0;
    JobSummary {
        strokes,
        scored_mm: r(scored),
        travel_mm: r(travel),
        tool_lifts: strokes,
        estimated_s: r(time),
    }
}
