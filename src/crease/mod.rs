//! The full crease pattern (geometry S9, S10): the 2N copies of the strip as one mesh with
//! merged vertices, every edge classified (M / V / F, boundary, blank edge), the 3D folded
//! mesh, the CP face-overlap check and the outside orientation.
//!
//! The tucking stage adds its fin faces to the same [`MeshBuilder`] before `finish`.

pub mod mesh;
pub mod orientation;
pub mod overlap;

pub use mesh::{Crease, CreaseKind, CreasePattern, EdgeContext, Face, FaceOrigin, MeshBuilder};
pub use orientation::{Side, outside_side};
pub use overlap::{FaceOverlap, face_overlaps};

use crate::geometry::frame::ccw_triangle;
use crate::geometry::{GeometryError, Region, RegionKind, Strip};
use crate::tolerance::Tolerances;

/// A builder pre-filled with the 2N copies of every strip triangle (S9): copy `(k, m)` is
/// `Rot(2 k theta) o M_B^m` in the CP and `Rz(2 k theta) o M_odd^m` in 3D; mirrored copies
/// take the reversed vertex order so every face stays counter-clockwise in the CP.
pub fn surface_builder(strip: &Strip, tol: &Tolerances) -> Result<MeshBuilder, GeometryError> {
    let frame = strip.frame();
    let mut builder = MeshBuilder::new(strip.scale(), tol);
    for copy in 0..frame.order() {
        for mirrored in [false, true] {
            for i in 2..=strip.last() {
                let mut idx = ccw_triangle(i);
                if mirrored {
                    idx.reverse();
                }
                let cp = idx.map(|j| frame.copy2(copy, mirrored, strip.cp[j]));
                let folded = idx.map(|j| frame.copy3(copy, mirrored, strip.folded[j]));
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

/// The full crease pattern of the untucked surface (`flat` in radians).
pub fn build_surface(
    strip: &Strip,
    regions: &[Region],
    tol: &Tolerances,
    flat: f64,
) -> Result<CreasePattern, GeometryError> {
    surface_builder(strip, tol)?.finish(&edge_context(strip, regions), flat)
}

/// The faces of wedge 0 (copy `k = 0`, both halves): the probes of the overlap test.
pub fn wedge0_faces(pattern: &CreasePattern) -> Vec<usize> {
    pattern
        .faces
        .iter()
        .enumerate()
        .filter(|(_, f)| matches!(f.origin, FaceOrigin::Surface { copy: 0, .. }))
        .map(|(i, _)| i)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Edit, EditMode, ForwardSpec, apply_edit, find_regions, forward};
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
        let p = build_surface(strip, &regions, &tol, 1f64.to_radians()).unwrap();
        (regions, p)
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
