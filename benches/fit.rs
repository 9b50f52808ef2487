//! Benchmark of `fit` (run with `cargo bench --bench fit`): the requests of the issue that
//! asked for it, each timed whole (search, final builds, design text) on this machine's cores,
//! minimum and median of three runs, with what the best candidate folds to.

use std::time::{Duration, Instant};
use tuckplot::fit::{Family, FitRequest, TuckWish, fit};

fn main() {
    let cases = [
        (Family::Stool, 8, 500.0, (220.0, 150.0)),
        (Family::Stool, 6, 500.0, (220.0, 150.0)),
        (Family::Stool, 10, 500.0, (220.0, 150.0)),
        (Family::Stool, 12, 500.0, (220.0, 150.0)),
        (Family::Stool, 8, 300.0, (132.0, 90.0)),
        (Family::Stool, 8, 600.0, (264.0, 180.0)),
        (Family::Dome, 8, 500.0, (250.0, 120.0)),
        (Family::Bowl, 8, 500.0, (220.0, 110.0)),
    ];
    println!(
        "{:<28} {:>9} {:>9} {:>6}  best: folded x y z (mm), error",
        "request", "min", "median", "evals"
    );
    for (family, order, sheet, size) in cases {
        let request = FitRequest {
            family,
            order,
            sheet: (sheet, sheet),
            size,
            margin_mm: tuckplot::plot::DEFAULT_MARGIN_MM,
            tucks: TuckWish::Inside,
            top: 5,
            seed: 1,
            rank: tuckplot::fit::Rank::Size,
        };
        let mut times: Vec<Duration> = Vec::new();
        let mut last = None;
        for _ in 0..3 {
            let t = Instant::now();
            last = Some(fit(&request).expect("the benchmark's requests are reachable"));
            times.push(t.elapsed());
        }
        times.sort();
        let result = last.unwrap();
        let best = &result.candidates[0];
        let f = best.measure.folded;
        println!(
            "{:<28} {:>7.2} s {:>7.2} s {:>6}  {:.1} x {:.1} x {:.1}, {:.1} %",
            format!("{} N={order} {sheet} {}x{}", family.name(), size.0, size.1),
            times[0].as_secs_f64(),
            times[1].as_secs_f64(),
            result.evaluated,
            f.x,
            f.y,
            f.z,
            best.size_error * 100.0
        );
    }
}
