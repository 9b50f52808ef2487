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

    /// Whether the box meets the closed box `lo..hi` (touching counts, as in [`BoxIndex`]).
    fn meets(&self, lo: DVec3, hi: DVec3) -> bool {
        self.lo.cmple(hi).all() && lo.cmple(self.hi).all()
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
///
/// Every query comes from a wedge-0 probe, so the R-tree holds the triangles whose box comes
/// near wedge 0; the others get theirs when a query box first reaches out of wedge 0's box (a
/// fin that sticks out), not before (a surface with no such fin never pays for it).
#[derive(Debug, Clone)]
pub struct SurfaceSet {
    items: Vec<(FaceOrigin, Boxed)>,
    /// The R-tree over the items near wedge 0, by their place in `indexed`.
    index: BoxIndex<[f64; 3]>,
    indexed: Vec<usize>,
    /// The other items, and their R-tree once a query needs it.
    others: Vec<usize>,
    others_index: std::sync::OnceLock<BoxIndex<[f64; 3]>>,
    /// Wedge 0's box (lower, upper corner), grown by the tolerance: a query box inside it
    /// meets indexed items only.
    reach: (DVec3, DVec3),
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
                let turn = frame.copy(copy, mirrored);
                for i in 2..=strip.last() {
                    let tri = ccw_triangle(i).map(|j| turn.map3(strip.folded[j]));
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
        let tol = tol.tri_rel * strip.scale();
        let (lo, hi) = items.iter().filter(|(origin, _)| origin.in_wedge0()).fold(
            (DVec3::INFINITY, DVec3::NEG_INFINITY),
            |(lo, hi), (_, b)| (lo.min(b.lo), hi.max(b.hi)),
        );
        let reach = (lo - tol, hi + tol);
        let (indexed, others): (Vec<usize>, Vec<usize>) =
            (0..items.len()).partition(|&k| items[k].1.meets(reach.0, reach.1));
        let index = BoxIndex::new(indexed.iter().map(|&k| corners(&items[k].1, 0.0)));
        SurfaceSet {
            items,
            index,
            indexed,
            others,
            others_index: std::sync::OnceLock::new(),
            reach,
            tol,
        }
    }

    /// The items whose boxes meet the box `b` grown by the tolerance (touching counts), in
    /// order.
    fn meeting(&self, b: &Boxed) -> Vec<usize> {
        let (lo, hi) = corners(b, self.tol);
        let mut found: Vec<usize> = self
            .index
            .meeting(lo, hi)
            .into_iter()
            .map(|k| self.indexed[k])
            .collect();
        let inside = DVec3::from_array(lo).cmpge(self.reach.0).all()
            && DVec3::from_array(hi).cmple(self.reach.1).all();
        if !inside {
            let index = self.others_index.get_or_init(|| {
                BoxIndex::new(self.others.iter().map(|&k| corners(&self.items[k].1, 0.0)))
            });
            let out = index.meeting(lo, hi);
            found.extend(out.into_iter().map(|k| self.others[k]));
            found.sort_unstable();
        }
        found
    }

    /// The surface triangles whose boxes come within the tolerance of `b`, in order.
    fn near(&self, b: &Boxed) -> impl Iterator<Item = &(FaceOrigin, Boxed)> {
        self.meeting(b).into_iter().map(|k| &self.items[k])
    }

    /// S11 `surface_self`: every surface face of wedge 0 against all surface faces, each
    /// unordered pair once (two wedge-0 faces as (earlier, later)).
    pub fn self_hits(&self) -> Vec<Hit> {
        let mut hits = Vec::new();
        for (i, (probe, pb)) in self.items.iter().enumerate() {
            if !probe.in_wedge0() {
                continue;
            }
            let others = self.meeting(pb).into_iter();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{ForwardSpec, forward};

    /// The R-tree over wedge 0's neighbourhood, with the scan of the rest, finds what testing
    /// every surface triangle finds: for wedge-0 probes and for boxes far out of wedge 0.
    #[test]
    fn the_surface_finds_what_every_triangle_finds() {
        let tol = Tolerances::default();
        let spec = ForwardSpec {
            order: 24,
            phi: 120f64.to_radians(),
            radii: (0..21)
                .map(|k| 22.1 + 3.0 * k as f64 + 0.9 * (k % 2) as f64)
                .collect(),
            branch: vec![],
            free_angles: Default::default(),
        };
        let strip = forward(&spec, &tol).unwrap();
        let surface = SurfaceSet::new(&strip, &tol);
        assert!(
            surface.others.len() > surface.indexed.len(),
            "most triangles lie far from wedge 0: {} indexed, {} not",
            surface.indexed.len(),
            surface.others.len()
        );
        let every = |b: &Boxed| -> Vec<usize> {
            let (lo, hi) = corners(b, surface.tol);
            let (lo, hi) = (DVec3::from_array(lo), DVec3::from_array(hi));
            (0..surface.items.len())
                .filter(|&k| surface.items[k].1.meets(lo, hi))
                .collect()
        };
        let wedge0: Vec<Boxed> = surface
            .items
            .iter()
            .filter(|(o, _)| o.in_wedge0())
            .map(|(_, b)| *b)
            .collect();
        for b in &wedge0 {
            assert_eq!(surface.meeting(b), every(b));
        }
        assert!(
            surface.others_index.get().is_none(),
            "wedge 0's own probes stay in its box"
        );
        // A wedge-0 triangle turned a radian about the axis: among other copies' triangles.
        let turned = |b: &Boxed| Boxed::new(b.tri.map(|x| rotate_z(x, 1.0)));
        let mut outside = 0;
        for probe in wedge0.iter().map(turned) {
            let found = surface.meeting(&probe);
            assert_eq!(found, every(&probe));
            outside += usize::from(found.iter().any(|k| surface.others.contains(k)));
        }
        assert!(
            outside > 0,
            "some turned probes meet triangles out of the R-tree"
        );
    }
}
