//! 3D editing of a strip (geometry S4): move `P_k` in its symmetry plane and update the crease
//! pattern, either by re-deriving the rest of the strip ("propagate") or by unfolding the
//! moved strip ("freeze").

use super::error::GeometryError;
use super::forward::check_not_behind_axis;
use super::frame::Parity;
use super::step::{Step, StepRoots, candidates, circle_point_closest, hinge_fold};
use super::strip::{Strip, area3};
use super::unfold::{place_cp_vertex, unfold};
use crate::tolerance::Tolerances;
use serde::Serialize;

/// How the rest of the strip reacts to moving one vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EditMode {
    /// Keep the CP except `p_k`, re-derive `P_{k+1..n}` (the default; reproduces the paper).
    #[default]
    Propagate,
    /// Only `P_k` moves; the CP is unfolded again (S4, "freeze").
    Freeze,
}

/// One edit: `P_k += du h_k + dv e_z` (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edit {
    /// The vertex `k`, `2 <= k <= n`.
    pub vertex: usize,
    /// Along the plane's horizontal (radial) direction, mm.
    pub du: f64,
    /// Along `+z`, mm.
    pub dv: f64,
    /// Propagate or freeze.
    pub mode: EditMode,
}

/// A non-fatal finding of an edit.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum EditWarning {
    /// The CP-ccw area of these triangles is no longer positive: crease lines intersect.
    CpTriangleFlipped {
        /// The edited vertex.
        vertex: usize,
        /// The `i` of each flipped `T_i`.
        triangles: Vec<usize>,
    },
}

impl std::fmt::Display for EditWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EditWarning::CpTriangleFlipped { vertex, triangles } => {
                let list: Vec<String> = triangles.iter().map(|t| format!("T{t}")).collect();
                write!(
                    f,
                    "cp_triangle_flipped: the edit of P{vertex} turned {} over in the crease pattern (crease lines intersect)",
                    list.join(", ")
                )
            }
        }
    }
}

/// Apply one edit (S4) and return the new strip with any warnings.
pub fn apply_edit(
    strip: &Strip,
    edit: &Edit,
    tol: &Tolerances,
) -> Result<(Strip, Vec<EditWarning>), GeometryError> {
    let n = strip.last();
    let k = edit.vertex;
    if !(2..=n).contains(&k) {
        return Err(GeometryError::InvalidEdit {
            k,
            reason: format!("only P_2..P_{n} can move (P_0 and P_1 are fixed)"),
        });
    }
    if !(edit.du.is_finite() && edit.dv.is_finite()) {
        return Err(GeometryError::InvalidEdit {
            k,
            reason: "du/dv must be finite".into(),
        });
    }
    let frame = *strip.frame();
    let mut folded = strip.folded.clone();
    folded[k] += frame.plane_point(Parity::of(k), edit.du, edit.dv);
    let scale = strip.scale().max(folded[k].length());
    check_not_behind_axis(&frame, k, folded[k], scale, tol)?;
    match edit.mode {
        EditMode::Freeze => {
            let cp = unfold(&frame, &folded, tol)?;
            Ok((Strip::new(frame, folded, cp), vec![]))
        }
        EditMode::Propagate => propagate(strip, folded, k, scale, tol),
    }
}

fn propagate(
    old: &Strip,
    mut folded: Vec<glam::DVec3>,
    k: usize,
    scale: f64,
    tol: &Tolerances,
) -> Result<(Strip, Vec<EditWarning>), GeometryError> {
    let frame = *old.frame();
    let n = old.last();
    let mut cp = old.cp.clone();
    // 1. p_k from the new 3D distances of T_k.
    let area = area3(folded[k - 2], folded[k - 1], folded[k]);
    if area <= tol.area_rel * scale * scale {
        return Err(GeometryError::DegenerateTriangle { triangle: k, area });
    }
    let r2 = (folded[k] - folded[k - 2]).length();
    let r1 = (folded[k] - folded[k - 1]).length();
    cp[k] = place_cp_vertex(&cp, k, r2, r1, scale, tol)?;
    // 2. Re-derive P_{k+1..n} from the (partly new) CP distances, closest to the old P_j.
    for j in k + 1..=n {
        let old_pj = old.folded[j];
        let roots = candidates(&frame, &Step::of(j, &cp, &folded), scale, tol).map_err(|f| {
            GeometryError::PropagationNoSolution {
                vertex: j,
                reason: f.reason,
                value: f.value,
            }
        })?;
        let x = match roots {
            StepRoots::Points(c) if c.len() == 1 => c[0],
            StepRoots::Points(c) => {
                let d0 = (c[0] - old_pj).length();
                let d1 = (c[1] - old_pj).length();
                if (d0 - d1).abs() <= 1e-12 * scale {
                    // Tie: the branch rule +1 (larger hinge fold).
                    let f0 = hinge_fold(&frame, j, &folded[..j], c[0]);
                    let f1 = hinge_fold(&frame, j, &folded[..j], c[1]);
                    if f0 >= f1 { c[0] } else { c[1] }
                } else if d0 < d1 {
                    c[0]
                } else {
                    c[1]
                }
            }
            StepRoots::Circle { centre, radius } => {
                circle_point_closest(&frame, j, centre, radius, old_pj)
            }
        };
        check_not_behind_axis(&frame, j, x, scale, tol)?;
        folded[j] = x;
    }
    let strip = Strip::new(frame, folded, cp);
    // 3. Flipped CP triangles next to p_k.
    let flipped: Vec<usize> = (k..=(k + 2).min(n))
        .filter(|&i| strip.cp_signed_area2(i) <= 0.0)
        .collect();
    let warnings = if flipped.is_empty() {
        vec![]
    } else {
        vec![EditWarning::CpTriangleFlipped {
            vertex: k,
            triangles: flipped,
        }]
    };
    Ok((strip, warnings))
}
