//! The Held-Karp lower bound of the pen-up travel of one layer's strokes (how far any order is
//! from the limit; the benchmarks report it beside ours).
//!
//! Ordering a layer is a travelling-salesman tour with forced edges. Nodes: the two ends of
//! every stroke, the start `O` and the finish `P`; the forced edges join the two ends of each
//! stroke and `O` to `P` and cost nothing (a stroke is scored whole; the pen does not drive from
//! the finish back to the start). Every other edge costs its length, or nothing from a *free*
//! start or to a free finish (a layer that starts where the previous one ended, or ends where it
//! likes), so a tour's cost is the pen-up travel of an order: `O`, the strokes, `P`.
//!
//! Without `O` a tour is a Hamiltonian path through `P` and the stroke ends that holds every
//! stroke edge, so it is a spanning tree holding them; `O` adds its forced edge to `P` and one
//! more edge. A *1-tree* (the cheapest such tree plus `O`'s forced edge and its cheapest other
//! edge) therefore costs at most as much as the best tour. With node penalties `pi` every edge
//! `(u, v)` costs `c(u, v) + pi_u + pi_v` and every tour `2 sum(pi)` more, so
//! `L(pi) = cost of the cheapest 1-tree under pi - 2 sum(pi)` is a lower bound for every `pi`
//! (Held and Karp 1970). Subgradient steps (`pi += t (degree - 2)`) push the 1-tree towards a
//! tour and the bound up.
//!
//! Only the evaluation that is returned must be exact; the search for good penalties may use a
//! sparse candidate graph. Up to `EXACT_STROKES` strokes every 1-tree is computed on the
//! complete graph (Prim, O(n^2)); above it the penalties are searched on the `k` nearest ends
//! plus the edges of the complete graph's minimum spanning tree (Kruskal), the best penalties
//! so far are evaluated on the complete graph every `EXACT_EVERY` steps (whose tree edges then
//! join the candidate graph) and at the end. The returned value is the best exact evaluation,
//! so it is a valid bound whatever the search found.
//!
//! Checked against the subtour LP solved by cutting planes (HiGHS, scipy) on the generated
//! 16 x 60 design: 2 699.9 mm (LP on the 12 nearest neighbours, which can only be higher:
//! 2 699.9). The LP ignores parity: it may close cheap fractional
//! triangles between nearby stroke ends (three half legs), where an order must leave one of
//! the three ends by a long leg. `held_karp_moats` adds that: a dual of the legs' matching
//! (`moat.rs`: grown moats, or the exact matching's dual) comes off every leg's cost as
//! Lagrange multipliers and its value is added back, so the 1-trees are searched on what the
//! dual leaves unpaid; in the exact search the subgradient steps also move the values of the
//! exact dual's odd sets (`OddSets`). On the stool's score layer: Held-Karp 837 mm, grown
//! moats 1 099 (with Held-Karp 1 209), the exact matching 1 224 (with Held-Karp and the
//! steps 1 235; the order: 1 271). On gen-16x60: Held-Karp 2 700, the matching 2 737, both
//! 2 763 (2 744 without the steps; the order 2 883).

use crate::moat::MoatDual;
use glam::DVec2;
use std::collections::HashSet;
use tuckplot::stage::order::{Ends, NearestEnds, nearest_neighbour, oriented, travel};

/// Strokes up to which every subgradient step evaluates the complete graph.
pub const EXACT_STROKES: usize = 1_500;

/// Subgradient steps of the sparse search at most.
const SPARSE_ITERATIONS: usize = 5_000;

/// Sparse steps between exact evaluations.
const EXACT_EVERY: usize = 250;

/// First period of the sparse search at most. The period starts at `n` steps in the exact
/// search; on a layer of 20 096 strokes that outlasts `SPARSE_ITERATIONS` (the ascent never
/// left its first period: 29 675 mm), while periods of 150 to 2 000 steps all converge to
/// about 30 860 mm (in 382 to 5 001 steps).
const SPARSE_PERIOD: usize = 1_000;

/// Nearest ends per end in the sparse candidate graph.
const SPARSE_NEIGHBOURS: usize = 8;

/// First subgradient step, as a fraction of the upper bound's mean leg.
const FIRST_STEP: f64 = 0.01;

/// The nodes: ends `2s`, `2s + 1` of stroke `s`, then the finish `P` (id `2n`); the start `O`
/// (id `2n + 1`) is the 1-tree's special node and has no point of its own here.
struct Nodes<'a> {
    points: Vec<DVec2>,
    strokes: usize,
    /// Cost of the edge from `O` to each stroke end (0 for a free start), less the sets'
    /// loads when there are sets.
    from_start: Vec<f64>,
    /// Cost of the edge from each stroke end to `P` (0 for a free finish), likewise.
    to_finish: Vec<f64>,
    /// Distances between stroke ends, row by row (the exact search with sets).
    matrix: Option<Vec<f64>>,
    /// Moats whose loads come off every leg's cost (the sparse search).
    dual: Option<&'a MoatDual>,
    /// The sets of a dual as multipliers of the exact search (their loads come off every
    /// leg's cost; the search may move their values).
    sets: Option<OddSets>,
}

impl Nodes<'_> {
    fn pair(&self, u: usize, v: usize) -> f64 {
        match (&self.matrix, &self.sets) {
            (Some(m), Some(sets)) => m[u * 2 * self.strokes + v] - sets.load(u, v),
            _ => {
                let d = self.points[u].distance(self.points[v]);
                self.dual.map_or(d, |m| d - m.load(u as u32, v as u32))
            }
        }
    }

    fn finish(&self) -> usize {
        2 * self.strokes
    }

    /// The legs from the start and to the finish under the sets' current values.
    fn unload_start_and_finish(&mut self, start: Option<DVec2>, finish: Option<DVec2>) {
        let Some(sets) = &self.sets else { return };
        let (o, p) = (self.finish() + 1, self.finish());
        for v in 0..2 * self.strokes {
            let q = self.points[v];
            self.from_start[v] = start.map_or(0.0, |a| a.distance(q)) - sets.load(v, o);
            self.to_finish[v] = finish.map_or(0.0, |b| b.distance(q)) - sets.load(v, p);
        }
    }
}

/// A dual's sets (`moat.rs`) as Lagrange multipliers of the exact search, on the ids of
/// `Nodes` (stroke ends, `P`, `O`) followed by the sets. A free start or finish, which grown
/// moats leave out, is a node outside every set. Where every set is odd (`adjustable`), each
/// subgradient step also moves every set's value by `t (1 - legs of the 1-tree crossing it)`
/// (at least 0): every tour's legs cross an odd set at least once, so any values `>= 0` keep
/// the bound valid, and the steps raise it where the 1-tree crosses a set more or less than a
/// matching would. The points' own values stay (the node penalties already do their work).
struct OddSets {
    parent: Vec<u32>,
    /// Every node, children before their parents.
    bottom_up: Vec<u32>,
    own: Vec<f64>,
    /// A node's value plus those of every set above it.
    above: Vec<f64>,
    /// The lowest set holding both of each pair of stroke ends, `P` and `O` (row by row;
    /// `u32::MAX`: none).
    common: Vec<u32>,
    /// `2n + 2`: the stroke ends, `P` and `O`.
    width: usize,
    adjustable: bool,
    /// Legs crossing each set (scratch).
    crossing: Vec<i32>,
}

impl OddSets {
    fn new(dual: &MoatDual, strokes: usize) -> OddSets {
        let forest = dual.forest();
        let ends = 2 * strokes as u32;
        let width = 2 * strokes + 2;
        let map = |x: u32| -> u32 {
            if x == u32::MAX || x < ends {
                x
            } else if Some(x) == dual.start {
                ends + 1
            } else if Some(x) == dual.finish {
                ends
            } else {
                x - forest.points as u32 + width as u32
            }
        };
        let count = width + forest.parent.len() - forest.points;
        let mut parent = vec![u32::MAX; count];
        let mut own = vec![0.0; count];
        for x in 0..forest.parent.len() {
            let y = map(x as u32) as usize;
            parent[y] = map(forest.parent[x]);
            own[y] = forest.own[x];
        }
        let depth: Vec<usize> = (0..count)
            .map(|x| {
                let (mut d, mut y) = (0, parent[x]);
                while y != u32::MAX {
                    d += 1;
                    y = parent[y as usize];
                }
                d
            })
            .collect();
        let mut bottom_up: Vec<u32> = (0..count as u32).collect();
        bottom_up.sort_by_key(|&x| std::cmp::Reverse(depth[x as usize]));
        let mut common = vec![u32::MAX; width * width];
        let mut mark = vec![u32::MAX; count];
        for u in 0..width {
            let mut y = parent[u];
            while y != u32::MAX {
                mark[y as usize] = u as u32;
                y = parent[y as usize];
            }
            for v in 0..width {
                let mut y = parent[v];
                while y != u32::MAX && mark[y as usize] != u as u32 {
                    y = parent[y as usize];
                }
                common[u * width + v] = if u == v { u32::MAX } else { y };
            }
        }
        let mut sets = OddSets {
            parent,
            bottom_up,
            own,
            above: vec![0.0; count],
            common,
            width,
            adjustable: dual.odd_sets,
            crossing: vec![0; count],
        };
        sets.refresh();
        sets
    }

    fn refresh(&mut self) {
        for &x in self.bottom_up.iter().rev() {
            let up = self.parent[x as usize];
            let above = if up == u32::MAX {
                0.0
            } else {
                self.above[up as usize]
            };
            self.above[x as usize] = self.own[x as usize] + above;
        }
    }

    fn total(&self) -> f64 {
        self.own.iter().sum()
    }

    /// The sets separating nodes `u` and `v` (both below `width`).
    fn load(&self, u: usize, v: usize) -> f64 {
        let c = self.common[u * self.width + v];
        let both = if c == u32::MAX {
            0.0
        } else {
            self.above[c as usize]
        };
        self.above[u] + self.above[v] - 2.0 * both
    }

    /// One subgradient step of the sets' values from the legs of a 1-tree.
    fn step(&mut self, legs: &[(usize, usize)], t: f64) {
        self.crossing.fill(0);
        for &(u, v) in legs {
            self.crossing[u] += 1;
            self.crossing[v] += 1;
            let c = self.common[u * self.width + v];
            if c != u32::MAX {
                self.crossing[c as usize] -= 2;
            }
        }
        for &x in &self.bottom_up {
            let up = self.parent[x as usize];
            if up != u32::MAX {
                self.crossing[up as usize] += self.crossing[x as usize];
            }
        }
        for x in self.width..self.own.len() {
            self.own[x] = (self.own[x] + t * (1 - self.crossing[x]) as f64).max(0.0);
        }
        self.refresh();
    }
}

/// A 1-tree under penalties `pi`: its Lagrangian value `L(pi)` and every node's degree
/// (`degree[2n + 1]` is the start's, always 2); in the exact search also its legs (the tree's
/// edges and the start's edge to a stroke end).
struct OneTree {
    value: f64,
    degree: Vec<i32>,
    legs: Vec<(usize, usize)>,
}

/// The 1-tree value and degrees from the tree part's edges (`tree_cost` already includes their
/// penalties and `degree` counts them): adds the forced edges and the start's two edges.
fn close(
    nodes: &Nodes,
    pi: &[f64],
    tree_cost: f64,
    mut degree: Vec<i32>,
    mut legs: Vec<(usize, usize)>,
) -> OneTree {
    let n = nodes.strokes;
    let (finish, start) = (nodes.finish(), nodes.finish() + 1);
    let mut value = tree_cost;
    for s in 0..n {
        value += pi[2 * s] + pi[2 * s + 1];
        degree[2 * s] += 1;
        degree[2 * s + 1] += 1;
    }
    // O - P (forced) and O's cheapest edge to a stroke end.
    value += pi[start] + pi[finish];
    degree[start] += 1;
    degree[finish] += 1;
    let (v, w) = (0..2 * n)
        .map(|v| (v, nodes.from_start[v] + pi[v]))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
        .expect("at least one stroke");
    value += w + pi[start];
    degree[start] += 1;
    degree[v] += 1;
    legs.push((v, start));
    value -= 2.0 * pi.iter().sum::<f64>();
    OneTree {
        value,
        degree,
        legs,
    }
}

/// The 1-tree on the complete graph.
fn exact(nodes: &Nodes, pi: &[f64]) -> OneTree {
    let (cost, edges) = prim(nodes, pi);
    let mut degree = vec![0i32; nodes.finish() + 2];
    for &(u, v) in &edges {
        degree[u] += 1;
        degree[v] += 1;
    }
    close(nodes, pi, cost, degree, edges)
}

/// The tree part of the 1-tree on the complete graph under penalties `pi`: a minimum spanning
/// tree over "super nodes" (each stroke, whose forced edge it must hold, and `P`), where the
/// cost between two of them is the cheapest edge between their nodes. Prim's algorithm,
/// O(n^2). Returns its cost (penalties included) and its edges as node pairs.
fn prim(nodes: &Nodes, pi: &[f64]) -> (f64, Vec<(usize, usize)>) {
    let n = nodes.strokes;
    let finish = nodes.finish();
    // Super node t < n: stroke t (nodes 2t, 2t + 1); t = n: P, the tree's root.
    let mut in_tree = vec![false; n];
    // Best cost to the tree, and the edge (tree node, own node) that gives it.
    let mut key = vec![f64::INFINITY; n];
    let mut via = vec![(usize::MAX, usize::MAX); n];
    for t in 0..n {
        for v in [2 * t, 2 * t + 1] {
            let w = nodes.to_finish[v] + pi[finish] + pi[v];
            if w < key[t] {
                key[t] = w;
                via[t] = (finish, v);
            }
        }
    }
    let mut edges = Vec::with_capacity(n);
    let mut cost = 0.0;
    for _ in 0..n {
        let next = (0..n)
            .filter(|&t| !in_tree[t])
            .min_by(|&a, &b| key[a].total_cmp(&key[b]).then(a.cmp(&b)))
            .expect("a stroke is left");
        in_tree[next] = true;
        cost += key[next];
        edges.push(via[next]);
        // Relax from the two ends just added.
        for t in 0..n {
            if in_tree[t] {
                continue;
            }
            for u in [2 * next, 2 * next + 1] {
                let piu = pi[u];
                for v in [2 * t, 2 * t + 1] {
                    let w = nodes.pair(u, v) + piu + pi[v];
                    if w < key[t] {
                        key[t] = w;
                        via[t] = (u, v);
                    }
                }
            }
        }
    }
    (cost, edges)
}

/// Candidate edges of the sparse search: (node, node, cost) between different super nodes.
fn sparse_edges(nodes: &Nodes, ends: &[Ends]) -> Vec<(u32, u32, f64)> {
    let n = nodes.strokes;
    let finish = nodes.finish();
    let cost = |u: usize, v: usize| {
        if v == finish {
            nodes.to_finish[u]
        } else {
            nodes.pair(u, v)
        }
    };
    let near = NearestEnds::new(ends, SPARSE_NEIGHBOURS);
    let mut edges: Vec<(u32, u32, f64)> = Vec::new();
    for u in 0..2 * n {
        for &v in near.of(u) {
            let (a, b) = (u.min(v as usize), u.max(v as usize));
            edges.push((a as u32, b as u32, cost(a, b)));
        }
        edges.push((u as u32, finish as u32, cost(u, finish)));
    }
    // The complete graph's minimum spanning tree (no penalties) keeps the graph connected.
    let (_, mst) = prim(nodes, &vec![0.0; finish + 2]);
    for (u, v) in mst {
        let (a, b) = (u.min(v), u.max(v));
        edges.push((a as u32, b as u32, cost(a, b)));
    }
    edges.sort_by_key(|e| (e.0, e.1));
    edges.dedup_by(|a, b| (a.0, a.1) == (b.0, b.1));
    edges
}

/// The 1-tree on the sparse candidate graph (Kruskal over super nodes).
fn sparse(nodes: &Nodes, pi: &[f64], edges: &[(u32, u32, f64)], order: &mut Vec<u32>) -> OneTree {
    let n = nodes.strokes;
    let finish = nodes.finish();
    let weight = |e: &(u32, u32, f64)| e.2 + pi[e.0 as usize] + pi[e.1 as usize];
    // The last step's order, with any new edges: nearly sorted under slowly changing
    // penalties, which the (adaptive, stable) merge sort takes in near-linear time.
    order.extend(order.len() as u32..edges.len() as u32);
    order.sort_by(|&a, &b| {
        weight(&edges[a as usize])
            .total_cmp(&weight(&edges[b as usize]))
            .then(a.cmp(&b))
    });
    let super_of = |v: usize| if v == finish { n } else { v / 2 };
    let mut parent: Vec<usize> = (0..=n).collect();
    fn find(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    let mut degree = vec![0i32; finish + 2];
    let mut cost = 0.0;
    let mut joined = 0;
    for &e in order.iter() {
        let e = &edges[e as usize];
        let (a, b) = (
            find(&mut parent, super_of(e.0 as usize)),
            find(&mut parent, super_of(e.1 as usize)),
        );
        if a != b {
            parent[a] = b;
            cost += weight(e);
            degree[e.0 as usize] += 1;
            degree[e.1 as usize] += 1;
            joined += 1;
            if joined == n {
                break;
            }
        }
    }
    close(nodes, pi, cost, degree, Vec::new())
}

/// The Held-Karp bound of the pen-up travel of any order of strokes with these ends that starts
/// at `start` and finishes at `finish` (`None`: free, the leg costs nothing). `iterations` caps
/// the subgradient steps.
pub fn held_karp(
    ends: &[Ends],
    start: Option<DVec2>,
    finish: Option<DVec2>,
    iterations: usize,
) -> f64 {
    held_karp_with(ends, start, finish, iterations, EXACT_STROKES, None)
}

/// `held_karp` on the leg costs less the moats' loads, plus all the moats: a Lagrangian bound.
/// Every order's legs cross each odd set of points at least once, so for moats `y_S >= 0` its
/// travel is at least its cost under `c(u, v) - (moats separating u, v)` plus `sum y_S`, and
/// the 1-trees bound that cost from below. The multipliers need not be a feasible dual here, so
/// a free start's edge to the first stroke end counts as a leg of cost 0 (minus the moats
/// around that end; likewise a free finish) and no moat is dropped. Where the dual's sets are
/// all odd (an exact matching's blossoms) the exact search moves their values too
/// (`OddSets`). Often above both the Held-Karp and the moat bound (the stool's score layer:
/// 1 209 mm against 837 and 1 099 with grown moats).
pub fn held_karp_moats(
    ends: &[Ends],
    start: Option<DVec2>,
    finish: Option<DVec2>,
    iterations: usize,
    dual: &MoatDual,
) -> f64 {
    held_karp_with(ends, start, finish, iterations, EXACT_STROKES, Some(dual))
}

/// `held_karp` (plus the moats, with a dual), with the stroke count above which the penalty
/// search goes sparse.
fn held_karp_with(
    ends: &[Ends],
    start: Option<DVec2>,
    finish: Option<DVec2>,
    iterations: usize,
    exact_strokes: usize,
    dual: Option<&MoatDual>,
) -> f64 {
    let n = ends.len();
    if n == 0 {
        return match (start, finish) {
            (Some(a), Some(b)) => a.distance(b),
            _ => 0.0,
        };
    }
    let use_exact = n <= exact_strokes;
    let mut points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
    let leg = |to: Option<DVec2>| -> Vec<f64> {
        points
            .iter()
            .map(|p| to.map_or(0.0, |q| q.distance(*p)))
            .collect()
    };
    let (mut from_start, mut to_finish) = (leg(start), leg(finish));
    let (mut matrix, mut sets) = (None, None);
    match dual {
        Some(m) if use_exact => {
            let mut distances = vec![0.0; 4 * n * n];
            for u in 0..2 * n {
                for v in 0..2 * n {
                    distances[u * 2 * n + v] = points[u].distance(points[v]);
                }
            }
            matrix = Some(distances);
            sets = Some(OddSets::new(m, n));
        }
        Some(m) => {
            // A free start's edge to its first stroke end is no leg, but counting it as one
            // (cost 0) makes the moats around that end odd again (Lagrange multipliers need
            // not be feasible): it costs minus the moats around the end.
            for v in 0..2 * n {
                from_start[v] -= m.start.map_or(m.around(v as u32), |o| m.load(v as u32, o));
                to_finish[v] -= m.finish.map_or(m.around(v as u32), |p| m.load(v as u32, p));
            }
        }
        None => {}
    }
    points.push(finish.unwrap_or(DVec2::ZERO));
    let mut nodes = Nodes {
        points,
        strokes: n,
        from_start,
        to_finish,
        matrix,
        dual: if use_exact { None } else { dual },
        sets,
    };
    nodes.unload_start_and_finish(start, finish);
    let adjustable = nodes.sets.as_ref().is_some_and(|s| s.adjustable);
    // What the multipliers add back: the sets' values (fixed in the sparse search).
    let added = |nodes: &Nodes| match (&nodes.sets, dual) {
        (Some(sets), _) => sets.total(),
        (None, Some(m)) => m.total(),
        (None, None) => 0.0,
    };
    // An upper bound for the step size: the nearest-neighbour order (from the first stroke's
    // start for a free start, which costs at least as much as the free start's best).
    let from = start.unwrap_or(ends[0].a);
    let upper = travel(
        &oriented(&nearest_neighbour(ends, from), ends),
        from,
        finish,
    );
    let mut edges = if use_exact {
        Vec::new()
    } else {
        sparse_edges(&nodes, ends)
    };
    let mut known: HashSet<(u32, u32)> = edges.iter().map(|e| (e.0, e.1)).collect();
    let iterations = if use_exact {
        iterations
    } else {
        iterations.min(SPARSE_ITERATIONS)
    };
    let mut order = Vec::new();
    let mut best_exact = f64::NEG_INFINITY;
    // The exact 1-tree under `pi` (its value is a valid bound); in the sparse search its edges
    // join the candidate graph, so the sparse trees follow the exact ones more closely.
    let mut exact_check = |nodes: &Nodes, pi: &[f64], edges: &mut Vec<(u32, u32, f64)>| {
        let (cost, tree) = prim(nodes, pi);
        let mut degree = vec![0i32; nodes.finish() + 2];
        for &(u, v) in &tree {
            degree[u] += 1;
            degree[v] += 1;
            let (a, b) = (u.min(v) as u32, u.max(v) as u32);
            if known.insert((a, b)) {
                let c = if b as usize == nodes.finish() {
                    nodes.to_finish[a as usize]
                } else {
                    nodes.pair(a as usize, b as usize)
                };
                edges.push((a, b, c));
            }
        }
        let value = close(nodes, pi, cost, degree, Vec::new()).value + added(nodes);
        best_exact = best_exact.max(value);
    };
    let one_tree = |nodes: &Nodes, pi: &[f64], edges: &[(u32, u32, f64)], order: &mut Vec<u32>| {
        if use_exact {
            exact(nodes, pi)
        } else {
            sparse(nodes, pi, edges, order)
        }
    };
    // The ascent of LKH (Helsgaun 2000, section 4.1): steps `t (0.7 g + 0.3 g_previous)` with
    // `g = degree - 2`; in the first period `t` doubles while the bound rises; after each period
    // of steps the period and `t` halve, and a period whose last step still improved doubles.
    let mut pi = vec![0.0; 2 * n + 2];
    let mut tree = one_tree(&nodes, &pi, &edges, &mut order);
    let mut best = (tree.value + added(&nodes), pi.clone());
    let mut t = FIRST_STEP * upper / (n as f64 + 1.0);
    let mut period = if use_exact {
        n.max(100)
    } else {
        n.clamp(100, SPARSE_PERIOD)
    };
    let mut initial_phase = true;
    let mut previous: Vec<i32> = tree.degree.iter().map(|d| d - 2).collect();
    let mut steps = 0;
    'ascent: while t > 1e-9 * upper.max(1e-9) && period > 0 {
        let mut p = 1;
        while p <= period {
            if steps >= iterations || tree.degree.iter().all(|&d| d == 2) {
                // Out of steps, or the 1-tree is a tour (the bound is the optimum).
                break 'ascent;
            }
            steps += 1;
            for ((x, &d), &last) in pi.iter_mut().zip(&tree.degree).zip(&previous) {
                *x += t * (0.7 * (d - 2) as f64 + 0.3 * last as f64);
            }
            previous = tree.degree.iter().map(|d| d - 2).collect();
            if adjustable {
                if let Some(sets) = nodes.sets.as_mut() {
                    sets.step(&tree.legs, t);
                }
                nodes.unload_start_and_finish(start, finish);
            }
            tree = one_tree(&nodes, &pi, &edges, &mut order);
            if !use_exact && steps % EXACT_EVERY == 0 {
                exact_check(&nodes, &best.1, &mut edges);
            }
            let value = tree.value + added(&nodes);
            if value > best.0 {
                best = (value, pi.clone());
                if initial_phase {
                    t *= 2.0;
                }
                if p == period {
                    period *= 2;
                }
            } else if initial_phase && p > period / 2 {
                initial_phase = false;
                p = 0;
                t *= 0.75;
            }
            p += 1;
        }
        period /= 2;
        t /= 2.0;
    }
    if use_exact {
        best.0
    } else {
        exact_check(&nodes, &best.1, &mut edges);
        best_exact
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::{an_order, optimum, random_ends};
    use tuckplot::seeded::Rng;

    #[test]
    fn never_above_the_optimum_and_close_to_it() {
        let mut state = Rng::new(12345);
        let (mut ratios, mut flat) = (Vec::new(), Vec::new());
        for case in 0..24 {
            let ends = random_ends(3 + case % 7, &mut state);
            let o = Some(DVec2::new(10.0, -5.0));
            let p = Some(DVec2::new(-3.0, 40.0));
            for (start, finish) in [(o, p), (o, None), (None, p), (None, None)] {
                let opt = optimum(&ends, start, finish);
                let hk = held_karp(&ends, start, finish, 1000);
                assert!(
                    hk <= opt * (1.0 + 1e-12),
                    "bound {hk} above the optimum {opt}"
                );
                ratios.push(hk / opt);
                // No subgradient steps: the minimum 1-tree alone.
                flat.push(held_karp(&ends, start, finish, 1) / opt);
            }
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        // Measured: 0.968 with the search, 0.46 without it.
        assert!(
            mean(&ratios) > 0.95,
            "mean bound / optimum {}",
            mean(&ratios)
        );
        assert!(mean(&ratios) > mean(&flat) + 0.05);
    }

    #[test]
    fn strokes_in_a_row() {
        // Strokes [2k + 1, 2k + 2] on the x axis, out from the origin and back: every order
        // drives at least 1 mm per gap and back from the far end, 120 mm in all, and the
        // subtour LP (the limit of the bound) is 120 too (every cut across the axis is
        // crossed twice, once by a stroke's forced edge inside a stroke). Collinear ties slow
        // the subgradient search here: measured 98.1 mm (40.0 with a free finish, exact).
        let ends: Vec<Ends> = (0..40)
            .map(|k| Ends {
                a: DVec2::new(2.0 * k as f64 + 2.0, 0.0),
                b: DVec2::new(2.0 * k as f64 + 1.0, 0.0),
            })
            .collect();
        let hk = held_karp(&ends, Some(DVec2::ZERO), Some(DVec2::ZERO), 20_000);
        assert!(hk <= 120.0 + 1e-9 && hk > 0.8 * 120.0, "{hk}");
        let hk = held_karp(&ends, Some(DVec2::ZERO), None, 20_000);
        assert!((hk - 40.0).abs() < 1e-6, "{hk}");
    }

    #[test]
    fn the_sparse_search_with_moats_is_valid_too() {
        let mut state = Rng::new(31);
        let ends = random_ends(9, &mut state);
        for (o, p) in [
            (Some(DVec2::ZERO), Some(DVec2::new(50.0, 0.0))),
            (None, None),
        ] {
            let dual = MoatDual::grow(&ends, o, p);
            let exact = held_karp_with(&ends, o, p, 1000, usize::MAX, Some(&dual));
            let sparse = held_karp_with(&ends, o, p, 1000, 0, Some(&dual));
            let opt = optimum(&ends, o, p);
            assert!(exact <= opt * (1.0 + 1e-9) && sparse <= opt * (1.0 + 1e-9));
            assert!(sparse > 0.9 * exact, "sparse {sparse}, exact {exact}");
        }
    }

    #[test]
    fn the_sparse_search_gives_a_valid_bound_near_the_exact_one() {
        let mut state = Rng::new(99);
        let ends = random_ends(600, &mut state);
        let (o, p) = (Some(DVec2::ZERO), Some(DVec2::new(100.0, 0.0)));
        let exact = held_karp_with(&ends, o, p, 300, usize::MAX, None);
        let sparse = held_karp_with(&ends, o, p, 300, 0, None);
        let ours = an_order(&ends, Some(DVec2::ZERO), p);
        assert!(exact <= ours && sparse <= ours, "{exact} {sparse} {ours}");
        assert!(sparse > 0.97 * exact, "sparse {sparse} exact {exact}");
    }
}
