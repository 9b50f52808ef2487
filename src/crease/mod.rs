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
