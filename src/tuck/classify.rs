//! Where a fin lies (S10): the wedge test at each seam, the fin's class from its seams, and the
//! fold of its tip by the stacking rule.

use super::parts::{FinClass, FinFace, FinVertex, Seam, SeamSide, Tip};
use crate::geometry::orientation::Side;
use crate::geometry::{Parity, Strip};
use glam::DVec3;
use std::f64::consts::TAU;

/// The fin face on seam `j` (chain edge `c_j c_{j+1}`) and its apex: `F_1` (apex `t_1`) for
/// `j = 0`, `G_j` (apex `t_j`) after.
fn seam_face<'a>(faces: &'a [FinFace], chain: &[usize], j: usize) -> (&'a FinFace, DVec3) {
    let (u, w) = (FinVertex::Strip(chain[j]), FinVertex::Strip(chain[j + 1]));
    let face = faces
        .iter()
        .find(|f| f.vertices.contains(&u) && f.vertices.contains(&w))
        .expect("every seam has a fin face");
    let apex = (0..3)
        .find(|&k| face.vertices[k] != u && face.vertices[k] != w)
        .unwrap();
    (face, face.folded[apex])
}

/// The surface triangle on H's side of chain edge `(c_j, c_{j+1})`: `T_{max(c_{j+1}, 2)}`, and
/// the vertex of it that is not on the edge.
fn seam_surface(strip: &Strip, from: usize, to: usize) -> (usize, DVec3) {
    let i = to.max(2);
    let opp = [i - 2, i - 1, i]
        .into_iter()
        .find(|&v| v != from && v != to)
        .unwrap();
    (i, strip.folded[opp])
}

fn unit_normal(t: &[DVec3; 3]) -> DVec3 {
    (t[1] - t[0]).cross(t[2] - t[0]).normalize()
}

/// Angle of `v` about the edge, from `s` towards `e x s`, in `[0, 2 pi)`.
fn beta(e: DVec3, s: DVec3, v: DVec3) -> f64 {
    let a = e.cross(s).dot(v).atan2(s.dot(v));
    if a < 0.0 { a + TAU } else { a }
}

/// The wedge test of S10 at every seam (chain edge) of the fin: is the fin face outside the
/// surface there, inside, or on it.
pub(super) fn seam_tests(
    strip: &Strip,
    line: Parity,
    chain: &[usize],
    faces: &[FinFace],
    outside: Side,
) -> Vec<Seam> {
    let frame = strip.frame();
    (0..chain.len() - 1)
        .map(|j| {
            let (from, to) = (chain[j], chain[j + 1]);
            let x0 = strip.folded[from];
            let e = (strip.folded[to] - x0).normalize();
            let perp = |v: DVec3| {
                let w = v - x0;
                (w - e * w.dot(e)).normalize()
            };
            let (tri, opp) = seam_surface(strip, from, to);
            let s = perp(opp);
            let s_star = perp(frame.mirror3(line, opp));
            let (_, apex) = seam_face(faces, chain, j);
            let f = perp(apex);
            let b_star = beta(e, s, s_star);
            // The outside wedge is the one next to S on the side its outward normal faces:
            // (0, beta(s*)) if outside * normal(S) points towards +(e x s), else
            // (beta(s*), 2 pi). (Testing which wedge the normal *ray* falls in is wrong when S
            // and S* meet at less than 90 deg on that side: the ray then passes S*.)
            let out_dir = unit_normal(&strip.triangle3(tri)) * outside.sign();
            let outside_low = e.cross(s).dot(out_dir) > 0.0;
            let bf = beta(e, s, f);
            const ON: f64 = 1e-9;
            let side = if bf < ON || TAU - bf < ON || (bf - b_star).abs() < ON {
                SeamSide::On
            } else if (bf < b_star) == outside_low {
                SeamSide::Outside
            } else {
                SeamSide::Inside
            };
            Seam { from, to, side }
        })
        .collect()
}

/// The class of a fin from its seams (S10): flap if any seam is outside and none inside, tuck
/// the other way round, on the surface if all are on it, mixed (penetrating) if both.
pub(super) fn classify(seams: &[Seam]) -> FinClass {
    let outside = seams.iter().any(|s| s.side == SeamSide::Outside);
    let inside = seams.iter().any(|s| s.side == SeamSide::Inside);
    match (outside, inside) {
        (false, false) => FinClass::OnSurface,
        (true, false) => FinClass::Flap,
        (false, true) => FinClass::Tuck,
        (true, true) => FinClass::Mixed,
    }
}

/// The stacking rule of S10 at every seam whose wedge test is not `on`; the first one decides.
pub(super) fn tip_fold(
    strip: &Strip,
    line: Parity,
    chain: &[usize],
    faces: &[FinFace],
    seams: &[Seam],
    class: FinClass,
    outside: Side,
) -> (Tip, bool) {
    let frame = strip.frame();
    let mut tips = Vec::new();
    for (j, seam) in seams.iter().enumerate() {
        if seam.side == SeamSide::On {
            continue;
        }
        let x0 = strip.folded[seam.from];
        let e = (strip.folded[seam.to] - x0).normalize();
        let perp = |v: DVec3| {
            let w = v - x0;
            (w - e * w.dot(e)).normalize()
        };
        let (face, apex) = seam_face(faces, chain, j);
        let (_, opp) = seam_surface(strip, seam.from, seam.to);
        let w = perp(apex);
        let s0 = perp(opp);
        let s1 = perp(frame.mirror3(line, opp));
        let ew = e.cross(w);
        let b = |v: DVec3| {
            let a = ew.dot(v).atan2(w.dot(v));
            if a < 0.0 { a + TAU } else { a }
        };
        let tau = if b(s1) < b(s0) { ew } else { -ew };
        tips.push(if unit_normal(&face.folded).dot(tau) > 0.0 {
            Tip::Valley
        } else {
            Tip::Mountain
        });
    }
    match tips.first() {
        Some(&first) => (first, tips.iter().all(|&t| t == first)),
        None => {
            // On the surface: the tip of a flap (M when the front is the outside).
            debug_assert_eq!(class, FinClass::OnSurface);
            (
                if outside == Side::Front {
                    Tip::Mountain
                } else {
                    Tip::Valley
                },
                true,
            )
        }
    }
}
