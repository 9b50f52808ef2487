//! Assembly of the full crease pattern as a mesh with merged vertices (geometry S9), with every
//! edge classified and every crease given its fold angle and kind (S10).

use crate::geometry::GeometryError;
use crate::geometry::fold::fold_angle;
use crate::tolerance::Tolerances;
pub use crate::tuck::FaceOrigin;
use glam::{DVec2, DVec3};
use rustc_hash::FxHashMap;
use serde::Serialize;
use std::collections::BTreeSet;

/// The `strip` entry of a fin's t-point (t-points are not strip vertices).
pub const T_POINT: usize = usize::MAX;

/// A face: three mesh vertices in CP-ccw order, and the strip indices they come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    /// Mesh vertex ids, counter-clockwise in the CP.
    pub v: [usize; 3],
    /// The strip index (`i` of `p_i`) of each vertex; [`T_POINT`] for a fin's t-points.
    pub strip: [usize; 3],
    /// Where it comes from.
    pub origin: FaceOrigin,
}

/// The kind of an edge of the crease pattern (S9, S10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum CreaseKind {
    /// Mountain (red): fold angle below `-flat_deg`.
    #[serde(rename = "M")]
    Mountain,
    /// Valley (blue): fold angle above `flat_deg`.
    #[serde(rename = "V")]
    Valley,
    /// Almost flat (green): `|fold| < flat_deg`; keeps its true signed angle.
    #[serde(rename = "F")]
    Flat,
    /// Paper outline (cut).
    #[serde(rename = "boundary")]
    Boundary,
    /// A chain edge next to an untucked closed blank space or an overlap.
    #[serde(rename = "blank_edge")]
    BlankEdge,
}

/// How people see a crease kind, wherever it is shown: the report, the OBJ groups, the
/// pictures, the guide and the studio page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KindStyle {
    /// What the report and the JSON call it (`M`, `boundary`).
    pub label: &'static str,
    /// Its name in words (`mountain`, `blank_edge`).
    pub name: &'static str,
    /// The colour it is drawn in (red M, blue V, green F, near-black outline, orange blank
    /// edge), sRGB.
    pub colour: [u8; 3],
}

impl CreaseKind {
    /// Its style: the one table of letters, names and colours.
    pub fn style(self) -> KindStyle {
        let (label, name, colour) = match self {
            CreaseKind::Mountain => ("M", "mountain", [214, 39, 40]),
            CreaseKind::Valley => ("V", "valley", [31, 95, 214]),
            CreaseKind::Flat => ("F", "flat", [44, 160, 44]),
            CreaseKind::Boundary => ("boundary", "boundary", [20, 20, 20]),
            CreaseKind::BlankEdge => ("blank_edge", "blank_edge", [255, 127, 14]),
        };
        KindStyle {
            label,
            name,
            colour,
        }
    }

    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        self.style().label
    }

    /// Every kind, in report order.
    pub const ALL: [CreaseKind; 5] = [
        CreaseKind::Mountain,
        CreaseKind::Valley,
        CreaseKind::Flat,
        CreaseKind::Boundary,
        CreaseKind::BlankEdge,
    ];

    /// The kind of a crease with signed fold angle `fold` (radians).
    pub fn of_fold(fold: f64, flat: f64) -> CreaseKind {
        if fold.abs() < flat {
            CreaseKind::Flat
        } else if fold > 0.0 {
            CreaseKind::Valley
        } else {
            CreaseKind::Mountain
        }
    }
}

/// One edge of the crease pattern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crease {
    /// Mesh vertex ids (start, end): for a crease, the start-to-end direction is counter-clockwise
    /// in `faces[0]`.
    pub v: [usize; 2],
    /// What it is.
    pub kind: CreaseKind,
    /// Signed fold angle in radians (valley > 0); 0 for boundary and blank edges.
    pub fold: f64,
    /// The faces on it: `[f1, f2]` for a crease, `[f, f]` for a one-face edge.
    pub faces: [usize; 2],
}

/// The full crease pattern: CP and 3D mesh with merged vertices, faces and classified edges.
#[derive(Debug, Clone, PartialEq)]
pub struct CreasePattern {
    /// CP position of every mesh vertex (mm).
    pub cp: Vec<DVec2>,
    /// Folded 3D position of every mesh vertex (mm).
    pub folded: Vec<DVec3>,
    /// Faces, CP-ccw.
    pub faces: Vec<Face>,
    /// Every edge, sorted by vertex ids.
    pub creases: Vec<Crease>,
}

impl CreasePattern {
    /// Number of edges of each kind.
    pub fn count(&self, kind: CreaseKind) -> usize {
        self.creases.iter().filter(|c| c.kind == kind).count()
    }

    /// The 3D points of a face, in CP-ccw order.
    pub fn face3(&self, f: usize) -> [DVec3; 3] {
        self.faces[f].v.map(|v| self.folded[v])
    }

    /// The CP points of a face, counter-clockwise.
    pub fn face2(&self, f: usize) -> [DVec2; 3] {
        self.faces[f].v.map(|v| self.cp[v])
    }

    /// Bounding box of the CP (min, max).
    pub fn bbox_cp(&self) -> (DVec2, DVec2) {
        self.cp
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            })
    }

    /// Bounding box of the folded shape (min, max).
    pub fn bbox_3d(&self) -> (DVec3, DVec3) {
        self.folded
            .iter()
            .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            })
    }
}

/// What the edge classifier needs to know about one-face edges.
#[derive(Debug, Clone, Default)]
pub struct EdgeContext {
    /// `n`, the last strip index: edges `p_{n-1} p_n` are the paper outline.
    pub last: usize,
    /// Chain edges (strip index pairs, smaller first) of open blank regions: they are cut away
    /// with the paper edge, so they are `boundary`.
    pub open_chain_edges: BTreeSet<(usize, usize)>,
}

/// Builds a [`CreasePattern`] face by face, merging CP vertices closer than `merge_rel L`.
#[derive(Debug)]
pub struct MeshBuilder {
    merge: f64,
    consistency: f64,
    cp: Vec<DVec2>,
    folded: Vec<DVec3>,
    /// Vertex ids by grid cell, cells [`CELL_PER_MERGE`] merge distances wide.
    grid: FxHashMap<(i64, i64), Vec<usize>>,
    faces: Vec<Face>,
}

/// The vertex grid's cell, in merge distances: wide enough that a vertex's merge disk almost
/// always lies in its own cell (one lookup, not nine), far below any edge of a pattern.
const CELL_PER_MERGE: f64 = 64.0;

/// `(smaller id, larger id, face, local edge index)` for every face edge, sorted: the faces of
/// one edge become neighbours, in a deterministic order. A counting sort on the smaller id
/// (`vertices` of them), then a sort of each vertex's few edges: the order of a full sort.
fn sorted_edges(faces: &[Face], vertices: usize) -> Vec<(usize, usize, usize, usize)> {
    let ends = |face: &Face, e: usize| {
        let (a, b) = (face.v[e], face.v[(e + 1) % 3]);
        (a.min(b), a.max(b))
    };
    let mut start = vec![0usize; vertices + 1];
    for face in faces {
        for e in 0..3 {
            start[ends(face, e).0 + 1] += 1;
        }
    }
    for v in 0..vertices {
        start[v + 1] += start[v];
    }
    let mut next = start.clone();
    let mut half = vec![(0, 0, 0, 0); faces.len() * 3];
    for (f, face) in faces.iter().enumerate() {
        for e in 0..3 {
            let (lo, hi) = ends(face, e);
            half[next[lo]] = (lo, hi, f, e);
            next[lo] += 1;
        }
    }
    for v in 0..vertices {
        half[start[v]..start[v + 1]].sort_unstable();
    }
    half
}

impl MeshBuilder {
    /// A builder for a model of scale `L`.
    pub fn new(scale: f64, tol: &Tolerances) -> MeshBuilder {
        let merge = (tol.merge_rel * scale).max(f64::MIN_POSITIVE);
        MeshBuilder {
            merge,
            consistency: 1e-7 * scale,
            cp: Vec::new(),
            folded: Vec::new(),
            grid: FxHashMap::default(),
            faces: Vec::new(),
        }
    }

    fn cell(&self, p: DVec2) -> (i64, i64) {
        let side = CELL_PER_MERGE * self.merge;
        ((p.x / side).floor() as i64, (p.y / side).floor() as i64)
    }

    /// The vertex within the merge distance of `p` with the smallest id (the first added), or
    /// a new one; a merged vertex must fold to within the consistency distance of `x`.
    fn vertex(&mut self, p: DVec2, x: DVec3) -> Result<usize, GeometryError> {
        let reach = DVec2::splat(self.merge);
        let (lo, hi) = (self.cell(p - reach), self.cell(p + reach));
        let mut found: Option<usize> = None;
        for cx in lo.0..=hi.0 {
            for cy in lo.1..=hi.1 {
                let near = self.grid.get(&(cx, cy)).into_iter().flatten();
                for &id in near {
                    if (self.cp[id] - p).length() <= self.merge && found.is_none_or(|f| id < f) {
                        found = Some(id);
                    }
                }
            }
        }
        if let Some(id) = found {
            let distance = (self.folded[id] - x).length();
            if distance > self.consistency {
                return Err(GeometryError::InconsistentVertexMerge {
                    x: p.x,
                    y: p.y,
                    distance,
                });
            }
            return Ok(id);
        }
        let id = self.cp.len();
        self.cp.push(p);
        self.folded.push(x);
        self.grid.entry(self.cell(p)).or_default().push(id);
        Ok(id)
    }

    /// Add a face given in CP-ccw order.
    pub fn add_face(
        &mut self,
        cp: [DVec2; 3],
        folded: [DVec3; 3],
        strip: [usize; 3],
        origin: FaceOrigin,
    ) -> Result<usize, GeometryError> {
        let mut v = [0; 3];
        for j in 0..3 {
            v[j] = self.vertex(cp[j], folded[j])?;
        }
        self.faces.push(Face { v, strip, origin });
        Ok(self.faces.len() - 1)
    }

    /// Classify every edge and compute fold angles (`flat` in radians).
    pub fn finish(self, context: &EdgeContext, flat: f64) -> Result<CreasePattern, GeometryError> {
        let half = sorted_edges(&self.faces, self.cp.len());
        let mut creases = Vec::new();
        let mut i = 0;
        while i < half.len() {
            let mut j = i;
            while j < half.len() && half[j].0 == half[i].0 && half[j].1 == half[i].1 {
                j += 1;
            }
            let group = &half[i..j];
            let (lo, hi) = (group[0].0, group[0].1);
            match group.len() {
                1 => {
                    let (_, _, f, e) = group[0];
                    let face = &self.faces[f];
                    let s = (face.strip[e], face.strip[(e + 1) % 3]);
                    let s = (s.0.min(s.1), s.0.max(s.1));
                    let kind = if s == (context.last - 1, context.last)
                        || context.open_chain_edges.contains(&s)
                    {
                        CreaseKind::Boundary
                    } else {
                        CreaseKind::BlankEdge
                    };
                    creases.push(Crease {
                        v: [face.v[e], face.v[(e + 1) % 3]],
                        kind,
                        fold: 0.0,
                        faces: [f, f],
                    });
                }
                2 => {
                    let (_, _, f1, e1) = group[0];
                    let (_, _, f2, e2) = group[1];
                    let u = self.faces[f1].v[e1];
                    let w = self.faces[f1].v[(e1 + 1) % 3];
                    let c = self.faces[f1].v[(e1 + 2) % 3];
                    let d = self.faces[f2].v[(e2 + 2) % 3];
                    let fold = fold_angle(
                        self.folded[u],
                        self.folded[w],
                        self.folded[c],
                        self.folded[d],
                    );
                    let kind = CreaseKind::of_fold(fold, flat);
                    creases.push(Crease {
                        v: [u, w],
                        kind,
                        fold,
                        faces: [f1, f2],
                    });
                }
                count => {
                    return Err(GeometryError::NonManifoldEdge {
                        x1: self.cp[lo].x,
                        y1: self.cp[lo].y,
                        x2: self.cp[hi].x,
                        y2: self.cp[hi].y,
                        faces: count,
                    });
                }
            }
            i = j;
        }
        Ok(CreasePattern {
            cp: self.cp,
            folded: self.folded,
            faces: self.faces,
            creases,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vertices merge within the merge distance wherever the grid's cells fall, and a point near
    /// two kept vertices takes the first added; a merge that folds apart is refused.
    #[test]
    fn vertices_merge_within_the_merge_distance_across_cells() {
        let mut b = MeshBuilder::new(1000.0, &Tolerances::default());
        let m = b.merge;
        let side = CELL_PER_MERGE * m;
        let up = DVec3::Z;
        // Either side of a cell corner, a quarter of the merge distance from it.
        let a = b.vertex(DVec2::splat(side - 0.25 * m), up).unwrap();
        let same = b.vertex(DVec2::splat(side + 0.25 * m), up).unwrap();
        assert_eq!(a, same);
        let apart = b.vertex(DVec2::new(side + 1.5 * m, side), up).unwrap();
        assert_ne!(apart, a);
        // 0.75 m from both a (at side - 0.25 m) and apart (at side + 1.5 m, 1.75 m from a).
        let between = DVec2::new(side + 0.625 * m, side - 0.25 * m + 0.3 * m);
        assert!((between - DVec2::splat(side - 0.25 * m)).length() <= m);
        assert!((between - DVec2::new(side + 1.5 * m, side)).length() <= m);
        assert_eq!(b.vertex(between, up).unwrap(), a.min(apart));
        let far = b.vertex(DVec2::splat(-3.0 * side), up).unwrap();
        assert_eq!(far, 2);
        assert!(matches!(
            b.vertex(DVec2::splat(side), DVec3::X),
            Err(GeometryError::InconsistentVertexMerge { .. })
        ));
    }

    /// The counting sort gives the full sort's order, for faces that share vertices and
    /// edges in any order.
    #[test]
    fn edges_sort_as_a_full_sort_does() {
        let mut rng = crate::seeded::Rng::new(7);
        let vertices = 40;
        let faces: Vec<Face> = (0..300)
            .map(|k| Face {
                v: [0; 3].map(|_| rng.below(vertices)),
                strip: [k, k + 1, k + 2],
                origin: FaceOrigin::Surface {
                    triangle: 2,
                    copy: 0,
                    mirrored: false,
                },
            })
            .collect();
        let mut full: Vec<_> = faces
            .iter()
            .enumerate()
            .flat_map(|(f, face)| {
                (0..3).map(move |e| {
                    let (a, b) = (face.v[e], face.v[(e + 1) % 3]);
                    (a.min(b), a.max(b), f, e)
                })
            })
            .collect();
        full.sort_unstable();
        assert_eq!(sorted_edges(&faces, vertices), full);
    }
}
