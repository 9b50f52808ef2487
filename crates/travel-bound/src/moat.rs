//! The moat lower bound of one layer's pen-up travel: a feasible dual of the matching that the
//! legs form, grown as moats around the stroke ends (Goemans and Williamson 1995, for T-joins;
//! Jünger and Pulleyblank's moats for Euclidean matching).
//!
//! An order of a layer drives legs `O -> a_1`, `b_1 -> a_2`, ..., `b_n -> P` between the start
//! `O`, the stroke ends and the finish `P`: the legs are a perfect matching of those points. A
//! free start (the previous layer ended wherever it did) drops `O` and leaves the first stroke's
//! start `x` unmatched; a free finish drops `P` and leaves the last stroke's end unmatched.
//! No leg joins the two ends of one stroke, or the start to the finish, so those pairs are
//! left out: the legs are a perfect matching in the graph of the other pairs. Any such matching
//! (a T-join, T = the matched points) crosses every *odd* set of points `S` (one holding an odd
//! number of them) at least once, so moats `y_S >= 0` around odd sets that load no allowed pair
//! beyond its distance, `sum over S separating u, v of y_S <= |u v|`, bound every order's legs
//! from below by `sum y_S` (LP duality; for T-joins this LP is exact, Edmonds and Johnson
//! 1973). It counts what the Held-Karp bound misses: that the legs match ends in pairs (the
//! subtour LP may close fractional triangles of nearby ends at half cost each). Leaving the
//! stroke pairs out matters: a stroke's two ends no longer pair up between themselves (random
//! layers: 0.873 -> 0.945 of the optimum), and a start and finish at one place no longer
//! cancel (both legs to the strokes count).
//!
//! The moats are grown at unit rate around every odd component (all points start as odd
//! singletons); when two moats touch, their components merge, and an even merged component
//! stops growing. Growth stops when no odd component is left (or one, for an odd number of
//! points, when an end is free). With `d_v` the sum of the moats around point `v`, a pair
//! `(u, v)` is loaded by the moats around one of them only: `d_u + d_v` less twice the moats
//! around both (the component that first held both, and the ones after it). For a free end at
//! an unknown point `x`, the moats around `x` may no longer be odd: dropping them leaves
//! `sum y - d_x`, and the bound takes the worst `x` (for two free ends, the two worst: moats
//! around both are dropped twice, which only lowers the value). `held_karp::held_karp_moats` uses
//! the moats as Lagrange multipliers instead, where nothing needs dropping.
//!
//! `MoatDual::exact` gives the optimal dual instead (the blossom algorithm of `matching.rs`):
//! its blossoms are odd sets and its vertex potentials singleton moats of any sign, so loads
//! and checks are the same. On gen-16x60's layer: grown moats 2 719 mm, the exact dual (the
//! cheapest matching) 2 737.
//!
//! Growth looks at candidate pairs only (the nearest points, plus pairs that join the candidate
//! graph up); afterwards every pair of points is checked against its distance with a grid, the
//! pairs loaded beyond it join the candidates and the moats are grown again, up to
//! `PRICING_ROUNDS` times. If pairs are still over after that, all moats are scaled down by the
//! worst ratio, which keeps the value a valid bound whatever the candidate graph was.

use crate::matching::{Matching, min_cost_perfect};
use glam::DVec2;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use tuckplot::stage::order::{Ends, Grid};

/// Candidate pairs per point to begin with: its nearest other points.
const NEIGHBOURS: usize = 8;

/// Rounds of growing the moats again with the pairs the check found loaded beyond their length.
const PRICING_ROUNDS: usize = 10;

/// Relative slack of the feasibility check (rounding in the sums of moats).
const SLACK: f64 = 1e-12;

/// Candidate pairs per stroke end for the exact matching: its nearest allowed other ends.
const EXACT_NEIGHBOURS: usize = 10;

/// No mate (a point with no forbidden partner).
const NONE: u32 = u32::MAX;

/// Grown (and checked) moats of one layer, for the bound and for the reduced leg costs.
pub struct MoatDual {
    moats: Moats,
    /// Every moat is scaled by this (1 unless the check left pairs over their length).
    scale: f64,
    free: usize,
    /// Point ids of the start and the finish, if fixed (after the stroke ends).
    pub start: Option<u32>,
    /// Point id of the finish, if fixed.
    pub finish: Option<u32>,
    /// Whether every set above the points is odd (an exact dual's blossoms; grown moats also
    /// keep the even components they merged into), so that any values `>= 0` on them stay
    /// Lagrange multipliers of valid constraints.
    pub odd_sets: bool,
}

/// A dual's sets as a forest for the Lagrangian bound: nodes `0..points` are the points, the
/// later ones sets of them.
pub struct Forest {
    pub points: usize,
    /// The enclosing set of each node (`u32::MAX` at the top).
    pub parent: Vec<u32>,
    /// Each node's own value: its moat, or a point's potential.
    pub own: Vec<f64>,
}

impl MoatDual {
    /// The moats of a layer's strokes (at least one) with a fixed or free (`None`) start and
    /// finish, as in `held_karp`.
    pub fn grow(ends: &[Ends], start: Option<DVec2>, finish: Option<DVec2>) -> MoatDual {
        assert!(!ends.is_empty(), "moats need a stroke");
        let mut points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        let n = points.len() as u32;
        points.extend(start);
        points.extend(finish);
        let free = usize::from(start.is_none()) + usize::from(finish.is_none());
        let start_id = start.map(|_| n);
        let finish_id = finish.map(|_| n + u32::from(start.is_some()));
        // No leg joins the two ends of a stroke, or the start to the finish.
        let mut mates: Vec<u32> = (0..n).map(|v| v ^ 1).collect();
        match (start_id, finish_id) {
            (Some(o), Some(p)) => mates.extend([p, o]),
            (Some(_), None) | (None, Some(_)) => mates.push(NONE),
            (None, None) => {}
        }
        let grid = Grid::new(&points);
        let mut graph = Candidates::nearest(&points, &grid, &mates, NEIGHBOURS);
        let mut round = 0;
        loop {
            let moats = grow(&points, &graph);
            let over = moats.overloaded(&points, &grid, &mates);
            if over.is_empty() || round == PRICING_ROUNDS {
                // Scale every moat by the worst ratio of length to load (1 when none is over).
                let scale = over
                    .iter()
                    .map(|&(_, _, length, load)| length / load)
                    .fold(1.0, f64::min)
                    .max(0.0);
                return MoatDual {
                    moats,
                    scale,
                    free,
                    start: start_id,
                    finish: finish_id,
                    odd_sets: false,
                };
            }
            for (u, v, _, _) in over {
                graph.add(u, v);
            }
            round += 1;
        }
    }

    /// The optimal dual of the legs' matching (`matching.rs`): the cheapest perfect matching of
    /// the stroke ends, the start `O` and the finish `P` (ids `2n`, `2n + 1`, always present:
    /// a free start or finish costs nothing to every end), computed on each end's
    /// `EXACT_NEIGHBOURS` nearest allowed ends (joined up as for grown moats) plus every leg
    /// from `O` and to `P`. Its blossoms
    /// are odd sets and its vertex potentials singleton moats of any sign, so the same loads
    /// apply. Every pair is then checked with the grid as for grown moats; pairs loaded beyond
    /// their length join the candidates and the matching is solved again (up to
    /// `PRICING_ROUNDS` times); any pair still over lowers one of its ends' potentials by the
    /// excess, which keeps the dual feasible (lowering a potential only unloads pairs). `None`
    /// when the candidates admit no perfect matching (then `grow` is the bound's dual).
    pub fn exact(ends: &[Ends], start: Option<DVec2>, finish: Option<DVec2>) -> Option<MoatDual> {
        assert!(!ends.is_empty(), "a matching needs a stroke");
        let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        let n = points.len() as u32;
        let (o, p) = (n, n + 1);
        let mates: Vec<u32> = (0..n).map(|v| v ^ 1).collect();
        let leg = |to: Option<DVec2>, q: DVec2| to.map_or(0.0, |t| t.distance(q));
        let grid = Grid::new(&points);
        let graph = Candidates::nearest(&points, &grid, &mates, EXACT_NEIGHBOURS);
        let mut pairs: Vec<(u32, u32)> = (0..n)
            .flat_map(|u| {
                graph.adjacent[u as usize]
                    .iter()
                    .map(move |&v| (u.min(v), u.max(v)))
            })
            .collect();
        let mut round = 0;
        loop {
            pairs.sort_unstable();
            pairs.dedup();
            let mut edges: Vec<(u32, u32, f64)> = pairs
                .iter()
                .map(|&(u, v)| (u, v, points[u as usize].distance(points[v as usize])))
                .collect();
            for (v, &q) in (0..n).zip(&points) {
                edges.push((v, o, leg(start, q)));
                edges.push((v, p, leg(finish, q)));
            }
            let matching = min_cost_perfect(n as usize + 2, &edges)?;
            let mut moats = Moats::of_matching(&matching);
            debug_assert!(matching.mate.iter().all(|&m| m != NONE));
            debug_assert!((moats.total - matching.cost).abs() <= 1e-6 * matching.cost.max(1.0));
            let over = moats.overloaded(&points, &grid, &mates);
            if over.is_empty() || round == PRICING_ROUNDS {
                for (u, v, length, _) in over {
                    moats.unload(u, v, length);
                }
                for (v, &q) in (0..n).zip(&points) {
                    moats.unload(v, o, leg(start, q));
                    moats.unload(v, p, leg(finish, q));
                }
                return Some(MoatDual {
                    moats,
                    scale: 1.0,
                    free: 0,
                    start: Some(o),
                    finish: Some(p),
                    odd_sets: true,
                });
            }
            pairs.extend(over.into_iter().map(|(u, v, _, _)| (u, v)));
            round += 1;
        }
    }

    /// The bound: the moats, less those around the worst points for the free ends.
    pub fn value(&self) -> f64 {
        self.scale * self.moats.value(self.free)
    }

    /// Every moat (none dropped for free ends).
    pub fn total(&self) -> f64 {
        self.scale * self.moats.total
    }

    /// The moats around point `v`.
    pub fn around(&self, v: u32) -> f64 {
        self.scale * self.moats.around(v)
    }

    /// The sets and their (scaled) values, as a forest.
    pub fn forest(&self) -> Forest {
        let m = &self.moats;
        let own = (0..m.parent.len())
            .map(|x| {
                let up = m.parent[x];
                let above = if up == u32::MAX {
                    0.0
                } else {
                    m.above[up as usize]
                };
                self.scale * (m.above[x] - above)
            })
            .collect();
        Forest {
            points: m.points,
            parent: m.parent.clone(),
            own,
        }
    }

    /// The moats separating points `u` and `v` (at most their distance; below 0 where an
    /// exact dual's potentials are).
    pub fn load(&self, u: u32, v: u32) -> f64 {
        self.scale * self.moats.load(u, v)
    }
}

/// The candidate graph: adjacency lists of point ids.
struct Candidates {
    adjacent: Vec<Vec<u32>>,
}

impl Candidates {
    fn add(&mut self, u: u32, v: u32) {
        self.adjacent[u as usize].push(v);
        self.adjacent[v as usize].push(u);
    }

    /// Every point's `k` nearest others, then, while the graph falls apart, an edge from each
    /// part but the largest to the nearest point outside it (each round at least halves the
    /// parts), so that no odd component can be left without a pair to grow into.
    fn nearest(points: &[DVec2], grid: &Grid, mates: &[u32], k: usize) -> Candidates {
        let n = points.len();
        let mut graph = Candidates {
            adjacent: vec![Vec::new(); n],
        };
        let mut local = Vec::new();
        for (u, &p) in points.iter().enumerate() {
            let keep = |q: u32| q as usize != u && q != mates[u];
            grid.k_nearest(points, p, k, keep, &mut local);
            for &(_, v) in &local {
                if (v as usize) > u || !graph.adjacent[v as usize].contains(&(u as u32)) {
                    graph.add(u as u32, v);
                }
            }
        }
        loop {
            let part = graph.parts();
            let parts = part.iter().copied().max().map_or(0, |m| m as usize + 1);
            if parts <= 1 {
                break;
            }
            let mut size = vec![0usize; parts];
            for &c in &part {
                size[c as usize] += 1;
            }
            let largest = (0..parts)
                .max_by_key(|&c| (size[c], usize::MAX - c))
                .unwrap_or(0);
            // The nearest outside point of each part, over its members.
            let mut best: Vec<Option<(f64, u32, u32)>> = vec![None; parts];
            for (u, &p) in points.iter().enumerate() {
                let c = part[u] as usize;
                if c == largest {
                    continue;
                }
                let outside = |q: u32| part[q as usize] as usize != c && q != mates[u];
                grid.k_nearest(points, p, 1, outside, &mut local);
                if let Some(&(d, v)) = local.first()
                    && best[c].is_none_or(|b| (d, u as u32, v) < b)
                {
                    best[c] = Some((d, u as u32, v));
                }
            }
            let before = graph.adjacent.iter().map(Vec::len).sum::<usize>();
            for (_, u, v) in best.into_iter().flatten() {
                graph.add(u, v);
            }
            if graph.adjacent.iter().map(Vec::len).sum::<usize>() == before {
                // Parts with no allowed pair outside (a lone stroke's two ends).
                break;
            }
        }
        graph
    }

    /// The connected part of each point, numbered from 0 in the order of their first points.
    fn parts(&self) -> Vec<u32> {
        let mut part = vec![u32::MAX; self.adjacent.len()];
        let mut next = 0;
        let mut stack = Vec::new();
        for s in 0..self.adjacent.len() {
            if part[s] != u32::MAX {
                continue;
            }
            part[s] = next;
            stack.push(s as u32);
            while let Some(u) = stack.pop() {
                for &v in &self.adjacent[u as usize] {
                    if part[v as usize] == u32::MAX {
                        part[v as usize] = next;
                        stack.push(v);
                    }
                }
            }
            next += 1;
        }
        part
    }
}

/// A pair of moats touching at `time` (a min-heap entry: the earliest first, ties by ids).
#[derive(PartialEq)]
struct Touch {
    time: f64,
    u: u32,
    v: u32,
}

impl Eq for Touch {}

impl Ord for Touch {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .time
            .total_cmp(&self.time)
            .then(other.u.cmp(&self.u))
            .then(other.v.cmp(&self.v))
    }
}

impl PartialOrd for Touch {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The grown moats as a merge forest: nodes `0..n` are the points, each later node the
/// component two earlier ones merged into.
struct Moats {
    /// Points (the first nodes).
    points: usize,
    /// Sum of all moats.
    total: f64,
    /// Parent of each node (`u32::MAX` for the components left at the end).
    parent: Vec<u32>,
    /// Sum of the moats around a node's component and all later components that hold it.
    above: Vec<f64>,
    /// Depth of each node in its tree (roots: 0).
    depth: Vec<u32>,
}

impl Moats {
    /// The sum of the moats around point `v`.
    fn around(&self, v: u32) -> f64 {
        self.above[v as usize]
    }

    /// The moats a matching's dual stands for: each vertex's potential (`y_v` plus the
    /// blossoms around it) as `above`, the blossoms as the inner nodes.
    fn of_matching(m: &Matching) -> Moats {
        let points = m.pot.len();
        // The blossoms in use (those above some vertex), numbered after the vertices in the
        // order they are met; `size` counts their vertices.
        let mut id = vec![u32::MAX; m.parent.len()];
        let mut blossoms = Vec::new();
        let mut size = Vec::new();
        for v in 0..points {
            let mut b = m.parent[v];
            while b != u32::MAX {
                if id[b as usize] == u32::MAX {
                    id[b as usize] = (points + blossoms.len()) as u32;
                    blossoms.push(b);
                    size.push(0usize);
                }
                size[id[b as usize] as usize - points] += 1;
                b = m.parent[b as usize];
            }
        }
        let count = points + blossoms.len();
        let up = |x: u32| {
            let p = m.parent[x as usize];
            if p == u32::MAX { p } else { id[p as usize] }
        };
        let mut parent: Vec<u32> = (0..points as u32).map(up).collect();
        parent.extend(blossoms.iter().map(|&b| up(b)));
        let mut own: Vec<f64> = m.pot.clone();
        for v in 0..points {
            // A vertex's own value is its y: its potential less the blossoms around it.
            let mut b = parent[v];
            while b != u32::MAX {
                own[v] -= m.z[blossoms[b as usize - points] as usize];
                b = parent[b as usize];
            }
        }
        own.extend(blossoms.iter().map(|&b| m.z[b as usize]));
        let mut moats = Moats {
            points,
            total: 0.0,
            parent,
            above: vec![0.0; count],
            depth: vec![0; count],
        };
        moats.set_own(&own);
        moats
    }

    /// Set every node's own value and recompute the sums above each node, the depths and the
    /// total (any node order: climbs to the first node already done).
    fn set_own(&mut self, own: &[f64]) {
        let count = self.parent.len();
        let mut done = vec![false; count];
        let mut chain = Vec::new();
        for x in 0..count {
            chain.clear();
            let mut y = x as u32;
            while y != u32::MAX && !done[y as usize] {
                chain.push(y);
                y = self.parent[y as usize];
            }
            let (mut sum, mut depth) = if y == u32::MAX {
                (0.0, 0)
            } else {
                (self.above[y as usize], self.depth[y as usize] + 1)
            };
            for &c in chain.iter().rev() {
                sum += own[c as usize];
                self.above[c as usize] = sum;
                self.depth[c as usize] = depth;
                done[c as usize] = true;
                depth += 1;
            }
        }
        self.total = own.iter().sum();
    }

    /// The moats separating `u` and `v`.
    fn load(&self, u: u32, v: u32) -> f64 {
        self.around(u) + self.around(v) - 2.0 * self.around_both(u, v)
    }

    /// Lower `u`'s potential so that the pair `(u, v)` is loaded no more than `length` (an
    /// exact dual's own moat around `u` may go below 0; other pairs only lose load).
    fn unload(&mut self, u: u32, v: u32, length: f64) {
        let excess = self.load(u, v) - length;
        if excess > 0.0 {
            self.above[u as usize] -= excess;
            self.total -= excess;
        }
    }

    /// The bound: every moat, less those around the worst point for each free end.
    fn value(&self, free: usize) -> f64 {
        let n = self.points;
        let mut worst = [0.0f64; 2];
        for v in 0..n as u32 {
            let d = self.around(v);
            if d > worst[0] {
                worst = [d, worst[0]];
            } else if d > worst[1] {
                worst[1] = d;
            }
        }
        let dropped: f64 = worst[..free.min(2)].iter().sum();
        (self.total - dropped).max(0.0)
    }

    /// The moats around both `u` and `v`: `above` of the first component that held both.
    fn around_both(&self, mut u: u32, mut v: u32) -> f64 {
        while self.depth[u as usize] > self.depth[v as usize] {
            u = self.parent[u as usize];
        }
        while self.depth[v as usize] > self.depth[u as usize] {
            v = self.parent[v as usize];
        }
        while u != v {
            u = self.parent[u as usize];
            v = self.parent[v as usize];
            if u == u32::MAX || v == u32::MAX {
                return 0.0;
            }
        }
        self.above[u as usize]
    }

    /// Every pair loaded beyond its length: (u, v, length, load), u < v.
    fn overloaded(
        &self,
        points: &[DVec2],
        grid: &Grid,
        mates: &[u32],
    ) -> Vec<(u32, u32, f64, f64)> {
        let n = points.len();
        let widest = (0..n as u32).map(|v| self.around(v)).fold(0.0, f64::max);
        let mut over = Vec::new();
        for (u, &p) in points.iter().enumerate() {
            let du = self.around(u as u32);
            let reach = du + widest;
            grid.rings(p, |event, ring_d| match event {
                Some(v) => {
                    if v as usize > u && v != mates[u] {
                        let length = p.distance(points[v as usize]);
                        let loose = du + self.around(v);
                        if loose > length * (1.0 + SLACK) + SLACK {
                            let load = loose - 2.0 * self.around_both(u as u32, v);
                            if load > length * (1.0 + SLACK) + SLACK {
                                over.push((u as u32, v, length, load));
                            }
                        }
                    }
                    false
                }
                None => ring_d > reach,
            });
        }
        over
    }
}

/// Grow the moats on the candidate graph.
fn grow(points: &[DVec2], graph: &Candidates) -> Moats {
    let n = points.len();
    // Union-find over points; a root's component holds `members` and grows at rate 1 while
    // `odd`. A point's moat sum is `base + grown(root)`, `grown(r) = acc + (now - since)` while
    // odd (`acc` alone while even).
    let mut root: Vec<u32> = (0..n as u32).collect();
    let mut members: Vec<Vec<u32>> = (0..n as u32).map(|v| vec![v]).collect();
    let mut base = vec![0.0; n];
    let mut acc = vec![0.0; n];
    let mut since = vec![0.0; n];
    let mut odd = vec![true; n];
    let mut node = (0..n as u32).collect::<Vec<u32>>();
    // The merge forest: each node's parent and the time it was formed, and whether it grew.
    let mut parent = vec![u32::MAX; n];
    let mut formed = vec![0.0; n];
    let mut grew = vec![true; n];
    let mut now = 0.0f64;
    let mut total = 0.0;
    let mut odd_count = n;
    let stop = n % 2;
    let grown = |r: usize, now: f64, acc: &[f64], since: &[f64], odd: &[bool]| {
        acc[r] + if odd[r] { now - since[r] } else { 0.0 }
    };
    let length = |u: u32, v: u32| points[u as usize].distance(points[v as usize]);
    let mut heap = BinaryHeap::new();
    for u in 0..n as u32 {
        for &v in &graph.adjacent[u as usize] {
            if v > u {
                heap.push(Touch {
                    time: length(u, v) / 2.0,
                    u,
                    v,
                });
            }
        }
    }
    while odd_count > stop {
        let Some(Touch { time, u, v }) = heap.pop() else {
            break;
        };
        let (ru, rv) = (root[u as usize] as usize, root[v as usize] as usize);
        if ru == rv {
            continue;
        }
        let rate = usize::from(odd[ru]) + usize::from(odd[rv]);
        if rate == 0 {
            // Both even: pushed again if one of them turns odd.
            continue;
        }
        let du = base[u as usize] + grown(ru, now, &acc, &since, &odd);
        let dv = base[v as usize] + grown(rv, now, &acc, &since, &odd);
        let due = now + ((length(u, v) - du - dv) / rate as f64).max(0.0);
        if due > time * (1.0 + SLACK) + SLACK {
            // The key was made while more of the pair grew: touching later now.
            heap.push(Touch { time: due, u, v });
            continue;
        }
        let at = due.max(now);
        total += (at - now) * odd_count as f64;
        now = at;
        // Merge the smaller component into the larger, moving its members' bases.
        let (big, small) = if members[ru].len() >= members[rv].len() {
            (ru, rv)
        } else {
            (rv, ru)
        };
        let was_odd = [odd[big], odd[small]];
        let (g_big, g_small) = (
            grown(big, now, &acc, &since, &odd),
            grown(small, now, &acc, &since, &odd),
        );
        let moved = std::mem::take(&mut members[small]);
        let kept = members[big].len();
        for &w in &moved {
            base[w as usize] += g_small - g_big;
            root[w as usize] = big as u32;
        }
        members[big].extend_from_slice(&moved);
        acc[big] = g_big;
        since[big] = now;
        odd[big] = was_odd[0] != was_odd[1];
        odd_count = odd_count + usize::from(odd[big]) - rate;
        let merged = parent.len() as u32;
        parent[node[big] as usize] = merged;
        parent[node[small] as usize] = merged;
        parent.push(u32::MAX);
        formed.push(now);
        grew.push(odd[big]);
        node[big] = merged;
        // A part that was even grows again: its pairs touch sooner than their keys say.
        if odd[big] {
            let still: Vec<u32> = if !was_odd[1] {
                moved
            } else if !was_odd[0] {
                members[big][..kept].to_vec()
            } else {
                Vec::new()
            };
            for w in still {
                let dw = base[w as usize] + grown(big, now, &acc, &since, &odd);
                for &x in &graph.adjacent[w as usize] {
                    let rx = root[x as usize] as usize;
                    if rx == big {
                        continue;
                    }
                    let dx = base[x as usize] + grown(rx, now, &acc, &since, &odd);
                    let rate = 1 + usize::from(odd[rx]);
                    let due = now + ((length(w, x) - dw - dx) / rate as f64).max(0.0);
                    let (a, b) = (w.min(x), w.max(x));
                    heap.push(Touch {
                        time: due,
                        u: a,
                        v: b,
                    });
                }
            }
        }
    }
    // Each node's moat: its growth from when it formed to when it merged (or the end).
    let count = parent.len();
    let mut above = vec![0.0; count];
    let mut depth = vec![0u32; count];
    let mut grown_sum = 0.0;
    for x in (0..count).rev() {
        let end = if parent[x] == u32::MAX {
            now
        } else {
            formed[parent[x] as usize]
        };
        let own = if grew[x] { end - formed[x] } else { 0.0 };
        let (up, d) = if parent[x] == u32::MAX {
            (0.0, 0)
        } else {
            (above[parent[x] as usize], depth[parent[x] as usize] + 1)
        };
        above[x] = own + up;
        depth[x] = d;
        grown_sum += own;
    }
    debug_assert!((grown_sum - total).abs() <= 1e-9 * total.max(1.0));
    Moats {
        points: n,
        total,
        parent,
        above,
        depth,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::{an_order, optimum, random_ends};
    use crate::held_karp::{held_karp, held_karp_moats};
    use tuckplot::seeded::Rng;
    use tuckplot::stage::order::{OrientedStroke, oriented, travel};

    /// Brute force: every pair loaded beyond its length (same slack as the check).
    fn over_by_brute_force(points: &[DVec2], moats: &Moats, mates: &[u32]) -> Vec<(u32, u32)> {
        let mut over = Vec::new();
        for u in 0..points.len() as u32 {
            for v in u + 1..points.len() as u32 {
                if v == mates[u as usize] {
                    continue;
                }
                let length = points[u as usize].distance(points[v as usize]);
                let load = moats.around(u) + moats.around(v) - 2.0 * moats.around_both(u, v);
                if load > length * (1.0 + SLACK) + SLACK {
                    over.push((u, v));
                }
            }
        }
        over
    }

    /// Random layers of 2 to 9 strokes, each with a fixed and a free start and finish, and
    /// their optimal travel (dynamic programming).
    type Case = (Vec<Ends>, Option<DVec2>, Option<DVec2>, f64);
    fn random_cases(seed: u64) -> Vec<Case> {
        let mut state = Rng::new(seed);
        let mut cases = Vec::new();
        for case in 0..40 {
            let ends = random_ends(2 + case % 8, &mut state);
            let o = Some(DVec2::new(10.0, -5.0));
            let p = Some(DVec2::new(-3.0, 40.0));
            for (start, finish) in [(o, p), (o, None), (None, p), (None, None)] {
                let opt = optimum(&ends, start, finish);
                cases.push((ends.clone(), start, finish, opt));
            }
        }
        cases
    }

    #[test]
    fn never_above_the_optimum() {
        let (mut moats, mut both) = (Vec::new(), Vec::new());
        for (ends, start, finish, opt) in random_cases(777) {
            let dual = MoatDual::grow(&ends, start, finish);
            let combined = held_karp_moats(&ends, start, finish, 1000, &dual);
            for value in [dual.value(), combined] {
                assert!(value <= opt * (1.0 + 1e-9) + 1e-9, "{value} above {opt}");
            }
            moats.push(dual.value() / opt);
            both.push(combined / opt);
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        // Measured: 0.945 (moats alone; 0.873 when a stroke's own ends could pair), 0.987 (with
        // Held-Karp; Held-Karp alone: 0.968).
        assert!(mean(&moats) > 0.9, "moats / optimum {}", mean(&moats));
        assert!(mean(&both) > 0.95, "combined / optimum {}", mean(&both));
    }

    /// Every allowed pair with its cost: stroke ends (not a stroke's own two), and every end to
    /// the start `O` (id `2n`) and the finish `P` (`2n + 1`; 0 when free).
    fn allowed_pairs(
        ends: &[Ends],
        start: Option<DVec2>,
        finish: Option<DVec2>,
    ) -> Vec<(u32, u32, f64)> {
        let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        let n = points.len() as u32;
        let leg = |to: Option<DVec2>, q: DVec2| to.map_or(0.0, |t| t.distance(q));
        let mut pairs = Vec::new();
        for u in 0..n {
            for v in u + 1..n {
                if v != u ^ 1 {
                    pairs.push((u, v, points[u as usize].distance(points[v as usize])));
                }
            }
            pairs.push((u, n, leg(start, points[u as usize])));
            pairs.push((u, n + 1, leg(finish, points[u as usize])));
        }
        pairs
    }

    /// The exact dual, checked: its value is the cheapest matching over every allowed pair
    /// (the complete graph), and no allowed pair is loaded beyond its cost.
    fn checked_exact(ends: &[Ends], start: Option<DVec2>, finish: Option<DVec2>) -> MoatDual {
        let dual = MoatDual::exact(ends, start, finish).expect("a perfect matching");
        let pairs = allowed_pairs(ends, start, finish);
        let cheapest = min_cost_perfect(2 * ends.len() + 2, &pairs)
            .expect("a perfect matching")
            .cost;
        assert!(
            (dual.value() - cheapest).abs() < 1e-6,
            "{} against {cheapest}",
            dual.value()
        );
        let worst = pairs
            .iter()
            .map(|&(u, v, cost)| dual.load(u, v) - cost)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(worst <= 1e-9, "a pair loaded {worst} beyond its cost");
        dual
    }

    #[test]
    fn the_exact_dual_is_the_cheapest_matching_feasible_and_below_the_optimum() {
        let (mut matched, mut both) = (Vec::new(), Vec::new());
        let (mut fixed, mut grown_both) = (Vec::new(), Vec::new());
        for (ends, start, finish, opt) in random_cases(2024) {
            let dual = checked_exact(&ends, start, finish);
            let grown = MoatDual::grow(&ends, start, finish);
            assert!(dual.value() >= grown.value() - 1e-9);
            let combined = held_karp_moats(&ends, start, finish, 1000, &dual);
            for value in [dual.value(), combined] {
                assert!(value <= opt * (1.0 + 1e-9) + 1e-9, "{value} above {opt}");
            }
            let mut still = MoatDual::exact(&ends, start, finish).expect("a matching");
            still.odd_sets = false;
            matched.push(dual.value() / opt);
            both.push(combined / opt);
            fixed.push(held_karp_moats(&ends, start, finish, 1000, &still) / opt);
            grown_both.push(held_karp_moats(&ends, start, finish, 1000, &grown) / opt);
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        // Measured: 0.984 (the matching alone), 0.9985 (with Held-Karp and the sets' steps;
        // 0.9973 without the steps, 0.9929 with grown moats instead).
        assert!(
            mean(&matched) > 0.97,
            "matching / optimum {}",
            mean(&matched)
        );
        assert!(mean(&both) > mean(&fixed));
        assert!(mean(&both) > mean(&grown_both));
    }

    #[test]
    fn the_exact_dual_checks_the_pairs_its_candidates_missed() {
        // Ten short strokes in a 3 mm cluster, and six long strokes that start 12 mm from it
        // (a hexagon of side 12 mm) and run out 200 mm. The ten nearest allowed ends of each
        // hexagon corner are all in the cluster, so the candidates lack the sides; but pairing
        // corners along the sides beats legs into the cluster, so the first matching is too
        // dear (661.0 mm, the optimum 651.9) and its dual overloads five sides. Lowering the
        // potentials alone (no second round) leaves 642.5; the second round is exact.
        // The cluster, written out (it was drawn once from a seeded generator).
        let cluster: [(f64, f64, f64, f64); 10] = [
            (
                1.130079463140584,
                1.4771381503756855,
                1.196566154763108,
                1.8597168048931076,
            ),
            (
                0.9753656190806625,
                1.0847828357415192,
                1.665757508002618,
                1.3153458869889427,
            ),
            (
                1.5938753301738384,
                1.1269399198008507,
                1.6754582424187037,
                1.7947898960174817,
            ),
            (
                0.6066183115542731,
                0.7204343784884364,
                0.7182416880703919,
                1.2315283121314016,
            ),
            (
                1.427065292928303,
                0.9134273362388972,
                2.027850074472106,
                1.4189940906730965,
            ),
            (
                0.5923806156157305,
                0.3670165433989938,
                1.5862742479383898,
                0.9978863252493387,
            ),
            (
                0.5395590438039017,
                0.9579693529551632,
                1.3764709358243787,
                1.1454507448728024,
            ),
            (
                1.0113773824848262,
                1.935804543765184,
                1.5789539590622355,
                2.353800176226355,
            ),
            (
                1.3671380777906617,
                1.6343352495815278,
                1.845848598125551,
                2.491506695725885,
            ),
            (
                0.8899901911345931,
                0.960988222916457,
                1.1351945080920822,
                1.2259663824801383,
            ),
        ];
        let mut ends: Vec<Ends> = cluster
            .iter()
            .map(|&(ax, ay, bx, by)| Ends {
                a: DVec2::new(ax, ay),
                b: DVec2::new(bx, by),
            })
            .collect();
        for k in 0..6 {
            let a = std::f64::consts::TAU * k as f64 / 6.0;
            let dir = DVec2::new(a.cos(), a.sin());
            ends.push(Ends {
                a: DVec2::ONE + dir * 12.0,
                b: dir * 200.0,
            });
        }
        let o = Some(DVec2::new(150.0, 150.0));
        checked_exact(&ends, o, o);
    }

    #[test]
    fn the_check_finds_every_pair_the_candidates_missed() {
        let mut state = Rng::new(4242);
        let ends = random_ends(150, &mut state);
        let mut points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        points.push(DVec2::ZERO);
        let grid = Grid::new(&points);
        // A chain in id order only: growth on it overloads many pairs of the plane.
        let mut chain = Candidates {
            adjacent: vec![Vec::new(); points.len()],
        };
        for v in 1..points.len() as u32 {
            chain.add(v - 1, v);
        }
        let moats = grow(&points, &chain);
        let mut mates: Vec<u32> = (0..300).map(|v| v ^ 1).collect();
        mates.push(NONE);
        let mut found: Vec<(u32, u32)> = moats
            .overloaded(&points, &grid, &mates)
            .into_iter()
            .map(|(u, v, _, _)| (u, v))
            .collect();
        found.sort_unstable();
        let expected = over_by_brute_force(&points, &moats, &mates);
        assert!(expected.len() > 10, "the chain should overload pairs");
        assert_eq!(found, expected);
        // With the pricing rounds, no pair is over (or all moats are scaled down).
        for (start, finish) in [(Some(DVec2::ZERO), None), (None, None)] {
            let dual = MoatDual::grow(&ends, start, finish);
            let mut pts: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
            pts.extend(start);
            for u in 0..pts.len() as u32 {
                for v in u + 1..pts.len() as u32 {
                    if u < 300 && v == u ^ 1 {
                        continue; // a stroke's own ends: never a leg
                    }
                    let length = pts[u as usize].distance(pts[v as usize]);
                    assert!(dual.load(u, v) <= length * (1.0 + 1e-9) + 1e-9);
                }
            }
        }
    }

    #[test]
    fn one_stroke_by_hand() {
        // The stroke (10, 0) - (20, 0), start and finish at the origin: every order drives
        // 10 + 20 mm. Moats: all four points grow to 5 (the end at 10 touches the start and
        // the finish, which are no pair); then the end at 20 and the rest grow to 10: 4 x 5 +
        // 2 x 5 = 30, the optimum.
        let ends = [Ends {
            a: DVec2::new(10.0, 0.0),
            b: DVec2::new(20.0, 0.0),
        }];
        let o = Some(DVec2::ZERO);
        assert!((MoatDual::grow(&ends, o, o).value() - 30.0).abs() < 1e-9);
        // Free at both ends: nothing to drive, and the lone stroke's ends have no pair at all.
        assert_eq!(MoatDual::grow(&ends, None, None).value(), 0.0);
    }

    #[test]
    fn far_parts_are_joined_up() {
        // Two clusters of short strokes 1 m apart and one stroke across: each cluster holds an
        // odd number of points, so some leg must cross the metre back (the finish is at the
        // origin). The nearest-point candidates alone never reach across.
        let mut ends = vec![Ends {
            a: DVec2::new(5.0, 0.0),
            b: DVec2::new(995.0, 0.0),
        }];
        for k in 0..6 {
            let y = 2.0 * k as f64 + 2.0;
            for x in [0.0, 1000.0] {
                ends.push(Ends {
                    a: DVec2::new(x, y),
                    b: DVec2::new(x + 1.0, y),
                });
            }
        }
        let origin = Some(DVec2::ZERO);
        let value = MoatDual::grow(&ends, origin, origin).value();
        assert!(
            value > 990.0 && value <= an_order_of_the_clusters(&ends),
            "{value}"
        );
    }

    /// An order of the two clusters above: the left column up, the stroke across, the right
    /// column, back to the origin.
    fn an_order_of_the_clusters(ends: &[Ends]) -> f64 {
        let o = DVec2::ZERO;
        let mut seq: Vec<OrientedStroke> =
            (0..6).map(|k| OrientedStroke::forward(1 + 2 * k)).collect();
        seq.push(OrientedStroke::forward(0));
        seq.extend((0..6).map(|k| OrientedStroke::forward(2 + 2 * k)));
        travel(&oriented(&seq, ends), o, Some(o))
    }

    #[test]
    fn many_ends_at_one_point() {
        // 200 strokes out of one point: its 200 ends are each other's nearest, so the first
        // candidates never leave the point; the check must add what growth needs.
        let centre = DVec2::new(30.0, 30.0);
        let ends: Vec<Ends> = (0..200)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 200.0;
                Ends {
                    a: centre,
                    b: centre + 20.0 * DVec2::new(a.cos(), a.sin()),
                }
            })
            .collect();
        let o = Some(DVec2::ZERO);
        let dual = MoatDual::grow(&ends, o, o);
        // An order: to the outer end nearest the origin (stroke 125, 22.4 mm), in along it, out
        // along the next, across to the next outer end (0.63 mm), in, ...; back from the last
        // outer end, next to the first.
        let seq: Vec<OrientedStroke> = (0..200)
            .map(|i| OrientedStroke {
                stroke: (125 + i) % 200,
                reversed: i % 2 == 0,
            })
            .collect();
        let order = travel(&oriented(&seq, &ends), DVec2::ZERO, o);
        let hops = 99.0 * 40.0 * (std::f64::consts::PI / 200.0).sin();
        // The moats pair the outer ends and count both legs to the nearest outer end (the
        // start and the finish are no pair). Measured: 107.05 mm, the order 107.07.
        assert_eq!(dual.scale, 1.0);
        let legs = 2.0 * (centre.length() - 20.0);
        assert!(
            dual.value() > 0.99 * (hops + legs) && dual.value() <= order,
            "{}",
            dual.value()
        );
    }

    /// A prism graph (two rings of 8 nodes and 8 spokes, every node on three edges) as
    /// strokes stopping 1 mm short of the nodes, with the start and finish.
    fn prism() -> (Vec<Ends>, Option<DVec2>, Option<DVec2>) {
        let node = |ring: usize, k: usize| {
            let a = std::f64::consts::TAU * k as f64 / 8.0;
            DVec2::new(a.cos(), a.sin()) * (20.0 + 20.0 * ring as f64)
        };
        let mut ends = Vec::new();
        let mut stroke = |p: DVec2, q: DVec2| {
            let dir = (q - p).normalize();
            ends.push(Ends {
                a: p + dir,
                b: q - dir,
            });
        };
        for k in 0..8 {
            stroke(node(0, k), node(0, (k + 1) % 8));
            stroke(node(1, k), node(1, (k + 1) % 8));
            stroke(node(0, k), node(1, k));
        }
        let o = Some(DVec2::new(-50.0, -50.0));
        (ends, o, o)
    }

    #[test]
    fn ends_that_meet_in_threes_need_legs_the_held_karp_bound_misses() {
        // The prism graph's strokes: at a node, an order can hop between two of the three
        // ends (1.7 mm) but must leave or reach the third by a long leg. The
        // subtour LP closes each node's triangle of ends with three half legs instead, and
        // the moats count the long legs.
        let (ends, o, p) = prism();
        let dual = MoatDual::grow(&ends, o, p);
        let hk = held_karp(&ends, o, p, 20_000);
        let combined = held_karp_moats(&ends, o, p, 20_000, &dual);
        let order = an_order(&ends, o, p);
        // Measured: Held-Karp 98.0 mm, moats 211.0 (166.2 when a stroke's own ends could pair),
        // combined 212.9, the exact matching 231.3 (with Held-Karp: no more), the order 233.1.
        assert!(combined <= order + 1e-9);
        let exact = MoatDual::exact(&ends, o, p).expect("a perfect matching");
        assert!(exact.value() > combined && exact.value() <= order + 1e-9);
        assert!(
            dual.value() > 2.0 * hk,
            "moats {}, Held-Karp {hk}",
            dual.value()
        );
        assert!(combined >= dual.value(), "combined {combined}");
    }
}
