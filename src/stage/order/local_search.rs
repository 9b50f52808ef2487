//! Local search over an order: fixed-depth moves, each applied only when it shortens the pen-up
//! travel, round after round until none does or the evaluation budget is spent. The moves are
//! 2-opt (reverse a run, each stroke turned too), run exchange and double reversal (the four
//! pure 3-opt moves) and Or-opt (move a run of 1-3 strokes, either way round). Their
//! candidates come from each stroke's nearest other strokes, so a round is O(n k), and a move
//! is O(span) (the rotation or reversal and the position refresh).

use super::OrderOptions;
use super::nearest::NearestEnds;
use super::stroke::{Ends, OrientedStroke, reverse_run};
use glam::DVec2;

/// Layers of up to this many strokes get the Lin-Kernighan search and the full local search;
/// larger ones the fast settings (short moves, a smaller budget). The search on larger layers
/// shortens the travel, but costs more per stroke there than below (its reversals are
/// O(sqrt(n)) on the two-level tour, and it starts from the fast settings' rougher order),
/// which the scale sweep would show as a step (`docs/ordering.md`).
pub(super) const LIN_KERNIGHAN_STROKES: usize = 25_000;

/// Gains at or below this (mm) are treated as none (rounding).
const GAIN_MM: f64 = 1e-9;

/// Rounds at most: each round tries every move at every position.
const MAX_ROUNDS: usize = 200;

/// Candidate evaluations per stroke at most on layers past `LIN_KERNIGHAN_STROKES`.
const FAST_EVALUATIONS_PER_STROKE: usize = 150;

/// Largest distance in the sequence between the two ends of a move: each move costs O(span).
/// Long moves matter for travel on layers of up to a few ten thousand strokes; beyond that a
/// short span keeps the stage near-linear.
fn max_move_span(strokes: usize) -> usize {
    if strokes <= LIN_KERNIGHAN_STROKES {
        20_000
    } else {
        1_000
    }
}

/// Improve `seq` (an order of the strokes `ends`, from `origin`, to `park` if the layer parks)
/// within the budget of `options`.
pub(super) fn improve(
    seq: &mut Vec<OrientedStroke>,
    ends: &[Ends],
    near: &NearestEnds,
    origin: DVec2,
    park: Option<DVec2>,
    options: &OrderOptions,
) {
    let n = seq.len();
    if n < 3 {
        return;
    }
    let per_stroke = if n <= LIN_KERNIGHAN_STROKES {
        options.evaluations_per_stroke
    } else {
        options
            .evaluations_per_stroke
            .min(FAST_EVALUATIONS_PER_STROKE)
    };
    let mut search = Sequence::new(std::mem::take(seq), ends, near, origin, park);
    search.budget = per_stroke.saturating_mul(n);
    search.span = max_move_span(n);
    let moves: [fn(&mut Sequence) -> Option<bool>; 4] =
        [two_opt, run_exchange, double_reversal, or_opt];
    let mut improved = true;
    let mut rounds = 0;
    'rounds: while improved && rounds < MAX_ROUNDS && search.budget > 0 {
        improved = false;
        rounds += 1;
        for step in moves {
            match step(&mut search) {
                Some(better) => improved |= better,
                None => break 'rounds,
            }
        }
    }
    *seq = search.seq;
}

/// An order under local search: the strokes' positions, their candidate partners and the
/// budget left. Position `-1` is the pen's start; past the last stroke is the park, or, for a
/// layer that ends free, the last stroke's own end (its link costs nothing, so moves near the
/// end are valued conservatively).
struct Sequence<'a> {
    seq: Vec<OrientedStroke>,
    ends: &'a [Ends],
    /// The position of every stroke in `seq`.
    pos: Vec<usize>,
    /// The nearest other strokes of every stroke (by its two ends), nearest first.
    neighbours: Vec<Vec<u32>>,
    /// Nearest ends per end in the table the neighbours come from.
    k: usize,
    origin: DVec2,
    park: Option<DVec2>,
    /// Candidate evaluations left.
    budget: usize,
    span: usize,
}

impl<'a> Sequence<'a> {
    fn new(
        seq: Vec<OrientedStroke>,
        ends: &'a [Ends],
        near: &NearestEnds,
        origin: DVec2,
        park: Option<DVec2>,
    ) -> Sequence<'a> {
        let k = near.k;
        let neighbours = (0..ends.len())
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
        let mut search = Sequence {
            pos: vec![0; ends.len()],
            seq,
            ends,
            neighbours,
            k,
            origin,
            park,
            budget: 0,
            span: 0,
        };
        search.refresh(0, search.seq.len());
        search
    }

    fn len(&self) -> usize {
        self.seq.len()
    }

    /// The ends of the stroke at position `i`, in its orientation.
    fn at(&self, i: usize) -> Ends {
        self.seq[i].ends(self.ends)
    }

    /// Where the pen leaves position `i` (`-1`: the start).
    fn end_at(&self, i: isize) -> DVec2 {
        if i < 0 {
            self.origin
        } else {
            self.at(i as usize).b
        }
    }

    /// Where the pen comes down at position `i` (past the last stroke: the park, see above).
    fn start_at(&self, i: usize) -> DVec2 {
        if i < self.len() {
            self.at(i).a
        } else {
            self.park.unwrap_or_else(|| self.at(self.len() - 1).b)
        }
    }

    /// The candidate partners of position `i`: the positions of the strokes near its stroke;
    /// for the start (`-1`), the first `2 k + 1` positions.
    fn partners(&self, i: isize) -> Vec<usize> {
        if i >= 0 {
            self.near(i as usize).map(|o| self.pos[o]).collect()
        } else {
            (0..self.len().min(1 + 2 * self.k)).collect()
        }
    }

    /// The strokes near the stroke at position `i`.
    fn near(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        self.neighbours[self.seq[i].stroke]
            .iter()
            .map(|&o| o as usize)
    }

    /// One candidate evaluated.
    fn spend(&mut self) {
        self.budget = self.budget.saturating_sub(1);
    }

    /// Positions `from..to` hold their strokes again after a move.
    fn refresh(&mut self, from: usize, to: usize) {
        for i in from..to.min(self.len()) {
            self.pos[self.seq[i].stroke] = i;
        }
    }

    /// Reverse positions `from..=to`.
    fn reverse(&mut self, from: usize, to: usize) {
        reverse_run(&mut self.seq[from..=to]);
    }
}

/// 2-opt: for the link after position i, remove it and another link c and reverse the strokes
/// between them. The new links join b_lo -> b_hi and a_lo+1 -> a_hi+1, so the candidates c are
/// the positions of strokes near the stroke at i, and the positions just before strokes near
/// the stroke at i + 1, on either side of i. The first shortening move is taken. `None`: the
/// budget ran out.
fn two_opt(s: &mut Sequence) -> Option<bool> {
    over_positions(s, -1..s.len() as isize - 1, |s, i| {
        let mut cands: Vec<isize> = s.partners(i).into_iter().map(|p| p as isize).collect();
        cands.extend(s.near((i + 1) as usize).map(|o| s.pos[o] as isize - 1));
        cands.retain(|&c| c != i && c.abs_diff(i) <= s.span);
        cands.sort_unstable();
        cands.dedup();
        for c in cands {
            s.spend();
            let (lo, hi) = (i.min(c), i.max(c));
            let b_lo = s.end_at(lo);
            let a_first = s.start_at((lo + 1) as usize);
            let b_hi = s.end_at(hi);
            let a_after = s.start_at((hi + 1) as usize);
            let gain = b_lo.distance(a_first) + b_hi.distance(a_after)
                - b_lo.distance(b_hi)
                - a_first.distance(a_after);
            if gain > GAIN_MM {
                let (from, to) = ((lo + 1) as usize, hi as usize);
                s.reverse(from, to);
                s.refresh(from, to + 1);
                return true;
            }
        }
        false
    })
}

/// Run exchange (the pure 3-opt moves that keep B's direction or turn it): for the link after
/// position i, runs B = i+1..=j and C = j+1..=k swap places, A C B D or A C B' D. The first
/// new link joins b_i to the start of C (so C starts at a stroke near the stroke at i); the
/// second joins C's end to B (a stroke near the stroke at i + 1, or near the stroke at j). The
/// best move at each i is taken.
fn run_exchange(s: &mut Sequence) -> Option<bool> {
    over_positions(s, -1..s.len() as isize - 2, |s, i| {
        let b_i = s.end_at(i);
        let first = (i + 1) as usize;
        let mut best: Option<(usize, usize, bool, f64)> = None;
        for c_start in s.partners(i) {
            if c_start <= first || c_start - first > s.span {
                continue;
            }
            let j = c_start - 1;
            let (a_b, b_j) = (s.at(first).a, s.at(j).b);
            let a_c = s.at(c_start).a;
            let removed_ij = b_i.distance(a_b) + b_j.distance(a_c);
            let near: Vec<usize> = s.near(first).chain(s.near(j)).collect();
            for o2 in near {
                s.spend();
                let k = s.pos[o2];
                if k < c_start || k - first > s.span {
                    continue;
                }
                let b_k = s.at(k).b;
                let a_d = s.start_at(k + 1);
                let removed = removed_ij + b_k.distance(a_d);
                let keep = b_i.distance(a_c) + b_k.distance(a_b) + b_j.distance(a_d);
                let turn = b_i.distance(a_c) + b_k.distance(b_j) + a_b.distance(a_d);
                for (turned, added) in [(false, keep), (true, turn)] {
                    let gain = removed - added;
                    if gain > GAIN_MM && best.is_none_or(|(_, _, _, g)| gain > g) {
                        best = Some((j, k, turned, gain));
                    }
                }
            }
        }
        let Some((j, k, turned, _)) = best else {
            return false;
        };
        let b_len = j + 1 - first;
        s.seq[first..=k].rotate_left(b_len);
        if turned {
            s.reverse(k + 1 - b_len, k);
        }
        s.refresh(first, k + 1);
        true
    })
}

/// Double reversal (the other two pure 3-opt moves): with B = i+1..=j and C = j+1..=k,
/// A C' B D (links b_i-b_k, a_j+1-a_i+1, b_j-a_k+1) and A B' C' D (b_i-b_j, a_i+1-b_k,
/// a_j+1-a_k+1). The first new link leaves b_i for a stroke near the stroke at i; the second
/// position comes from strokes near the stroke at i + 1. The best move at each i is taken.
fn double_reversal(s: &mut Sequence) -> Option<bool> {
    over_positions(s, -1..s.len() as isize - 2, |s, i| {
        let b_i = s.end_at(i);
        let first = (i + 1) as usize;
        let a_b = s.at(first).a;
        let removed_i = b_i.distance(a_b);
        let mut best: Option<(usize, usize, bool, f64)> = None;
        let near_first: Vec<usize> = s.near(first).collect();
        for m in s.partners(i) {
            if m < first || m - first > s.span {
                continue;
            }
            let b_m = s.at(m).b;
            for &o2 in &near_first {
                s.spend();
                let p = s.pos[o2];
                // A C' B D: m = k (b_k near b_i), p = j + 1 (a_j+1 near a_i+1).
                if p > first && p <= m {
                    let (j, k) = (p - 1, m);
                    let (b_j, a_c) = (s.at(j).b, s.at(p).a);
                    let a_d = s.start_at(k + 1);
                    let removed = removed_i + b_j.distance(a_c) + b_m.distance(a_d);
                    let added = b_i.distance(b_m) + a_c.distance(a_b) + b_j.distance(a_d);
                    let gain = removed - added;
                    if gain > GAIN_MM && best.is_none_or(|(_, _, _, g)| gain > g) {
                        best = Some((j, k, false, gain));
                    }
                }
                // A B' C' D: m = j (b_j near b_i), p = k (b_k near a_i+1).
                if p > m && p - first <= s.span {
                    let (j, k) = (m, p);
                    let a_c = s.at(j + 1).a;
                    let b_k = s.at(k).b;
                    let a_d = s.start_at(k + 1);
                    let removed = removed_i + b_m.distance(a_c) + b_k.distance(a_d);
                    let added = b_i.distance(b_m) + a_b.distance(b_k) + a_c.distance(a_d);
                    let gain = removed - added;
                    if gain > GAIN_MM && best.is_none_or(|(_, _, _, g)| gain > g) {
                        best = Some((j, k, true, gain));
                    }
                }
            }
        }
        let Some((j, k, both, _)) = best else {
            return false;
        };
        if both {
            // A B' C' D: each run reversed in place.
            s.reverse(first, j);
            s.reverse(j + 1, k);
        } else {
            // A C' B D: reverse C in place, then move it before B.
            s.reverse(j + 1, k);
            s.seq[first..=k].rotate_right(k - j);
        }
        s.refresh(first, k + 1);
        true
    })
}

/// Or-opt: move a run of 1-3 strokes just after or just before a stroke near either end of
/// the run, either way round. The best place for each run is taken.
fn or_opt(s: &mut Sequence) -> Option<bool> {
    let mut improved = false;
    for len in 1..=3usize {
        improved |= over_positions(s, 0..(s.len() + 1 - len) as isize, |s, i| {
            let i = i as usize;
            let first = s.at(i);
            let last = s.at(i + len - 1);
            let prev = s.end_at(i as isize - 1);
            let next = s.start_at(i + len);
            let removal_gain = prev.distance(first.a) + last.b.distance(next) - prev.distance(next);
            let mut best: Option<(isize, bool, f64)> = None;
            // Insert between position j and j + 1 (j = -1: first, after the start).
            let places: Vec<isize> = s
                .near(i)
                .chain(s.near(i + len - 1))
                .flat_map(|o| [s.pos[o] as isize, s.pos[o] as isize - 1])
                .collect();
            for j in places {
                s.spend();
                let ii = i as isize;
                if j + 1 >= ii && j < ii + len as isize || j.abs_diff(ii) > s.span {
                    continue;
                }
                let (p, q) = (s.end_at(j), s.start_at((j + 1) as usize));
                for flip in [false, true] {
                    let (from, to) = if flip {
                        (last.b, first.a)
                    } else {
                        (first.a, last.b)
                    };
                    let cost = p.distance(from) + to.distance(q) - p.distance(q);
                    let gain = removal_gain - cost;
                    if gain > GAIN_MM && best.is_none_or(|(_, _, g)| gain > g) {
                        best = Some((j, flip, gain));
                    }
                }
            }
            let Some((j, flip, _)) = best else {
                return false;
            };
            // Rotate the window between the run and its new place: O(span).
            let at = if j > i as isize {
                let j = j as usize;
                s.seq[i..=j].rotate_left(len);
                j + 1 - len
            } else {
                let j1 = (j + 1) as usize;
                s.seq[j1..i + len].rotate_right(len);
                j1
            };
            if flip {
                s.reverse(at, at + len - 1);
            }
            s.refresh(i.min(at), (i + len).max(at + len));
            true
        })?;
    }
    Some(improved)
}

/// Try a move at every position of `positions` in turn, until the budget runs out (`None`) or
/// to the end (whether one was applied).
fn over_positions(
    s: &mut Sequence,
    positions: std::ops::Range<isize>,
    mut try_at: impl FnMut(&mut Sequence, isize) -> bool,
) -> Option<bool> {
    let mut improved = false;
    for i in positions {
        if s.budget == 0 {
            return None;
        }
        improved |= try_at(s, i);
    }
    Some(improved)
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{each_stroke_once, random_ends};
    use super::super::nearest_neighbour;
    use super::super::stroke::{oriented, travel};
    use super::*;
    use crate::test_support::Rng;

    #[test]
    fn every_stroke_once_never_longer_and_shorter_on_scattered_strokes() {
        // A zig-zag of uneven strokes, which nearest neighbour already orders well, and
        // scattered strokes, which it does not.
        let zigzag: Vec<Ends> = (0..40)
            .map(|k| {
                let x = k as f64 * 3.0;
                Ends {
                    a: DVec2::new(x, 0.0),
                    b: DVec2::new(x, 10.0 + (k % 3) as f64),
                }
            })
            .collect();
        let scattered = random_ends(60, &mut Rng::new(5));
        let park = Some(DVec2::ZERO);
        for (ends, must_shorten) in [(zigzag, false), (scattered, true)] {
            let g = nearest_neighbour::order(&ends, DVec2::ZERO);
            let mut s = g.clone();
            let near = NearestEnds::new(&ends, 10);
            improve(
                &mut s,
                &ends,
                &near,
                DVec2::ZERO,
                park,
                &OrderOptions::default(),
            );
            let cost = |s: &[OrientedStroke]| travel(&oriented(s, &ends), DVec2::ZERO, park);
            each_stroke_once(&s, ends.len());
            assert!(
                cost(&s) <= cost(&g) + 1e-9,
                "{} against {}",
                cost(&s),
                cost(&g)
            );
            if must_shorten {
                assert!(
                    cost(&s) < cost(&g) - 1.0,
                    "{} against {}",
                    cost(&s),
                    cost(&g)
                );
            }
        }
    }

    /// On a job small enough that every stroke is in every candidate list, the local search
    /// ends 2-opt optimal (no reversal of any run, single-stroke flips included, shortens the
    /// travel; this found a search that skipped single flips and partners before the link) and
    /// optimal for every pure 3-opt move (exchanges of two adjacent runs, either way round, and
    /// double reversals; this found double reversals skipped at the origin link).
    #[test]
    fn small_jobs_end_two_opt_optimal() {
        let mut rng = Rng::new(7);
        for _case in 0..50 {
            let ends: Vec<Ends> = (0..12)
                .map(|_| {
                    let a = DVec2::new(rng.mm(100.0), rng.mm(100.0));
                    let d = DVec2::new(rng.mm(100.0) - 50.0, rng.mm(100.0) - 50.0);
                    Ends { a, b: a + d * 0.2 }
                })
                .collect();
            let park = Some(DVec2::new(100.0, 0.0));
            let cost = |s: &[OrientedStroke]| travel(&oriented(s, &ends), DVec2::ZERO, park);
            let mut s = nearest_neighbour::order(&ends, DVec2::ZERO);
            // 22 nearest ends per end: every other stroke is a candidate of every stroke.
            let near = NearestEnds::new(&ends, 22);
            // A budget that never runs out: the search stops at its local optimum.
            let unlimited = OrderOptions {
                evaluations_per_stroke: 1_000_000,
                ..OrderOptions::default()
            };
            improve(&mut s, &ends, &near, DVec2::ZERO, park, &unlimited);
            let saves = |t: &[OrientedStroke]| cost(&s) - cost(t);
            for i in 0..s.len() {
                for j in i..s.len() {
                    let mut t = s.clone();
                    reverse_run(&mut t[i..=j]);
                    assert!(saves(&t) <= 1e-6, "reversing {i}..={j} saves {}", saves(&t));
                    for k in j + 1..s.len() {
                        // Run exchange: B = i..=j and C = j+1..=k swap, B kept or turned.
                        for turned in [false, true] {
                            let mut t = s.clone();
                            t[i..=k].rotate_left(j + 1 - i);
                            if turned {
                                reverse_run(&mut t[k - j + i..=k]);
                            }
                            assert!(
                                saves(&t) <= 1e-6,
                                "exchanging {i}..={j} and ..={k} (turned {turned}) saves {}",
                                saves(&t)
                            );
                        }
                        // Double reversals: A C' B D and A B' C' D.
                        let mut t = s.clone();
                        reverse_run(&mut t[j + 1..=k]);
                        t[i..=k].rotate_right(k - j);
                        let mut u = s.clone();
                        reverse_run(&mut u[i..=j]);
                        reverse_run(&mut u[j + 1..=k]);
                        for (what, v) in [("A C' B D", t), ("A B' C' D", u)] {
                            assert!(
                                saves(&v) <= 1e-6,
                                "{what} at {i}..={j}..={k} saves {}",
                                saves(&v)
                            );
                        }
                    }
                }
            }
        }
    }
}
