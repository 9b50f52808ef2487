//! The Lin-Kernighan search's tour: a cycle of nodes that answers `succ`, `pred` and `between`
//! and reverses paths. Two representations behind one trait:
//!
//! * `ArrayTour`: the nodes in an array plus each node's position. `succ` and `between` are
//!   a lookup; a reversal swaps its nodes, O(length) (the shorter side of the cycle).
//! * `TwoLevelTour`: the two-level doubly-linked list of Fredman, Johnson, McGeoch and
//!   Ostheimer (1995, "Data structures for traveling salesmen"). The cycle is cut into about
//!   `sqrt(n)` segments, each a doubly-linked list of nodes with a *reversed* bit; the segments
//!   form a doubly-linked cycle of their own. A reversal splits one or two segments (moving
//!   the smaller part of each into its neighbour) and then reverses a run of whole segments by
//!   flipping their bits and relinking them: O(sqrt(n)) instead of O(n). `succ` and `pred`
//!   stay O(1), a few lookups more than the array's.
//!
//! On long tours the array's reversals made any-length moves too dear, so they were cut off;
//! the two-level list allows any length at little cost and gives shorter travel
//! (`docs/ordering.md`).
//!
//! Invariants of `TwoLevelTour` (checked by `check` in the tests):
//! * every segment holds at least one node; `first` and `last` are its ends in its own
//!   (internal) order, and `seq` increases by one along it, from `first` to `last`;
//! * `next` / `prev` link a segment's nodes in internal order (not across segments: a
//!   segment's ends find their neighbours through the segment cycle);
//! * a segment's tour order is its internal order, or the reverse when `reversed`;
//! * `rank` numbers the segment cycle `0..S` from one segment on, so the pair `(rank of the
//!   segment, seq in tour order)` orders the nodes along the tour from that segment's head.

/// The other node of a node's forced edge: the other end of its stroke (`O`'s is `P`); nodes
/// 0 and 1 are the pen's start and finish, node `2 + e` is stroke end `e`.
pub(super) fn mate(v: u32) -> u32 {
    if v < 2 { 1 - v } else { 2 + ((v - 2) ^ 1) }
}

/// A cycle of nodes `0..len` as the Lin-Kernighan search uses it.
pub(super) trait Tour {
    fn len(&self) -> usize;

    /// The next node along the tour.
    fn succ(&self, v: u32) -> u32;

    /// The previous node along the tour.
    fn pred(&self, v: u32) -> u32;

    /// Whether `b` is on the path from `a` forward to `c` (ends included).
    fn between(&self, a: u32, b: u32, c: u32) -> bool;

    /// Reverse the path from `a` forward to `b`. The cycle as a set of edges is the same
    /// whichever side is reversed, so an implementation may reverse the other side (and the
    /// tour's direction may change).
    fn reverse(&mut self, a: u32, b: u32);

    /// Replace the edges `t1 - t2` and `t3 - t4` by `t2 - t3` and `t4 - t1`, where `t4` is the
    /// neighbour of `t3` on the side that keeps one cycle (`t2 = succ(t1)` needs `t4 =
    /// pred(t3)`, and the other way round).
    fn two_opt(&mut self, t1: u32, t2: u32, t3: u32, t4: u32) {
        if self.succ(t1) == t2 {
            debug_assert_eq!(self.pred(t3), t4);
            self.reverse(t2, t4);
        } else {
            debug_assert_eq!(self.succ(t3), t4);
            self.reverse(t4, t2);
        }
    }
}

/// The tour as an array of nodes and each node's position in it.
pub(super) struct ArrayTour {
    /// Position -> node.
    pub order: Vec<u32>,
    /// Node -> position.
    pub pos: Vec<u32>,
}

impl ArrayTour {
    pub fn new(order: Vec<u32>) -> Self {
        let mut pos = vec![0u32; order.len()];
        for (i, &v) in order.iter().enumerate() {
            pos[v as usize] = i as u32;
        }
        ArrayTour { order, pos }
    }
}

impl Tour for ArrayTour {
    fn len(&self) -> usize {
        self.order.len()
    }

    fn succ(&self, v: u32) -> u32 {
        let p = self.pos[v as usize] as usize + 1;
        self.order[if p == self.len() { 0 } else { p }]
    }

    fn pred(&self, v: u32) -> u32 {
        let p = self.pos[v as usize] as usize;
        self.order[if p == 0 { self.len() - 1 } else { p - 1 }]
    }

    fn between(&self, a: u32, b: u32, c: u32) -> bool {
        let (a, b, c) = (
            self.pos[a as usize],
            self.pos[b as usize],
            self.pos[c as usize],
        );
        if a <= c {
            a <= b && b <= c
        } else {
            b >= a || b <= c
        }
    }

    fn reverse(&mut self, a: u32, b: u32) {
        let n = self.len();
        let (mut i, mut j) = (self.pos[a as usize] as usize, self.pos[b as usize] as usize);
        let inside = (j + n - i) % n + 1;
        if 2 * inside > n {
            // The complement: from after b to before a.
            (i, j) = ((j + 1) % n, (i + n - 1) % n);
        }
        let count = if 2 * inside > n { n - inside } else { inside };
        for _ in 0..count / 2 {
            self.order.swap(i, j);
            self.pos[self.order[i] as usize] = i as u32;
            self.pos[self.order[j] as usize] = j as u32;
            i = if i + 1 == n { 0 } else { i + 1 };
            j = if j == 0 { n - 1 } else { j - 1 };
        }
    }
}

/// A segment grows at most to this many times its share (`n / segments`) before the whole
/// list is rebuilt in equal segments (O(n), rare: splits move the smaller part).
const MAX_GROWTH: usize = 4;

/// Paths of up to this many nodes inside one segment are always reversed node by node.
const CHEAP_PATH: usize = 16;

/// The tour as a two-level doubly-linked list (see the module documentation).
pub(super) struct TwoLevelTour {
    /// Per node: its segment, its sequence number there, and its neighbours in the segment's
    /// internal order (meaningless past the segment's ends).
    segment: Vec<u32>,
    seq: Vec<i64>,
    next: Vec<u32>,
    prev: Vec<u32>,
    /// Per segment.
    reversed: Vec<bool>,
    first: Vec<u32>,
    last: Vec<u32>,
    size: Vec<usize>,
    rank: Vec<u32>,
    seg_next: Vec<u32>,
    seg_prev: Vec<u32>,
    /// Nodes per segment when the list was (re)built.
    share: usize,
    /// Scratch for the nodes a split or an in-segment reversal moves.
    scratch: Vec<u32>,
}

impl TwoLevelTour {
    /// The tour `order` (at least 8 nodes), in about `sqrt(n)` segments of equal size.
    pub fn new(order: &[u32]) -> Self {
        let n = order.len();
        assert!(n >= 8, "a two-level tour needs at least 8 nodes");
        let mut tour = TwoLevelTour {
            segment: vec![0; n],
            seq: vec![0; n],
            next: vec![0; n],
            prev: vec![0; n],
            reversed: Vec::new(),
            first: Vec::new(),
            last: Vec::new(),
            size: Vec::new(),
            rank: Vec::new(),
            seg_next: Vec::new(),
            seg_prev: Vec::new(),
            share: 0,
            scratch: Vec::new(),
        };
        tour.build(order);
        tour
    }

    fn build(&mut self, order: &[u32]) {
        let n = order.len();
        // At least 4 segments, so a segment's two neighbours are other segments.
        let share = n.isqrt().clamp(1, n / 4);
        let segments = n.div_ceil(share);
        self.share = share;
        self.reversed = vec![false; segments];
        self.first = vec![0; segments];
        self.last = vec![0; segments];
        self.size = vec![0; segments];
        self.rank = (0..segments as u32).collect();
        self.seg_next = (0..segments as u32)
            .map(|s| (s + 1) % segments as u32)
            .collect();
        self.seg_prev = (0..segments as u32)
            .map(|s| (s + segments as u32 - 1) % segments as u32)
            .collect();
        for (s, chunk) in order.chunks(share).enumerate() {
            self.first[s] = chunk[0];
            self.last[s] = *chunk.last().expect("chunks are not empty");
            self.size[s] = chunk.len();
            for (i, &v) in chunk.iter().enumerate() {
                self.segment[v as usize] = s as u32;
                self.seq[v as usize] = i as i64;
                if i > 0 {
                    self.prev[v as usize] = chunk[i - 1];
                    self.next[chunk[i - 1] as usize] = v;
                }
            }
        }
    }

    /// The nodes in tour order from node 0.
    fn nodes(&self) -> Vec<u32> {
        let mut order = Vec::with_capacity(self.segment.len());
        let mut v = 0;
        loop {
            order.push(v);
            v = self.succ(v);
            if v == 0 {
                return order;
            }
        }
    }

    fn head(&self, s: u32) -> u32 {
        let s = s as usize;
        if self.reversed[s] {
            self.last[s]
        } else {
            self.first[s]
        }
    }

    fn tail(&self, s: u32) -> u32 {
        let s = s as usize;
        if self.reversed[s] {
            self.first[s]
        } else {
            self.last[s]
        }
    }

    /// The node's sequence number in its segment's tour order.
    fn along(&self, v: u32) -> i64 {
        let q = self.seq[v as usize];
        if self.reversed[self.segment[v as usize] as usize] {
            -q
        } else {
            q
        }
    }

    /// Node order along the tour from the head of the segment of rank 0.
    fn key(&self, v: u32) -> (u32, i64) {
        (self.rank[self.segment[v as usize] as usize], self.along(v))
    }

    /// Whether `a` and `b` share a segment with `b` at or after `a` in tour order: the path
    /// from `a` to `b` lies inside that segment.
    fn inside_one_segment(&self, a: u32, b: u32) -> bool {
        self.segment[a as usize] == self.segment[b as usize] && self.along(a) <= self.along(b)
    }

    /// Whether reversing the path from `a` to `b` (inside one segment) node by node costs less
    /// than cutting it out and flipping it whole: the cuts move at most the nodes of the
    /// segment outside the path.
    fn cheaper_inside(&self, a: u32, b: u32) -> bool {
        let path = (self.along(b) - self.along(a)) as usize + 1;
        let rest = self.size[self.segment[a as usize] as usize] - path;
        path <= rest.max(CHEAP_PATH)
    }

    /// Put `v` at the end of segment `t` in tour order.
    fn push_back(&mut self, t: u32, v: u32) {
        let (ti, vi) = (t as usize, v as usize);
        if self.reversed[ti] {
            let f = self.first[ti];
            self.seq[vi] = self.seq[f as usize] - 1;
            self.prev[f as usize] = v;
            self.next[vi] = f;
            self.first[ti] = v;
        } else {
            let l = self.last[ti];
            self.seq[vi] = self.seq[l as usize] + 1;
            self.next[l as usize] = v;
            self.prev[vi] = l;
            self.last[ti] = v;
        }
        self.segment[vi] = t;
        self.size[ti] += 1;
    }

    /// Put `v` at the start of segment `t` in tour order.
    fn push_front(&mut self, t: u32, v: u32) {
        let (ti, vi) = (t as usize, v as usize);
        if self.reversed[ti] {
            let l = self.last[ti];
            self.seq[vi] = self.seq[l as usize] + 1;
            self.next[l as usize] = v;
            self.prev[vi] = l;
            self.last[ti] = v;
        } else {
            let f = self.first[ti];
            self.seq[vi] = self.seq[f as usize] - 1;
            self.prev[f as usize] = v;
            self.next[vi] = f;
            self.first[ti] = v;
        }
        self.segment[vi] = t;
        self.size[ti] += 1;
    }

    /// Make `a` the head of a segment: the smaller of the parts of its segment before `a` and
    /// from `a` on moves into the neighbouring segment on its side.
    fn split_before(&mut self, a: u32) {
        let s = self.segment[a as usize];
        let si = s as usize;
        let head = self.head(s);
        if head == a {
            return;
        }
        let before = (self.along(a) - self.along(head)) as usize;
        let mut moved = std::mem::take(&mut self.scratch);
        moved.clear();
        if before <= self.size[si] - before {
            // head .. pred(a) to the end of the previous segment.
            let mut v = head;
            while v != a {
                moved.push(v);
                v = self.succ(v);
            }
            if self.reversed[si] {
                self.last[si] = a;
            } else {
                self.first[si] = a;
            }
            self.size[si] -= before;
            let t = self.seg_prev[si];
            for &v in &moved {
                self.push_back(t, v);
            }
        } else {
            // a .. tail to the start of the next segment, last node first.
            let new_tail = self.pred(a);
            let mut v = self.tail(s);
            loop {
                moved.push(v);
                if v == a {
                    break;
                }
                v = self.pred(v);
            }
            if self.reversed[si] {
                self.first[si] = new_tail;
            } else {
                self.last[si] = new_tail;
            }
            self.size[si] -= moved.len();
            let u = self.seg_next[si];
            for &v in &moved {
                self.push_front(u, v);
            }
        }
        self.scratch = moved;
    }

    /// Reverse the path from `a` to `b` inside one segment (`inside_one_segment(a, b)`).
    fn reverse_inside(&mut self, a: u32, b: u32) {
        let s = self.segment[a as usize] as usize;
        // The path in internal order.
        let (lo, hi) = if self.reversed[s] { (b, a) } else { (a, b) };
        let mut nodes = std::mem::take(&mut self.scratch);
        nodes.clear();
        let mut v = lo;
        loop {
            nodes.push(v);
            if v == hi {
                break;
            }
            v = self.next[v as usize];
        }
        let outer_prev = (lo != self.first[s]).then(|| self.prev[lo as usize]);
        let outer_next = (hi != self.last[s]).then(|| self.next[hi as usize]);
        let base = self.seq[lo as usize];
        nodes.reverse();
        for (i, &v) in nodes.iter().enumerate() {
            self.seq[v as usize] = base + i as i64;
            if i > 0 {
                self.prev[v as usize] = nodes[i - 1];
                self.next[nodes[i - 1] as usize] = v;
            }
        }
        let (new_lo, new_hi) = (nodes[0], *nodes.last().expect("a path"));
        match outer_prev {
            Some(p) => {
                self.next[p as usize] = new_lo;
                self.prev[new_lo as usize] = p;
            }
            None => self.first[s] = new_lo,
        }
        match outer_next {
            Some(q) => {
                self.prev[q as usize] = new_hi;
                self.next[new_hi as usize] = q;
            }
            None => self.last[s] = new_hi,
        }
        self.scratch = nodes;
    }

    /// Reverse the run of whole segments from `s1` forward to `s2` (not all of them): their
    /// order in the segment cycle and each one's direction. Ranks belong to places in the
    /// cycle, so the run's ranks are handed out again in the same order.
    fn reverse_segments(&mut self, s1: u32, s2: u32) {
        let mut run = Vec::new();
        let mut s = s1;
        loop {
            run.push(s);
            if s == s2 {
                break;
            }
            s = self.seg_next[s as usize];
        }
        let (p, q) = (self.seg_prev[s1 as usize], self.seg_next[s2 as usize]);
        let ranks: Vec<u32> = run.iter().map(|&s| self.rank[s as usize]).collect();
        run.reverse();
        for (i, &s) in run.iter().enumerate() {
            self.rank[s as usize] = ranks[i];
            self.reversed[s as usize] ^= true;
            if i > 0 {
                self.seg_prev[s as usize] = run[i - 1];
                self.seg_next[run[i - 1] as usize] = s;
            }
        }
        let (new_first, new_last) = (run[0], *run.last().expect("a run"));
        self.seg_next[p as usize] = new_first;
        self.seg_prev[new_first as usize] = p;
        self.seg_prev[q as usize] = new_last;
        self.seg_next[new_last as usize] = q;
    }

    /// Segments on the run from `s1` forward to `s2`.
    fn run_length(&self, s1: u32, s2: u32) -> usize {
        let count = self.rank.len();
        (self.rank[s2 as usize] as usize + count - self.rank[s1 as usize] as usize) % count + 1
    }

    /// Test helper: panics unless the invariants of the module documentation hold and the
    /// tour visits every node once.
    #[cfg(test)]
    fn check(&self) {
        let segments = self.rank.len();
        let mut seen_ranks = vec![false; segments];
        let mut s = 0u32;
        for _ in 0..segments {
            let si = s as usize;
            assert!(self.size[si] >= 1);
            let mut v = self.first[si];
            let mut count = 1;
            while v != self.last[si] {
                let w = self.next[v as usize];
                assert_eq!(self.prev[w as usize], v);
                assert_eq!(self.seq[w as usize], self.seq[v as usize] + 1);
                assert_eq!(self.segment[w as usize], s);
                v = w;
                count += 1;
            }
            assert_eq!(count, self.size[si]);
            let n = self.seg_next[si];
            assert_eq!(self.seg_prev[n as usize], s);
            assert_eq!(
                self.rank[n as usize] as usize,
                (self.rank[si] as usize + 1) % segments
            );
            seen_ranks[self.rank[si] as usize] = true;
            s = n;
        }
        assert_eq!(s, 0, "the segment cycle has every segment once");
        assert!(seen_ranks.iter().all(|&r| r));
        let nodes = self.nodes();
        assert_eq!(nodes.len(), self.segment.len());
        for &v in &nodes {
            assert_eq!(self.pred(self.succ(v)), v);
        }
    }
}

impl Tour for TwoLevelTour {
    fn len(&self) -> usize {
        self.segment.len()
    }

    fn succ(&self, v: u32) -> u32 {
        let s = self.segment[v as usize] as usize;
        if self.reversed[s] {
            if v == self.first[s] {
                self.head(self.seg_next[s])
            } else {
                self.prev[v as usize]
            }
        } else if v == self.last[s] {
            self.head(self.seg_next[s])
        } else {
            self.next[v as usize]
        }
    }

    fn pred(&self, v: u32) -> u32 {
        let s = self.segment[v as usize] as usize;
        if self.reversed[s] {
            if v == self.last[s] {
                self.tail(self.seg_prev[s])
            } else {
                self.next[v as usize]
            }
        } else if v == self.first[s] {
            self.tail(self.seg_prev[s])
        } else {
            self.prev[v as usize]
        }
    }

    fn between(&self, a: u32, b: u32, c: u32) -> bool {
        let (a, b, c) = (self.key(a), self.key(b), self.key(c));
        if a <= c {
            a <= b && b <= c
        } else {
            b >= a || b <= c
        }
    }

    fn reverse(&mut self, a: u32, b: u32) {
        let (c, d) = (self.succ(b), self.pred(a));
        if a == b || c == a {
            // One node, or the whole cycle: the same edges.
            return;
        }
        // Cut so that a and c head segments; then a .. b and c .. d are runs of whole
        // segments. A split moves nodes and may take a, b (or c, d) into one segment, which
        // the next round sees; in a few rounds one of the three cases holds.
        let mut rounds = 0;
        loop {
            if self.inside_one_segment(a, b) && self.cheaper_inside(a, b) {
                return self.reverse_inside(a, b);
            }
            if self.inside_one_segment(c, d) && self.cheaper_inside(c, d) {
                return self.reverse_inside(c, d);
            }
            if self.head(self.segment[a as usize]) != a {
                self.split_before(a);
            } else if self.head(self.segment[c as usize]) != c {
                self.split_before(c);
            } else {
                break;
            }
            rounds += 1;
            if rounds > 8 {
                // Never seen (the tests would fail here); kept so that no input can loop:
                // reverse in a rebuilt list.
                debug_assert!(false, "reverse({a}, {b}) did not settle");
                let mut order = self.nodes();
                let i = order.iter().position(|&v| v == a).expect("a node");
                order.rotate_left(i);
                let j = order.iter().position(|&v| v == b).expect("a node");
                order[..=j].reverse();
                return self.build(&order);
            }
        }
        let (sa, sb) = (self.segment[a as usize], self.segment[b as usize]);
        let (sc, sd) = (self.segment[c as usize], self.segment[d as usize]);
        if 2 * self.run_length(sa, sb) <= self.rank.len() {
            self.reverse_segments(sa, sb);
        } else {
            self.reverse_segments(sc, sd);
        }
        let limit = MAX_GROWTH * self.share;
        if self.size[sa as usize].max(self.size[sd as usize]) > limit
            || self.size[sb as usize].max(self.size[sc as usize]) > limit
        {
            let order = self.nodes();
            self.build(&order);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::Rng;

    /// The cycle's edges as sorted pairs.
    fn edges(t: &dyn Tour) -> Vec<(u32, u32)> {
        let mut e: Vec<(u32, u32)> = (0..t.len() as u32)
            .map(|v| {
                let w = t.succ(v);
                (v.min(w), v.max(w))
            })
            .collect();
        e.sort_unstable();
        e
    }

    #[test]
    fn two_level_reversals_match_the_array() {
        let mut rng = Rng::new(0x5eed);
        for n in [8usize, 9, 17, 64, 301, 1000] {
            let start: Vec<u32> = {
                let mut o: Vec<u32> = (0..n as u32).collect();
                for i in (1..n).rev() {
                    o.swap(i, rng.below(i + 1));
                }
                o
            };
            let mut array = ArrayTour::new(start.clone());
            let mut two = TwoLevelTour::new(&start);
            two.check();
            for step in 0..3000 {
                let a = rng.below(n) as u32;
                // Short paths (inside a segment) as often as long ones.
                let b = if step % 2 == 0 {
                    let mut b = a;
                    for _ in 0..rng.below(6) {
                        b = two.succ(b);
                    }
                    b
                } else {
                    rng.below(n) as u32
                };
                array_reverse_same_path(&mut array, &two, a, b);
                two.reverse(a, b);
                two.check();
                assert_eq!(edges(&array), edges(&two), "n {n}, step {step}");
                // between() agrees with walking the two-level tour itself.
                let (x, y, z) = (
                    rng.below(n) as u32,
                    rng.below(n) as u32,
                    rng.below(n) as u32,
                );
                let mut on_path = false;
                let mut v = x;
                loop {
                    on_path |= v == y;
                    if v == z {
                        break;
                    }
                    v = two.succ(v);
                }
                assert_eq!(two.between(x, y, z), on_path, "n {n}, step {step}");
            }
        }
    }

    /// Reverse in `array` the path from `a` to `b` of `two` (whose direction may differ).
    fn array_reverse_same_path(array: &mut ArrayTour, two: &TwoLevelTour, a: u32, b: u32) {
        if array.succ(a) == two.succ(a) {
            array.reverse(a, b);
        } else {
            array.reverse(b, a);
        }
    }

    #[test]
    fn two_opt_moves_agree_on_both() {
        // The Lin-Kernighan search's primitive: the same move gives the same cycle.
        let mut rng = Rng::new(77);
        let n = 500;
        let start: Vec<u32> = (0..n as u32).collect();
        let mut array = ArrayTour::new(start.clone());
        let mut two = TwoLevelTour::new(&start);
        for _ in 0..5000 {
            let t1 = rng.below(n) as u32;
            let t3 = rng.below(n) as u32;
            let (t2, t4) = (array.succ(t1), array.succ(t3));
            if t3 == t1 || t3 == t2 || t4 == t1 {
                continue;
            }
            // Edges t1-t2 and t3-t4 (t2 = succ t1, t4 = succ t3 in the array) become t2-t4 and
            // t1-t3; in `two_opt`'s terms: (t1, t2, t4, t3).
            array.two_opt(t1, t2, t4, t3);
            // Either direction of `two`: `two_opt` takes both.
            two.two_opt(t1, t2, t4, t3);
            assert_eq!(edges(&array), edges(&two));
        }
        two.check();
    }
}
