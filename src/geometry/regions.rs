//! Blank spaces and overlaps from the chains of the crease pattern (geometry S7).

use super::frame::Parity;
use super::strip::Strip;
use crate::tolerance::Tolerances;
use glam::DVec2;
use serde::Serialize;

/// What a run of off-line chain vertices opens in the crease pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RegionKind {
    /// All vertices moved into H, both ends on the line: a closed polygon to tuck.
    Blank,
    /// Moved into H and the run reaches the end of the chain (the paper edge).
    OpenBlank,
    /// All vertices crossed the line: faces of neighbouring copies overlap (invalid).
    Overlap,
    /// Mixed signs: the chain crosses its line (invalid).
    Crossing,
}

impl RegionKind {
    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            RegionKind::Blank => "blank",
            RegionKind::OpenBlank => "open_blank",
            RegionKind::Overlap => "overlap",
            RegionKind::Crossing => "crossing",
        }
    }

    /// Overlaps and crossings make the crease pattern invalid.
    pub fn is_invalid(self) -> bool {
        matches!(self, RegionKind::Overlap | RegionKind::Crossing)
    }
}

/// A blank space or overlap along one symmetry line, in wedge 0 (S7).
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// The symmetry line: odd chain on B, even chain on R.
    pub line: Parity,
    /// What the region is.
    pub kind: RegionKind,
    /// The on-line chain vertex before the run.
    pub a: usize,
    /// The on-line chain vertex after the run, if the run does not reach the chain end.
    pub b: Option<usize>,
    /// The off-line chain vertices `q_1..q_m` (strip indices).
    pub q: Vec<usize>,
    /// Their signed offsets into H (`p . m_line`), mm.
    pub offsets: Vec<f64>,
    /// `p_a, q_1..q_m, [p_b,] M(q_m)..M(q_1)` (wedge-0 CP coordinates).
    pub polygon: Vec<DVec2>,
    /// Polygon area (absolute shoelace), mm^2.
    pub area: f64,
}

impl Region {
    /// The id as reports print it: `"B:a-b"`, `"R:a-b"` or `"R:a-end"`.
    pub fn id(&self) -> String {
        match self.b {
            Some(b) => format!("{}:{}-{}", self.line.line_name(), self.a, b),
            None => format!("{}:{}-end", self.line.line_name(), self.a),
        }
    }
}

/// The chain of strip indices along the line of `parity`: odd `[0, 1, 3, 5, ..]`, even
/// `[0, 2, 4, ..]`, up to `n`.
pub fn chain(parity: Parity, n: usize) -> Vec<usize> {
    let start = match parity {
        Parity::Odd => 1,
        Parity::Even => 2,
    };
    std::iter::once(0).chain((start..=n).step_by(2)).collect()
}

/// Find every region of both chains (odd chain first), S7.
pub fn find_regions(strip: &Strip, tol: &Tolerances) -> Vec<Region> {
    let frame = strip.frame();
    let n = strip.last();
    let on_line = tol.on_line_rel * strip.scale();
    let mut regions = Vec::new();
    for parity in [Parity::Odd, Parity::Even] {
        let m = frame.m(parity);
        let chain = chain(parity, n);
        let sigma: Vec<f64> = chain
            .iter()
            .map(|&i| if i == 0 { 0.0 } else { strip.cp[i].dot(m) })
            .collect();
        let mut pos = 0;
        while pos < chain.len() {
            if sigma[pos].abs() <= on_line {
                pos += 1;
                continue;
            }
            let start = pos;
            while pos < chain.len() && sigma[pos].abs() > on_line {
                pos += 1;
            }
            // p0 is always on-line, so start >= 1.
            let a = chain[start - 1];
            let b = chain.get(pos).copied();
            let q: Vec<usize> = chain[start..pos].to_vec();
            let offsets: Vec<f64> = sigma[start..pos].to_vec();
            let all_in = offsets.iter().all(|&s| s > 0.0);
            let all_out = offsets.iter().all(|&s| s < 0.0);
            let kind = match (all_in, all_out, b.is_some()) {
                (true, _, true) => RegionKind::Blank,
                (true, _, false) => RegionKind::OpenBlank,
                (_, true, _) => RegionKind::Overlap,
                _ => RegionKind::Crossing,
            };
            let mut polygon = vec![strip.cp[a]];
            polygon.extend(q.iter().map(|&i| strip.cp[i]));
            if let Some(b) = b {
                polygon.push(strip.cp[b]);
            }
            polygon.extend(q.iter().rev().map(|&i| frame.mirror2(parity, strip.cp[i])));
            let area = polygon_area(&polygon).abs();
            regions.push(Region {
                line: parity,
                kind,
                a,
                b,
                q,
                offsets,
                polygon,
                area,
            });
        }
    }
    regions
}

/// Signed shoelace area of a closed polygon.
pub fn polygon_area(poly: &[DVec2]) -> f64 {
    let mut s = 0.0;
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        s += a.x * b.y - a.y * b.x;
    }
    0.5 * s
}
