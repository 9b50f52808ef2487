//! Lower bounds of the pen-up travel of tuckplot's stroke orders: how far an order is from the
//! limit. Research code for the benchmarks (`benches/pipeline.rs`), the stage tests and the
//! quality suite; `plot` never runs it.
//!
//! * `held_karp.rs`: the Held-Karp bound (connectivity: 1-trees under node penalties);
//! * `moat.rs`: grown moats and the exact matching's dual (the legs pair up the stroke ends),
//!   with the blossom algorithm of `matching.rs`;
//! * the quality suite (`quality.rs`, `#[ignore]`d): the tuning ratios of the ordering stage,
//!   run with `cargo test -p travel-bound -- --ignored`.
//!
//! Strokes are `tuckplot::stage::order::Ends`; the nearest-neighbour grid and the upper
//! bounds come from the ordering stage itself.

#![warn(missing_docs)]

use glam::DVec2;
use tuckplot::job::Path;
use tuckplot::stage::order::ends_of;

mod held_karp;
mod matching;
mod moat;
#[cfg(test)]
mod quality;

pub use held_karp::{EXACT_STROKES, held_karp, held_karp_moats};
pub use moat::MoatDual;

/// Subgradient steps of the Held-Karp bound in `travel_lower_bound`.
pub const BOUND_ITERATIONS: usize = 20_000;

/// A lower bound of the pen-up travel of any order of a job's device layers (strokes as the
/// ordering stage leaves them, taken layer after layer) that starts at `origin` and parks at
/// `park`: the sum over layers of the best of four bounds, the first layer starting at the
/// origin and the last parking, the legs between layers counted as free (a relaxation: where a
/// layer ends is not known in advance). The four: the Held-Karp bound (connectivity), grown
/// moats (the legs pair up the stroke ends) and, on layers of up to `EXACT_STROKES` strokes,
/// the exact matching dual and Held-Karp on the leg costs less that dual's loads plus the
/// dual, its odd sets re-weighted by the same subgradient steps (a Lagrangian bound with both
/// kinds of multipliers). O(n^2) per subgradient step on layers of up to a few thousand
/// strokes, a few O(n^2) passes on larger ones.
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
            let grown = MoatDual::grow(&ends, start, finish);
            let small = ends.len() <= EXACT_STROKES;
            let exact = small
                .then(|| MoatDual::exact(&ends, start, finish))
                .flatten();
            let held_karp = held_karp(&ends, start, finish, BOUND_ITERATIONS);
            let both = if small {
                let dual = exact.as_ref().unwrap_or(&grown);
                held_karp_moats(&ends, start, finish, BOUND_ITERATIONS, dual)
            } else {
                0.0
            };
            let matched = exact.map_or(0.0, |d| d.value());
            grown.value().max(matched).max(held_karp).max(both)
        })
        .sum()
}

/// Inputs and reference values shared by the tests.
#[cfg(test)]
mod fixtures {
    use glam::DVec2;
    use tuckplot::seeded::Rng;
    use tuckplot::stage::order::{
        Ends, OrderOptions, finish_costs, order_strokes, oriented, travel,
    };

    /// The optimal travel by dynamic programming over subsets of strokes (small n only).
    pub fn optimum(ends: &[Ends], start: Option<DVec2>, finish: Option<DVec2>) -> f64 {
        let n = ends.len();
        let exit = |s: usize, r: usize| if r == 0 { ends[s].b } else { ends[s].a };
        let entry = |s: usize, r: usize| if r == 0 { ends[s].a } else { ends[s].b };
        let full = 1usize << n;
        let mut best = vec![f64::INFINITY; full * n * 2];
        let at = |set: usize, s: usize, r: usize| (set * n + s) * 2 + r;
        for s in 0..n {
            for r in 0..2 {
                best[at(1 << s, s, r)] = start.map_or(0.0, |o| o.distance(entry(s, r)));
            }
        }
        for set in 1..full {
            for s in 0..n {
                for r in 0..2 {
                    let here = best[at(set, s, r)];
                    if !here.is_finite() {
                        continue;
                    }
                    for t in (0..n).filter(|t| set & (1 << t) == 0) {
                        for q in 0..2 {
                            let v = here + exit(s, r).distance(entry(t, q));
                            let slot = &mut best[at(set | (1 << t), t, q)];
                            *slot = slot.min(v);
                        }
                    }
                }
            }
        }
        (0..2 * n)
            .map(|i| {
                let (s, r) = (i / 2, i % 2);
                best[at(full - 1, s, r)] + finish.map_or(0.0, |p| exit(s, r).distance(p))
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// `n` strokes with pseudo-random ends in a 100 mm square, on a 0.01 mm grid.
    pub fn random_ends(n: usize, rng: &mut Rng) -> Vec<Ends> {
        let mut rnd = || rng.mm(100.0);
        (0..n)
            .map(|_| Ends {
                a: DVec2::new(rnd(), rnd()),
                b: DVec2::new(rnd(), rnd()),
            })
            .collect()
    }

    /// The travel of the ordering stage's order from `o` (a free start: the first stroke's
    /// start) to `p`.
    pub fn an_order(ends: &[Ends], o: Option<DVec2>, p: Option<DVec2>) -> f64 {
        let from = o.unwrap_or(ends[0].a);
        let finish = finish_costs(ends, p, None);
        let seq = order_strokes(ends, from, p, &finish, &OrderOptions::default());
        travel(&oriented(&seq, ends), from, p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tuckplot::stage::order::{Ends, nearest_neighbour, oriented, travel};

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
        let ends: Vec<Ends> = ends_of(&paths);
        let park = Some(DVec2::ZERO);
        let as_given = travel(&ends, DVec2::ZERO, park);
        let nearest = travel(
            &oriented(&nearest_neighbour(&ends, DVec2::ZERO), &ends),
            DVec2::ZERO,
            park,
        );
        let ordered = fixtures::an_order(&ends, Some(DVec2::ZERO), park);
        assert!(lb > 0.0, "{lb}");
        for order in [as_given, nearest, ordered] {
            assert!(lb <= order + 1e-9, "bound {lb} above an order of {order}");
        }
    }
}
