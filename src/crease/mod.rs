//! The full crease pattern (geometry S9, S10): the 2N copies of the strip as one mesh with
//! merged vertices, every edge classified (M / V / F, boundary, blank edge), the 3D folded
//! mesh, the CP face-overlap check and the outside orientation.
//!
//! The tucking stage adds its fin faces to the same [`MeshBuilder`] before `finish`.

pub mod crossings;
pub mod mesh;
pub mod overlap;

pub use crate::geometry::orientation::Side;
pub use crossings::{Crossing, CrossingFace};
pub use mesh::{
    Crease, CreaseKind, CreasePattern, EdgeContext, Face, FaceOrigin, MeshBuilder, T_POINT,
};
pub use overlap::{FaceOverlap, face_overlaps};

use crate::geometry::angles::angle_at;
use crate::geometry::frame::{ccw_triangle, rotate_z};
use crate::geometry::{GeometryError, Region, RegionKind, Strip};
use crate::tolerance::Tolerances;
use crate::tuck::{Fin, FinClass, FinVertex, SeamSide};
use glam::{DVec2, DVec3};

/// A builder pre-filled with the 2N copies of every strip triangle (S9): copy `(k, m)` is
/// `Rot(2 k theta) o M_B^m` in the CP and `Rz(2 k theta) o M_odd^m` in 3D; mirrored copies
/// take the reversed vertex order so every face stays counter-clockwise in the CP.
pub fn surface_builder(strip: &Strip, tol: &Tolerances) -> Result<MeshBuilder, GeometryError> {
    let frame = strip.frame();
    let mut builder = MeshBuilder::new(strip.scale(), tol);
    for copy in 0..frame.order() {
        for mirrored in [false, true] {
            let turn = frame.copy(copy, mirrored);
            for i in 2..=strip.last() {
                let mut idx = ccw_triangle(i);
                if mirrored {
                    idx.reverse();
                }
                let cp = idx.map(|j| turn.map2(strip.cp[j]));
                let folded = idx.map(|j| turn.map3(strip.folded[j]));
                builder.add_face(
                    cp,
                    folded,
                    idx,
                    FaceOrigin::Surface {
                        triangle: i,
                        copy,
                        mirrored,
                    },
                )?;
            }
        }
    }
    Ok(builder)
}

/// The edge context of a strip and its regions: open blank chains are cut with the outline.
pub fn edge_context(strip: &Strip, regions: &[Region]) -> EdgeContext {
    let mut context = EdgeContext {
        last: strip.last(),
        ..EdgeContext::default()
    };
    for region in regions.iter().filter(|r| r.kind == RegionKind::OpenBlank) {
        let mut chain = vec![region.a];
        chain.extend(&region.q);
        for pair in chain.windows(2) {
            context
                .open_chain_edges
                .insert((pair[0].min(pair[1]), pair[0].max(pair[1])));
        }
    }
    context
}

/// The faces of wedge 0 (copy `k = 0`, both halves, fins included): the probes of the overlap
/// test.
pub fn wedge0_faces(pattern: &CreasePattern) -> Vec<usize> {
    pattern
        .faces
        .iter()
        .enumerate()
        .filter(|(_, f)| f.origin.in_wedge0())
        .map(|(i, _)| i)
        .collect()
}

/// Add the 2 halves x N rotations of a fin to the mesh (S9).
pub fn add_fin(
    builder: &mut MeshBuilder,
    strip: &Strip,
    index: usize,
    fin: &Fin,
) -> Result<(), GeometryError> {
    let frame = strip.frame();
    for copy in 0..frame.order() {
        let angle = 2.0 * copy as f64 * frame.theta();
        let rot = DVec2::from_angle(angle);
        for (face, f) in fin.faces.iter().enumerate() {
            let strip_idx = f.vertices.map(|v| match v {
                FinVertex::Strip(i) => i,
                FinVertex::T(_) => T_POINT,
            });
            let folded = f.folded.map(|x| rotate_z(x, angle));
            for mirrored in [false, true] {
                let (mut cp, mut folded, mut strip_idx) = (f.cp, folded, strip_idx);
                // The mirrored half: CP mirrored in the line, the same 3D points, reversed
                // order.
                if mirrored {
                    cp = cp.map(|p| frame.mirror2(fin.line, p));
                    cp.reverse();
                    folded.reverse();
                    strip_idx.reverse();
                }
                let origin = FaceOrigin::Fin {
                    fin: index,
                    face,
                    copy,
                    mirrored,
                };
                builder.add_face(cp.map(|p| rot.rotate(p)), folded, strip_idx, origin)?;
            }
        }
    }
    Ok(())
}

/// The folds that the dihedral cannot give (S10): the tip crease on the symmetry line (the two
/// halves coincide) takes the fin's stacking-rule value, and a seam crease whose fin face lies in
/// the plane of its surface face (wedge test `on`) is told apart by `on_seam_fold`.
/// `outside > 0`: the front is the outside; `flat` (radians) is the almost-flat threshold.
pub fn apply_fin_folds(pattern: &mut CreasePattern, fins: &[&Fin], outside: Side, flat: f64) {
    let faces = &pattern.faces;
    let folded = &pattern.folded;
    for c in pattern.creases.iter_mut() {
        if c.faces[0] == c.faces[1] {
            continue;
        }
        let (a, b) = (faces[c.faces[0]], faces[c.faces[1]]);
        let tip = FaceOrigin::tip_between(a.origin, b.origin);
        let fold = match (a.origin, b.origin) {
            _ if tip.is_some() => tip.map(|fin| fins[fin].tip.fold()),
            (FaceOrigin::Surface { .. }, FaceOrigin::Fin { fin, .. }) => {
                on_seam_fold(folded, &a, &b, c.v, fins[fin], outside)
            }
            (FaceOrigin::Fin { fin, .. }, FaceOrigin::Surface { .. }) => {
                on_seam_fold(folded, &b, &a, c.v, fins[fin], outside)
            }
            _ => None,
        };
        if let Some(fold) = fold {
            c.fold = fold;
            c.kind = CreaseKind::of_fold(fold, flat);
        }
    }
}

/// The fold of a seam crease `v` between `surface` and `fin_face` whose seam is `on` (S10), or
/// `None` when the seam is not `on` (its dihedral stands). The two faces share a plane, and the
/// third vertices say how, per crease: on the same side of the crease line the fin face is
/// folded back onto the surface face (+-180, valley when it lies against the front side of the
/// surface), on opposite sides it continues the surface flat (fold 0). In the Sec. 3.2 case the
/// seam p3p5 is folded back while its mirrored crease p3'p5' is flat.
fn on_seam_fold(
    folded: &[DVec3],
    surface: &Face,
    fin_face: &Face,
    v: [usize; 2],
    fin: &Fin,
    outside: Side,
) -> Option<f64> {
    let strip_of = |m: usize| {
        surface
            .v
            .iter()
            .position(|&x| x == m)
            .map(|k| surface.strip[k])
    };
    let (u, w) = (strip_of(v[0])?, strip_of(v[1])?);
    let seam = fin
        .seams
        .iter()
        .find(|s| (s.from, s.to) == (u, w) || (s.from, s.to) == (w, u))?;
    if seam.side != SeamSide::On {
        return None;
    }
    let third = |face: &Face| face.v.into_iter().find(|x| !v.contains(x));
    let (opp, apex) = (third(surface)?, third(fin_face)?);
    let (a, b) = (folded[v[0]], folded[v[1]]);
    let e = (b - a).normalize_or_zero();
    let perp = |x: DVec3| {
        let r = x - a;
        r - e * r.dot(e)
    };
    if perp(folded[apex]).dot(perp(folded[opp])) < 0.0 {
        return Some(0.0);
    }
    let against_outside = fin.class != FinClass::Tuck;
    let against_front = against_outside == (outside == Side::Front);
    Some(if against_front {
        std::f64::consts::PI
    } else {
        -std::f64::consts::PI
    })
}

/// Angle sums (CP, 3D; radians) at every interior vertex of the mesh: a vertex none of whose
/// edges is a boundary or blank edge.
pub fn interior_vertex_sums(pattern: &CreasePattern) -> Vec<(usize, f64, f64)> {
    let nv = pattern.cp.len();
    let mut open = vec![false; nv];
    for c in &pattern.creases {
        if c.faces[0] == c.faces[1] {
            open[c.v[0]] = true;
            open[c.v[1]] = true;
        }
    }
    let mut cp_sum = vec![0.0; nv];
    let mut sum3 = vec![0.0; nv];
    for f in 0..pattern.faces.len() {
        let v = pattern.faces[f].v;
        let t2 = pattern.face2(f).map(|p| p.extend(0.0));
        let t3 = pattern.face3(f);
        for k in 0..3 {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            cp_sum[v[k]] += angle_at(t2[k], t2[i], t2[j]);
            sum3[v[k]] += angle_at(t3[k], t3[i], t3[j]);
        }
    }
    (0..nv)
        .filter(|&v| !open[v])
        .map(|v| (v, cp_sum[v], sum3[v]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Edit, EditMode, ForwardSpec, apply_edit, find_regions, forward};
    use crate::tuck::Root::Plus as P;
    use std::collections::BTreeMap;

    fn dome(order: usize) -> Strip {
        let spec = ForwardSpec {
            order,
            phi: 125f64.to_radians(),
            radii: vec![40.0, 36.0, 81.8, 61.4, 121.6, 105.9, 142.6, 130.0, 179.5],
            branch: vec![1, 1, 1, 1, 1, -1, 1, -1],
            free_angles: BTreeMap::new(),
        };
        forward(&spec, &Tolerances::default()).unwrap()
    }

    fn pattern(strip: &Strip) -> (Vec<Region>, CreasePattern) {
        let tol = Tolerances::default();
        let regions = find_regions(strip, &tol);
        let p = surface_builder(strip, &tol)
            .and_then(|b| b.finish(&edge_context(strip, &regions), 1f64.to_radians()))
            .unwrap();
        (regions, p)
    }

    /// The issue-15 design: P5 and P7 moved onto the midpoints of P4P4' and P6P6', so the
    /// `extend` fin of B:3-9 lies in the surface at its seams p3p5 and p5p7.
    fn on_surface_pattern() -> (Fin, CreasePattern) {
        let tol = Tolerances::default();
        let spec = ForwardSpec {
            order: 8,
            phi: 90f64.to_radians(),
            radii: vec![
                40.0,
                43.29568801169576,
                80.0,
                88.0,
                120.0,
                128.0,
                160.0,
                168.0,
                200.0,
                208.0,
                240.0,
                248.0,
            ],
            branch: vec![1, 1, 1, -1, 1, 1, 1, 1, 1, 1, 1],
            free_angles: BTreeMap::from([(3, 165f64.to_radians())]),
        };
        let strip = crate::test_support::edited_strip(
            &spec,
            &[
                (5, 2.5773098927080706, 42.80711473501805),
                (7, -59.630033826738284, 9.778527655560376),
            ],
            &tol,
        );
        let regions = find_regions(&strip, &tol);
        assert_eq!(regions.len(), 1);
        let outside = crate::geometry::orientation::outside(&strip);
        let fin = crate::tuck::build_fin(
            &strip,
            &regions[0],
            &crate::tuck::Placement::Extend,
            &[P, P],
            outside,
            &tol,
        )
        .unwrap();
        let sides: Vec<SeamSide> = fin.seams.iter().map(|s| s.side).collect();
        assert_eq!(sides, [SeamSide::On, SeamSide::On, SeamSide::Outside]);
        let mut builder = surface_builder(&strip, &tol).unwrap();
        add_fin(&mut builder, &strip, 0, &fin).unwrap();
        let flat = 1f64.to_radians();
        let mut p = builder
            .finish(&edge_context(&strip, &regions), flat)
            .unwrap();
        apply_fin_folds(&mut p, &[&fin], outside, flat);
        (fin, p)
    }

    /// The creases of wedge 0 between a fin face and a surface face on the strip edge `(u, w)`,
    /// as (fin face mirrored, fold).
    fn seam_creases(p: &CreasePattern, u: usize, w: usize) -> Vec<(bool, f64)> {
        let mut out = Vec::new();
        for c in &p.creases {
            let [a, b] = c.faces.map(|f| p.faces[f]);
            let (fin, surface) = match (a.origin, b.origin) {
                (FaceOrigin::Fin { .. }, FaceOrigin::Surface { .. }) => (a, b),
                (FaceOrigin::Surface { .. }, FaceOrigin::Fin { .. }) => (b, a),
                _ => continue,
            };
            let FaceOrigin::Fin {
                copy: 0, mirrored, ..
            } = fin.origin
            else {
                continue;
            };
            let strip: Vec<usize> =
                c.v.iter()
                    .map(|m| surface.strip[surface.v.iter().position(|x| x == m).unwrap()])
                    .collect();
            if strip == [u, w] || strip == [w, u] {
                out.push((mirrored, c.fold));
            }
        }
        out.sort_by_key(|x| x.0);
        out
    }

    #[test]
    fn an_on_seam_is_folded_back_on_its_side_and_flat_on_the_mirrored_side() {
        let (fin, p) = on_surface_pattern();
        assert_eq!(fin.class, FinClass::Flap);
        for (u, w) in [(3, 5), (5, 7)] {
            let creases = seam_creases(&p, u, w);
            assert_eq!(creases.len(), 2, "p{u}p{w} and its mirror");
            // p_u p_w: the fin face lies folded back onto the front (outside) of T_w.
            assert_eq!(creases[0], (false, std::f64::consts::PI), "p{u}p{w}");
            // p_u' p_w': the mirrored fin face continues the mirrored surface face flat.
            assert_eq!(creases[1], (true, 0.0), "p{u}'p{w}'");
        }
        // An `outside` seam keeps its dihedral on both sides.
        for (_, fold) in seam_creases(&p, 7, 9) {
            assert!(fold.abs() > 1e-3 && fold.abs() < std::f64::consts::PI - 1e-3);
        }
        // The counts of the issue: the 16 mirrored seam creases are flat, not valleys.
        assert_eq!(p.count(CreaseKind::Flat), 72);
        assert_eq!(p.count(CreaseKind::Mountain), 152);
        assert_eq!(p.count(CreaseKind::Valley), 128);
    }

    #[test]
    fn a_developable_sheet_is_one_disc_for_n_3_to_24() {
        for order in [3, 8, 24] {
            let spec = ForwardSpec {
                order,
                phi: 120f64.to_radians(),
                radii: vec![40.0, 45.0, 60.0, 70.0, 80.0, 95.0],
                branch: vec![],
                free_angles: BTreeMap::new(),
            };
            let strip = forward(&spec, &Tolerances::default()).unwrap();
            let (_, p) = pattern(&strip);
            let n = strip.last();
            assert_eq!(p.faces.len(), 2 * order * (n - 1));
            // Euler characteristic of a disc.
            let chi = p.cp.len() as i64 - p.creases.len() as i64 + p.faces.len() as i64;
            assert_eq!(chi, 1, "N = {order}");
            assert_eq!(p.count(CreaseKind::Boundary), 2 * order);
            assert_eq!(p.count(CreaseKind::BlankEdge), 0);
            let creases = p.count(CreaseKind::Mountain)
                + p.count(CreaseKind::Valley)
                + p.count(CreaseKind::Flat);
            assert_eq!(creases + 2 * order, p.creases.len());
        }
    }

    #[test]
    fn an_interior_kite_is_a_hole_with_blank_edges() {
        let tol = Tolerances::default();
        let edit = Edit {
            vertex: 4,
            du: -6.0,
            dv: 0.0,
            mode: EditMode::Propagate,
        };
        let (strip, _) = apply_edit(&dome(8), &edit, &tol).unwrap();
        let (regions, p) = pattern(&strip);
        assert_eq!(regions.len(), 1);
        let chi = p.cp.len() as i64 - p.creases.len() as i64 + p.faces.len() as i64;
        assert_eq!(chi, 1 - 8, "one hole per pair of neighbouring wedges");
        assert_eq!(p.count(CreaseKind::BlankEdge), 4 * 8);
        assert!(face_overlaps(&p, &wedge0_faces(&p), 1e-9 * strip.scale()).is_empty());
    }

    #[test]
    fn an_open_blank_is_cut_with_the_outline() {
        let tol = Tolerances::default();
        let strip0 = dome(8);
        let n = strip0.last();
        let edit = Edit {
            vertex: n,
            du: -4.0,
            dv: 0.0,
            mode: EditMode::Propagate,
        };
        let (strip, _) = apply_edit(&strip0, &edit, &tol).unwrap();
        let (regions, p) = pattern(&strip);
        assert_eq!(regions.len(), 1);
        assert_eq!(regions[0].kind, RegionKind::OpenBlank);
        assert_eq!(regions[0].id(), format!("B:{}-end", n - 2));
        // Outline p_{n-1} p_n plus the cut chain edge p_{n-2} p_n, in each of the 2N halves.
        assert_eq!(p.count(CreaseKind::Boundary), 4 * 8);
        assert_eq!(p.count(CreaseKind::BlankEdge), 0);
    }

    #[test]
    fn an_overlap_is_found_by_the_face_test() {
        let tol = Tolerances::default();
        let edit = Edit {
            vertex: 5,
            du: 0.0,
            dv: -6.0,
            mode: EditMode::Propagate,
        };
        let (strip, _) = apply_edit(&dome(8), &edit, &tol).unwrap();
        let (regions, p) = pattern(&strip);
        assert_eq!(regions[0].kind, RegionKind::Overlap);
        assert!(!face_overlaps(&p, &wedge0_faces(&p), 1e-9 * strip.scale()).is_empty());
    }
}
