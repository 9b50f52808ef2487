//! Where fins penetrate (S11 located): each crossing pair of the penetration test as two faces
//! of the mesh and the segment where they meet, so reports, pictures and messages can name it.

use super::mesh::{CreasePattern, FaceOrigin};
use crate::geometry::frame::rotate_z;
use crate::tuck::{Contact, Fin, Hit};
use glam::DVec3;
use std::collections::{HashMap, HashSet};

/// One face of a crossing pair.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossingFace {
    /// Where it comes from (for a fin, the layer the test probes: `mirrored: false`).
    pub origin: FaceOrigin,
    /// The region of its fin; `None` for a surface face.
    pub region: Option<String>,
    /// Its index in the mesh (`CreasePattern::faces`, the OBJ's face order).
    pub mesh_face: usize,
}

/// Two faces that cross (a fin face against the surface or another fin face).
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    /// The probe (a wedge-0 fin or surface face), then the face it passes through.
    pub faces: [CrossingFace; 2],
    /// The ends of the segment where they meet, mm.
    pub segment: [DVec3; 2],
}

impl Crossing {
    /// A point of the crossing: the middle of its segment.
    pub fn point(&self) -> DVec3 {
        (self.segment[0] + self.segment[1]) / 2.0
    }
}

impl std::fmt::Display for CrossingFace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.origin, &self.region) {
            (FaceOrigin::Fin { face, copy, .. }, Some(region)) => {
                write!(f, "fin {region} face {face} (copy {copy})")
            }
            (
                FaceOrigin::Surface {
                    triangle,
                    copy,
                    mirrored,
                },
                _,
            ) => {
                let m = if mirrored { ", mirrored" } else { "" };
                write!(f, "surface T{triangle} (copy {copy}{m})")
            }
            (
                FaceOrigin::Fin {
                    fin, face, copy, ..
                },
                None,
            ) => {
                write!(f, "fin {fin} face {face} (copy {copy})")
            }
        }
    }
}

impl std::fmt::Display for Crossing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let p = self.point();
        write!(
            f,
            "{} crosses {} at ({:.1}, {:.1}, {:.1}) mm",
            self.faces[0], self.faces[1], p.x, p.y, p.z
        )
    }
}

/// Every rotation copy of the crossings (the test probes wedge 0; the N copies cross alike):
/// which mesh faces cross something, and the segments where they do.
#[derive(Debug, Clone, Default)]
pub struct Marks {
    /// Per mesh face: whether it is one of a crossing pair (both layers of a fin face).
    pub faces: Vec<bool>,
    /// The crossing segments of all N copies, mm.
    pub segments: Vec<[DVec3; 2]>,
}

/// The faces and segments of `crossings` in all `order` rotation copies.
pub fn marks(pattern: &CreasePattern, crossings: &[Crossing], order: usize) -> Marks {
    let turned = |o: FaceOrigin, by: usize| match o {
        FaceOrigin::Fin {
            fin, face, copy, ..
        } => [false, true].map(|mirrored| FaceOrigin::Fin {
            fin,
            face,
            copy: (copy + by) % order,
            mirrored,
        }),
        FaceOrigin::Surface {
            triangle,
            copy,
            mirrored,
        } => {
            [FaceOrigin::Surface {
                triangle,
                copy: (copy + by) % order,
                mirrored,
            }; 2]
        }
    };
    let mut marked = HashSet::new();
    let mut segments = Vec::new();
    for c in crossings {
        for k in 0..order {
            for f in &c.faces {
                marked.extend(turned(f.origin, k));
            }
            let angle = std::f64::consts::TAU * k as f64 / order as f64;
            segments.push(c.segment.map(|p| rotate_z(p, angle)));
        }
    }
    Marks {
        faces: pattern
            .faces
            .iter()
            .map(|f| marked.contains(&f.origin))
            .collect(),
        segments,
    }
}

/// The crossing pairs of `hits` located in `pattern`, in the test's order. `fins` are the fins
/// the hits index (the pattern's own).
pub fn located(pattern: &CreasePattern, fins: &[&Fin], hits: &[Hit]) -> Vec<Crossing> {
    if hits.iter().all(|h| h.contact != Contact::Cross) {
        return Vec::new();
    }
    let index: HashMap<FaceOrigin, usize> = pattern
        .faces
        .iter()
        .enumerate()
        .map(|(k, f)| (f.origin, k))
        .collect();
    let face = |origin: FaceOrigin| {
        let region = match origin {
            FaceOrigin::Fin { fin, .. } => fins.get(fin).map(|f| f.region.clone()),
            FaceOrigin::Surface { .. } => None,
        };
        index.get(&origin).map(|&mesh_face| CrossingFace {
            origin,
            region,
            mesh_face,
        })
    };
    hits.iter()
        .filter(|h| h.contact == Contact::Cross)
        .filter_map(|h| {
            Some(Crossing {
                faces: [face(h.probe)?, face(h.other)?],
                segment: h.segment?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn penetrating() -> crate::Model {
        let text = include_str!("../../samples/gallery/fig7b-penetrating.toml");
        let design = crate::design::parse(std::path::Path::new("fig7b.toml"), text).unwrap();
        crate::build(&design, &crate::ModelOptions::default()).unwrap()
    }

    /// Distance of `x` from the plane of mesh face `f`.
    fn off_plane(pattern: &CreasePattern, f: usize, x: DVec3) -> f64 {
        let [a, b, c] = pattern.face3(f);
        (b - a).cross(c - a).normalize().dot(x - a).abs()
    }

    #[test]
    fn a_crossing_is_located_on_both_faces_and_marked_in_every_copy() {
        let model = penetrating();
        let p = &model.pattern;
        assert_eq!(model.penetrations.len(), 1);
        let c = &model.penetrations[0];
        assert_eq!(
            c.to_string(),
            "fin R:2-6 face 0 (copy 0) crosses surface T6 (copy 0) at (-21.5, 52.8, -27.7) mm"
        );
        for f in &c.faces {
            for end in c.segment {
                assert!(off_plane(p, f.mesh_face, end) < 1e-9);
            }
        }
        let marks = marks(p, &model.penetrations, 8);
        // One fin face (two layers) and one surface face, in each of the 8 copies.
        assert_eq!(marks.faces.iter().filter(|&&m| m).count(), 3 * 8);
        assert_eq!(marks.segments.len(), 8);
        // Copy k of the segment lies on copy k of both faces.
        for (k, seg) in marks.segments.iter().enumerate() {
            let on: Vec<usize> = (0..p.faces.len())
                .filter(|&f| marks.faces[f])
                .filter(|&f| match p.faces[f].origin {
                    FaceOrigin::Fin { copy, .. } | FaceOrigin::Surface { copy, .. } => copy == k,
                })
                .collect();
            assert_eq!(on.len(), 3, "copy {k}");
            for f in on {
                assert!(off_plane(p, f, (seg[0] + seg[1]) / 2.0) < 1e-9, "copy {k}");
            }
        }
    }
}
