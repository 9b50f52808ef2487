//! A fin: a closed blank polygon filled with creases and folded (geometry S8).
//!
//! The half polygon on H's side, `c_0 = p_a, c_1..c_m = q_1..q_m, c_{m+1} = p_b`, gets t-points
//! `t_1..t_m` on the symmetry line and the zig-zag triangulation
//! `F_1 = (p_a, q_1, t_1)`, `G_j = (t_j, q_j, c_{j+1})`, `F_{j+1} = (t_j, q_{j+1}, t_{j+1})`; the
//! other half is its mirror image in the line. In 3D both halves coincide (the crease on the
//! line folds to 180 deg) and every `T_j` follows by trilateration.

use super::error::TuckError;
use super::trilateration::{TriFailure, TriRoots, trilaterate};
use crate::geometry::frame::cross2;
use crate::geometry::{Parity, Region, RegionKind, Strip};
use crate::tolerance::Tolerances;
use glam::{DVec2, DVec3};
use serde::Serialize;
use std::f64::consts::TAU;

/// How the t-points are placed.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// `t_j = p_a + s_j (p_b - p_a)`; empty = the default `s_j = j / (m + 1)`.
    S(Vec<f64>),
    /// `t_j` on the extension of `p_{idx(q_j)-1} q_j` (the paper's Sec. 3.2).
    Extend,
}

/// A vertex of a fin face: a strip vertex of the chain or a t-point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FinVertex {
    /// Strip vertex `p_i` / `P_i` (on the chain of the region).
    Strip(usize),
    /// `t_j` / `T_j` (0-based `j`).
    T(usize),
}

/// One fin face of the half on H's side, counter-clockwise in the CP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinFace {
    /// Where each vertex comes from.
    pub vertices: [FinVertex; 3],
    /// CP points (wedge 0).
    pub cp: [DVec2; 3],
    /// 3D points (wedge 0).
    pub folded: [DVec3; 3],
}

/// The wedge test of one seam edge (S8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeamSide {
    /// The fin face leaves the surface on its outside.
    Outside,
    /// The fin face leaves the surface on its inside.
    Inside,
    /// The fin face lies in the surface (within 1e-9 rad).
    On,
}

/// A seam: the chain edge `(from, to)` where the fin meets the surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seam {
    /// Strip index of the start `c_j`.
    pub from: usize,
    /// Strip index of the end `c_{j+1}`.
    pub to: usize,
    /// The wedge test.
    pub side: SeamSide,
}

/// Flap (outside), tuck (inside), on the surface, or both (S8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FinClass {
    /// Outside the shape.
    Flap,
    /// Inside the shape.
    Tuck,
    /// Every seam `on`: the fin lies on the surface.
    OnSurface,
    /// Part outside, part inside: it must pass through the surface (counts as penetrating).
    Mixed,
}

impl FinClass {
    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            FinClass::Flap => "flap",
            FinClass::Tuck => "tuck",
            FinClass::OnSurface => "on_surface",
            FinClass::Mixed => "mixed",
        }
    }
}

/// The fold of the tip crease on the symmetry line: mountain (-180) or valley (+180).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Tip {
    /// -180 deg.
    #[serde(rename = "M")]
    Mountain,
    /// +180 deg.
    #[serde(rename = "V")]
    Valley,
}

impl Tip {
    /// The signed fold angle (radians).
    pub fn fold(self) -> f64 {
        match self {
            Tip::Mountain => -std::f64::consts::PI,
            Tip::Valley => std::f64::consts::PI,
        }
    }
}

/// A folded fin of one blank region (wedge 0; the N copies are rotations of it).
#[derive(Debug, Clone, PartialEq)]
pub struct Fin {
    /// Region id.
    pub region: String,
    /// The symmetry line.
    pub line: Parity,
    /// Strip indices `c_0..c_{m+1}`.
    pub chain: Vec<usize>,
    /// `s_j` (the parameter of `t_j` along `p_a p_b`, also for `extend`).
    pub s: Vec<f64>,
    /// `+1/-1` per t-point.
    pub roots: Vec<i8>,
    /// `t_j` in the CP.
    pub t: Vec<DVec2>,
    /// `T_j` in 3D.
    pub big_t: Vec<DVec3>,
    /// The `2m` faces of the half on H's side, CP-ccw.
    pub faces: Vec<FinFace>,
    /// Wedge test of each seam, in chain order.
    pub seams: Vec<Seam>,
    /// Class.
    pub class: FinClass,
    /// The tip crease's mountain / valley (stacking rule, S10).
    pub tip: Tip,
    /// Whether every non-`on` seam gave the same tip (false: warning `inconsistent_tip`).
    pub tip_consistent: bool,
}

/// Fin faces with a CP angle below this (degrees) are slivers: their 3D angles are
/// ill-conditioned and the fold will not be accurate (warning `thin_fin_face`).
pub const THIN_FACE_DEG: f64 = 0.01;

impl Fin {
    /// The smallest angle (degrees) of any fin face in the CP.
    pub fn min_face_angle_deg(&self) -> f64 {
        use crate::geometry::angles::angle_at;
        self.faces
            .iter()
            .flat_map(|f| {
                let p = f.cp.map(|x| x.extend(0.0));
                (0..3).map(move |k| angle_at(p[k], p[(k + 1) % 3], p[(k + 2) % 3]).to_degrees())
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// `m`, the number of t-points.
    pub fn m(&self) -> usize {
        self.t.len()
    }

    /// Some seam lies in the surface.
    pub fn touches_surface(&self) -> bool {
        self.seams.iter().any(|s| s.side == SeamSide::On)
    }
}

fn invalid(region: &Region, reason: impl Into<String>) -> TuckError {
    TuckError::InvalidTuck {
        region: region.id(),
        reason: reason.into(),
    }
}

/// The parameters `s_j` of the t-points on `p_a p_b` (S8).
fn t_parameters(
    strip: &Strip,
    region: &Region,
    placement: &Placement,
) -> Result<Vec<f64>, TuckError> {
    let m = region.q.len();
    let pa = strip.cp[region.a];
    let pb = strip.cp[region.b.expect("closed region")];
    match placement {
        Placement::S(s) if s.is_empty() => Ok((1..=m).map(|j| j as f64 / (m + 1) as f64).collect()),
        Placement::S(s) => {
            if s.len() != m {
                return Err(invalid(
                    region,
                    format!(
                        "s has {} values; region {} has m = {m} off-line vertices",
                        s.len(),
                        region.id()
                    ),
                ));
            }
            if s.iter().any(|x| !(0.0..=1.0).contains(x)) || s.windows(2).any(|w| w[1] < w[0]) {
                return Err(invalid(
                    region,
                    format!("s = {s:?} must be non-decreasing values in [0, 1]"),
                ));
            }
            Ok(s.clone())
        }
        Placement::Extend => {
            let dir = strip.frame().ray(region.line);
            let seg = pb - pa;
            let mut out = Vec::with_capacity(m);
            for &qi in &region.q {
                let p = strip.cp[qi - 1];
                let q = strip.cp[qi];
                let denom = cross2(dir, q - p);
                if denom.abs() <= 1e-12 * (q - p).length() {
                    return Err(invalid(
                        region,
                        format!(
                            "t_mode = \"extend\": line p{}p{qi} is parallel to the symmetry line",
                            qi - 1
                        ),
                    ));
                }
                let lambda = -cross2(dir, p) / denom;
                let t = p + (q - p) * lambda;
                let s = (t - pa).dot(seg) / seg.length_squared();
                if !(0.0..=1.0).contains(&s) {
                    return Err(invalid(
                        region,
                        format!(
                            "t_mode = \"extend\": line p{}p{qi} meets the symmetry line outside p{}p{} (s = {s:.6})",
                            qi - 1,
                            region.a,
                            region.b.unwrap_or(0)
                        ),
                    ));
                }
                if let Some(&prev) = out.last()
                    && s < prev
                {
                    return Err(invalid(
                        region,
                        format!(
                            "t_mode = \"extend\": t-points out of order (s = {prev:.6} then {s:.6})"
                        ),
                    ));
                }
                out.push(s);
            }
            Ok(out)
        }
    }
}

/// The zig-zag triangulation of the H half (S8) as vertex triples, before orientation.
fn zigzag(m: usize, chain_vertex: impl Fn(usize) -> FinVertex) -> Vec<[FinVertex; 3]> {
    let t = FinVertex::T;
    let mut faces = vec![[chain_vertex(0), chain_vertex(1), t(0)]];
    for j in 1..=m {
        faces.push([t(j - 1), chain_vertex(j), chain_vertex(j + 1)]);
        if j < m {
            faces.push([t(j - 1), chain_vertex(j + 1), t(j)]);
        }
    }
    faces
}

/// Build the fin of a closed blank region (S8) with the given t-points and roots.
/// `sigma_out` is `+1` when the front is the outside.
pub fn build_fin(
    strip: &Strip,
    region: &Region,
    placement: &Placement,
    roots: &[i8],
    sigma_out: f64,
    tol: &Tolerances,
) -> Result<Fin, TuckError> {
    if region.kind != RegionKind::Blank {
        return Err(TuckError::NotAClosedBlankPolygon {
            region: region.id(),
            region_kind: region.kind.as_str(),
        });
    }
    let m = region.q.len();
    let roots: Vec<i8> = if roots.is_empty() {
        vec![1; m]
    } else {
        roots.to_vec()
    };
    if roots.len() != m || roots.iter().any(|&r| r != 1 && r != -1) {
        return Err(invalid(
            region,
            format!("roots = {roots:?}: need m = {m} values of +1 or -1"),
        ));
    }
    let b = region.b.expect("blank regions are closed");
    let mut chain = vec![region.a];
    chain.extend(&region.q);
    chain.push(b);
    let s = t_parameters(strip, region, placement)?;
    let pa = strip.cp[region.a];
    let pb = strip.cp[b];
    let t: Vec<DVec2> = s.iter().map(|&sj| pa + (pb - pa) * sj).collect();
    let scale = strip.scale();
    let cp_of = |v: FinVertex| match v {
        FinVertex::Strip(i) => strip.cp[i],
        FinVertex::T(j) => t[j],
    };
    // CP triangulation: non-zero areas, one orientation; then CP-ccw.
    let mut triples = zigzag(m, |k| FinVertex::Strip(chain[k]));
    let areas: Vec<f64> = triples
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(cp_of);
            cross2(b - a, c - a)
        })
        .collect();
    let min_area = tol.area_rel * scale * scale * 2.0;
    if let Some(k) = areas.iter().position(|a| a.abs() <= min_area) {
        return Err(invalid(
            region,
            format!(
                "fin face {} has zero area in the crease pattern (s = {s:?}); t-points must lie strictly inside p{}p{b} and strictly increase",
                k + 1,
                region.a
            ),
        ));
    }
    if areas.iter().any(|a| a.signum() != areas[0].signum()) {
        return Err(invalid(
            region,
            format!(
                "fin faces overlap in the crease pattern (s = {s:?} out of order for this polygon)"
            ),
        ));
    }
    if areas[0] < 0.0 {
        for f in &mut triples {
            f.swap(1, 2);
        }
    }
    // 3D: sequential trilateration.
    let n_line = strip.frame().n(region.line);
    let merge = tol.merge_rel * scale;
    let x3 = |i: usize| strip.folded[i];
    let mut big_t: Vec<DVec3> = Vec::with_capacity(m);
    for j in 0..m {
        let (prev_cp, prev_3d) = if j == 0 {
            (pa, x3(region.a))
        } else {
            (t[j - 1], big_t[j - 1])
        };
        let centres = [prev_3d, x3(chain[j + 1]), x3(chain[j + 2])];
        let radii = [
            (t[j] - prev_cp).length(),
            (t[j] - strip.cp[chain[j + 1]]).length(),
            (t[j] - strip.cp[chain[j + 2]]).length(),
        ];
        let root = match trilaterate(centres, radii, merge, tol) {
            Ok(TriRoots::One(x)) => x,
            Ok(TriRoots::Two(x, y)) => {
                let (dx, dy) = (x.dot(n_line), y.dot(n_line));
                let x_is_plus = if (dx - dy).abs() > 1e-12 * scale {
                    dx > dy
                } else {
                    x.z >= y.z
                };
                if (roots[j] > 0) == x_is_plus { x } else { y }
            }
            Err(TriFailure::NoSolution { z2 }) => {
                return Err(TuckError::TrilaterationNoSolution {
                    region: region.id(),
                    t_index: j + 1,
                    centers: format!(
                        "{:?}",
                        centres.map(|c| [round3(c.x), round3(c.y), round3(c.z)])
                    ),
                    radii: format!("{:?}", radii.map(round3)),
                    z2,
                });
            }
            Err(TriFailure::CoincidentCentres) => {
                return Err(TuckError::TrilaterationDegenerate {
                    region: region.id(),
                    t_index: j + 1,
                    reason: "coincident centres",
                });
            }
            Err(TriFailure::CollinearCentres) => {
                return Err(TuckError::TrilaterationDegenerate {
                    region: region.id(),
                    t_index: j + 1,
                    reason: "collinear centres",
                });
            }
        };
        big_t.push(root);
    }
    let folded_of = |v: FinVertex| match v {
        FinVertex::Strip(i) => strip.folded[i],
        FinVertex::T(j) => big_t[j],
    };
    let faces: Vec<FinFace> = triples
        .iter()
        .map(|f| FinFace {
            vertices: *f,
            cp: f.map(cp_of),
            folded: f.map(folded_of),
        })
        .collect();
    let seams = seam_tests(strip, region.line, &chain, &faces, sigma_out);
    let class = classify(&seams);
    let (tip, tip_consistent) =
        tip_fold(strip, region.line, &chain, &faces, &seams, class, sigma_out);
    Ok(Fin {
        region: region.id(),
        line: region.line,
        chain,
        s,
        roots,
        t,
        big_t,
        faces,
        seams,
        class,
        tip,
        tip_consistent,
    })
}

fn round3(x: f64) -> f64 {
    (x * 1e3).round() / 1e3
}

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

fn seam_tests(
    strip: &Strip,
    line: Parity,
    chain: &[usize],
    faces: &[FinFace],
    sigma_out: f64,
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
            // (0, beta(s*)) if sigma_out * normal(S) points towards +(e x s), else
            // (beta(s*), 2 pi). (Testing which wedge the normal *ray* falls in is wrong when S
            // and S* meet at less than 90 deg on that side: the ray then passes S*.)
            let out_dir = unit_normal(&strip.triangle3(tri)) * sigma_out;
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

fn classify(seams: &[Seam]) -> FinClass {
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
fn tip_fold(
    strip: &Strip,
    line: Parity,
    chain: &[usize],
    faces: &[FinFace],
    seams: &[Seam],
    class: FinClass,
    sigma_out: f64,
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
                if sigma_out > 0.0 {
                    Tip::Mountain
                } else {
                    Tip::Valley
                },
                true,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Frame;

    #[test]
    fn extend_outside_the_segment_is_invalid() {
        // p4 off the ray R; p3 chosen so that the line p3 p4 meets R beyond p6.
        let frame = Frame::new(8);
        let d = frame.ray(Parity::Even);
        let m = frame.m(Parity::Even);
        let p4 = d * 45.0 + m * 3.0;
        let beyond = d * 80.0;
        let p3 = p4 + (p4 - beyond) * 0.5;
        let mut cp = vec![DVec2::ZERO; 7];
        cp[1] = frame.ray(Parity::Odd) * 15.0;
        cp[2] = d * 30.0;
        cp[3] = p3;
        cp[4] = p4;
        cp[5] = frame.ray(Parity::Odd) * 70.0;
        cp[6] = d * 60.0;
        let folded = cp.iter().map(|p| p.extend(0.0)).collect();
        let strip = Strip::new(frame, folded, cp.clone());
        let region = Region {
            line: Parity::Even,
            kind: RegionKind::Blank,
            a: 2,
            b: Some(6),
            q: vec![4],
            offsets: vec![3.0],
            polygon: vec![cp[2], cp[4], cp[6], frame.mirror2(Parity::Even, cp[4])],
            area: 1.0,
        };
        let e = build_fin(
            &strip,
            &region,
            &Placement::Extend,
            &[],
            1.0,
            &Tolerances::default(),
        )
        .unwrap_err();
        match e {
            TuckError::InvalidTuck { reason, .. } => {
                assert!(reason.contains("outside p2p6"), "{reason}")
            }
            other => panic!("{other:?}"),
        }
    }
}
