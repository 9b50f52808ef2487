//! Stroke order (the plotter-travel stage): the same segments, each scored once, in an order
//! with less pen-up travel. For every device layer, in layer order:
//!
//! 1. **join** strokes that continue each other end to end (`join.rs`);
//! 2. **construct** orders from the pen's position: nearest neighbour
//!    (`nearest_neighbour.rs`), greedy edge (`greedy_edge.rs`) and, on small layers, matching
//!    and patching (`patching.rs`), all over the spatial index of stroke ends (`nearest.rs`);
//! 3. **improve** them by local search (2-opt, Or-opt and the pure 3-opt moves,
//!    `local_search.rs`), then by a Lin-Kernighan variable-depth search with kicks
//!    (`lin_kernighan.rs`, on an array or two-level list tour, `tour.rs`);
//! 4. keep the shortest; which searches a layer gets for its size, and where an earlier layer
//!    should end, is the layer policy (`layers.rs`).
//!
//! Every search runs under an evaluation budget proportional to the number of strokes (a count,
//! not a clock, so the output stays byte-for-byte reproducible), and moves are only applied
//! when they shorten the travel. How far an order is from the limit is measured by the lower
//! bounds of the `travel-bound` workspace crate (`docs/ordering.md`).

use crate::job::Job;
use glam::DVec2;

mod greedy_edge;
mod inside_first;
mod join;
mod layers;
mod lin_kernighan;
mod local_search;
mod nearest;
mod nearest_neighbour;
mod patching;
mod stroke;
mod tour;

pub use inside_first::inside_first;
pub use join::join;
pub use layers::{finish_costs, order_strokes, order_with};
pub use nearest::{Grid, NearestEnds};
pub use nearest_neighbour::order as nearest_neighbour;
pub use stroke::{Ends, OrientedStroke, ends_of, oriented, reverse_run, travel};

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

/// Order with the default options (straight joins only, origin and park at 0,0).
pub fn order(job: Job) -> Job {
    order_with(job, &OrderOptions::default())
}

/// Inputs shared by the ordering tests.
#[cfg(test)]
mod fixtures {
    use super::Ends;
    use crate::test_support::Rng;
    use glam::DVec2;

    /// `n` strokes with pseudo-random ends in a 100 mm square.
    pub fn random_ends(n: usize, rng: &mut Rng) -> Vec<Ends> {
        (0..n)
            .map(|_| Ends {
                a: DVec2::new(rng.mm(100.0), rng.mm(100.0)),
                b: DVec2::new(rng.mm(100.0), rng.mm(100.0)),
            })
            .collect()
    }

    /// Every stroke of `n` exactly once in `seq`.
    pub fn each_stroke_once(seq: &[super::OrientedStroke], n: usize) {
        let mut seen = vec![false; n];
        for s in seq {
            assert!(!seen[s.stroke], "stroke {} twice", s.stroke);
            seen[s.stroke] = true;
        }
        assert_eq!(seq.len(), n, "a stroke is missing");
    }
}
