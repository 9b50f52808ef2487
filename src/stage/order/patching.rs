//! The matching-and-patching construction of a stroke order: pair the stroke ends up by
//! shortest legs first (a greedy matching, loops allowed), which leaves the strokes in
//! cycles, then join the cycles by the cheapest exchanges of two legs (Karp's patching).
//!
//! Nodes as in `lin_kernighan`: the start `O` (0), the finish `P` (1), stroke end `e` as
//! `2 + e`; each node's *mate* is the other end of its stroke (`O`'s is `P`), and a tour is the
//! strokes and `O - P` joined by one *leg* per node. Greedy edge (`greedy_edge.rs`) refuses a
//! link that would close a loop, so where stroke ends meet in clusters (crease patterns
//! stopping short of their vertices) it strands ends that must then leave the cluster by long
//! legs; matching first keeps every short leg and pays only for joining the cycles, each
//! joined by exchanging two legs between them (either way round, the two cycles become one).
//! On clustered designs the patched order is the shortest construction and the best start for
//! the local search (figures: `docs/ordering.md`).

use super::nearest::{Grid, NearestEnds};
use super::stroke::OrientedStroke;
use super::tour::mate;
use glam::DVec2;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

const FREE: u32 = u32::MAX;

/// An exchange of two legs: `legs = [p, q, r, s]` puts `p - q` and `r - s` in place of
/// `p - r` and `q - s` (a min-heap entry by the change in travel, ties by ids).
#[derive(PartialEq)]
struct Exchange {
    delta: f64,
    legs: [u32; 4],
}

impl Eq for Exchange {}

impl Ord for Exchange {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .delta
            .total_cmp(&self.delta)
            .then(other.legs.cmp(&self.legs))
    }
}

impl PartialOrd for Exchange {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

struct Patching<'a> {
    near: &'a NearestEnds,
    origin: DVec2,
    finish: &'a [f64],
    /// Each node's leg partner.
    link: Vec<u32>,
    /// Each node's candidate partners (`candidates_of`).
    near_nodes: Vec<Vec<u32>>,
}

impl Patching<'_> {
    fn nodes(&self) -> usize {
        2 + self.near.points.len()
    }

    /// The cost of a leg between two nodes.
    fn d(&self, u: u32, v: u32) -> f64 {
        match (u, v) {
            (1, x) | (x, 1) => {
                if x < 2 {
                    f64::INFINITY
                } else {
                    self.finish[x as usize - 2]
                }
            }
            (0, x) | (x, 0) => self.origin.distance(self.near.points[x as usize - 2]),
            _ => self.near.points[u as usize - 2].distance(self.near.points[v as usize - 2]),
        }
    }

    /// Candidate partners of a node: the nearest ends of other strokes, the start and the
    /// finish for a stroke end; the ends nearest the start, or cheapest to finish at.
    fn candidates_of(&self, v: u32, k: usize) -> Vec<u32> {
        if v >= 2 {
            let mut c: Vec<u32> = self
                .near
                .of(v as usize - 2)
                .iter()
                .map(|&q| q + 2)
                .collect();
            c.extend([0, 1]);
            return c;
        }
        let mut all: Vec<u32> = (2..self.nodes() as u32).collect();
        let key = |x: &u32| self.d(v, *x);
        let by = |a: &u32, b: &u32| key(a).total_cmp(&key(b)).then(a.cmp(b));
        if all.len() > k {
            all.select_nth_unstable_by(k, by);
            all.truncate(k);
        }
        all.sort_unstable_by(by);
        all
    }

    /// Greedy matching: legs shortest first between free nodes (never a node and its mate).
    fn match_greedily(&mut self) {
        let nodes = self.nodes() as u32;
        let mut legs: Vec<(f64, u32, u32)> = Vec::new();
        for v in 0..nodes {
            for &u in &self.near_nodes[v as usize] {
                if u != v && u != mate(v) {
                    legs.push((self.d(v, u), v.min(u), v.max(u)));
                }
            }
        }
        legs.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
        for (_, u, v) in legs {
            if self.link[u as usize] == FREE && self.link[v as usize] == FREE {
                self.link[u as usize] = v;
                self.link[v as usize] = u;
            }
        }
        // Nodes whose candidates were all taken: the nearest free other node, in id order.
        let free: Vec<u32> = (0..nodes)
            .filter(|&v| self.link[v as usize] == FREE)
            .collect();
        for &v in &free {
            if self.link[v as usize] != FREE {
                continue;
            }
            let partner = free
                .iter()
                .copied()
                .filter(|&u| u != v && u != mate(v) && self.link[u as usize] == FREE)
                .min_by(|&a, &b| self.d(v, a).total_cmp(&self.d(v, b)).then(a.cmp(&b)));
            if let Some(u) = partner {
                self.link[u as usize] = v;
                self.link[v as usize] = u;
            }
        }
        // Left: pairs of mates only (each other's last free node). Each takes over a leg:
        // v - x and mate(v) - y for the leg x - y at the node nearest v.
        for v in 0..nodes {
            if self.link[v as usize] != FREE {
                continue;
            }
            let w = mate(v);
            let x = (0..nodes)
                .filter(|&x| x != v && x != w && self.link[x as usize] != FREE)
                .min_by(|&a, &b| self.d(v, a).total_cmp(&self.d(v, b)).then(a.cmp(&b)))
                .expect("other nodes have legs");
            let y = self.link[x as usize];
            for (a, b) in [(v, x), (w, y)] {
                self.link[a as usize] = b;
                self.link[b as usize] = a;
            }
        }
    }

    /// Each node's cycle (strokes, `O - P` and legs), numbered from 0.
    fn cycles(&self) -> (Vec<u32>, usize) {
        let mut cycle = vec![FREE; self.nodes()];
        let mut count = 0;
        for s in 0..self.nodes() as u32 {
            let mut v = s;
            while cycle[v as usize] == FREE {
                cycle[v as usize] = count;
                let w = mate(v);
                cycle[w as usize] = count;
                v = self.link[w as usize];
            }
            if cycle[s as usize] == count {
                count += 1;
            }
        }
        (cycle, count as usize)
    }

    /// The better exchange of the legs at `a` and at `c` (`None` if both ways would use a
    /// stroke or `O - P` as a leg).
    fn exchange(&self, a: u32, c: u32) -> Option<Exchange> {
        let (b, e) = (self.link[a as usize], self.link[c as usize]);
        let removed = self.d(a, b) + self.d(c, e);
        [(a, c, b, e), (a, e, b, c)]
            .into_iter()
            .filter(|&(p, q, r, s)| q != mate(p) && s != mate(r))
            .map(|(p, q, r, s)| Exchange {
                delta: self.d(p, q) + self.d(r, s) - removed,
                legs: [p, q, r, s],
            })
            .filter(|x| x.delta.is_finite())
            .min_by(|x, y| y.cmp(x))
    }

    /// Join the cycles: cheapest exchanges first between legs of nodes that are candidates of
    /// each other; what is left (cycles with no candidate outside) joins its nearest node in
    /// another cycle.
    fn patch(&mut self) {
        let (cycle, count) = self.cycles();
        if count <= 1 {
            return;
        }
        let mut joined = super::greedy_edge::Fragments::new(count);
        let mut heap = BinaryHeap::new();
        for a in 0..self.nodes() as u32 {
            for &c in &self.near_nodes[a as usize] {
                if a < c && cycle[a as usize] != cycle[c as usize] {
                    heap.extend(self.exchange(a, c));
                }
            }
        }
        let mut left = count;
        while left > 1 {
            let Some(x) = heap.pop() else { break };
            let [p, q, r, s] = x.legs;
            // Still the legs it was made from (p - r and q - s, or p - s and q - r)?
            let current = self.link[p as usize] == r && self.link[q as usize] == s;
            if !current || !joined.union(cycle[p as usize], cycle[q as usize]) {
                continue;
            }
            for (u, v) in [(p, q), (r, s)] {
                self.link[u as usize] = v;
                self.link[v as usize] = u;
            }
            left -= 1;
            // The new legs may join further cycles.
            for u in [p, q, r, s] {
                for &c in &self.near_nodes[u as usize] {
                    let (ru, rc) = (
                        joined.find(cycle[u as usize]),
                        joined.find(cycle[c as usize]),
                    );
                    if ru != rc {
                        heap.extend(self.exchange(u, c));
                    }
                }
            }
        }
        if left > 1 {
            self.join_the_rest();
        }
    }

    /// Join cycles that have no candidate pair: each time, the smallest cycle's node with
    /// the nearest node in another cycle (a grid query), by the better exchange.
    fn join_the_rest(&mut self) {
        let grid_points: Vec<DVec2> = std::iter::once(self.origin)
            .chain(std::iter::once(self.origin))
            .chain(self.near.points.iter().copied())
            .collect();
        let grid = Grid::new(&grid_points);
        let mut local = Vec::new();
        loop {
            let (cycle, count) = self.cycles();
            if count <= 1 {
                return;
            }
            let mut size = vec![0usize; count];
            for &c in &cycle {
                size[c as usize] += 1;
            }
            let small = (0..count).min_by_key(|&c| (size[c], c)).expect("cycles") as u32;
            let mut best: Option<Exchange> = None;
            for a in (0..self.nodes() as u32).filter(|&a| cycle[a as usize] == small && a != 1) {
                grid.k_nearest(
                    &grid_points,
                    grid_points[a as usize],
                    2,
                    |q| q != 1 && cycle[q as usize] != small,
                    &mut local,
                );
                for &(_, c) in &local {
                    if let Some(x) = self.exchange(a, c)
                        && best.as_ref().is_none_or(|b| x.cmp(b) == Ordering::Greater)
                    {
                        best = Some(x);
                    }
                }
            }
            let [p, q, r, s] = best.expect("another cycle has a node with a leg").legs;
            for (u, v) in [(p, q), (r, s)] {
                self.link[u as usize] = v;
                self.link[v as usize] = u;
            }
        }
    }
}

/// The order and orientation of the strokes from matching and patching, starting at
/// `origin`; `finish[e]` is the cost of ending the layer at stroke end `e`.
pub(super) fn order(near: &NearestEnds, origin: DVec2, finish: &[f64]) -> Vec<OrientedStroke> {
    let strokes = near.points.len() / 2;
    if strokes == 0 {
        return Vec::new();
    }
    let mut p = Patching {
        near,
        origin,
        finish,
        link: vec![FREE; 2 + 2 * strokes],
        near_nodes: Vec::new(),
    };
    p.near_nodes = (0..p.nodes() as u32)
        .map(|v| p.candidates_of(v, near.k))
        .collect();
    p.match_greedily();
    p.patch();
    // From O along its leg, stroke by stroke, until P.
    let mut seq = Vec::with_capacity(strokes);
    let mut v = p.link[0];
    while v != 1 {
        seq.push(OrientedStroke::entered_at((v - 2) as usize));
        v = p.link[mate(v) as usize];
    }
    debug_assert_eq!(seq.len(), strokes);
    seq
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{each_stroke_once, random_ends};
    use super::super::stroke::{Ends, oriented, travel};
    use super::super::{finish_costs, greedy_edge};
    use super::*;
    use crate::test_support::Rng;

    #[test]
    fn every_stroke_once() {
        let mut rng = Rng::new(2024);
        let o = DVec2::new(-10.0, 5.0);
        for n in (1..40).chain([200, 1000]) {
            let ends = random_ends(n, &mut rng);
            let near = NearestEnds::new(&ends, 10);
            for park in [Some(DVec2::ZERO), None] {
                let finish = finish_costs(&ends, park, None);
                each_stroke_once(&order(&near, o, &finish), n);
            }
        }
        // Degenerate: every end at one point (every candidate a tie), and pairs of strokes
        // whose ends coincide.
        for n in 1..12 {
            let p = DVec2::new(3.0, 4.0);
            let ends = vec![Ends { a: p, b: p }; n];
            let near = NearestEnds::new(&ends, 10);
            each_stroke_once(&order(&near, p, &finish_costs(&ends, Some(p), None)), n);
            let twins: Vec<Ends> = (0..n)
                .map(|k| Ends {
                    a: DVec2::new((k / 2) as f64, 0.0),
                    b: DVec2::new((k / 2) as f64, 1.0),
                })
                .collect();
            let near = NearestEnds::new(&twins, 3);
            each_stroke_once(&order(&near, p, &finish_costs(&twins, None, None)), n);
        }
    }

    #[test]
    fn ends_that_meet_at_nodes_keep_their_short_links() {
        // A square grid of 12 x 12 nodes, 10 mm apart, joined by strokes that stop 1 mm short
        // of the nodes: four ends about each inner node, 1.4 mm apart. Greedy edge may not
        // close a loop, so it strands ends that leave their node by long legs; matching keeps
        // the short links and only pays for joining the loops.
        let mut ends = Vec::new();
        let node = |i: usize, j: usize| DVec2::new(10.0 * i as f64, 10.0 * j as f64);
        for i in 0..12 {
            for j in 0..12 {
                for (di, dj) in [(1, 0), (0, 1)] {
                    if i + di < 12 && j + dj < 12 {
                        let (p, q) = (node(i, j), node(i + di, j + dj));
                        let dir = (q - p).normalize();
                        ends.push(Ends {
                            a: p + dir,
                            b: q - dir,
                        });
                    }
                }
            }
        }
        let o = DVec2::new(-5.0, -5.0);
        let near = NearestEnds::new(&ends, 10);
        let finish = finish_costs(&ends, Some(o), None);
        let cost = |seq: &[OrientedStroke]| travel(&oriented(seq, &ends), o, Some(o));
        let patched = cost(&order(&near, o, &finish));
        let edge = cost(&greedy_edge::order(&ends, &near, o));
        // How much shorter is in `docs/ordering.md`.
        assert!(patched < edge, "patched {patched}, greedy edge {edge}");
    }
}
