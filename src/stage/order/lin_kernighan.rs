//! Lin-Kernighan variable-depth search over the tour of stroke ends (after the fixed-depth
//! moves of `improve`, which it cannot make worse: it only applies chains that shorten the
//! travel).
//!
//! The order is a cycle of nodes: the start `O` (node 0), the finish `P` (node 1) and the two
//! ends of every stroke (node `2 + e` for end `e` of `NearestEnds`). Every node has one *forced*
//! edge in the cycle: `O - P`, and each stroke's two ends (a stroke is scored whole). Only the
//! other edge of a node, its *link*, can be removed.
//!
//! A chain starts by removing the link `t1 - t2`, adds `t2 - t3` to a candidate `t3` near `t2`
//! and removes `t3`'s link `t3 - t4`. When `t4` is on the side of `t3` that lets `t4 - t1` close
//! a cycle, that is a 2-opt move (the path between `t2` and `t4` reverses). Otherwise (half the
//! candidates, since the other side is `t3`'s forced edge) it is the first half of a sequential
//! 3-opt move: `t4 - t5` is added for a `t5` between `t2` and `t3` and `t5`'s link removed, which
//! exchanges two runs or reverses both. The chain goes on from the last removed link's free end
//! while the running gain (removed minus added, before closing) stays positive, up to
//! `MAX_DEPTH` steps, trying `BREADTH[level]` candidates at the first levels, best running gain
//! first. The best closed prefix of the chain is kept
//! if it shortens the tour; the rest is undone. Nodes whose links changed are searched again
//! ("don't-look bits"). The tour is an array or a two-level list (`tour.rs`).
//!
//! Kicks, after that descent: a local double bridge (three links near a random node cut, the
//! two runs between them swap places), chains from the six nodes it touched, all undone unless
//! the tour ends shorter. Evaluation budgets (counts, not clocks) bound the search and the kicks
//! follow a fixed pseudo-random sequence, so the result is reproducible.

use super::nearest::NearestEnds;
use super::stroke::OrientedStroke;
use super::tour::{ArrayTour, Tour, TwoLevelTour, mate};
use glam::DVec2;
use std::collections::VecDeque;

/// Steps per chain.
const MAX_DEPTH: usize = 12;

/// Candidates tried at each level before the chain is given up (deeper levels: 1).
const BREADTH: [usize; 3] = [5, 3, 1];

/// Candidates per node looked at (the lists are k nearest plus the start and finish).
const MAX_CANDIDATES: usize = 32;

/// Largest distance in the tour (nodes) between a kick's node and its cuts.
const KICK_SPAN: usize = 500;

/// Tours of at least this many nodes (stroke ends, start and finish) are two-level lists,
/// whose reversals cost O(sqrt(n)); smaller ones arrays, whose `succ` is cheaper
/// (`docs/ordering.md`).
pub(super) const TWO_LEVEL_NODES: usize = 20_000;

/// Gains at or below this (mm) are treated as none (rounding).
const EPS: f64 = 1e-9;

struct Search<T: Tour> {
    tour: T,
    points: Vec<DVec2>,
    /// Cost of the edge from each node to the finish (`to_finish[0]`, `[1]`: unused).
    to_finish: Vec<f64>,
    candidates: Vec<Vec<u32>>,
    budget: usize,
    /// Edges added by the current chain (they must not be removed by it).
    added: Vec<(u32, u32)>,
}

impl<T: Tour> Search<T> {
    fn d(&self, u: u32, v: u32) -> f64 {
        if u == 1 {
            self.to_finish[v as usize]
        } else if v == 1 {
            self.to_finish[u as usize]
        } else {
            self.points[u as usize].distance(self.points[v as usize])
        }
    }

    /// The node's link: its tour neighbour that is not its mate.
    fn link(&self, v: u32) -> u32 {
        let s = self.tour.succ(v);
        if s == mate(v) { self.tour.pred(v) } else { s }
    }

    fn is_added(&self, x: u32, y: u32) -> bool {
        self.added
            .iter()
            .any(|&(a, b)| (a, b) == (x, y) || (b, a) == (x, y))
    }

    /// Undo the primitive moves past `keep`.
    fn undo_to(&mut self, moves: &mut Vec<[u32; 4]>, keep: usize) {
        while moves.len() > keep {
            let [a, b, c, d] = moves.pop().expect("a move past keep");
            self.tour.two_opt(a, d, c, b);
        }
    }

    fn apply(&mut self, moves: &mut Vec<[u32; 4]>, m: [u32; 4]) {
        self.tour.two_opt(m[0], m[1], m[2], m[3]);
        moves.push(m);
    }

    /// Extend the chain from `t1` (fixed) and `t2` (`t1 - t2` is the closing edge, to be
    /// removed) with running gain `g`; `moves` holds the primitive 2-opt moves applied so far,
    /// `best` the best closed gain and the number of moves that give it. True when an
    /// improving chain was found (its moves are left applied).
    ///
    /// A step adds `t2 - t3` and removes `t3`'s link `t3 - t4`. When `t4` lies on the side of
    /// `t3` that keeps one cycle, that is a 2-opt move. Otherwise (the other half of the
    /// candidates, since `t3`'s other edge is forced) it is the first half of a sequential
    /// 3-opt move: `t4 - t5` is added for a `t5` between `t2` and `t3`, and `t5`'s link
    /// `t5 - t6` removed; depending on the side of `t6` this exchanges two runs or reverses
    /// both.
    fn step(
        &mut self,
        t1: u32,
        t2: u32,
        g: f64,
        level: usize,
        moves: &mut Vec<[u32; 4]>,
        best: &mut (f64, usize),
    ) -> bool {
        let breadth = BREADTH.get(level).copied().unwrap_or(1);
        let mut tried = 0;
        // Lookahead: the viable t3, best `g2` (the gain once t3's link is removed) first.
        let mut viable = [(0.0f64, 0u32, 0u32); MAX_CANDIDATES];
        let mut count = 0;
        for c in 0..self.candidates[t2 as usize].len().min(MAX_CANDIDATES) {
            if self.budget == 0 {
                break;
            }
            self.budget -= 1;
            let t3 = self.candidates[t2 as usize][c];
            let g1 = g - self.d(t2, t3);
            if g1 <= EPS {
                // Candidates are nearest first: no later one gains either.
                break;
            }
            if t3 == t1 || t3 == self.tour.succ(t2) || t3 == self.tour.pred(t2) {
                continue;
            }
            let t4 = self.link(t3);
            if self.is_added(t3, t4) {
                continue;
            }
            viable[count] = (g1 + self.d(t3, t4), t3, t4);
            count += 1;
        }
        let viable = &mut viable[..count];
        viable.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        for &(g2, t3, t4) in viable.iter() {
            if self.budget == 0 || tried >= breadth {
                break;
            }
            // The tour's direction, again after every undo: an undo restores the cycle, but a
            // representation may reverse the other side (the two-level list does).
            let forward = self.tour.succ(t1) == t2;
            let mark = moves.len();
            let two_opt_side = if forward {
                self.tour.pred(t3)
            } else {
                self.tour.succ(t3)
            };
            if t4 == two_opt_side {
                tried += 1;
                self.apply(moves, [t1, t2, t3, t4]);
                self.added.push((t2, t3));
                if self.close_and_go_on(t1, t4, g2, level, moves, best) {
                    return true;
                }
                self.added.pop();
                self.undo_to(moves, mark);
                continue;
            }
            // The 3-opt step: t5 between t2 and t3 (on the t2 side of t3), near t4.
            for c5 in 0..self.candidates[t4 as usize].len() {
                if self.budget == 0 || tried >= breadth {
                    break;
                }
                self.budget -= 1;
                let t5 = self.candidates[t4 as usize][c5];
                let g3 = g2 - self.d(t4, t5);
                if g3 <= EPS {
                    break;
                }
                let forward = self.tour.succ(t1) == t2;
                let inside = |v: u32| {
                    if forward {
                        self.tour.between(t2, v, t3)
                    } else {
                        self.tour.between(t3, v, t2)
                    }
                };
                if t5 == t3 || !inside(t5) {
                    continue;
                }
                let t6 = self.link(t5);
                if !inside(t6) || self.is_added(t5, t6) {
                    continue;
                }
                tried += 1;
                // t6 after t5 (towards t3): the runs [t2..t5] and [t6..t3] change places;
                // before it: both runs [t2..t6], [t5..t3] turn round.
                let t6_towards_t3 = if forward {
                    self.tour.succ(t5) == t6
                } else {
                    self.tour.pred(t5) == t6
                };
                if t6_towards_t3 {
                    self.apply(moves, [t1, t2, t4, t3]);
                    self.apply(moves, [t1, t3, t5, t6]);
                    self.apply(moves, [t3, t5, t4, t2]);
                } else {
                    self.apply(moves, [t1, t2, t5, t6]);
                    self.apply(moves, [t4, t3, t2, t5]);
                }
                self.added.push((t2, t3));
                self.added.push((t4, t5));
                if self.close_and_go_on(t1, t6, g3 + self.d(t5, t6), level, moves, best) {
                    return true;
                }
                self.added.truncate(self.added.len() - 2);
                self.undo_to(moves, mark);
            }
        }
        false
    }

    /// After a step that leaves `t1 - last` as the closing edge with running gain `g`: record
    /// the closed gain and extend the chain. True when the chain improves the tour.
    fn close_and_go_on(
        &mut self,
        t1: u32,
        last: u32,
        g: f64,
        level: usize,
        moves: &mut Vec<[u32; 4]>,
        best: &mut (f64, usize),
    ) -> bool {
        debug_assert!(self.tour.succ(t1) == last || self.tour.pred(t1) == last);
        let closed = g - self.d(last, t1);
        if closed > best.0 + EPS {
            *best = (closed, moves.len());
        }
        if level + 1 < MAX_DEPTH {
            self.step(t1, last, g, level + 1, moves, best);
        }
        best.0 > EPS
    }

    /// One chain from `t1`: its gain and the primitive moves it left applied (none: no
    /// improvement).
    fn improve_from(&mut self, t1: u32) -> (f64, Vec<[u32; 4]>) {
        let t2 = self.link(t1);
        let mut moves = Vec::new();
        let mut best = (0.0, 0);
        self.added.clear();
        let g = self.d(t1, t2);
        if !self.step(t1, t2, g, 0, &mut moves, &mut best) {
            return (0.0, Vec::new());
        }
        // Keep the best prefix of the chain.
        self.undo_to(&mut moves, best.1);
        (best.0, moves)
    }

    /// Run chains from the queued nodes until none improves (or the budget is spent),
    /// queueing the nodes of every improving chain again. Returns the total gain; the applied
    /// moves are appended to `log`.
    fn settle(
        &mut self,
        queue: &mut VecDeque<u32>,
        queued: &mut [bool],
        log: &mut Vec<[u32; 4]>,
    ) -> f64 {
        let mut gain = 0.0;
        while let Some(t1) = queue.pop_front() {
            queued[t1 as usize] = false;
            if self.budget == 0 {
                break;
            }
            let (g, moves) = self.improve_from(t1);
            gain += g;
            for &v in moves.iter().flatten() {
                if !queued[v as usize] {
                    queued[v as usize] = true;
                    queue.push_back(v);
                }
            }
            log.extend(moves);
        }
        queue.clear();
        queued.iter_mut().for_each(|q| *q = false);
        gain
    }
}

impl Search<ArrayTour> {
    /// Kicks: a local double bridge (three links near a random node cut, the two runs between
    /// them swap places), chains from the six nodes it touched, kept only when the tour is
    /// shorter in the end, otherwise undone. A fixed pseudo-random sequence, so the result is
    /// reproducible.
    fn kick(&mut self, kicks: usize, queue: &mut VecDeque<u32>, queued: &mut [bool]) {
        let n = self.tour.len();
        let mut state = 0x9E37_79B9_7F4A_7C15u64 ^ n as u64;
        let mut random = move |below: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % below as u64) as usize
        };
        let mut log: Vec<[u32; 4]> = Vec::new();
        for _ in 0..kicks {
            if self.budget == 0 {
                break;
            }
            // Cut positions: links at the node and at nodes near it, in tour order.
            let v = random(n) as u32;
            let home = self.tour.pos[v as usize] as usize;
            let span = KICK_SPAN;
            let mut cuts: Vec<usize> = std::iter::once(v)
                .chain(self.candidates[v as usize].iter().copied())
                .map(|u| self.tour.pos[u as usize] as usize)
                .filter(|&p| {
                    p + 1 < n
                        && p.abs_diff(home) <= span
                        && mate(self.tour.order[p]) != self.tour.order[p + 1]
                })
                .collect();
            cuts.sort_unstable();
            cuts.dedup();
            if cuts.len() < 3 {
                continue;
            }
            let mut pick = [0usize; 3];
            for slot in &mut pick {
                let i = random(cuts.len());
                *slot = cuts.swap_remove(i);
            }
            pick.sort_unstable();
            let [p1, p2, p3] = pick;
            let at = |p: usize| self.tour.order[p];
            let (x1, y1, x2, y2, x3, y3) =
                (at(p1), at(p1 + 1), at(p2), at(p2 + 1), at(p3), at(p3 + 1));
            let delta = self.d(x1, y2) + self.d(x3, y1) + self.d(x2, y3)
                - self.d(x1, y1)
                - self.d(x2, y2)
                - self.d(x3, y3);
            log.clear();
            // x1 [y1..x2][y2..x3] y3 -> x1 [y2..x3][y1..x2] y3, as three 2-opt moves.
            for m in [[x1, y1, y3, x3], [x1, x3, x2, y2], [x3, x2, y3, y1]] {
                self.tour.two_opt(m[0], m[1], m[2], m[3]);
                log.push(m);
            }
            for u in [x1, y1, x2, y2, x3, y3] {
                if !queued[u as usize] {
                    queued[u as usize] = true;
                    queue.push_back(u);
                }
            }
            let gain = self.settle(queue, queued, &mut log) - delta;
            if gain <= EPS {
                self.undo_to(&mut log, 0);
            }
        }
    }
}

/// How hard the search works: budgets are counts, not clocks.
#[derive(Debug, Clone, Copy)]
pub(super) struct Effort {
    /// Candidate evaluations of the first descent.
    pub budget: usize,
    /// Kicks after it, and the candidate evaluations they may use together.
    pub kicks: usize,
    pub kick_budget: usize,
}

/// Improve the oriented stroke sequence `seq` from `origin`; `finish[e]` is the cost of ending
/// the layer at stroke end `e` (the park leg; for an earlier layer, the leg to the next one).
pub(super) fn optimize(
    seq: &mut Vec<OrientedStroke>,
    near: &NearestEnds,
    origin: DVec2,
    finish: &[f64],
    effort: Effort,
) {
    let two_level = 2 + 2 * seq.len() >= TWO_LEVEL_NODES;
    optimize_on(seq, near, origin, finish, effort, two_level);
}

/// `optimize` on an array tour or a two-level list (no kicks on the latter).
fn optimize_on(
    seq: &mut Vec<OrientedStroke>,
    near: &NearestEnds,
    origin: DVec2,
    finish: &[f64],
    effort: Effort,
    two_level: bool,
) {
    let strokes = seq.len();
    if strokes < 3 {
        return;
    }
    let nodes = 2 + 2 * strokes;
    let mut points = Vec::with_capacity(nodes);
    points.push(origin);
    points.push(origin);
    points.extend(near.points.iter().copied());
    let mut to_finish = vec![0.0; 2];
    to_finish.extend_from_slice(finish);
    let dist = |u: usize, v: usize| {
        if u == 1 {
            to_finish[v]
        } else if v == 1 {
            to_finish[u]
        } else {
            points[u].distance(points[v])
        }
    };
    // Candidates, nearest first: for a stroke end, the nearest ends of other strokes and the
    // finish (any stroke may end the layer); for the start, the ends nearest it, which have it
    // as a candidate in turn; for the finish, the ends it costs least to finish at.
    let k = near.k;
    let nearest_by = |key: &dyn Fn(usize) -> f64| -> Vec<u32> {
        let mut all: Vec<u32> = (2..nodes as u32).collect();
        let by_key =
            |a: &u32, b: &u32| key(*a as usize).total_cmp(&key(*b as usize)).then(a.cmp(b));
        if all.len() > k {
            all.select_nth_unstable_by(k, by_key);
            all.truncate(k);
        }
        all.sort_by(by_key);
        all
    };
    let mut candidates: Vec<Vec<u32>> = vec![
        nearest_by(&|v| origin.distance(points[v])),
        nearest_by(&|v| to_finish[v]),
    ];
    // `near` lists are nearest first already: the start and finish go in at their places.
    let insert = |c: &mut Vec<u32>, v: usize, x: u32| {
        let d = dist(v, x as usize);
        let at = c.partition_point(|&y| dist(v, y as usize) <= d);
        c.insert(at, x);
    };
    candidates.extend((0..2 * strokes).map(|e| {
        let mut c: Vec<u32> = near.of(e).iter().map(|&q| q + 2).collect();
        insert(&mut c, e + 2, 1);
        c
    }));
    for i in 0..candidates[0].len() {
        let v = candidates[0][i] as usize;
        let mut c = std::mem::take(&mut candidates[v]);
        insert(&mut c, v, 0);
        candidates[v] = c;
    }
    let mut order: Vec<u32> = Vec::with_capacity(nodes);
    order.push(0);
    for s in seq.iter() {
        let (a, b) = (2 + 2 * s.stroke as u32, 3 + 2 * s.stroke as u32);
        if s.reversed {
            order.extend([b, a]);
        } else {
            order.extend([a, b]);
        }
    }
    order.push(1);
    if !two_level {
        let mut search = Search {
            tour: ArrayTour::new(order),
            points,
            to_finish,
            candidates,
            budget: effort.budget,
            added: Vec::new(),
        };
        let (mut queue, mut queued) = search.descend();
        search.budget = effort.kick_budget;
        search.kick(effort.kicks, &mut queue, &mut queued);
        search.write_back(seq);
    } else {
        // Kicks are for small layers (their cut positions come from the array).
        debug_assert_eq!(effort.kicks, 0, "kicks on a two-level tour");
        let mut search = Search {
            tour: TwoLevelTour::new(&order),
            points,
            to_finish,
            candidates,
            budget: effort.budget,
            added: Vec::new(),
        };
        search.descend();
        search.write_back(seq);
    }
    debug_assert_eq!(seq.len(), strokes);
}

impl<T: Tour> Search<T> {
    /// The first descent, from every node; returns the (empty) queue for the kicks.
    fn descend(&mut self) -> (VecDeque<u32>, Vec<bool>) {
        let n = self.tour.len();
        let mut queue: VecDeque<u32> = VecDeque::with_capacity(n);
        let mut v = 0;
        for _ in 0..n {
            queue.push_back(v);
            v = self.tour.succ(v);
        }
        let mut queued = vec![true; n];
        self.settle(&mut queue, &mut queued, &mut Vec::new());
        (queue, queued)
    }

    /// The tour back as oriented strokes: from O, away from P, until P.
    fn write_back(&self, seq: &mut Vec<OrientedStroke>) {
        let tour = &self.tour;
        let forward = tour.succ(0) != 1;
        let mut v = if forward { tour.succ(0) } else { tour.pred(0) };
        seq.clear();
        while v != 1 {
            seq.push(OrientedStroke::entered_at((v - 2) as usize));
            let out = mate(v);
            v = if forward {
                tour.succ(out)
            } else {
                tour.pred(out)
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{each_stroke_once, random_ends};
    use super::super::stroke::{Ends, oriented, travel};
    use super::super::{finish_costs, nearest_neighbour};
    use super::*;
    use crate::test_support::Rng;

    /// Nearest neighbour, then this search on an array tour or a two-level list; the order and
    /// its travel before and after.
    fn search(
        ends: &[Ends],
        origin: DVec2,
        park: Option<DVec2>,
        kicks: usize,
        two_level: bool,
    ) -> (Vec<OrientedStroke>, f64, f64) {
        let near = NearestEnds::new(ends, 10);
        let mut seq = nearest_neighbour(ends, origin);
        let before = travel(&oriented(&seq, ends), origin, park);
        let finish = finish_costs(ends, park, None);
        let effort = Effort {
            budget: 1000 * ends.len(),
            kicks,
            kick_budget: 300 * kicks,
        };
        optimize_on(&mut seq, &near, origin, &finish, effort, two_level);
        let after = travel(&oriented(&seq, ends), origin, park);
        (seq, before, after)
    }

    #[test]
    fn the_two_level_tour_gives_the_orders_of_the_array() {
        // The search does not depend on how the tour is kept: the same chains on the same
        // cycles (only its direction may differ), so the same travel. (It did, before the
        // direction was read again after every undo: the two-level list's undo may reverse
        // the other side, and a stale direction made a 2-opt move that did not close.)
        let mut rng = Rng::new(31);
        let mut shorter = 0;
        for case in 0..40 {
            let n = 3 + case * 5;
            let ends = random_ends(n, &mut rng);
            let park = (case % 2 == 0).then_some(DVec2::new(50.0, -10.0));
            let (_, before, array) = search(&ends, DVec2::ZERO, park, 0, false);
            let (seq, _, two) = search(&ends, DVec2::ZERO, park, 0, true);
            each_stroke_once(&seq, n);
            assert!(
                (two - array).abs() < 1e-9,
                "{two} on the list, {array} on the array"
            );
            shorter += usize::from(two < before - 1e-9);
        }
        // The search finds something on most layers (not on the smallest, already optimal).
        assert!(shorter >= 30, "shorter on {shorter} of 40");
    }

    #[test]
    fn every_stroke_once_and_never_longer() {
        let mut rng = Rng::new(4242);
        for case in 0..40 {
            let n = 3 + case * 3;
            let ends = random_ends(n, &mut rng);
            let park = (case % 2 == 0).then_some(DVec2::new(50.0, -10.0));
            for kicks in [0, n] {
                let (seq, before, after) = search(&ends, DVec2::new(-5.0, 0.0), park, kicks, false);
                each_stroke_once(&seq, n);
                assert!(after <= before + 1e-9, "{after} > {before}");
            }
        }
    }
}
