//! The greedy-edge construction of a stroke order (the "greedy matching" TSP heuristic on
//! stroke ends): links between the ends of different strokes are taken shortest first, each
//! end at most once and never closing a loop (a union-find over strokes), so the strokes grow
//! into fragments; the fragments are then chained by nearest neighbour from the pen's position.
//!
//! Candidate links are the `k` nearest ends of every end (a grid query), so the construction is
//! O(n k log(n k)). On crease patterns it beats nearest neighbour because it never strands a
//! stroke behind the pen: the short links are decided first, wherever they are.

use super::nearest::{Grid, NearestEnds};
use super::stroke::{Ends, OrientedStroke};
use glam::DVec2;

const FREE: u32 = u32::MAX;

/// Union-find (path halving, union by size): over strokes here, over loops in `patching`.
pub(super) struct Fragments {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl Fragments {
    pub(super) fn new(n: usize) -> Fragments {
        Fragments {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }

    pub(super) fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let up = self.parent[self.parent[x as usize] as usize];
            self.parent[x as usize] = up;
            x = up;
        }
        x
    }

    /// Merge the fragments of `x` and `y`; false when they are one already.
    pub(super) fn union(&mut self, x: u32, y: u32) -> bool {
        let (mut a, mut b) = (self.find(x), self.find(y));
        if a == b {
            return false;
        }
        if self.size[a as usize] < self.size[b as usize] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b as usize] = a;
        self.size[a as usize] += self.size[b as usize];
        true
    }
}

/// The greedy-edge order and orientation of the strokes, starting from `start`; `near` gives
/// the candidate links of the first round.
pub(super) fn order(ends: &[Ends], near: &NearestEnds, start: DVec2) -> Vec<OrientedStroke> {
    let n = ends.len();
    let k = near.k;
    // End ids: 2s = start of stroke s, 2s + 1 = its end.
    let points = &near.points;
    let mut link = vec![FREE; points.len()];
    let mut fragments = Fragments::new(n);
    // Rounds over the still-free ends: the first links stroke ends; each further round links
    // the fragments' free ends among themselves (the k nearest ends of other fragments), until
    // one fragment is left or a round adds nothing (then nearest neighbour chains the rest).
    let mut free: Vec<u32> = (0..points.len() as u32).collect();
    let mut local: Vec<(f64, u32)> = Vec::new();
    let mut pairs: Vec<(f64, u32, u32)> = Vec::new();
    let mut first_round = true;
    while free.len() > 2 {
        pairs.clear();
        if first_round {
            // Every end is free: the shared nearest-end table gives the candidates.
            for p in 0..points.len() as u32 {
                pairs.extend(near.of(p as usize).iter().map(|&q| {
                    let d = points[p as usize].distance_squared(points[q as usize]);
                    (d, p.min(q), p.max(q))
                }));
            }
            first_round = false;
        } else {
            let free_points: Vec<DVec2> = free.iter().map(|&e| points[e as usize]).collect();
            let grid = Grid::new(&free_points);
            let root: Vec<u32> = free.iter().map(|&e| fragments.find(e / 2)).collect();
            for (i, &at) in free_points.iter().enumerate() {
                grid.k_nearest(
                    &free_points,
                    at,
                    k,
                    |j| root[j as usize] != root[i],
                    &mut local,
                );
                // Each pair by its end ids, lower first (found from either side).
                let p = free[i];
                pairs.extend(local.iter().map(|&(d, j)| {
                    let q = free[j as usize];
                    (d, p.min(q), p.max(q))
                }));
            }
        }
        // Shortest first, ties by the ends. The squared lengths are finite and at least +0,
        // so their bits sort as the numbers do: one u128 key per pair gives the order of
        // comparing the fields, faster than comparing them (`docs/ordering.md`).
        pairs.sort_unstable_by_key(|&(d, p, q)| {
            (u128::from(d.to_bits()) << 64) | (u128::from(p) << 32) | u128::from(q)
        });
        pairs.dedup_by(|a, b| a.1 == b.1 && a.2 == b.2);
        let mut added = false;
        for &(_, p, q) in &pairs {
            if link[p as usize] == FREE && link[q as usize] == FREE && fragments.union(p / 2, q / 2)
            {
                link[p as usize] = q;
                link[q as usize] = p;
                added = true;
            }
        }
        if !added {
            break;
        }
        free.retain(|&e| link[e as usize] == FREE);
    }
    // Chain the fragments by nearest neighbour over their free ends (one fragment: start at
    // its end nearer the pen).
    let free_points: Vec<DVec2> = free.iter().map(|&e| points[e as usize]).collect();
    let free_grid = Grid::new(&free_points);
    let root: Vec<u32> = (0..n as u32).map(|s| fragments.find(s)).collect();
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut at = start;
    while order.len() < n {
        let mut best: Option<(u32, f64)> = None;
        free_grid.rings(at, |event, ring_d| match event {
            Some(id) => {
                let e = free[id as usize];
                if !done[root[(e / 2) as usize] as usize] {
                    let d = points[e as usize].distance_squared(at);
                    if best.is_none_or(|(be, bd)| d < bd || (d == bd && e < be)) {
                        best = Some((e, d));
                    }
                }
                false
            }
            None => best.is_some_and(|(_, bd)| ring_d * ring_d > bd),
        });
        let (mut e, _) = best.expect("a fragment is left");
        done[root[(e / 2) as usize] as usize] = true;
        loop {
            order.push(OrientedStroke::entered_at(e as usize));
            let exit = e ^ 1;
            at = points[exit as usize];
            match link[exit as usize] {
                FREE => break,
                next => e = next,
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ends(list: &[[f64; 4]]) -> Vec<Ends> {
        list.iter()
            .map(|&[ax, ay, bx, by]| Ends {
                a: DVec2::new(ax, ay),
                b: DVec2::new(bx, by),
            })
            .collect()
    }

    #[test]
    fn every_stroke_once_and_short_links_first() {
        // Three strokes on a line with small gaps, given out of order and the middle one
        // reversed: the construction links them end to end.
        let e = ends(&[
            [20.0, 0.0, 30.0, 0.0],
            [19.0, 0.0, 11.0, 0.0],
            [0.0, 0.0, 10.0, 0.0],
        ]);
        let o = order(&e, &NearestEnds::new(&e, 4), DVec2::new(-5.0, 0.0));
        let (first, second) = (
            OrientedStroke::forward(2),
            OrientedStroke::forward(1).turned(),
        );
        assert_eq!(o, vec![first, second, OrientedStroke::forward(0)]);
    }

    #[test]
    fn no_loops_and_all_fragments_visited() {
        // Four strokes forming a closed square of gaps: a greedy link set would close a loop;
        // the union-find keeps one link open, so the result is one path through all four.
        let e = ends(&[
            [0.0, 1.0, 0.0, 9.0],
            [1.0, 10.0, 9.0, 10.0],
            [10.0, 9.0, 10.0, 1.0],
            [9.0, 0.0, 1.0, 0.0],
            [100.0, 100.0, 101.0, 100.0],
        ]);
        let o = order(&e, &NearestEnds::new(&e, 4), DVec2::ZERO);
        let mut seen: Vec<usize> = o.iter().map(|s| s.stroke).collect();
        seen.sort_unstable();
        assert_eq!(seen, vec![0, 1, 2, 3, 4]);
        // The far stroke comes last; the square is one run of three short links.
        assert_eq!(o[4].stroke, 4);
        let seq = super::super::oriented(&o, &e);
        let links: Vec<f64> = seq.windows(2).map(|w| w[0].b.distance(w[1].a)).collect();
        assert!(
            links[..3].iter().all(|&d| (d - 2f64.sqrt()).abs() < 1e-12),
            "{links:?}"
        );
    }
}
