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
    if k == 2 && edit.mode == EditMode::Propagate && is_flat_centre(strip, tol) {
        return rim_edit(strip, edit, tol);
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
    let mut cp = old.cp.clone();
    // 1. p_k from the new 3D distances of T_k.
    let area = area3(folded[k - 2], folded[k - 1], folded[k]);
    if area <= tol.area_rel * scale * scale {
        return Err(GeometryError::DegenerateTriangle { triangle: k, area });
    }
    let r2 = (folded[k] - folded[k - 2]).length();
    let r1 = (folded[k] - folded[k - 1]).length();
    cp[k] = place_cp_vertex(&cp, k, r2, r1, scale, tol)?;
    rederive(old, &mut folded, &cp, k + 1, scale, tol)?;
    Ok(flip_checked(Strip::new(*old.frame(), folded, cp), k))
}

/// S4.2: re-derive `P_from..P_n` from the CP distances of `cp`, each closest to the old `P_j`.
fn rederive(
    old: &Strip,
    folded: &mut [glam::DVec3],
    cp: &[glam::DVec2],
    from: usize,
    scale: f64,
    tol: &Tolerances,
) -> Result<(), GeometryError> {
    let frame = *old.frame();
    for j in from..=old.last() {
        let old_pj = old.folded[j];
        let roots = candidates(&frame, &Step::of(j, cp, folded), scale, tol).map_err(|f| {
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
    Ok(())
}

/// S4.3: the strip with a warning for each of `T_k..T_{k+2}` turned over in the CP.
fn flip_checked(strip: Strip, k: usize) -> (Strip, Vec<EditWarning>) {
    let flipped: Vec<usize> = (k..=(k + 2).min(strip.last()))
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
    (strip, warnings)
}

/// A flat centre (S3): `P_1` and `P_2` at `z = 0` with `P_1 P_2` perpendicular to Pi1, so the
/// step for `P_3` is degenerate (its two circles coincide).
pub fn is_flat_centre(strip: &Strip, tol: &Tolerances) -> bool {
    let scale = strip.scale();
    let near = tol.merge_rel * scale;
    let (p1, p2) = (strip.folded[1], strip.folded[2]);
    let frame = strip.frame();
    strip.last() >= 3
        && p1.z.abs() <= near
        && p2.z.abs() <= near
        && (p2.dot(frame.h(Parity::Odd)) - p1.length()).abs() <= near
}

/// S4 (propagate) for `P_2` on the rim of a flat centre. With `P_1` fixed, any other `P_2` at
/// `z = 0` makes `P_1 P_2` oblique to Pi1 and the circles for `P_3` tangent at `z = 0`: the whole
/// design folds flat. So the centre grows or shrinks instead: `P_2` moves by `du` along its ray,
/// `P_1` slides along its ray to keep `angle p0 p1 p2 = 90 deg` (`rho_1 = rho_2 cos theta`), and
/// `P_3..P_n` are re-derived. `p_1` and `p_2` stay on their lines, so every angle sum stays 360.
fn rim_edit(
    strip: &Strip,
    edit: &Edit,
    tol: &Tolerances,
) -> Result<(Strip, Vec<EditWarning>), GeometryError> {
    let refuse = |reason: String| GeometryError::InvalidEdit { k: 2, reason };
    if edit.dv != 0.0 {
        return Err(refuse(
            "P2 is the rim of the flat centre (P1 and P2 lie at z = 0 with P1P2 perpendicular \
             to the plane of P1): it moves only along u, the centre growing or shrinking with it; \
             dv would lift the rim off the centre's plane while P0 and P1 stay in it, and no \
             folded shape follows (the vertex P1 locks). Set dv_mm = 0, use mode = \"freeze\", \
             or phi_deg != 90 for a centre that is not flat"
                .into(),
        ));
    }
    let frame = *strip.frame();
    let scale = strip.scale();
    let rho2 = strip.radial(2) + edit.du;
    let rho1 = rho2 * frame.theta().cos();
    let rho3 = strip.cp[3].dot(frame.ray(Parity::Odd));
    if rho2 <= tol.merge_rel * scale || rho1 >= rho3 - tol.merge_rel * scale {
        return Err(refuse(format!(
            "the flat centre's rim moves to rho_2 = {rho2:.3} mm, so P1 would slide to rho_1 = \
             rho_2 cos(180/N) = {rho1:.3} mm; it must stay between 0 and p3 ({rho3:.3} mm)"
        )));
    }
    let mut folded = strip.folded.clone();
    folded[1] = frame.plane_point(Parity::Odd, rho1, 0.0);
    folded[2] = frame.plane_point(Parity::Even, rho2, 0.0);
    let mut cp = strip.cp.clone();
    cp[1] = frame.ray(Parity::Odd) * rho1;
    cp[2] = frame.ray(Parity::Even) * rho2;
    rederive(strip, &mut folded, &cp, 3, scale.max(rho2), tol)?;
    Ok(flip_checked(Strip::new(frame, folded, cp), 2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{ForwardSpec, angle_sums, forward};
    use std::collections::BTreeMap;

    /// The stool's shape without its edits: a flat octagonal centre, walls going down.
    fn flat_centre_strip() -> Strip {
        let theta = std::f64::consts::PI / 8.0;
        let mut radii = vec![
            71.67, 0.0, 97.52, 101.29, 122.84, 133.73, 147.55, 194.51, 178.73,
        ];
        radii[1] = radii[0] / theta.cos();
        let spec = ForwardSpec {
            order: 8,
            phi: 90f64.to_radians(),
            radii,
            branch: vec![-1, 1, -1, 1, -1, 1, -1, 1],
            free_angles: BTreeMap::from([(3, 134.31f64.to_radians())]),
        };
        forward(&spec, &Tolerances::default()).unwrap()
    }

    fn rim(du: f64, dv: f64) -> Result<(Strip, Vec<EditWarning>), GeometryError> {
        let edit = Edit {
            vertex: 2,
            du,
            dv,
            mode: EditMode::Propagate,
        };
        apply_edit(&flat_centre_strip(), &edit, &Tolerances::default())
    }

    fn height(s: &Strip) -> f64 {
        let z = s.folded.iter().map(|p| p.z);
        z.clone().fold(f64::MIN, f64::max) - z.fold(f64::MAX, f64::min)
    }

    #[test]
    fn the_flat_centre_is_recognised() {
        let tol = Tolerances::default();
        assert!(is_flat_centre(&flat_centre_strip(), &tol));
        let (edited, _) = rim(-3.0, 0.0).unwrap();
        assert!(is_flat_centre(&edited, &tol));
    }

    #[test]
    fn moving_only_p2_of_a_flat_centre_folds_the_design_flat() {
        // Why the rim rule exists: the general propagate edit keeps P1, and the steps after it
        // have only the flat solution (the 359 x 359 x 0 mm shape).
        let old = flat_centre_strip();
        let tol = Tolerances::default();
        let mut folded = old.folded.clone();
        folded[2] += old.frame().plane_point(Parity::Even, 0.5, 0.0);
        let (flat, _) = propagate(&old, folded, 2, old.scale(), &tol).unwrap();
        assert!(height(&old) > 100.0);
        assert!(height(&flat) < 1e-2, "height {}", height(&flat));
    }

    #[test]
    fn an_edit_of_the_rim_grows_or_shrinks_the_flat_centre() {
        let old = flat_centre_strip();
        let theta = old.frame().theta();
        for du in [0.5, -3.0, -10.0] {
            let (s, warnings) = rim(du, 0.0).unwrap();
            assert!(warnings.is_empty());
            let rho2 = old.radial(2) + du;
            assert!((s.radial(2) - rho2).abs() < 1e-12);
            assert!((s.radial(1) - rho2 * theta.cos()).abs() < 1e-12);
            assert!(s.folded[1].z == 0.0 && s.folded[2].z == 0.0);
            // Still folded: the walls keep their tilt.
            assert!(height(&s) > 100.0, "du {du}: height {}", height(&s));
            // Every interior vertex stays developable and the CP is congruent with 3D.
            for (j, sum) in angle_sums(&s.folded, 8).iter().enumerate() {
                assert!((sum.to_degrees() - 360.0).abs() < 1e-9, "S_{j} = {sum}");
            }
            for i in 2..=s.last() {
                for (a, b) in [(i - 2, i), (i - 1, i)] {
                    let d3 = (s.folded[a] - s.folded[b]).length();
                    let d2 = (s.cp[a] - s.cp[b]).length();
                    assert!((d3 - d2).abs() < 1e-9, "|P{a}P{b}| {d3} vs {d2}");
                }
            }
            // Only p1 and p2 move in the CP.
            assert!(s.cp[3..] == old.cp[3..]);
        }
    }

    #[test]
    fn the_rim_cannot_be_lifted_nor_pass_p3() {
        for (du, dv, says) in [
            (0.0, 2.0, "moves only along u"),
            (30.0, 0.0, "must stay between 0 and p3"),
            (-80.0, 0.0, "must stay between 0 and p3"),
        ] {
            match rim(du, dv) {
                Err(GeometryError::InvalidEdit { k: 2, reason }) => {
                    assert!(reason.contains(says), "{reason}")
                }
                other => panic!("du {du} dv {dv}: {other:?}"),
            }
        }
    }
}
