//! The penetration test of geometry S11: fin faces against the surface and against fins.

use super::contact::{Contact, crossing_segment, triangle_contact};
use super::fin::{Fin, FinClass};
use super::origin::FaceOrigin;
use crate::geometry::Strip;
use crate::geometry::frame::{ccw_triangle, rotate_z};
use crate::spatial::BoxIndex;
use crate::tolerance::Tolerances;
use glam::DVec3;
use serde::Serialize;

/// A triangle with its bounding box.
#[derive(Debug, Clone, Copy)]
struct Boxed {
    tri: [DVec3; 3],
    lo: DVec3,
    hi: DVec3,
}

impl Boxed {
    fn new(tri: [DVec3; 3]) -> Boxed {
        Boxed {
            tri,
            lo: tri[0].min(tri[1]).min(tri[2]),
            hi: tri[0].max(tri[1]).max(tri[2]),
        }
    }

    fn near(&self, other: &Boxed, tol: f64) -> bool {
        self.lo.cmple(other.hi + tol).all() && other.lo.cmple(self.hi + tol).all()
    }
}

/// One contact found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hit {
    /// The probe (a wedge-0 face).
    pub probe: FaceOrigin,
    /// The other triangle.
    pub other: FaceOrigin,
    /// `cross` (penetration) or `coplanar` (contact).
    pub contact: Contact,
    /// For a crossing: the ends of the segment where the two triangles meet (mm).
    pub segment: Option<[DVec3; 2]>,
}

/// The surface triangles (all 2N copies), prepared once for many fin tests.
#[derive(Debug, Clone)]
pub struct SurfaceSet {
    items: Vec<(FaceOrigin, Boxed)>,
    index: BoxIndex<[f64; 3]>,
    tol: f64,
}

fn corners(b: &Boxed, tol: f64) -> ([f64; 3], [f64; 3]) {
    ((b.lo - tol).to_array(), (b.hi + tol).to_array())
}

impl SurfaceSet {
    /// All surface triangles of a strip (S9 copies, 3D).
    pub fn new(strip: &Strip, tol: &Tolerances) -> SurfaceSet {
        let frame = strip.frame();
        let mut items = Vec::new();
        for copy in 0..frame.order() {
            for mirrored in [false, true] {
                for i in 2..=strip.last() {
                    let tri = ccw_triangle(i).map(|j| frame.copy3(copy, mirrored, strip.folded[j]));
                    items.push((
                        FaceOrigin::Surface {
                            triangle: i,
                            copy,
                            mirrored,
                        },
                        Boxed::new(tri),
                    ));
                }
            }
        }
        let index = BoxIndex::new(items.iter().map(|(_, b)| corners(b, 0.0)));
        SurfaceSet {
            items,
            index,
            tol: tol.tri_rel * strip.scale(),
        }
    }

    /// The surface triangles whose boxes come within the tolerance of `b`, in order.
    fn near(&self, b: &Boxed) -> impl Iterator<Item = &(FaceOrigin, Boxed)> {
        let (lo, hi) = corners(b, self.tol);
        self.index
            .meeting(lo, hi)
            .into_iter()
            .map(|k| &self.items[k])
    }

    /// S11 `surface_self`: every surface face of wedge 0 against all surface faces, each
    /// unordered pair once (two wedge-0 faces as (earlier, later)).
    pub fn self_hits(&self) -> Vec<Hit> {
        let mut hits = Vec::new();
        for (i, (probe, pb)) in self.items.iter().enumerate() {
            if !probe.in_wedge0() {
                continue;
            }
            let (lo, hi) = corners(pb, self.tol);
            let others = self.index.meeting(lo, hi).into_iter();
            let untested = others
                .filter(|&j| j > i || !self.items[j].0.in_wedge0())
                .map(|j| &self.items[j]);
            contacts(*probe, pb, untested, self.tol, &mut hits);
        }
        hits
    }
}

/// The contacts of one probe with `others`, in their order.
fn contacts<'a>(
    probe: FaceOrigin,
    pb: &Boxed,
    others: impl Iterator<Item = &'a (FaceOrigin, Boxed)>,
    tol: f64,
    hits: &mut Vec<Hit>,
) {
    for (other, ob) in others {
        if !pb.near(ob, tol) {
            continue;
        }
        let c = triangle_contact(&pb.tri, &ob.tri, tol);
        if c != Contact::None {
            hits.push(Hit {
                probe,
                other: *other,
                contact: c,
                segment: match c {
                    Contact::Cross => crossing_segment(&pb.tri, &ob.tri, tol),
                    _ => None,
                },
            });
        }
    }
}

/// Every contact of a wedge-0 triangle of `items` with the surface and with the rest of
/// `items`, each unordered pair once (S11 counts pairs): two wedge-0 triangles are tested only
/// as (earlier, later).
fn pair_hits(items: &[(FaceOrigin, Boxed)], surface: &SurfaceSet) -> Vec<Hit> {
    let mut hits = Vec::new();
    for (i, (probe, pb)) in items.iter().enumerate() {
        if !probe.in_wedge0() {
            continue;
        }
        let untested = items
            .iter()
            .enumerate()
            .filter(|(j, (other, _))| *j > i || !other.in_wedge0())
            .map(|(_, item)| item);
        contacts(
            *probe,
            pb,
            surface.near(pb).chain(untested),
            surface.tol,
            &mut hits,
        );
    }
    hits
}

/// The N rotated copies of one layer of a fin.
fn fin_pieces(strip: &Strip, index: usize, fin: &Fin) -> Vec<(FaceOrigin, Boxed)> {
    let frame = strip.frame();
    let mut out = Vec::new();
    for copy in 0..frame.order() {
        let angle = 2.0 * copy as f64 * frame.theta();
        for (face, f) in fin.faces.iter().enumerate() {
            let tri = f.folded.map(|x| rotate_z(x, angle));
            out.push((
                // One layer: the mirrored half has the same 3D points.
                FaceOrigin::Fin {
                    fin: index,
                    face,
                    copy,
                    mirrored: false,
                },
                Boxed::new(tri),
            ));
        }
    }
    out
}

/// Every contact of a wedge-0 fin face with the surface or with any fin face (S11), each
/// unordered pair once.
pub fn fin_hits(strip: &Strip, surface: &SurfaceSet, fins: &[&Fin]) -> Vec<Hit> {
    let pieces: Vec<(FaceOrigin, Boxed)> = fins
        .iter()
        .enumerate()
        .flat_map(|(k, f)| fin_pieces(strip, k, f))
        .collect();
    pair_hits(&pieces, surface)
}

/// A fin set is penetration-free if no contact is a crossing, no fin is `mixed` (a mixed fin
/// must pass through the surface) and every fin's tip is consistent: when the stacking rule
/// puts the mirrored layer on different sides at different seams, the two layers of the fin
/// would have to cross each other.
pub fn penetration_free(fins: &[&Fin], hits: &[Hit]) -> bool {
    hits.iter().all(|h| h.contact != Contact::Cross)
        && fins
            .iter()
            .all(|f| f.class != FinClass::Mixed && f.tip_consistent)
}
