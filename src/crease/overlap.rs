//! The definitive "crease lines intersect" check of S7: a 2D separating-axis overlap test of
//! CP faces.

use super::mesh::CreasePattern;
use crate::geometry::triangle::triangles_overlap;
use glam::DVec2;

/// A pair of CP faces whose interiors overlap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FaceOverlap {
    /// A face of wedge 0 (a probe face).
    pub probe: usize,
    /// The other face.
    pub other: usize,
}

fn bbox(t: &[DVec2; 3]) -> (DVec2, DVec2) {
    (t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2]))
}

fn boxes_meet(a: (DVec2, DVec2), b: (DVec2, DVec2), eps: f64) -> bool {
    a.0.x < b.1.x - eps && b.0.x < a.1.x - eps && a.0.y < b.1.y - eps && b.0.y < a.1.y - eps
}

/// Every overlapping pair `(probe, other)` with `probe` among `probes` (by the D_N symmetry of
/// the crease pattern, the faces of wedge 0 against all faces cover every pair). `eps` is the
/// absolute overlap tolerance (mm).
pub fn face_overlaps(pattern: &CreasePattern, probes: &[usize], eps: f64) -> Vec<FaceOverlap> {
    if probes.is_empty() {
        return vec![];
    }
    let boxes: Vec<(DVec2, DVec2)> = (0..pattern.faces.len())
        .map(|f| bbox(&pattern.face2(f)))
        .collect();
    let region = probes
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &f| {
            (lo.min(boxes[f].0), hi.max(boxes[f].1))
        });
    let near: Vec<usize> = (0..pattern.faces.len())
        .filter(|&f| boxes_meet(boxes[f], region, -eps))
        .collect();
    let index = crate::spatial::BoxIndex::new(
        near.iter()
            .map(|&f| (boxes[f].0.to_array(), boxes[f].1.to_array())),
    );
    let mut hits = Vec::new();
    for &p in probes {
        let tp = pattern.face2(p);
        // Boxes overlapping by more than eps meet the probe's box; `near` is in face order.
        let grow = DVec2::splat((-eps).max(0.0));
        let meeting = index.meeting(
            (boxes[p].0 - grow).to_array(),
            (boxes[p].1 + grow).to_array(),
        );
        for o in meeting.into_iter().map(|k| near[k]) {
            if o == p || !boxes_meet(boxes[p], boxes[o], eps) {
                continue;
            }
            if triangles_overlap(&tp, &pattern.face2(o), eps) {
                hits.push(FaceOverlap { probe: p, other: o });
            }
        }
    }
    hits
}
