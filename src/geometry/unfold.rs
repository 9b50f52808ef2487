//! CP recomputation by rigid, anchored unfolding of the 3D strip (geometry S5).

use super::circle::{CircleMeet, intersect};
use super::error::GeometryError;
use super::frame::{Frame, Parity, cross2};
use super::strip::area3;
use crate::tolerance::Tolerances;
use glam::{DVec2, DVec3};

/// Lay `p_i` at distances `r_prev2` from `cp[i-2]` and `r_prev1` from `cp[i-1]`, on the side
/// that does not fold back (S5): for `i = 2` counter-clockwise of `p0 -> p1`, for `i >= 3`
/// opposite to `p_{i-3}` across the line `p_{i-2} p_{i-1}`.
pub fn place_cp_vertex(
    cp: &[DVec2],
    i: usize,
    r_prev2: f64,
    r_prev1: f64,
    scale: f64,
    tol: &Tolerances,
) -> Result<DVec2, GeometryError> {
    let a = cp[i - 2];
    let b = cp[i - 1];
    let roots = match intersect(a, r_prev2, b, r_prev1, tol.merge_rel * scale, tol.root_rel) {
        CircleMeet::Two(x, y) => [x, y],
        CircleMeet::One(x) => [x, x],
        _ => return Err(GeometryError::UnfoldNoSolution { vertex: i }),
    };
    let side = |c: DVec2| {
        if i == 2 {
            cross2(b - a, c - a)
        } else {
            -cross2(b - a, c - a) * cross2(b - a, cp[i - 3] - a).signum()
        }
    };
    Ok(if side(roots[0]) >= side(roots[1]) {
        roots[0]
    } else {
        roots[1]
    })
}

/// `unfold(P)` of S5: `p_0 = 0`, `p_1 = |P_1| b`, then every `p_i` from the 3D edge lengths of
/// `T_i`. Degenerate 3D triangles are an error.
pub fn unfold(
    frame: &Frame,
    folded: &[DVec3],
    tol: &Tolerances,
) -> Result<Vec<DVec2>, GeometryError> {
    let scale = folded.iter().map(|p| p.length()).fold(0.0, f64::max);
    let mut cp = Vec::with_capacity(folded.len());
    cp.push(DVec2::ZERO);
    cp.push(frame.ray(Parity::Odd) * folded[1].length());
    for i in 2..folded.len() {
        let area = area3(folded[i - 2], folded[i - 1], folded[i]);
        if area <= tol.area_rel * scale * scale {
            return Err(GeometryError::DegenerateTriangle { triangle: i, area });
        }
        let r2 = (folded[i] - folded[i - 2]).length();
        let r1 = (folded[i] - folded[i - 1]).length();
        // The CP scale grows with the layout; L of the 3D points bounds it (same edge lengths).
        let p = place_cp_vertex(&cp, i, r2, r1, scale, tol)?;
        cp.push(p);
    }
    Ok(cp)
}
