//! The crease pattern as the thickness model sees it, rebuilt from the segments alone: merged
//! vertices, the ring of creases round every interior vertex (counter-clockwise), and the
//! triangular faces.

use crate::crease::CreaseKind;
use crate::job::Segment;
use glam::DVec2;
use std::collections::{BTreeMap, BTreeSet};

/// Segment ends closer than this (mm) are one vertex (the split's ends are the mesh's merged
/// vertices, so they agree far closer).
const MERGE_MM: f64 = 1e-4;

/// One interior vertex: every edge at it is a crease, and its sectors close round it.
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    /// The vertex (index into [`Sheet::points`]).
    pub vertex: usize,
    /// The creases at it (segment indices), counter-clockwise by direction from the vertex.
    pub creases: Vec<usize>,
}

/// A triangular face: vertices counter-clockwise, and the segment on each side (`edges[k]`
/// joins `v[k]` and `v[(k + 1) % 3]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    /// Vertex indices, counter-clockwise in the CP.
    pub v: [usize; 3],
    /// Segment indices of the sides.
    pub edges: [usize; 3],
}

/// The pattern's vertices, rings and faces, with segment `i` joining `ends[i]`.
#[derive(Debug, Clone)]
pub struct Sheet {
    /// Merged CP points, mm.
    pub points: Vec<DVec2>,
    /// Each segment's end vertices (`a`, `b`).
    pub ends: Vec<[usize; 2]>,
    /// Interior vertices, in vertex order.
    pub rings: Vec<Ring>,
    /// Faces, ordered by their sorted vertex triples.
    pub faces: Vec<Face>,
}

fn is_crease(kind: CreaseKind) -> bool {
    matches!(
        kind,
        CreaseKind::Mountain | CreaseKind::Valley | CreaseKind::Flat
    )
}

impl Sheet {
    /// The sheet of `segments` (a crease pattern of triangles).
    pub fn new(segments: &[Segment]) -> Sheet {
        let key = |p: DVec2| {
            (
                (p.x / MERGE_MM).round() as i64,
                (p.y / MERGE_MM).round() as i64,
            )
        };
        let mut index: BTreeMap<(i64, i64), usize> = BTreeMap::new();
        let mut points = Vec::new();
        let mut vertex = |p: DVec2| {
            *index.entry(key(p)).or_insert_with(|| {
                points.push(p);
                points.len() - 1
            })
        };
        let ends: Vec<[usize; 2]> = segments
            .iter()
            .map(|s| [vertex(s.a), vertex(s.b)])
            .collect();
        let mut at: Vec<Vec<usize>> = vec![Vec::new(); points.len()];
        let mut between: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        for (i, e) in ends.iter().enumerate() {
            if e[0] == e[1] {
                continue;
            }
            at[e[0]].push(i);
            at[e[1]].push(i);
            between.insert((e[0].min(e[1]), e[0].max(e[1])), i);
        }
        let other = |i: usize, v: usize| {
            if ends[i][0] == v {
                ends[i][1]
            } else {
                ends[i][0]
            }
        };
        let angle = |i: usize, v: usize| {
            let d = points[other(i, v)] - points[v];
            d.y.atan2(d.x)
        };
        for (v, list) in at.iter_mut().enumerate() {
            list.sort_by(|&i, &j| angle(i, v).total_cmp(&angle(j, v)));
        }
        let mut rings = Vec::new();
        let mut triples = BTreeSet::new();
        let mut faces = Vec::new();
        for (v, list) in at.iter().enumerate() {
            let n = list.len();
            let mut closed = n >= 3;
            for k in 0..n {
                let (i, j) = (list[k], list[(k + 1) % n]);
                let mut gap = angle(j, v) - angle(i, v);
                if k + 1 == n {
                    gap += std::f64::consts::TAU;
                }
                let (u, w) = (other(i, v), other(j, v));
                let side = between.get(&(u.min(w), u.max(w))).copied();
                let face = gap > 0.0 && gap < std::f64::consts::PI && side.is_some();
                closed &= face && is_crease(segments[i].kind);
                if let (true, Some(s)) = (face, side) {
                    let mut t = [v, u, w];
                    t.sort_unstable();
                    if triples.insert(t) {
                        faces.push((
                            t,
                            Face {
                                v: [v, u, w],
                                edges: [i, s, j],
                            },
                        ));
                    }
                }
            }
            if closed {
                rings.push(Ring {
                    vertex: v,
                    creases: list.clone(),
                });
            }
        }
        faces.sort_by_key(|(t, _)| *t);
        Sheet {
            points,
            ends,
            rings,
            faces: faces.into_iter().map(|(_, f)| f).collect(),
        }
    }

    /// The unit direction of segment `i` from vertex `v` (one of its ends).
    pub fn direction(&self, i: usize, v: usize) -> DVec2 {
        let [a, b] = self.ends[i];
        let far = if a == v { b } else { a };
        (self.points[far] - self.points[v]).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn crease(a: DVec2, b: DVec2) -> Segment {
        Segment {
            a,
            b,
            kind: CreaseKind::Valley,
            fold: 0.5,
        }
    }

    #[test]
    fn a_fan_of_four_triangles_has_one_ring_and_four_faces() {
        let o = DVec2::ZERO;
        let c = [
            DVec2::new(10.0, 0.0),
            DVec2::new(0.0, 10.0),
            DVec2::new(-10.0, 0.0),
            DVec2::new(0.0, -10.0),
        ];
        let mut segments: Vec<Segment> = c.iter().map(|&p| crease(o, p)).collect();
        for k in 0..4 {
            segments.push(Segment {
                kind: CreaseKind::Boundary,
                fold: 0.0,
                ..crease(c[k], c[(k + 1) % 4])
            });
        }
        let sheet = Sheet::new(&segments);
        assert_eq!(sheet.points.len(), 5);
        assert_eq!(sheet.rings.len(), 1, "only the centre is interior");
        assert_eq!(sheet.rings[0].creases, vec![3, 0, 1, 2], "ccw from -pi");
        assert_eq!(sheet.faces.len(), 4);
        for f in &sheet.faces {
            let [a, b, c] = f.v.map(|v| sheet.points[v]);
            assert!((b - a).perp_dot(c - a) > 0.0, "counter-clockwise");
        }
    }
}
