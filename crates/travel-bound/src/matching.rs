//! Minimum-cost perfect matching with an optimal dual: Edmonds' blossom algorithm (Edmonds
//! 1965; the primal-dual form with all exposed vertices growing trees at once, as in Galil's
//! 1986 survey), for the exact matching bound of `moat.rs`.
//!
//! The dual is kept in *crossing* form: a potential `y_v` of every vertex (any sign) and a
//! value `z_B >= 0` of every odd set `B` the algorithm shrank into a blossom, such that every
//! edge's reduced cost `c(u, v) - y_u - y_v - (z of the blossoms holding exactly one of u, v)`
//! is at least 0. A perfect matching crosses every odd set at least once and meets every vertex
//! once, so `sum y + sum z` is at most the cost of every perfect matching (LP duality). The
//! algorithm keeps the matched edges and the blossoms' cycle edges tight (reduced cost 0,
//! within `TIGHT`), so at the end the dual equals the matching's cost.
//!
//! Internally each vertex keeps `pot[v] = y_v + (z of the blossoms holding v)`: an edge
//! between two top-level blossoms then costs `c - pot[u] - pot[v]`, and a dual step on a
//! top-level blossom moves the `pot` of its vertices only. Each stage labels the top-level
//! blossoms with an exposed base outer (roots) and alternates: scan outer vertices for tight
//! edges (grow a tree by an unlabeled blossom and its mate, shrink an odd cycle of one tree into
//! a blossom, or augment between two trees, which ends the stage); when none is left, step the
//! duals by the largest amount that keeps them feasible (outer `+delta`, inner `-delta`): up to
//! the first edge from an outer vertex to an unlabeled blossom, half the first edge between
//! two outer blossoms, or the first inner blossom's `z` reaching 0 (it is expanded). O(m) per
//! dual step, at most `n / 2` stages; it is for bounds, not for the plotting path.

/// Reduced costs at most this are tight (millimetre costs: far below any length that matters,
/// far above the rounding of the sums).
const TIGHT: f64 = 1e-9;

const NONE: u32 = u32::MAX;

/// A minimum-cost perfect matching and its optimal dual.
pub struct Matching {
    /// The vertex matched to each vertex.
    pub mate: Vec<u32>,
    /// Sum of the matched edges' costs.
    pub cost: f64,
    /// `y_v` plus the `z` of every blossom holding `v`, per vertex.
    pub pot: Vec<f64>,
    /// The enclosing blossom of each node (vertices `0..n`, then blossom ids), or `NONE`.
    pub parent: Vec<u32>,
    /// The dual `z` of each node (0 for vertices and unused ids).
    pub z: Vec<f64>,
}

#[derive(Clone, Copy, PartialEq)]
enum Label {
    Unlabeled,
    Outer,
    Inner,
}

/// What the dual step makes tight.
enum Event {
    Scan(u32),
    Expand(u32),
}

struct Solver<'a> {
    n: usize,
    edges: &'a [(u32, u32, f64)],
    adjacent: Vec<Vec<u32>>,
    pot: Vec<f64>,
    mate: Vec<u32>,
    /// Per node (vertices `0..n`, blossoms `n..2n`).
    parent: Vec<u32>,
    /// A blossom's sub-blossoms around its odd cycle, the base's first.
    children: Vec<Vec<u32>>,
    /// `cycle[b][i] = (a, c)`: the edge from vertex `a` in `children[b][i]` to vertex `c` in
    /// the next child (cyclically); the odd-numbered ones are matched.
    cycle: Vec<Vec<(u32, u32)>>,
    base: Vec<u32>,
    z: Vec<f64>,
    in_use: Vec<bool>,
    label: Vec<Label>,
    /// The edge (outside vertex, inside vertex) a labeled top-level node was reached by;
    /// `(NONE, NONE)` for a root.
    from: Vec<(u32, u32)>,
    /// The top-level node holding each vertex.
    top: Vec<u32>,
    unused: Vec<u32>,
    queue: Vec<u32>,
    mark: Vec<u32>,
    stamp: u32,
}

/// The minimum-cost perfect matching of the graph on vertices `0..n` with these edges
/// `(u, v, cost)`, and its dual; `None` if the graph has no perfect matching.
pub fn min_cost_perfect(n: usize, edges: &[(u32, u32, f64)]) -> Option<Matching> {
    if n % 2 == 1 {
        return None;
    }
    let mut adjacent = vec![Vec::new(); n];
    for (e, &(u, v, _)) in edges.iter().enumerate() {
        if u != v {
            adjacent[u as usize].push(e as u32);
            adjacent[v as usize].push(e as u32);
        }
    }
    let nodes = 2 * n.max(1);
    let mut solver = Solver {
        n,
        edges,
        adjacent,
        pot: vec![0.0; n],
        mate: vec![NONE; n],
        parent: vec![NONE; nodes],
        children: vec![Vec::new(); nodes],
        cycle: vec![Vec::new(); nodes],
        base: (0..nodes as u32).collect(),
        z: vec![0.0; nodes],
        in_use: vec![false; nodes],
        label: vec![Label::Unlabeled; nodes],
        from: vec![(NONE, NONE); nodes],
        top: (0..n as u32).collect(),
        unused: (n as u32..nodes as u32).rev().collect(),
        queue: Vec::new(),
        mark: vec![0; nodes],
        stamp: 0,
    };
    for _ in 0..n / 2 {
        solver.stage()?;
    }
    let cost = (0..n)
        .filter(|&v| (solver.mate[v] as usize) > v)
        .map(|v| solver.edge_cost(v as u32, solver.mate[v]))
        .sum();
    Some(Matching {
        mate: solver.mate,
        cost,
        pot: solver.pot,
        parent: solver.parent,
        z: solver.z,
    })
}

impl Solver<'_> {
    fn other(&self, e: u32, x: u32) -> u32 {
        let (u, v, _) = self.edges[e as usize];
        if u == x { v } else { u }
    }

    fn slack(&self, e: u32) -> f64 {
        let (u, v, c) = self.edges[e as usize];
        c - self.pot[u as usize] - self.pot[v as usize]
    }

    /// The cheapest edge between two matched vertices (the one the matching used is tight;
    /// parallel edges may exist).
    fn edge_cost(&self, u: u32, v: u32) -> f64 {
        self.adjacent[u as usize]
            .iter()
            .filter(|&&e| self.other(e, u) == v)
            .map(|&e| self.edges[e as usize].2)
            .fold(f64::INFINITY, f64::min)
    }

    fn leaves(&self, b: u32, out: &mut Vec<u32>) {
        let mut stack = vec![b];
        while let Some(x) = stack.pop() {
            if (x as usize) < self.n {
                out.push(x);
            } else {
                stack.extend(self.children[x as usize].iter().copied());
            }
        }
    }

    fn push_leaves(&mut self, b: u32) {
        let mut leaves = std::mem::take(&mut self.queue);
        self.leaves(b, &mut leaves);
        self.queue = leaves;
    }

    /// The child of blossom `b` that holds vertex `v`.
    fn child_holding(&self, b: u32, v: u32) -> u32 {
        let mut c = v;
        while self.parent[c as usize] != b {
            c = self.parent[c as usize];
        }
        c
    }

    /// One stage: grow trees from every exposed blossom until an augmentation; `None` when
    /// the duals can grow without bound (no perfect matching).
    fn stage(&mut self) -> Option<()> {
        self.label.fill(Label::Unlabeled);
        self.queue.clear();
        for v in 0..self.n as u32 {
            let b = self.top[v as usize];
            if self.mate[v as usize] == NONE && self.label[b as usize] == Label::Unlabeled {
                debug_assert_eq!(self.base[b as usize], v, "an exposed vertex is a base");
                self.label[b as usize] = Label::Outer;
                self.from[b as usize] = (NONE, NONE);
                self.push_leaves(b);
            }
        }
        loop {
            while let Some(x) = self.queue.pop() {
                for i in 0..self.adjacent[x as usize].len() {
                    let e = self.adjacent[x as usize][i];
                    let y = self.other(e, x);
                    let (bx, by) = (self.top[x as usize], self.top[y as usize]);
                    if bx == by || self.slack(e) > TIGHT {
                        continue;
                    }
                    match self.label[by as usize] {
                        Label::Inner => {}
                        Label::Unlabeled => self.grow(x, y),
                        Label::Outer => match self.common_ancestor(bx, by) {
                            Some(lca) => self.shrink(lca, x, y),
                            None => {
                                self.augment_to_root(x, y);
                                self.augment_to_root(y, x);
                                return Some(());
                            }
                        },
                    }
                }
            }
            let (delta, event) = self.dual_step()?;
            for v in 0..self.n {
                match self.label[self.top[v] as usize] {
                    Label::Outer => self.pot[v] += delta,
                    Label::Inner => self.pot[v] -= delta,
                    Label::Unlabeled => {}
                }
            }
            for b in self.n..2 * self.n {
                if self.in_use[b] && self.parent[b] == NONE {
                    match self.label[b] {
                        Label::Outer => self.z[b] += delta,
                        Label::Inner => self.z[b] -= delta,
                        Label::Unlabeled => {}
                    }
                }
            }
            match event {
                Event::Scan(x) => self.queue.push(x),
                Event::Expand(b) => {
                    self.z[b as usize] = 0.0;
                    self.expand(b);
                    // Children left unlabeled may have tight edges to outer vertices.
                    for v in 0..self.n as u32 {
                        if self.label[self.top[v as usize] as usize] == Label::Outer {
                            self.queue.push(v);
                        }
                    }
                }
            }
        }
    }

    /// The largest feasible dual step and what it makes tight.
    fn dual_step(&self) -> Option<(f64, Event)> {
        let mut best: Option<(f64, Event)> = None;
        let mut offer = |d: f64, event: Event| {
            if best.as_ref().is_none_or(|b| d < b.0) {
                best = Some((d, event));
            }
        };
        for x in 0..self.n as u32 {
            let bx = self.top[x as usize];
            if self.label[bx as usize] != Label::Outer {
                continue;
            }
            for &e in &self.adjacent[x as usize] {
                let by = self.top[self.other(e, x) as usize];
                if by == bx {
                    continue;
                }
                match self.label[by as usize] {
                    Label::Unlabeled => offer(self.slack(e), Event::Scan(x)),
                    Label::Outer => offer(self.slack(e) / 2.0, Event::Scan(x)),
                    Label::Inner => {}
                }
            }
        }
        for b in self.n..2 * self.n {
            if self.in_use[b] && self.parent[b] == NONE && self.label[b] == Label::Inner {
                offer(self.z[b], Event::Expand(b as u32));
            }
        }
        best.map(|(d, e)| (d.max(0.0), e))
    }

    /// The outer node two levels up the tree from outer node `s`, or `NONE` at a root.
    fn up(&self, s: u32) -> u32 {
        let (t, _) = self.from[s as usize];
        if t == NONE {
            return NONE;
        }
        let (s2, _) = self.from[self.top[t as usize] as usize];
        self.top[s2 as usize]
    }

    /// The nearest common outer ancestor of two outer top-level nodes, `None` if they are in
    /// different trees.
    fn common_ancestor(&mut self, mut a: u32, mut b: u32) -> Option<u32> {
        self.stamp += 1;
        let stamp = self.stamp;
        while a != NONE || b != NONE {
            for x in [&mut a, &mut b] {
                if *x != NONE {
                    if self.mark[*x as usize] == stamp {
                        return Some(*x);
                    }
                    self.mark[*x as usize] = stamp;
                    *x = self.up(*x);
                }
            }
        }
        None
    }

    /// Label the unlabeled blossom holding `y` inner (reached from outer `x`) and its mate's
    /// blossom outer.
    fn grow(&mut self, x: u32, y: u32) {
        let by = self.top[y as usize];
        self.label[by as usize] = Label::Inner;
        self.from[by as usize] = (x, y);
        let b0 = self.base[by as usize];
        let m = self.mate[b0 as usize];
        let bm = self.top[m as usize];
        self.label[bm as usize] = Label::Outer;
        self.from[bm as usize] = (b0, m);
        self.push_leaves(bm);
    }

    /// Shrink the cycle the tight edge `(x, y)` closes through their common ancestor `lca`.
    fn shrink(&mut self, lca: u32, x: u32, y: u32) {
        let b = self.unused.pop().expect("at most n / 2 blossoms");
        // The tree nodes from each end up to (not including) the ancestor.
        let path = |mut node: u32| {
            let mut nodes = Vec::new();
            while node != lca {
                nodes.push(node);
                node = self.top[self.from[node as usize].0 as usize];
            }
            nodes
        };
        let (xs, ys) = (path(self.top[x as usize]), path(self.top[y as usize]));
        let mut children = vec![lca];
        let mut cycle = Vec::new();
        for &c in xs.iter().rev() {
            children.push(c);
            cycle.push(self.from[c as usize]);
        }
        cycle.push((x, y));
        for &c in &ys {
            children.push(c);
            let (p, q) = self.from[c as usize];
            cycle.push((q, p));
        }
        let bu = b as usize;
        self.in_use[bu] = true;
        self.parent[bu] = NONE;
        self.base[bu] = self.base[lca as usize];
        self.z[bu] = 0.0;
        self.label[bu] = Label::Outer;
        self.from[bu] = self.from[lca as usize];
        for &c in &children {
            self.parent[c as usize] = b;
            if self.label[c as usize] == Label::Inner {
                // Its vertices are outer now.
                self.push_leaves(c);
            }
        }
        self.children[bu] = children;
        self.cycle[bu] = cycle;
        let mut leaves = Vec::new();
        self.leaves(b, &mut leaves);
        for v in leaves {
            self.top[v as usize] = b;
        }
    }

    /// Match `s` to `j` outside its top-level blossom, then flip the path up to its root.
    fn augment_to_root(&mut self, mut s: u32, mut j: u32) {
        loop {
            let bs = self.top[s as usize];
            self.rebase(bs, s);
            self.mate[s as usize] = j;
            let (t, _) = self.from[bs as usize];
            if t == NONE {
                return;
            }
            let bt = self.top[t as usize];
            let (s2, t2) = self.from[bt as usize];
            self.rebase(bt, t2);
            self.mate[t2 as usize] = s2;
            (s, j) = (s2, t2);
        }
    }

    /// Make vertex `v` the base of blossom `b`: flip the matching along the even side of the
    /// cycle from the child holding `v` to the base child.
    fn rebase(&mut self, b: u32, v: u32) {
        if (b as usize) < self.n {
            return;
        }
        let c = self.child_holding(b, v);
        self.rebase(c, v);
        let bu = b as usize;
        let k = self.children[bu].len();
        let i = self.children[bu]
            .iter()
            .position(|&x| x == c)
            .expect("a child");
        if i > 0 {
            // The even side: forward from an odd child, backward from an even one; the
            // even-numbered edges on it become matched.
            let newly: Vec<usize> = if i % 2 == 1 {
                (i + 1..k).step_by(2).collect()
            } else {
                (0..i - 1).step_by(2).collect()
            };
            for j in newly {
                let (a, d) = self.cycle[bu][j];
                let ca = self.child_holding(b, a);
                self.rebase(ca, a);
                let cd = self.child_holding(b, d);
                self.rebase(cd, d);
                self.mate[a as usize] = d;
                self.mate[d as usize] = a;
            }
            self.children[bu].rotate_left(i);
            self.cycle[bu].rotate_left(i);
        }
        self.base[bu] = v;
    }

    /// Expand the inner top-level blossom `b` (its `z` is 0): its children become top-level,
    /// those on the even side from the entry child to the base child keep the tree alternating.
    fn expand(&mut self, b: u32) {
        let bu = b as usize;
        let children = std::mem::take(&mut self.children[bu]);
        let cycle = std::mem::take(&mut self.cycle[bu]);
        let k = children.len();
        let mut leaves = Vec::new();
        for &c in &children {
            self.parent[c as usize] = NONE;
            self.label[c as usize] = Label::Unlabeled;
            leaves.clear();
            self.leaves(c, &mut leaves);
            for &v in &leaves {
                self.top[v as usize] = c;
            }
        }
        let (s, t) = self.from[bu];
        let entry = self.top[t as usize];
        let mut j = children.iter().position(|&x| x == entry).expect("a child");
        self.label[entry as usize] = Label::Inner;
        self.from[entry as usize] = (s, t);
        let forward = j % 2 == 1;
        // The edge from child j to the next child on the path, oriented (in j, in next).
        let step = |j: usize| -> (usize, (u32, u32)) {
            if forward {
                ((j + 1) % k, cycle[j])
            } else {
                let (a, d) = cycle[j - 1];
                (j - 1, (d, a))
            }
        };
        while j != 0 {
            let (outer, matched) = step(j);
            let oc = children[outer];
            self.label[oc as usize] = Label::Outer;
            self.from[oc as usize] = matched;
            self.push_leaves(oc);
            let (inner, edge) = step(outer);
            let ic = children[inner];
            self.label[ic as usize] = Label::Inner;
            self.from[ic as usize] = edge;
            j = inner;
        }
        self.in_use[bu] = false;
        self.label[bu] = Label::Unlabeled;
        self.unused.push(b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tuckplot::seeded::Rng;

    fn next(rng: &mut Rng) -> f64 {
        rng.unit()
    }

    /// The cheapest perfect matching by dynamic programming over subsets (the lowest
    /// unmatched vertex takes each partner in turn).
    fn optimum(n: usize, edges: &[(u32, u32, f64)]) -> Option<f64> {
        let mut cost = vec![vec![f64::INFINITY; n]; n];
        for &(u, v, c) in edges {
            let (u, v) = (u as usize, v as usize);
            cost[u][v] = cost[u][v].min(c);
            cost[v][u] = cost[v][u].min(c);
        }
        let full = (1usize << n) - 1;
        let mut best = vec![f64::INFINITY; 1 << n];
        best[0] = 0.0;
        for set in 1..=full {
            if set.count_ones() % 2 == 1 {
                continue;
            }
            let u = set.trailing_zeros() as usize;
            for (v, &c) in cost[u].iter().enumerate().skip(u + 1) {
                if set & (1 << v) != 0 {
                    let rest = set & !(1 << u) & !(1 << v);
                    best[set] = best[set].min(best[rest] + c);
                }
            }
        }
        best[full].is_finite().then_some(best[full])
    }

    /// The dual value `sum y + sum z` and the smallest reduced cost over all edges.
    fn dual_check(m: &Matching, n: usize, edges: &[(u32, u32, f64)]) -> (f64, f64) {
        let holding = |v: u32| {
            let mut chain = Vec::new();
            let mut x = m.parent[v as usize];
            while x != NONE {
                chain.push(x);
                x = m.parent[x as usize];
            }
            chain
        };
        let mut value = 0.0;
        for v in 0..n as u32 {
            let chain = holding(v);
            value += m.pot[v as usize] - chain.iter().map(|&b| m.z[b as usize]).sum::<f64>();
            for &b in &chain {
                assert!(
                    m.z[b as usize] >= -1e-9,
                    "z of blossom {b}: {}",
                    m.z[b as usize]
                );
            }
        }
        let mut blossoms: Vec<u32> = (0..n as u32).flat_map(holding).collect();
        blossoms.sort_unstable();
        blossoms.dedup();
        value += blossoms.iter().map(|&b| m.z[b as usize]).sum::<f64>();
        let mut least = f64::INFINITY;
        for &(u, v, c) in edges {
            let (cu, cv) = (holding(u), holding(v));
            let both: f64 = cu
                .iter()
                .filter(|b| cv.contains(b))
                .map(|&b| m.z[b as usize])
                .sum();
            let reduced = c - m.pot[u as usize] - m.pot[v as usize] + 2.0 * both;
            least = least.min(reduced);
        }
        (value, least)
    }

    fn check(n: usize, edges: &[(u32, u32, f64)]) {
        let expected = optimum(n, edges);
        let found = min_cost_perfect(n, edges);
        match (expected, found) {
            (None, None) => {}
            (Some(opt), Some(m)) => {
                for v in 0..n {
                    assert_eq!(m.mate[m.mate[v] as usize] as usize, v, "mates of {v}");
                }
                assert!((m.cost - opt).abs() < 1e-7, "cost {} against {opt}", m.cost);
                let (value, least) = dual_check(&m, n, edges);
                assert!(least > -1e-7, "an edge's reduced cost is {least}");
                assert!((value - opt).abs() < 1e-7, "dual {value} against {opt}");
            }
            (e, f) => panic!("expected {e:?}, found {}", f.is_some()),
        }
    }

    #[test]
    fn matches_the_optimum_of_random_graphs_with_a_tight_dual() {
        let mut state = Rng::new(99);
        for case in 0..400 {
            let n = 2 * (1 + case % 7);
            let density = 0.3 + 0.7 * next(&mut state);
            let mut edges = Vec::new();
            for u in 0..n as u32 {
                for v in u + 1..n as u32 {
                    if next(&mut state) < density {
                        // Small integer costs make ties (and blossoms) common.
                        let c = if case % 2 == 0 {
                            (next(&mut state) * 5.0).floor()
                        } else {
                            next(&mut state) * 100.0
                        };
                        edges.push((u, v, c));
                    }
                }
            }
            check(n, &edges);
        }
    }

    #[test]
    fn matches_the_optimum_of_points_in_the_plane() {
        let mut state = Rng::new(5);
        for case in 0..100 {
            let n = 4 + 2 * (case % 6);
            let p: Vec<(f64, f64)> = (0..n)
                .map(|_| (next(&mut state) * 10.0, next(&mut state) * 10.0))
                .collect();
            let mut edges = Vec::new();
            for u in 0..n {
                for v in u + 1..n {
                    let d = ((p[u].0 - p[v].0).powi(2) + (p[u].1 - p[v].1).powi(2)).sqrt();
                    edges.push((u as u32, v as u32, d));
                }
            }
            check(n, &edges);
        }
    }

    #[test]
    fn nested_blossoms_of_odd_cycles() {
        // Two triangles joined by one long edge, and a pentagon of triangles: cheap odd
        // cycles that must be shrunk (and expanded) to find the optimum.
        let triangles = [
            (0, 1, 1.0),
            (1, 2, 1.0),
            (0, 2, 1.0),
            (3, 4, 1.0),
            (4, 5, 1.0),
            (3, 5, 1.0),
            (2, 3, 10.0),
        ];
        check(6, &triangles);
        let mut edges = Vec::new();
        for t in 0..5u32 {
            let (a, b, c) = (3 * t, 3 * t + 1, 3 * t + 2);
            edges.extend([(a, b, 1.0), (b, c, 1.0), (a, c, 1.0)]);
            edges.push((c, (3 * t + 3) % 15, 2.0));
        }
        edges.push((15, 0, 7.0));
        check(16, &edges);
    }

    #[test]
    fn no_perfect_matching_is_none() {
        assert!(min_cost_perfect(3, &[(0, 1, 1.0), (1, 2, 1.0)]).is_none());
        // A star: the centre can take one leaf only.
        assert!(min_cost_perfect(4, &[(0, 1, 1.0), (0, 2, 1.0), (0, 3, 1.0)]).is_none());
    }
}
