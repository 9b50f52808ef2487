//! Which boxes meet a box: an R-tree (rstar) over axis-aligned bounding boxes, so the pair tests
//! (penetration, CP overlap) look at neighbours only instead of every pair, which made them
//! quadratic in the number of rings.

use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, Point, RTree};

/// Axis-aligned boxes (by index) that can be asked which of them meet a box.
#[derive(Debug, Clone)]
pub struct BoxIndex<P: Point> {
    tree: RTree<GeomWithData<Rectangle<P>, usize>>,
}

impl<P: Point> BoxIndex<P> {
    /// The index of boxes given as (lower corner, upper corner); box `k` is the `k`-th.
    pub fn new(boxes: impl IntoIterator<Item = (P, P)>) -> BoxIndex<P> {
        let items = boxes
            .into_iter()
            .enumerate()
            .map(|(k, (lo, hi))| GeomWithData::new(Rectangle::from_corners(lo, hi), k))
            .collect();
        BoxIndex {
            tree: RTree::bulk_load(items),
        }
    }

    /// Every box that meets the closed box `lo..hi` (touching counts), in index order.
    pub fn meeting(&self, lo: P, hi: P) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .tree
            .locate_in_envelope_intersecting(AABB::from_corners(lo, hi))
            .map(|g| g.data)
            .collect();
        v.sort_unstable();
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_index_finds_what_the_brute_force_finds() {
        // A deterministic scatter of boxes, some touching, some degenerate (points, segments).
        let mut rng = crate::seeded::Rng::new(12345);
        let mut next = || rng.unit();
        let boxes: Vec<([f64; 2], [f64; 2])> = (0..400)
            .map(|k| {
                let (x, y) = ((next() * 100.0).round(), (next() * 100.0).round());
                let (w, h) = if k % 7 == 0 {
                    (0.0, 0.0)
                } else {
                    ((next() * 10.0).round(), (next() * 10.0).round())
                };
                ([x, y], [x + w, y + h])
            })
            .collect();
        let index = BoxIndex::new(boxes.iter().copied());
        for (lo, hi) in &boxes {
            let brute: Vec<usize> = (0..boxes.len())
                .filter(|&k| {
                    let (l, h) = boxes[k];
                    (0..2).all(|d| l[d] <= hi[d] && lo[d] <= h[d])
                })
                .collect();
            assert_eq!(index.meeting(*lo, *hi), brute);
        }
    }
}
