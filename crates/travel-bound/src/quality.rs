//! The quality suite: tuning ratios of the ordering stage against the exact optimum and
//! nearest neighbour. They are measurements, not rules (a change that trades a little travel
//! for speed may move them), so they are `#[ignore]`d; the benchmarks' users run them with
//! `cargo test --release -p travel-bound -- --ignored` and read the figures they print.

use crate::fixtures::{optimum, random_ends};
use glam::DVec2;
use tuckplot::seeded::Rng;
use tuckplot::stage::order::{
    Ends, OrderOptions, finish_costs, nearest_neighbour, order_strokes, oriented, travel,
};

/// The ordering stage's travel from the origin to `park`.
fn ordered(ends: &[Ends], park: Option<DVec2>) -> f64 {
    let finish = finish_costs(ends, park, None);
    let seq = order_strokes(ends, DVec2::ZERO, park, &finish, &OrderOptions::default());
    travel(&oriented(&seq, ends), DVec2::ZERO, park)
}

#[test]
#[ignore = "quality suite: cargo test -p travel-bound -- --ignored"]
fn small_layers_end_at_the_optimum() {
    // Against the exact optimum (dynamic programming) on 7-stroke layers, parked and free.
    let mut state = Rng::new(99);
    let (mut optimal, mut worst) = (0, 1.0f64);
    let cases = 40;
    for case in 0..cases {
        let ends = random_ends(7, &mut state);
        let park = (case % 2 == 0).then_some(DVec2::ZERO);
        let opt = optimum(&ends, Some(DVec2::ZERO), park);
        let ours = ordered(&ends, park);
        assert!(ours >= opt - 1e-9, "{ours} below the optimum {opt}");
        optimal += usize::from(ours <= opt + 1e-9);
        worst = worst.max(ours / opt);
    }
    println!("optimal on {optimal} of {cases} layers, the worst {worst:.4} x the optimum");
    assert!(optimal >= 36, "optimal in {optimal} of {cases}");
    assert!(worst < 1.02, "worst {worst} x the optimum");
}

#[test]
#[ignore = "quality suite: cargo test -p travel-bound -- --ignored"]
fn big_layers_beat_nearest_neighbour_by_five_per_cent() {
    // 10 500 short strokes scattered over 300 mm: past the size where every construction is
    // improved, so the fast path.
    let mut state = Rng::new(11);
    let mut r = || state.mm_in_steps(300.0, 10_000.0);
    let ends: Vec<Ends> = (0..10_500)
        .map(|_| {
            let a = DVec2::new(r(), r());
            let b = a + DVec2::new(r() / 100.0, r() / 100.0 + 0.5);
            Ends { a, b }
        })
        .collect();
    let park = Some(DVec2::ZERO);
    let nearest = travel(
        &oriented(&nearest_neighbour(&ends, DVec2::ZERO), &ends),
        DVec2::ZERO,
        park,
    );
    let ours = ordered(&ends, park);
    println!(
        "{ours:.0} mm against nearest neighbour's {nearest:.0} ({:.3})",
        ours / nearest
    );
    assert!(ours < 0.95 * nearest, "{ours} mm against {nearest}");
}
