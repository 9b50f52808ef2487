//! A fin: a closed blank polygon filled with creases and folded (geometry S8).
//!
//! The half polygon on H's side, `c_0 = p_a, c_1..c_m = q_1..q_m, c_{m+1} = p_b`, gets t-points
//! `t_1..t_m` on the symmetry line and the zig-zag triangulation
//! `F_1 = (p_a, q_1, t_1)`, `G_j = (t_j, q_j, c_{j+1})`, `F_{j+1} = (t_j, q_{j+1}, t_{j+1})`; the
//! other half is its mirror image in the line. In 3D both halves coincide (the crease on the
//! line folds to 180 deg) and every `T_j` follows by trilateration.

use super::classify::{classify, seam_tests, tip_fold};
use super::error::TuckError;
pub use super::parts::{FinClass, FinFace, FinVertex, Seam, SeamSide, Tip};
use super::root::Root;
use super::trilateration::{TriFailure, TriRoots, trilaterate};
use crate::geometry::frame::cross2;
use crate::geometry::orientation::Side;
use crate::geometry::{Parity, Region, RegionKind, Strip};
use crate::tolerance::Tolerances;
use glam::{DVec2, DVec3};

/// How the t-points are placed.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// `t_j = p_a + s_j (p_b - p_a)`; empty = the default `s_j = j / (m + 1)`.
    S(Vec<f64>),
    /// `t_j` on the extension of `p_{idx(q_j)-1} q_j` (the paper's Sec. 3.2).
    Extend,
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
    pub roots: Vec<Root>,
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
/// `outside` is `+1` when the front is the outside.
pub fn build_fin(
    strip: &Strip,
    region: &Region,
    placement: &Placement,
    roots: &[Root],
    outside: Side,
    tol: &Tolerances,
) -> Result<Fin, TuckError> {
    if region.kind != RegionKind::Blank {
        return Err(TuckError::NotAClosedBlankPolygon {
            region: region.id(),
            region_kind: region.kind.as_str(),
        });
    }
    let m = region.q.len();
    let roots: Vec<Root> = if roots.is_empty() {
        vec![Root::Plus; m]
    } else {
        roots.to_vec()
    };
    if roots.len() != m {
        return Err(invalid(
            region,
            format!(
                "roots = {}: need m = {m} values of +1 or -1",
                Root::list(&roots)
            ),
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
    let triples = cp_triangulation(
        region,
        &chain,
        &s,
        &cp_of,
        tol.area_rel * scale * scale * 2.0,
    )?;
    let big_t = t_points_3d(strip, region, &chain, &t, &roots, tol)?;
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
    let seams = seam_tests(strip, region.line, &chain, &faces, outside);
    let class = classify(&seams);
    let (tip, tip_consistent) =
        tip_fold(strip, region.line, &chain, &faces, &seams, class, outside);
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

/// The zig-zag triangulation in the crease pattern, counter-clockwise: every face of non-zero
/// area (more than `min_area`, twice the area) and all of one orientation, or the t-points are
/// misplaced.
fn cp_triangulation(
    region: &Region,
    chain: &[usize],
    s: &[f64],
    cp_of: &impl Fn(FinVertex) -> DVec2,
    min_area: f64,
) -> Result<Vec<[FinVertex; 3]>, TuckError> {
    let m = region.q.len();
    let b = region.b.expect("blank regions are closed");
    let mut triples = zigzag(m, |k| FinVertex::Strip(chain[k]));
    let areas: Vec<f64> = triples
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(cp_of);
            cross2(b - a, c - a)
        })
        .collect();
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
    Ok(triples)
}

/// The 3D t-points `T_j` by sequential trilateration (S8): `T_j` keeps its distances in the
/// crease pattern to `T_{j-1}` (`P_a` for the first) and to the chain vertices of its faces;
/// `roots[j]` picks the root on the `+n` side of the symmetry plane (`+1`) or the other.
fn t_points_3d(
    strip: &Strip,
    region: &Region,
    chain: &[usize],
    t: &[DVec2],
    roots: &[Root],
    tol: &Tolerances,
) -> Result<Vec<DVec3>, TuckError> {
    let m = region.q.len();
    let scale = strip.scale();
    let pa = strip.cp[region.a];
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
                if (roots[j] == Root::Plus) == x_is_plus {
                    x
                } else {
                    y
                }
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
    Ok(big_t)
}

fn round3(x: f64) -> f64 {
    (x * 1e3).round() / 1e3
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Frame;
    use Root::{Minus as M, Plus as P};

    /// The strip, its region `id`, the outside sign and the tolerances of a sample.
    fn sample_region(file: &str, id: &str) -> (Strip, Region, Side, Tolerances) {
        let path = format!("{}/samples/{file}", env!("CARGO_MANIFEST_DIR"));
        let design = crate::design::load(std::path::Path::new(&path)).unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let region = model.regions.iter().find(|r| r.id() == id).unwrap().clone();
        (model.strip, region, model.outside, model.tol)
    }

    #[test]
    fn the_zigzag_has_two_m_faces_fanning_between_the_chain_and_the_t_points() {
        let c = FinVertex::Strip;
        let t = FinVertex::T;
        assert_eq!(zigzag(1, c), vec![[c(0), c(1), t(0)], [t(0), c(1), c(2)]]);
        let faces = zigzag(3, c);
        assert_eq!(faces.len(), 6);
        assert_eq!(faces[3], [t(1), c(2), c(3)]);
        assert_eq!(faces[4], [t(1), c(3), t(2)]);
        assert_eq!(faces[5], [t(2), c(3), c(4)]);
    }

    /// The stool's fin, as its design gives it (s = 0.3, 0.7): the t-points lie on p2p8 at
    /// those fractions, every face keeps its crease-pattern edge lengths in 3D (the fin is
    /// paper), and it is a consistent flap or tuck.
    #[test]
    fn fin_faces_are_isometric_and_the_t_points_where_s_puts_them() {
        let (strip, region, sigma, tol) = sample_region("stool.toml", "R:2-8");
        let fin = build_fin(
            &strip,
            &region,
            &Placement::S(vec![0.3, 0.7]),
            &[P, P],
            sigma,
            &tol,
        )
        .unwrap();
        let (pa, pb) = (strip.cp[2], strip.cp[8]);
        for (t, s) in fin.t.iter().zip([0.3, 0.7]) {
            assert!((*t - (pa + (pb - pa) * s)).length() < 1e-12, "{t}");
        }
        assert_eq!(fin.faces.len(), 2 * region.q.len());
        for f in &fin.faces {
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                let flat = (f.cp[a] - f.cp[b]).length();
                let folded = (f.folded[a] - f.folded[b]).length();
                assert!(
                    (flat - folded).abs() < 1e-9 * strip.scale(),
                    "{flat} {folded}"
                );
            }
            let [a, b, c] = f.cp;
            assert!(
                cross2(b - a, c - a) > 0.0,
                "faces are counter-clockwise in the CP"
            );
        }
        assert!(
            matches!(fin.class, FinClass::Flap | FinClass::Tuck),
            "{:?}",
            fin.class
        );
        assert!(fin.tip_consistent);
    }

    /// The two roots of a t-point are mirror images in the plane through its three centres:
    /// both keep the distances, and they differ.
    #[test]
    fn the_other_root_keeps_the_distances_and_moves_the_point() {
        let (strip, region, sigma, tol) = sample_region("stool.toml", "R:2-8");
        let place = Placement::S(vec![0.3, 0.7]);
        let plus = build_fin(&strip, &region, &place, &[P, P], sigma, &tol).unwrap();
        let minus = build_fin(&strip, &region, &place, &[M, P], sigma, &tol).unwrap();
        let first = |f: &Fin| f.big_t[0];
        assert!((first(&plus) - first(&minus)).length() > 1.0);
        for fin in [&plus, &minus] {
            let d = (fin.big_t[0] - strip.folded[2]).length();
            assert!((d - (fin.t[0] - strip.cp[2]).length()).abs() < 1e-9);
        }
    }

    #[test]
    fn the_default_t_points_divide_the_segment_evenly() {
        let (strip, region, _, _) = sample_region("stool.toml", "R:2-8");
        let m = region.q.len();
        let s = t_parameters(&strip, &region, &Placement::S(Vec::new())).unwrap();
        let even: Vec<f64> = (1..=m).map(|j| j as f64 / (m + 1) as f64).collect();
        assert_eq!(s, even);
    }

    /// Each misuse is refused with its reason: roots of the wrong count or value, s of the
    /// wrong count, out of order or outside [0, 1], t-points at an end (a face of no area).
    #[test]
    fn bad_roots_and_t_points_are_refused_with_the_reason() {
        let (strip, region, sigma, tol) = sample_region("stool.toml", "R:2-8");
        let fin = |s: Vec<f64>, roots: &[Root]| match build_fin(
            &strip,
            &region,
            &Placement::S(s),
            roots,
            sigma,
            &tol,
        ) {
            Err(TuckError::InvalidTuck { reason, .. }) => reason,
            other => panic!("{other:?}"),
        };
        assert!(fin(vec![0.3, 0.7], &[P]).contains("need m = 2 values"));
        assert!(fin(vec![0.3], &[P, P]).contains("s has 1 values"));
        assert!(fin(vec![0.7, 0.3], &[P, P]).contains("non-decreasing"));
        assert!(fin(vec![0.3, 1.2], &[P, P]).contains("non-decreasing values in [0, 1]"));
        assert!(fin(vec![0.0, 0.7], &[P, P]).contains("zero area"));
    }

    #[test]
    fn only_closed_blank_regions_get_fins() {
        let (strip, mut region, sigma, tol) = sample_region("stool.toml", "R:2-8");
        region.kind = RegionKind::Overlap;
        let e = build_fin(&strip, &region, &Placement::S(Vec::new()), &[], sigma, &tol);
        assert!(
            matches!(e, Err(TuckError::NotAClosedBlankPolygon { .. })),
            "{e:?}"
        );
    }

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
            Side::Front,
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
