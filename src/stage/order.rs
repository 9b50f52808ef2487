//! Stroke order (the plotter-travel stage). For every device layer, in layer order:
//!
//! 1. **join** strokes that continue each other end to end (exactly straight for drag blades; up
//!    to a turn-angle limit for pens), through a hash of end points;
//! 2. constructions from the pen's position: **greedy** nearest neighbour with stroke
//!    reversal (through a uniform grid of end points), **greedy edge** (shortest links
//!    between stroke ends first, no loops; `order/greedy_edge.rs`) and, on layers of up to
//!    `SMALL_JOB` strokes, **matching and patching** (shortest links first with loops allowed,
//!    then the loops joined by the cheapest exchanges of two links; `order/patching.rs`);
//! 3. **improve** with 2-opt (reverse a run of strokes, each stroke reversed too; the partner
//!    link on either side), Or-opt (move a run of 1-3 strokes just before or after a stroke
//!    near either of its ends, either way round), run exchange (two adjacent runs of any
//!    length swap places, the first kept or turned) and double reversal (A C' B D, A B' C' D):
//!    the pure 3-opt moves, over k-nearest-neighbour candidate lists;
//! 4. a **Lin-Kernighan** variable-depth search over the tour of stroke ends
//!    (`order/lin_kernighan.rs`: chains of 2-opt and sequential 3-opt steps up to 12 deep, on
//!    an array tour or, on long ones, a two-level list, `order/tour.rs`), on layers of up to
//!    `LARGE_JOB` strokes; on layers of up to `KICK_LAYER` strokes followed by kicks (local
//!    double bridges, kept only when the chains after them shorten the tour).
//!
//! Every search runs under an evaluation budget proportional to the number of strokes (a count,
//! not a clock, so the output stays byte-for-byte reproducible). Every construction is improved
//! on jobs of up to `SMALL_JOB` strokes, the cheaper of the first two above; the best of the
//! constructions and the improved orders is kept (moves are only applied when they shorten the
//! pen-up travel).
//!
//! The pen starts at the device origin and ends at the park position; both legs count. An
//! earlier layer has no park: the choice between its orders and the Lin-Kernighan search count
//! the leg from its last stroke to the nearest stroke end of the next layer, so it ends near
//! where the next one can start. Jobs of up to `EXIT_CHOICE_STROKES` strokes are also ordered
//! with the earlier layers ending towards the park (via a next-layer stroke end near it), and
//! the shorter of the two orders is kept. Ordering never changes what is scored: the same
//! segments, each once. `travel_lower_bound` (Held-Karp, `order/bound.rs`, and duals of the
//! legs' matching, `order/moat.rs` with `order/matching.rs`) says how far an order is from the
//! limit.

use crate::job::{Job, Path};
use glam::DVec2;

mod bound;
mod greedy_edge;
mod lin_kernighan;
mod matching;
mod moat;
mod patching;
mod tour;

/// Settings of the ordering stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrderOptions {
    /// Largest turn (degrees) at which two strokes meeting end to end are joined: 0 joins only
    /// straight continuations (drag blades must not turn mid-stroke).
    pub max_join_turn_deg: f64,
    /// Where the pen starts (device origin), sheet mm.
    pub origin: DVec2,
    /// Where it parks at the end, sheet mm.
    pub park: DVec2,
    /// Budget of the fixed-depth moves (2-opt, Or-opt, the pure 3-opt moves): candidate moves
    /// evaluated per stroke. The Lin-Kernighan search after them has its own
    /// (`LK_EVALUATIONS_PER_STROKE`).
    pub evaluations_per_stroke: usize,
    /// Neighbours per end point in the candidate lists.
    pub neighbours: usize,
}

impl Default for OrderOptions {
    fn default() -> Self {
        OrderOptions {
            max_join_turn_deg: 0.0,
            origin: DVec2::ZERO,
            park: DVec2::ZERO,
            evaluations_per_stroke: 300,
            neighbours: 10,
        }
    }
}

const JOIN_MM: f64 = 1e-6;

/// Largest distance in the sequence between the two ends of a 2-opt or Or-opt move: each move
/// costs O(span) (the reversal and the index refresh). Long moves matter for travel on jobs of
/// up to a few ten thousand strokes; beyond that a short span keeps the stage near-linear.
fn max_move_span(strokes: usize) -> usize {
    if strokes <= LARGE_JOB { 20_000 } else { 1_000 }
}

/// Jobs with more strokes than this get the fast settings (short moves, smaller budget, no
/// Lin-Kernighan search). The search on larger layers shortens the travel, but costs more per
/// stroke there than below (its reversals are O(sqrt(n)) on the two-level tour, and it starts
/// from the fast settings' rougher order), which the scale sweep would show as a step
/// (`docs/measurements.md`).
const LARGE_JOB: usize = 25_000;

/// Budget of the Lin-Kernighan descent: candidate evaluations per stroke (it usually ends, at
/// a local optimum, well inside it).
const LK_EVALUATIONS_PER_STROKE: usize = 1_000;

/// Layers with at most this many strokes get kicks after the Lin-Kernighan descent (one per
/// stroke, `KICK_EVALUATIONS_PER_STROKE` candidate evaluations each on average): on larger
/// layers their time grows faster than their gain (`docs/measurements.md`).
const KICK_LAYER: usize = 1_000;

/// Candidate evaluations per kick, on average.
const KICK_EVALUATIONS_PER_STROKE: usize = 300;

/// Jobs with at most this many strokes get the matching-and-patching construction and have
/// every construction improved. Above it the extra searches cost more than they give: they
/// slow big plots down, and from the patched order the search can end longer than from nearest
/// neighbour (`docs/measurements.md`).
const SMALL_JOB: usize = 10_000;

fn key(p: DVec2) -> (i64, i64) {
    (
        (p.x / JOIN_MM).round() as i64,
        (p.y / JOIN_MM).round() as i64,
    )
}

/// Turn angle (radians) from direction `u` to direction `v`.
fn turn(u: DVec2, v: DVec2) -> f64 {
    u.perp_dot(v).atan2(u.dot(v)).abs()
}

/// Join open strokes that continue each other end to end with a turn of at most `max_turn`
/// (radians; 0 = straight within 1e-9 rad). Closed paths are kept as they are.
pub fn join(paths: Vec<Path>, max_turn: f64) -> Vec<Path> {
    let limit = max_turn.max(1e-9);
    let mut pool: Vec<Option<Path>> = paths.into_iter().map(Some).collect();
    // Every open path under the keys of its two ends, sorted by key and then path: the paths
    // at a point are one run, found by binary search, in path order (a sorted table, not a
    // hash map of vectors: ordering 1 082 400 strokes took 4.60 s with the map, 4.17 s so).
    let mut table: Vec<((i64, i64), usize)> = Vec::with_capacity(2 * pool.len());
    for (k, p) in pool.iter().enumerate() {
        let p = p.as_ref().unwrap();
        if !p.closed {
            table.push((key(p.points[0]), k));
            table.push((key(*p.points.last().unwrap()), k));
        }
    }
    table.sort_unstable();
    let at = |point: DVec2| {
        let key = key(point);
        let from = table.partition_point(|e| e.0 < key);
        let to = from + table[from..].partition_point(|e| e.0 == key);
        &table[from..to]
    };
    let mut out = Vec::with_capacity(pool.len());
    for i in 0..pool.len() {
        let Some(mut p) = pool[i].take() else {
            continue;
        };
        if !p.closed {
            for _direction in 0..2 {
                loop {
                    let n = p.points.len();
                    let (a, b) = (p.points[n - 2], p.points[n - 1]);
                    let dir = b - a;
                    let mut best: Option<(usize, bool, f64)> = None;
                    for &(_, k) in at(b) {
                        let Some(q) = pool[k].as_ref() else { continue };
                        let starts_here = key(q.points[0]) == key(b);
                        let next = if starts_here {
                            q.points[1]
                        } else {
                            q.points[q.points.len() - 2]
                        };
                        let t = turn(dir, next - b);
                        if t <= limit && best.is_none_or(|(_, _, bt)| t < bt) {
                            best = Some((k, starts_here, t));
                        }
                    }
                    let Some((k, starts_here, _)) = best else {
                        break;
                    };
                    let mut q = pool[k].take().unwrap();
                    if !starts_here {
                        q.points.reverse();
                    }
                    p.points.extend_from_slice(&q.points[1..]);
                }
                p.points.reverse();
            }
            // Two reversals: the path is back in its original direction.
        }
        out.push(p);
    }
    out
}

/// A stroke's two ends in its current orientation.
#[derive(Debug, Clone, Copy)]
struct Ends {
    a: DVec2,
    b: DVec2,
}

impl Ends {
    /// The ends the other way round.
    fn flipped(self) -> Ends {
        Ends {
            a: self.b,
            b: self.a,
        }
    }
}

/// The ends of every path.
fn ends_of(paths: &[Path]) -> Vec<Ends> {
    paths
        .iter()
        .map(|p| {
            let (a, b) = p.ends();
            Ends { a, b }
        })
        .collect()
}

/// The ends of an oriented sequence.
fn oriented(seq: &[(usize, bool)], ends: &[Ends]) -> Vec<Ends> {
    seq.iter()
        .map(|&(k, r)| if r { ends[k].flipped() } else { ends[k] })
        .collect()
}

/// A uniform grid over points for nearest-neighbour queries.
struct Grid {
    lo: DVec2,
    cell: f64,
    cols: i64,
    rows: i64,
    cells: Vec<Vec<u32>>,
}

impl Grid {
    fn new(points: &[DVec2]) -> Grid {
        let (lo, hi) = points
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            });
        let size = (hi - lo).max(DVec2::splat(1e-9));
        let n = points.len().max(1) as f64;
        let cell = (size.x * size.y / n)
            .sqrt()
            .max(size.x.max(size.y) / 4096.0)
            .max(1e-6);
        let cols = ((size.x / cell).floor() as i64 + 1).max(1);
        let rows = ((size.y / cell).floor() as i64 + 1).max(1);
        let mut cells = vec![Vec::new(); (cols * rows) as usize];
        let mut g = Grid {
            lo,
            cell,
            cols,
            rows,
            cells: Vec::new(),
        };
        for (k, p) in points.iter().enumerate() {
            let (c, r) = g.cell_of(*p);
            cells[(r * cols + c) as usize].push(k as u32);
        }
        g.cells = cells;
        g
    }

    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        let c = ((p.x - self.lo.x) / self.cell).floor() as i64;
        let r = ((p.y - self.lo.y) / self.cell).floor() as i64;
        (c.clamp(0, self.cols - 1), r.clamp(0, self.rows - 1))
    }

    /// The `k` (at least 1) points nearest `at` among those `keep` accepts, nearest first (ties
    /// by id), as (squared distance, id) in `out`; `points` are the points the grid was built
    /// on.
    fn k_nearest(
        &self,
        points: &[DVec2],
        at: DVec2,
        k: usize,
        keep: impl Fn(u32) -> bool,
        out: &mut Vec<(f64, u32)>,
    ) {
        debug_assert!(k >= 1, "k_nearest needs k >= 1");
        let by_distance = |a: &(f64, u32), b: &(f64, u32)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
        out.clear();
        self.rings(at, |event, ring_d| match event {
            Some(q) => {
                if keep(q) {
                    out.push((points[q as usize].distance_squared(at), q));
                }
                false
            }
            None => {
                out.len() >= k && {
                    // Keep the k nearest so far (unordered); done when the next ring is
                    // farther than all of them.
                    if out.len() > k {
                        out.select_nth_unstable_by(k - 1, by_distance);
                        out.truncate(k);
                    }
                    let farthest = out.iter().fold(0.0f64, |m, e| m.max(e.0));
                    ring_d * ring_d > farthest
                }
            }
        });
        out.sort_unstable_by(by_distance);
        out.truncate(k);
    }

    /// The distance from `at` to the nearest of the (non-empty) `points` the grid was built on.
    fn nearest_distance(&self, points: &[DVec2], at: DVec2) -> f64 {
        let mut best = f64::INFINITY;
        self.rings(at, |event, ring_d| match event {
            Some(q) => {
                best = best.min(points[q as usize].distance_squared(at));
                false
            }
            None => ring_d * ring_d > best,
        });
        best.sqrt()
    }

    /// Visit the point ids in rings of cells around `p`: `f(Some(id), _)` for each point,
    /// `f(None, d)` before each further ring, where `d` bounds how near its points can be;
    /// returning `true` there stops.
    fn rings(&self, p: DVec2, mut f: impl FnMut(Option<u32>, f64) -> bool) {
        let (c0, r0) = self.cell_of(p);
        let max_ring = self.cols.max(self.rows);
        let visit = |id: u32, f: &mut dyn FnMut(Option<u32>, f64) -> bool| {
            f(Some(id), 0.0);
        };
        for ring in 0..=max_ring {
            // The nearest a point in this ring can be.
            if ring > 0 && f(None, (ring - 1) as f64 * self.cell) {
                return;
            }
            // Rows of the ring inside the grid only: a query from far outside a long, thin
            // grid would otherwise step through thousands of empty rows per ring. Where the
            // ring's side columns are both off the grid (a tall, narrow grid), only its top and
            // bottom rows hold cells: the rows between are skipped, not stepped through.
            // (The first and last rows in range are then the only ones visited; one that is
            // not an edge row of the ring holds none of its cells.)
            let sides = ring == 0 || c0 - ring >= 0 || c0 + ring < self.cols;
            let (lo, hi) = ((r0 - ring).max(0), (r0 + ring).min(self.rows - 1));
            let step = if sides || hi <= lo {
                1
            } else {
                (hi - lo) as usize
            };
            for r in (lo..=hi).step_by(step) {
                let mut cell = |c: i64| {
                    for &id in &self.cells[(r * self.cols + c) as usize] {
                        visit(id, &mut f);
                    }
                };
                if ring == 0 || r == r0 - ring || r == r0 + ring {
                    for c in (c0 - ring).max(0)..=(c0 + ring).min(self.cols - 1) {
                        cell(c);
                    }
                } else {
                    for c in [c0 - ring, c0 + ring] {
                        if (0..self.cols).contains(&c) {
                            cell(c);
                        }
                    }
                }
            }
        }
    }
}

/// The `k` nearest ends of other strokes of every stroke end (end id 2s = start of stroke s,
/// 2s + 1 = its end), nearest first, in one flat table (`u32::MAX` pads short rows). Built once
/// per layer and shared by the greedy-edge construction and the local search.
struct NearestEnds {
    k: usize,
    points: Vec<DVec2>,
    ids: Vec<u32>,
}

impl NearestEnds {
    fn new(ends: &[Ends], k: usize) -> NearestEnds {
        let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        let grid = Grid::new(&points);
        let mut ids = vec![u32::MAX; points.len() * k];
        let mut local: Vec<(f64, u32)> = Vec::new();
        for (p, &at) in points.iter().enumerate() {
            grid.k_nearest(&points, at, k, |q| q as usize / 2 != p / 2, &mut local);
            for (slot, &(_, q)) in ids[p * k..].iter_mut().zip(&local) {
                *slot = q;
            }
        }
        NearestEnds { k, points, ids }
    }

    /// The nearest ends of other strokes of end `e`, nearest first.
    fn of(&self, e: usize) -> &[u32] {
        let row = &self.ids[e * self.k..(e + 1) * self.k];
        let n = row.iter().position(|&q| q == u32::MAX).unwrap_or(self.k);
        &row[..n]
    }
}

/// Greedy nearest neighbour with reversal from `start`: the order and the orientation.
fn greedy(ends: &[Ends], start: DVec2) -> Vec<(usize, bool)> {
    let n = ends.len();
    // End point ids: 2k = start of stroke k, 2k+1 = its end.
    let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
    let grid = Grid::new(&points);
    let mut used = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut at = start;
    for _ in 0..n {
        let mut best: Option<(u32, f64)> = None;
        grid.rings(at, |event, ring_d| match event {
            Some(id) => {
                if !used[(id / 2) as usize] {
                    let d = points[id as usize].distance_squared(at);
                    if best.is_none_or(|(bid, bd)| d < bd || (d == bd && id < bid)) {
                        best = Some((id, d));
                    }
                }
                false
            }
            None => best.is_some_and(|(_, bd)| ring_d * ring_d > bd),
        });
        let (id, _) = best.expect("a stroke is left");
        let k = (id / 2) as usize;
        let reversed = id % 2 == 1;
        used[k] = true;
        order.push((k, reversed));
        at = if reversed { ends[k].a } else { ends[k].b };
    }
    order
}

/// Pen-up travel of an order: origin leg, links, and the park leg when there is one (the last
/// device layer parks; an earlier layer's end is free).
fn travel(seq: &[Ends], origin: DVec2, park: Option<DVec2>) -> f64 {
    if seq.is_empty() {
        return park.map_or(0.0, |p| origin.distance(p));
    }
    let mut t = origin.distance(seq[0].a) + park.map_or(0.0, |p| seq[seq.len() - 1].b.distance(p));
    for w in seq.windows(2) {
        t += w[0].b.distance(w[1].a);
    }
    t
}

/// Positions of the strokes near the stroke at position `i` (its candidate partners); for
/// `i = -1`, the pen's start, the first `2 k + 1` positions.
fn partners(
    neighbours: &[Vec<u32>],
    seq: &[(usize, bool)],
    pos: &[usize],
    i: isize,
    k: usize,
) -> Vec<usize> {
    if i >= 0 {
        neighbours[seq[i as usize].0]
            .iter()
            .map(|&o| pos[o as usize])
            .collect()
    } else {
        (0..seq.len().min(1 + 2 * k)).collect()
    }
}

/// The local search (2-opt, Or-opt, the pure 3-opt moves) over the oriented sequence, within
/// the evaluation budget.
fn improve(
    seq: &mut Vec<(usize, bool)>,
    ends: &[Ends],
    near: &NearestEnds,
    origin: DVec2,
    park: Option<DVec2>,
    options: &OrderOptions,
) {
    let per_stroke = if seq.len() <= LARGE_JOB {
        options.evaluations_per_stroke
    } else {
        options.evaluations_per_stroke.min(150)
    };
    let mut budget = per_stroke.saturating_mul(seq.len());
    let span = max_move_span(seq.len());
    let n = seq.len();
    if n < 3 {
        return;
    }
    let oriented = |s: &(usize, bool)| {
        if s.1 {
            Ends {
                a: ends[s.0].b,
                b: ends[s.0].a,
            }
        } else {
            ends[s.0]
        }
    };
    // The k nearest other strokes of every stroke (by its two ends): candidate partners.
    let k = near.k;
    let neighbours: Vec<Vec<u32>> = (0..ends.len())
        .map(|s| {
            let mut found: Vec<(f64, u32)> = Vec::with_capacity(2 * k);
            for (e, p) in [(2 * s, ends[s].a), (2 * s + 1, ends[s].b)] {
                found.extend(
                    near.of(e)
                        .iter()
                        .map(|&q| (near.points[q as usize].distance_squared(p), q / 2)),
                );
            }
            found.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            let mut v: Vec<u32> = Vec::with_capacity(found.len());
            for (_, o) in found {
                if !v.contains(&o) {
                    v.push(o);
                }
            }
            v
        })
        .collect();
    let mut pos = vec![0usize; ends.len()];
    let refresh = |seq: &Vec<(usize, bool)>, pos: &mut Vec<usize>, from: usize, to: usize| {
        for (i, s) in seq.iter().enumerate().take(to.min(seq.len())).skip(from) {
            pos[s.0] = i;
        }
    };
    refresh(seq, &mut pos, 0, n);
    // end of position i (i = -1: origin), start of position i (i = n: park)
    let end_at = |seq: &Vec<(usize, bool)>, i: isize| {
        if i < 0 {
            origin
        } else {
            oriented(&seq[i as usize]).b
        }
    };
    // Past the last stroke: the park position, or, for a free end, the last stroke's own end
    // (its link costs nothing; moves near the end are then valued conservatively).
    let start_at = |seq: &Vec<(usize, bool)>, i: usize| {
        if i < seq.len() {
            oriented(&seq[i]).a
        } else {
            park.unwrap_or_else(|| oriented(&seq[seq.len() - 1]).b)
        }
    };
    let mut improved = true;
    let mut rounds = 0;
    while improved && rounds < 200 && budget > 0 {
        improved = false;
        rounds += 1;
        // 2-opt: for the link after position i, remove it and another link c and reverse the
        // strokes between them. The new links join b_lo -> b_hi and a_lo+1 -> a_hi+1, so the
        // candidates c are the positions of strokes near the stroke at i, and the positions
        // just before strokes near the stroke at i + 1, on either side of i.
        for i in -1isize..(n as isize - 1) {
            if budget == 0 {
                return;
            }
            let mut cands: Vec<isize> = partners(&neighbours, seq, &pos, i, k)
                .into_iter()
                .map(|p| p as isize)
                .collect();
            cands.extend(
                neighbours[seq[(i + 1) as usize].0]
                    .iter()
                    .map(|&o| pos[o as usize] as isize - 1),
            );
            cands.retain(|&c| c != i && c.abs_diff(i) <= span);
            cands.sort_unstable();
            cands.dedup();
            for c in cands {
                budget = budget.saturating_sub(1);
                let (lo, hi) = (i.min(c), i.max(c));
                let b_lo = end_at(seq, lo);
                let a_first = start_at(seq, (lo + 1) as usize);
                let b_hi = end_at(seq, hi);
                let a_after = start_at(seq, (hi + 1) as usize);
                let gain = b_lo.distance(a_first) + b_hi.distance(a_after)
                    - b_lo.distance(b_hi)
                    - a_first.distance(a_after);
                if gain > 1e-9 {
                    let run = (lo + 1) as usize..=hi as usize;
                    seq[run.clone()].reverse();
                    for s in &mut seq[run] {
                        s.1 = !s.1;
                    }
                    refresh(seq, &mut pos, (lo + 1) as usize, hi as usize + 1);
                    improved = true;
                    break;
                }
            }
        }
        // Run exchange (the pure 3-opt moves that keep B's direction or turn it): for the link
        // after position i, runs B = i+1..=j and C = j+1..=k swap places, A C B D or A C B' D.
        // The first new link joins b_i to the start of C (so C starts at a stroke near the
        // stroke at i); the second joins C's end to B (a stroke near the stroke at i + 1, or
        // near the stroke at j).
        for i in -1isize..(n as isize - 2) {
            if budget == 0 {
                return;
            }
            let b_i = end_at(seq, i);
            let first = (i + 1) as usize;
            let mut best: Option<(usize, usize, bool, f64)> = None;
            // C starts at a stroke near the stroke at i.
            for c_start in partners(&neighbours, seq, &pos, i, k) {
                if c_start <= first || c_start - first > span {
                    continue;
                }
                let j = c_start - 1;
                let (a_b, b_j) = (oriented(&seq[first]).a, oriented(&seq[j]).b);
                let a_c = oriented(&seq[c_start]).a;
                let removed_ij = b_i.distance(a_b) + b_j.distance(a_c);
                for &o2 in neighbours[seq[first].0].iter().chain(&neighbours[seq[j].0]) {
                    budget = budget.saturating_sub(1);
                    let k = pos[o2 as usize];
                    if k < c_start || k - first > span {
                        continue;
                    }
                    let b_k = oriented(&seq[k]).b;
                    let a_d = start_at(seq, k + 1);
                    let removed = removed_ij + b_k.distance(a_d);
                    // A C B D and A C B' D.
                    let keep = b_i.distance(a_c) + b_k.distance(a_b) + b_j.distance(a_d);
                    let turn = b_i.distance(a_c) + b_k.distance(b_j) + a_b.distance(a_d);
                    for (turned, added) in [(false, keep), (true, turn)] {
                        let gain = removed - added;
                        if gain > 1e-9 && best.is_none_or(|(_, _, _, g)| gain > g) {
                            best = Some((j, k, turned, gain));
                        }
                    }
                }
            }
            if let Some((j, k, turned, _)) = best {
                let b_len = j + 1 - first;
                seq[first..=k].rotate_left(b_len);
                if turned {
                    let b_at = k + 1 - b_len;
                    seq[b_at..=k].reverse();
                    for s in &mut seq[b_at..=k] {
                        s.1 = !s.1;
                    }
                }
                refresh(seq, &mut pos, first, k + 1);
                improved = true;
            }
        }
        // Double reversal (the other two pure 3-opt moves): with B = i+1..=j and C = j+1..=k,
        // A C' B D (links b_i-b_k, a_j+1-a_i+1, b_j-a_k+1) and A B' C' D (b_i-b_j,
        // a_i+1-b_k, a_j+1-a_k+1). The first new link leaves b_i for a stroke near the stroke
        // at i; the second position comes from strokes near the stroke at i + 1.
        for i in -1isize..(n as isize - 2) {
            if budget == 0 {
                return;
            }
            let b_i = end_at(seq, i);
            let first = (i + 1) as usize;
            let a_b = oriented(&seq[first]).a;
            let removed_i = b_i.distance(a_b);
            let mut best: Option<(usize, usize, bool, f64)> = None;
            for m in partners(&neighbours, seq, &pos, i, k) {
                if m < first || m - first > span {
                    continue;
                }
                let b_m = oriented(&seq[m]).b;
                for &o2 in &neighbours[seq[first].0] {
                    budget = budget.saturating_sub(1);
                    let p = pos[o2 as usize];
                    // A C' B D: m = k (b_k near b_i), p = j + 1 (a_j+1 near a_i+1).
                    if p > first && p <= m {
                        let (j, k) = (p - 1, m);
                        let (b_j, a_c) = (oriented(&seq[j]).b, oriented(&seq[p]).a);
                        let a_d = start_at(seq, k + 1);
                        let removed = removed_i + b_j.distance(a_c) + b_m.distance(a_d);
                        let added = b_i.distance(b_m) + a_c.distance(a_b) + b_j.distance(a_d);
                        let gain = removed - added;
                        if gain > 1e-9 && best.is_none_or(|(_, _, _, g)| gain > g) {
                            best = Some((j, k, false, gain));
                        }
                    }
                    // A B' C' D: m = j (b_j near b_i), p = k (b_k near a_i+1).
                    if p > m && p - first <= span {
                        let (j, k) = (m, p);
                        let a_c = oriented(&seq[j + 1]).a;
                        let b_k = oriented(&seq[k]).b;
                        let a_d = start_at(seq, k + 1);
                        let removed = removed_i + b_m.distance(a_c) + b_k.distance(a_d);
                        let added = b_i.distance(b_m) + a_b.distance(b_k) + a_c.distance(a_d);
                        let gain = removed - added;
                        if gain > 1e-9 && best.is_none_or(|(_, _, _, g)| gain > g) {
                            best = Some((j, k, true, gain));
                        }
                    }
                }
            }
            if let Some((j, k, both, _)) = best {
                let flip = |seq: &mut Vec<(usize, bool)>, from: usize, to: usize| {
                    seq[from..=to].reverse();
                    for s in &mut seq[from..=to] {
                        s.1 = !s.1;
                    }
                };
                if both {
                    // A B' C' D: each run reversed in place.
                    flip(seq, first, j);
                    flip(seq, j + 1, k);
                } else {
                    // A C' B D: reverse C in place, then move it before B.
                    flip(seq, j + 1, k);
                    seq[first..=k].rotate_right(k - j);
                }
                refresh(seq, &mut pos, first, k + 1);
                improved = true;
            }
        }
        // Or-opt: move a run of 1-3 strokes between two others, either way round.
        for len in 1..=3usize {
            let mut i = 0;
            while i + len <= seq.len() {
                if budget == 0 {
                    return;
                }
                let first = oriented(&seq[i]);
                let last = oriented(&seq[i + len - 1]);
                let prev = end_at(seq, i as isize - 1);
                let next = start_at(seq, i + len);
                let removal_gain =
                    prev.distance(first.a) + last.b.distance(next) - prev.distance(next);
                let mut best: Option<(isize, bool, f64)> = None;
                // Candidate places: just after or just before a stroke near either end of
                // the run (j = -1: first, after the origin).
                let near_run = neighbours[seq[i].0]
                    .iter()
                    .chain(&neighbours[seq[i + len - 1].0]);
                for j in
                    near_run.flat_map(|&o| [pos[o as usize] as isize, pos[o as usize] as isize - 1])
                {
                    budget = budget.saturating_sub(1);
                    let ii = i as isize;
                    if j + 1 >= ii && j < ii + len as isize || j.abs_diff(ii) > span {
                        continue;
                    }
                    // Insert between position j and j + 1.
                    let (p, q) = (end_at(seq, j), start_at(seq, (j + 1) as usize));
                    for flip in [false, true] {
                        let (s, e) = if flip {
                            (last.b, first.a)
                        } else {
                            (first.a, last.b)
                        };
                        let cost = p.distance(s) + e.distance(q) - p.distance(q);
                        let gain = removal_gain - cost;
                        if gain > 1e-9 && best.is_none_or(|(_, _, g)| gain > g) {
                            best = Some((j, flip, gain));
                        }
                    }
                }
                if let Some((j, flip, _)) = best {
                    // Rotate the window between the block and its new place: O(span).
                    let at = if j > i as isize {
                        let j = j as usize;
                        seq[i..=j].rotate_left(len);
                        j + 1 - len
                    } else {
                        let j1 = (j + 1) as usize;
                        seq[j1..i + len].rotate_right(len);
                        j1
                    };
                    if flip {
                        seq[at..at + len].reverse();
                        for s in &mut seq[at..at + len] {
                            s.1 = !s.1;
                        }
                    }
                    refresh(seq, &mut pos, i.min(at), (i + len).max(at + len));
                    improved = true;
                }
                i += 1;
            }
        }
    }
}

/// Order the strokes of every device layer of a job.
pub fn order_with(job: Job, options: &OrderOptions) -> Job {
    let device_layers = job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .count();
    let strokes: usize = job.layers.iter().map(|l| l.paths.len()).sum();
    let all = 0..device_layers;
    if device_layers < 2 || strokes > EXIT_CHOICE_STROKES {
        return order_layers(job, options, LayerExit::NearNext, all, options.origin).0;
    }
    // Where an earlier layer should end depends on how the later ones go, which is not known
    // before they are ordered: the job is ordered under both rules, on two threads where
    // there are two cores (the orders do not depend on the threads), and the shorter kept.
    let rule =
        |job: Job, exit: LayerExit| order_layers(job, options, exit, all.clone(), options.origin);
    let two_cores = std::thread::available_parallelism().map_or(1, |n| n.get()) >= 2;
    let ((near_next, end_a), (towards_park, end_b)) = if two_cores {
        let copy = job.clone();
        std::thread::scope(|scope| {
            let other = scope.spawn(|| rule(copy, LayerExit::TowardsPark));
            let near_next = rule(job, LayerExit::NearNext);
            (near_next, other.join().expect("ordering thread"))
        })
    } else {
        (
            rule(job.clone(), LayerExit::NearNext),
            rule(job, LayerExit::TowardsPark),
        )
    };
    let total = |job: &Job, end: DVec2| {
        travel_of_layers(job, options.origin, device_layers) + end.distance(options.park)
    };
    if total(&towards_park, end_b) < total(&near_next, end_a) - 1e-9 {
        towards_park
    } else {
        near_next
    }
}

/// Pen-up travel from `origin` through the first `count` device layers (with strokes) of a
/// job, in their order, to the last stroke's end.
fn travel_of_layers(job: &Job, origin: DVec2, count: usize) -> f64 {
    let mut at = origin;
    let mut total = 0.0;
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .take(count)
    {
        for p in &layer.paths {
            let (a, b) = p.ends();
            total += at.distance(a);
            at = b;
        }
    }
    total
}

/// How an earlier layer values the place where it ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LayerExit {
    /// Near the next layer's nearest stroke end.
    NearNext,
    /// Near a stroke end of the next layer close to the park: right where the next layer
    /// comes back to its start before it parks (a closed round of strokes, such as a ring).
    TowardsPark,
}

/// Jobs of up to this many strokes (and two device layers or more) are ordered with both
/// `LayerExit` rules, the shorter kept: ending an earlier layer near the next layer's nearest
/// stroke end can send a next layer that comes back to its start (a ring, as on the dome) on a
/// long drive to the park. The second ordering doubles the stage's work; it runs on a second
/// thread, but a plot of many jobs already keeps both cores busy, hence the limit (the
/// measured trade-off is in the README's ordering section).
const EXIT_CHOICE_STROKES: usize = 1_000;

/// Next-layer stroke ends looked at per end for `LayerExit::TowardsPark`.
const EXIT_NEIGHBOURS: usize = 16;

/// `order_with` under one rule for the ends of the earlier layers, on the device layers
/// (with strokes) numbered `which`, the pen starting at `at`; returns the job and where the
/// pen ends.
fn order_layers(
    mut job: Job,
    options: &OrderOptions,
    exit: LayerExit,
    which: std::ops::Range<usize>,
    mut at: DVec2,
) -> (Job, DVec2) {
    // Device layers with strokes: the last of them parks (an empty last layer must not leave
    // the layer before it with a free end and an unplanned park leg).
    let device_layers: Vec<usize> = (0..job.layers.len())
        .filter(|&l| job.layers[l].cut_by_device && !job.layers[l].paths.is_empty())
        .collect();
    for (i, &l) in device_layers.iter().enumerate() {
        if !which.contains(&i) {
            continue;
        }
        // Where the next device layer's strokes end: an earlier layer should finish near one.
        let next_ends: Option<Vec<DVec2>> = device_layers.get(i + 1).map(|&m| {
            job.layers[m]
                .paths
                .iter()
                .flat_map(|p| {
                    let (a, b) = p.ends();
                    [a, b]
                })
                .collect()
        });
        let layer = &mut job.layers[l];
        let paths = join(
            std::mem::take(&mut layer.paths),
            options.max_join_turn_deg.to_radians(),
        );
        if paths.is_empty() {
            continue;
        }
        let ends = ends_of(&paths);
        // The last device layer parks; an earlier one ends where it likes (for the 2-opt and
        // Or-opt moves), or, for the choice between orders and the Lin-Kernighan search, where
        // the leg to the next layer's nearest stroke end is shortest. Above LARGE_JOB strokes
        // (no Lin-Kernighan search) that costs more than it gives: a query per end into a
        // layer that may be a sparse outline far away.
        let park = next_ends.is_none().then_some(options.park);
        let next = next_ends.as_deref().filter(|_| ends.len() <= LARGE_JOB);
        let finish = match (exit, next) {
            (LayerExit::TowardsPark, Some(next)) if park.is_none() && !next.is_empty() => {
                towards_park_costs(&ends, next, options.park)
            }
            _ => finish_costs(&ends, park, next),
        };
        let cost = |s: &[(usize, bool)]| {
            let v = oriented(s, &ends);
            let &(k, reversed) = s.last().expect("strokes");
            travel(&v, at, None) + finish[2 * k + usize::from(!reversed)]
        };
        // Constructions (nearest neighbour, greedy edge, and on jobs of up to SMALL_JOB strokes
        // matching and patching). Local search ends in different optima from each, so on those
        // jobs each is improved; on larger ones the cheaper of the first two. The best of the
        // constructions and the improved orders is kept.
        let greedy_order = greedy(&ends, at);
        let near = NearestEnds::new(&ends, options.neighbours.max(1));
        let edge_order = greedy_edge::order(&ends, &near, at);
        let mut candidates = vec![greedy_order, edge_order];
        if ends.len() <= SMALL_JOB {
            candidates.push(patching::order(&near, at, &finish));
        }
        let costs: Vec<f64> = candidates.iter().map(|s| cost(s)).collect();
        let starts: Vec<usize> = if ends.len() <= SMALL_JOB {
            (0..candidates.len()).collect()
        } else if costs[1] < costs[0] {
            vec![1]
        } else {
            vec![0]
        };
        let kicks = if ends.len() <= KICK_LAYER {
            ends.len()
        } else {
            0
        };
        let effort = lin_kernighan::Effort {
            budget: LK_EVALUATIONS_PER_STROKE.saturating_mul(ends.len()),
            kicks,
            kick_budget: KICK_EVALUATIONS_PER_STROKE.saturating_mul(kicks),
        };
        for s in starts {
            let mut seq = candidates[s].clone();
            improve(&mut seq, &ends, &near, at, park, options);
            // Then the Lin-Kernighan search (with kicks on small layers): from one improved
            // order it often finds nothing, from the other a few per cent.
            if ends.len() <= LARGE_JOB {
                lin_kernighan::optimize(&mut seq, &near, at, &finish, effort);
            }
            candidates.push(seq);
        }
        // Ties go to the earlier candidate (greedy first), so the choice is reproducible.
        let best = (0..candidates.len())
            .map(|c| (cost(&candidates[c]), c))
            .min_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)))
            .map(|(_, c)| c)
            .expect("two constructions");
        let seq = candidates.swap_remove(best);
        let mut slots: Vec<Option<Path>> = paths.into_iter().map(Some).collect();
        let mut ordered = Vec::with_capacity(slots.len());
        for (k, reversed) in seq {
            let mut p = slots[k].take().expect("each stroke once");
            if reversed {
                p.points.reverse();
            }
            ordered.push(p);
        }
        at = ordered.last().map_or(at, |p| p.ends().1);
        layer.paths = ordered;
    }
    (job, at)
}

/// The cost of finishing a layer at each stroke end (end id `2k`: start of stroke `k`, `2k + 1`:
/// its end): the park leg for the last layer, otherwise the distance to the nearest stroke end
/// of the next layer (`next`).
fn finish_costs(ends: &[Ends], park: Option<DVec2>, next: Option<&[DVec2]>) -> Vec<f64> {
    let points = ends.iter().flat_map(|e| [e.a, e.b]);
    match (park, next) {
        (Some(p), _) => points.map(|q| q.distance(p)).collect(),
        (None, Some(next)) if !next.is_empty() => {
            let grid = Grid::new(next);
            points.map(|q| grid.nearest_distance(next, q)).collect()
        }
        _ => vec![0.0; 2 * ends.len()],
    }
}

/// `LayerExit::TowardsPark` finish costs: from each stroke end, the least of the leg to a
/// next-layer stroke end `q` plus the leg from `q` to the park, over the `EXIT_NEIGHBOURS`
/// nearest `q`.
fn towards_park_costs(ends: &[Ends], next: &[DVec2], park: DVec2) -> Vec<f64> {
    let grid = Grid::new(next);
    let mut local = Vec::new();
    ends.iter()
        .flat_map(|e| [e.a, e.b])
        .map(|p| {
            grid.k_nearest(next, p, EXIT_NEIGHBOURS, |_| true, &mut local);
            local
                .iter()
                .map(|&(d2, q)| d2.sqrt() + next[q as usize].distance(park))
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// Order with the default options (straight joins only, origin and park at 0,0).
pub fn order(job: Job) -> Job {
    order_with(job, &OrderOptions::default())
}

/// Join collinear strokes only (the drag-blade rule), kept for callers and tests.
pub fn join_collinear(paths: Vec<Path>) -> Vec<Path> {
    join(paths, 0.0)
}

/// Subgradient steps of the Held-Karp bound in `travel_lower_bound`.
pub const BOUND_ITERATIONS: usize = 20_000;

/// A lower bound of the pen-up travel of any order of a job's device layers (strokes as the
/// ordering stage leaves them, taken layer after layer) that starts at `origin` and parks at
/// `park`: the sum over layers of the best of four bounds, the first layer starting at the
/// origin and the last parking, the legs between layers counted as free (a relaxation: where a
/// layer ends is not known in advance). The four: the Held-Karp bound (`order/bound.rs`,
/// connectivity), grown moats (`order/moat.rs`, the legs pair up the stroke ends) and, on
/// layers of up to `EXACT_STROKES` strokes, the exact matching dual (`order/matching.rs`) and
/// Held-Karp on the leg costs less that dual's loads plus the dual, its odd sets re-weighted by
/// the same subgradient steps (a Lagrangian bound with both kinds of multipliers). O(n^2) per
/// subgradient step on layers of up to a few thousand strokes, a few O(n^2) passes on larger
/// ones: for benchmarks and reports, not for the plotting path.
pub fn travel_lower_bound(layers: &[Vec<Path>], origin: DVec2, park: DVec2) -> f64 {
    let layers: Vec<&Vec<Path>> = layers.iter().filter(|l| !l.is_empty()).collect();
    if layers.is_empty() {
        return origin.distance(park);
    }
    let last = layers.len() - 1;
    layers
        .iter()
        .enumerate()
        .map(|(i, paths)| {
            let ends = ends_of(paths);
            let (start, finish) = ((i == 0).then_some(origin), (i == last).then_some(park));
            // The grown moats, the exact matching's dual (layers small enough for the exact
            // search), the Held-Karp bound, and the Held-Karp bound on the costs less a
            // dual's loads (the exact dual where there is one).
            let grown = moat::MoatDual::grow(&ends, start, finish);
            let small = ends.len() <= bound::EXACT_STROKES;
            let exact = small
                .then(|| moat::MoatDual::exact(&ends, start, finish))
                .flatten();
            let held_karp = bound::held_karp(&ends, start, finish, BOUND_ITERATIONS);
            let both = if small {
                let dual = exact.as_ref().unwrap_or(&grown);
                bound::held_karp_moats(&ends, start, finish, BOUND_ITERATIONS, dual)
            } else {
                0.0
            };
            let matched = exact.map_or(0.0, |d| d.value());
            grown.value().max(matched).max(held_karp).max(both)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_points_on_tall_and_wide_grids_match_the_brute_force() {
        // A column of points (a tall grid of one column, 4097 rows) and a row of them: the
        // rings skip the rows between a ring's top and bottom when its sides are off the grid.
        for transpose in [false, true] {
            let points: Vec<DVec2> = (0..34)
                .map(|k| {
                    let v = DVec2::new(0.0, (k as f64 * 7.3).powf(1.3));
                    if transpose { DVec2::new(v.y, v.x) } else { v }
                })
                .collect();
            let grid = Grid::new(&points);
            let mut got = Vec::new();
            for (p, &at) in points.iter().enumerate() {
                grid.k_nearest(&points, at, 10, |q| q as usize != p, &mut got);
                let mut want: Vec<(f64, u32)> = (0..points.len() as u32)
                    .filter(|&q| q as usize != p)
                    .map(|q| (points[q as usize].distance_squared(at), q))
                    .collect();
                want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                want.truncate(10);
                assert_eq!(got, want, "point {p}, transposed {transpose}");
                let nearest = grid.nearest_distance(&points, at + DVec2::splat(0.5));
                let brute = points
                    .iter()
                    .map(|q| q.distance(at + DVec2::splat(0.5)))
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(nearest, brute);
            }
        }
    }

    #[test]
    fn collinear_pieces_join_and_others_do_not() {
        let v = |x: f64, y: f64| DVec2::new(x, y);
        let paths = vec![
            Path::open(vec![v(0.0, 0.0), v(1.0, 0.0)]),
            Path::open(vec![v(2.0, 0.0), v(1.0, 0.0)]),
            Path::open(vec![v(2.0, 0.0), v(2.0, 1.0)]),
        ];
        let joined = join_collinear(paths.clone());
        assert_eq!(joined.len(), 2);
        assert_eq!(
            joined[0].points,
            vec![v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0)]
        );
        // A pen may turn the corner.
        let pen = join(paths, 90f64.to_radians());
        assert_eq!(pen.len(), 1);
        assert_eq!(pen[0].points.len(), 4);
    }

    #[test]
    fn the_lower_bound_is_below_every_order() {
        let paths: Vec<Path> = (0..30)
            .map(|k| {
                let x = (k * 7 % 13) as f64 * 4.0;
                let y = (k * 5 % 11) as f64 * 3.0;
                Path::open(vec![DVec2::new(x, y), DVec2::new(x + 1.0, y + 2.0)])
            })
            .collect();
        let lb = travel_lower_bound(std::slice::from_ref(&paths), DVec2::ZERO, DVec2::ZERO);
        let ends: Vec<Ends> = paths
            .iter()
            .map(|p| Ends {
                a: p.points[0],
                b: p.points[1],
            })
            .collect();
        let identity: Vec<Ends> = ends.clone();
        assert!(lb > 0.0 && lb <= travel(&identity, DVec2::ZERO, Some(DVec2::ZERO)) + 1e-9);
        let g = greedy(&ends, DVec2::ZERO);
        let v: Vec<Ends> = g
            .iter()
            .map(|&(k, r)| {
                if r {
                    Ends {
                        a: ends[k].b,
                        b: ends[k].a,
                    }
                } else {
                    ends[k]
                }
            })
            .collect();
        assert!(lb <= travel(&v, DVec2::ZERO, Some(DVec2::ZERO)) + 1e-9);
    }

    #[test]
    fn greedy_picks_the_nearest_end_and_reverses() {
        let ends = vec![
            Ends {
                a: DVec2::new(10.0, 0.0),
                b: DVec2::new(5.0, 0.0),
            },
            Ends {
                a: DVec2::new(1.0, 0.0),
                b: DVec2::new(2.0, 0.0),
            },
        ];
        assert_eq!(greedy(&ends, DVec2::ZERO), vec![(1, false), (0, true)]);
    }

    #[test]
    fn improvement_never_loses_to_greedy() {
        // A zig-zag of uneven strokes: the search must keep every stroke and never lose.
        let mut ends = Vec::new();
        for k in 0..40 {
            let x = k as f64 * 3.0;
            ends.push(Ends {
                a: DVec2::new(x, 0.0),
                b: DVec2::new(x, 10.0 + (k % 3) as f64),
            });
        }
        let g = greedy(&ends, DVec2::ZERO);
        let mut s = g.clone();
        let near = NearestEnds::new(&ends, 10);
        improve(
            &mut s,
            &ends,
            &near,
            DVec2::ZERO,
            Some(DVec2::ZERO),
            &OrderOptions::default(),
        );
        let cost = |s: &[(usize, bool)]| {
            let v = oriented(s, &ends);
            travel(&v, DVec2::ZERO, Some(DVec2::ZERO))
        };
        assert!(cost(&s) <= cost(&g) + 1e-9);
        let mut ids: Vec<usize> = s.iter().map(|x| x.0).collect();
        ids.sort();
        assert_eq!(ids, (0..40).collect::<Vec<_>>());
    }

    /// On a job small enough that every stroke is in every candidate list, the local search
    /// ends 2-opt optimal (no reversal of any run, single-stroke flips included, shortens the
    /// travel; this found a search that skipped single flips and partners before the link) and
    /// optimal for every pure 3-opt move (exchanges of two adjacent runs, either way round, and
    /// double reversals; this found double reversals skipped at the origin link).
    #[test]
    fn small_jobs_end_two_opt_optimal() {
        let mut state = 7u64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 10_000) as f64 / 100.0
        };
        for _case in 0..50 {
            let ends: Vec<Ends> = (0..12)
                .map(|_| {
                    let a = DVec2::new(rnd(), rnd());
                    Ends {
                        a,
                        b: a + DVec2::new(rnd() - 50.0, rnd() - 50.0) * 0.2,
                    }
                })
                .collect();
            let park = Some(DVec2::new(100.0, 0.0));
            let cost = |s: &[(usize, bool)]| travel(&oriented(s, &ends), DVec2::ZERO, park);
            let mut s = greedy(&ends, DVec2::ZERO);
            // 22 nearest ends per end: every other stroke is a candidate of every stroke.
            let near = NearestEnds::new(&ends, 22);
            // A budget that never runs out: the search stops at its local optimum.
            let unlimited = OrderOptions {
                evaluations_per_stroke: 1_000_000,
                ..OrderOptions::default()
            };
            improve(&mut s, &ends, &near, DVec2::ZERO, park, &unlimited);
            for i in 0..s.len() {
                for j in i..s.len() {
                    let mut t = s.clone();
                    t[i..=j].reverse();
                    for x in &mut t[i..=j] {
                        x.1 = !x.1;
                    }
                    assert!(
                        cost(&t) >= cost(&s) - 1e-6,
                        "reversing {i}..={j} saves {}",
                        cost(&s) - cost(&t)
                    );
                    // Run exchange: B = i..=j and C = j+1..=k swap, B kept or turned.
                    for k in j + 1..s.len() {
                        for turned in [false, true] {
                            let mut t = s.clone();
                            t[i..=k].rotate_left(j + 1 - i);
                            if turned {
                                let b_at = k - j + i;
                                t[b_at..=k].reverse();
                                for x in &mut t[b_at..=k] {
                                    x.1 = !x.1;
                                }
                            }
                            assert!(
                                cost(&t) >= cost(&s) - 1e-6,
                                "exchanging {i}..={j} and ..={k} (turned {turned}) saves {}",
                                cost(&s) - cost(&t)
                            );
                        }
                        // Double reversals: A C' B D and A B' C' D.
                        let flip = |t: &mut Vec<(usize, bool)>, from: usize, to: usize| {
                            t[from..=to].reverse();
                            for x in &mut t[from..=to] {
                                x.1 = !x.1;
                            }
                        };
                        let mut t = s.clone();
                        flip(&mut t, j + 1, k);
                        t[i..=k].rotate_right(k - j);
                        let mut u = s.clone();
                        flip(&mut u, i, j);
                        flip(&mut u, j + 1, k);
                        for (what, v) in [("A C' B D", t), ("A B' C' D", u)] {
                            assert!(
                                cost(&v) >= cost(&s) - 1e-6,
                                "{what} at {i}..={j}..={k} saves {}",
                                cost(&s) - cost(&v)
                            );
                        }
                    }
                }
            }
        }
    }

    fn test_tool() -> crate::job::Tool {
        crate::job::Tool {
            pen: 1,
            force: 100.0,
            force_unit: "g".into(),
            speed_mm_s: 100.0,
            passes: 1,
        }
    }

    /// A 300 mm front job with these layers.
    fn test_job(layers: Vec<crate::job::Layer>) -> Job {
        Job {
            name: "t".into(),
            sheet_mm: DVec2::new(300.0, 300.0),
            step: crate::job::Step::Front,
            flip_axis: crate::job::FlipAxis::Vertical,
            tile: None,
            thickness_mm: 0.5,
            caption: None,
            layers,
        }
    }

    /// An empty last device layer does not take the park leg away from the layer before it
    /// (found by the travel benchmark: the layer before ended free, then drove to the park).
    #[test]
    fn an_empty_last_layer_does_not_change_the_order() {
        use crate::job::Role;
        use crate::stage::split::layer;
        let tool = test_tool();
        let mut scored = layer(Role::Mountain, tool.clone());
        let mut state = 3u64;
        for _ in 0..40 {
            let mut r = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state % 3000) as f64 / 10.0
            };
            let a = DVec2::new(r(), r());
            scored
                .paths
                .push(Path::open(vec![a, a + DVec2::new(r() / 30.0, 3.0)]));
        }
        let alone = order(test_job(vec![scored.clone()]));
        let with_empty = order(test_job(vec![scored, layer(Role::Flat, tool)]));
        assert_eq!(alone.layers[0].paths, with_empty.layers[0].paths);
    }

    #[test]
    fn an_earlier_layer_ends_near_the_next_one() {
        use crate::job::Role;
        use crate::stage::split::layer;
        let tool = test_tool();
        // A row of 20 strokes with 1 mm gaps; the pen starts over the 13th. Right first and
        // back (59 mm, ending at x = 0) is 27 mm shorter than left first (86 mm, ending at
        // x = 99); with the leg to the next layer, which lies beyond x = 99, left first is
        // 72 mm shorter (91 against 163 mm).
        let mut row = layer(Role::Mountain, tool.clone());
        for k in 0..20 {
            let x = 5.0 * k as f64;
            row.paths.push(Path::open(vec![
                DVec2::new(x, 0.0),
                DVec2::new(x + 4.0, 0.0),
            ]));
        }
        let mut next = layer(Role::Valley, tool);
        for k in 0..5 {
            let y = 2.0 * k as f64;
            next.paths
                .push(Path::open(vec![DVec2::new(104.0, y), DVec2::new(106.0, y)]));
        }
        let job = test_job(vec![row, next]);
        let options = OrderOptions {
            origin: DVec2::new(61.0, 0.0),
            park: DVec2::new(110.0, 0.0),
            ..OrderOptions::default()
        };
        let ordered = order_with(job, &options);
        let last = ordered.layers[0].paths.last().expect("strokes").ends().1;
        assert!(last.x > 95.0, "the first layer ends at {last}");
    }

    /// A layer past `SMALL_JOB` strokes takes the paths of big jobs: one construction, the
    /// two-level tour under the Lin-Kernighan search. It keeps every stroke once and is
    /// shorter than nearest neighbour.
    #[test]
    fn a_big_layer_keeps_its_strokes_and_beats_greedy() {
        use crate::job::Role;
        use crate::stage::split::layer;
        let mut scored = layer(Role::Mountain, test_tool());
        let mut state = 11u64;
        let mut r = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 3_000_000) as f64 / 10_000.0
        };
        for _ in 0..SMALL_JOB + 500 {
            let a = DVec2::new(r(), r());
            let b = a + DVec2::new(r() / 100.0, r() / 100.0 + 0.5);
            scored.paths.push(Path::open(vec![a, b]));
        }
        let ends = ends_of(&scored.paths);
        let greedy_travel = travel(
            &oriented(&greedy(&ends, DVec2::ZERO), &ends),
            DVec2::ZERO,
            Some(DVec2::ZERO),
        );
        let key = |p: &Path| {
            let (a, b) = p.ends();
            let (a, b) = if (a.x, a.y) <= (b.x, b.y) {
                (a, b)
            } else {
                (b, a)
            };
            [a.x, a.y, b.x, b.y].map(f64::to_bits)
        };
        let mut before: Vec<_> = scored.paths.iter().map(key).collect();
        let ordered = order(test_job(vec![scored]));
        let mut after: Vec<_> = ordered.layers[0].paths.iter().map(key).collect();
        before.sort_unstable();
        after.sort_unstable();
        assert_eq!(before, after, "the same strokes, each once");
        let ends = ends_of(&ordered.layers[0].paths);
        let identity: Vec<(usize, bool)> = (0..ends.len()).map(|k| (k, false)).collect();
        let ours = travel(&oriented(&identity, &ends), DVec2::ZERO, Some(DVec2::ZERO));
        assert!(
            ours < 0.95 * greedy_travel,
            "{ours} mm against nearest neighbour's {greedy_travel}"
        );
    }

    /// A job is ordered under both `LayerExit` rules and the shorter kept. The dome's registered
    /// mountain scores followed by its outline (a ring that comes back to where it starts):
    /// ending the earlier layers towards the park is shorter there.
    #[test]
    fn the_shorter_exit_rule_is_kept() {
        let design = crate::design::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/samples/dome.toml"
        )))
        .unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let segs = crate::plot::segments(&model);
        let (mut front, _, cut) = crate::stage::split(
            &segs,
            &crate::profile::material("polypropylene-0.75mm").unwrap(),
            "dome",
            DVec2::splat(500.0),
            crate::job::FlipAxis::Vertical,
        );
        front.layers.extend(cut.layers);
        let job = crate::stage::place(front, DVec2::splat(250.0));
        let tool = crate::stage::split::tool_of(
            &crate::profile::material("polypropylene-0.75mm")
                .unwrap()
                .cut,
        );
        let mut job = crate::stage::register(job, 12.0, tool.clone(), tool, &[]);
        job.layers.retain(|l| l.cut_by_device);
        let options = OrderOptions::default();
        let device = job.layers.iter().filter(|l| !l.paths.is_empty()).count();
        assert!(
            device >= 2,
            "the dome's front job has {device} device layers"
        );
        let travel = |job: &Job| {
            let (mut at, mut total) = (options.origin, 0.0);
            for p in job.layers.iter().flat_map(|l| &l.paths) {
                let (a, b) = p.ends();
                total += at.distance(a);
                at = b;
            }
            total + at.distance(options.park)
        };
        let by_rule =
            |exit| travel(&order_layers(job.clone(), &options, exit, 0..device, options.origin).0);
        let (near_next, towards_park) = (
            by_rule(LayerExit::NearNext),
            by_rule(LayerExit::TowardsPark),
        );
        let chosen = travel(&order_with(job, &options));
        assert!((chosen - near_next.min(towards_park)).abs() < 1e-9);
        assert!(
            towards_park < near_next,
            "towards the park {towards_park} mm, near the next layer {near_next}"
        );
    }
}
