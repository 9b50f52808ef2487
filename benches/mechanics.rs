//! The fold path of every sample that plots (`cargo bench --bench mechanics`; the figures go in
//! the notes and `docs/mechanics.md`, not in tests): the time of the path as the commands build
//! it (median of 5, release build), then each fold order on its own with what it measured
//! against the goals (edges within 1 % of their flat length, no faces crossing, the creases
//! steady within 5 degrees, the last state within 0.1 mm of the folded form).

use std::path::Path;
use std::time::Instant;
use tuckplot::crease::CreaseKind;
use tuckplot::mechanics::{
    DEFAULT_STATES, FoldOrder, FoldPath, SheetStiffness, fold_path, fold_path_in,
};

fn row(name: &str, what: &str, ms: f64, p: &FoldPath) {
    let crossings: usize = p.states.iter().map(|s| s.crossings).sum();
    let goals =
        p.reaches_folded_form() && p.max_strain <= 0.01 && p.max_reversal.to_degrees() <= 5.0;
    println!(
        "{name:<14} {what:<10} {ms:>8.0} {:>6} {:>7} {:>8.3} {:>8.2} {:>8.2} {:>10.2e} {:>6} {}",
        p.states.len(),
        p.newton_steps,
        100.0 * p.max_strain,
        p.max_bending.to_degrees(),
        p.max_reversal.to_degrees(),
        p.final_distance_mm,
        crossings,
        if goals { "all goals" } else { "short" }
    );
}

fn main() {
    let sheet = SheetStiffness::of(&tuckplot::profile::material("polypropylene-0.75mm").unwrap());
    println!(
        "sample         order         ms  states  newton strain%  bend deg  back deg    final mm  cross"
    );
    for s in [
        "stool",
        "dome",
        "flap-quad",
        "hexagon-tuck",
        "on-surface",
        "search-rescue",
        "quad-blank-odd",
    ] {
        let file = format!("{}/samples/{s}.toml", env!("CARGO_MANIFEST_DIR"));
        let design = tuckplot::design::load(Path::new(&file)).unwrap();
        let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
        let mut times = Vec::new();
        let mut kept = None;
        for _ in 0..5 {
            let t = Instant::now();
            let p = fold_path(&model.pattern, &sheet, DEFAULT_STATES);
            times.push(t.elapsed().as_secs_f64() * 1e3);
            kept = Some(p);
        }
        times.sort_by(f64::total_cmp);
        match kept.unwrap() {
            Ok(p) => row(s, &format!("= {}", p.order.as_str()), times[2], &p),
            Err(e) => println!("{s:<14} no path: {e}"),
        }
        if let Ok(p) = fold_path(&model.pattern, &sheet, DEFAULT_STATES) {
            // The crease that steps back most, and where.
            let mut worst = (0.0, 0, 0);
            for (c, crease) in model.pattern.creases.iter().enumerate() {
                if !matches!(crease.kind, CreaseKind::Mountain | CreaseKind::Valley) {
                    continue;
                }
                let mut best = f64::NEG_INFINITY;
                for (k, st) in p.states.iter().enumerate() {
                    let a = crease.fold.signum() * st.angles[c];
                    best = best.max(a);
                    if best - a > worst.0 {
                        worst = (best - a, c, k);
                    }
                }
            }
            let (back, c, k) = worst;
            if back > 0.0 {
                let crease = &model.pattern.creases[c];
                let fin = crease.faces.iter().any(|&f| {
                    matches!(
                        model.pattern.faces[f].origin,
                        tuckplot::crease::FaceOrigin::Fin { .. }
                    )
                });
                println!(
                    "{s:<14} steps back most: crease {c} ({}, {:.1} deg, {}), {back_deg:.2} deg by {:.0} %",
                    crease.kind.style().name,
                    crease.fold.to_degrees(),
                    if fin { "fin" } else { "surface" },
                    p.states[k].percent,
                    back_deg = back.to_degrees()
                );
            }
        }
        for order in FoldOrder::ALL {
            let t = Instant::now();
            match fold_path_in(&model.pattern, &sheet, DEFAULT_STATES, order) {
                Ok(p) => row(s, order.as_str(), t.elapsed().as_secs_f64() * 1e3, &p),
                Err(e) => println!("{s:<14} {:<10} {e}", order.as_str()),
            }
        }
    }
}
