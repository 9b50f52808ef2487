//! Angle sums at interior vertices and vertex classes (geometry S6).

use super::frame::ccw_triangle;
use crate::tolerance::Tolerances;
use glam::DVec3;
use serde::Serialize;

/// The angle at `a` between `b - a` and `c - a`: `atan2(|u x w|, u.w)`.
pub fn angle_at(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let u = b - a;
    let w = c - a;
    u.cross(w).length().atan2(u.dot(w))
}

/// Angle sums (radians) of the interior vertices `0..=n-2` of a strip given by its points
/// (`P_i` in 3D, or `p_i` lifted to `z = 0`): `S_0 = 2N ang(P0; P1, P2)` and
/// `S_j = 2 sum_{i in {j, j+1, j+2}, 2 <= i <= n} ang(P_j; other two vertices of T_i)`.
pub fn angle_sums(pts: &[DVec3], order: usize) -> Vec<f64> {
    let n = pts.len() - 1;
    let mut sums = Vec::with_capacity(n - 1);
    sums.push(2.0 * order as f64 * angle_at(pts[0], pts[1], pts[2]));
    for j in 1..=n.saturating_sub(2) {
        let mut s = 0.0;
        for i in j.max(2)..=(j + 2).min(n) {
            let others: Vec<usize> = ccw_triangle(i).into_iter().filter(|&v| v != j).collect();
            s += angle_at(pts[j], pts[others[0]], pts[others[1]]);
        }
        sums.push(2.0 * s);
    }
    sums
}

/// Class of a strip vertex (S6; the report's `class`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VertexClass {
    /// `|360 - S| <= dev_deg`.
    Developable,
    /// Sum below 360: paper is missing around the vertex.
    Gap,
    /// Sum above 360: more paper than a flat neighbourhood.
    Excess,
    /// `p_{n-1}` and `p_n`, on the paper outline.
    Boundary,
}

impl VertexClass {
    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            VertexClass::Developable => "developable",
            VertexClass::Gap => "gap",
            VertexClass::Excess => "excess",
            VertexClass::Boundary => "boundary",
        }
    }
}

/// Classify an angle sum (radians).
pub fn classify(sum: f64, tol: &Tolerances) -> VertexClass {
    let delta = 360.0 - sum.to_degrees();
    if delta.abs() <= tol.dev_deg {
        VertexClass::Developable
    } else if delta > 0.0 {
        VertexClass::Gap
    } else {
        VertexClass::Excess
    }
}
