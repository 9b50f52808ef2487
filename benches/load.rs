//! `tuckplot load` on the samples that stand (`cargo bench --bench load`; the figures go in the
//! notes and the README, not in tests): the analysis as the command runs it (the profile's
//! material, 13 kg, contact) and the stool's MERLIN2-comparable cases (no contact). Median of 3,
//! release build.

use std::path::Path;
use std::time::Instant;
use tuckplot::mechanics::SheetStiffness;
use tuckplot::mechanics::load::{Feet, analyse, case};
use tuckplot::mechanics::part::PanelBending;

fn median_s(mut run: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..3)
        .map(|_| {
            let t = Instant::now();
            run();
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[1]
}

fn model(sample: &str) -> tuckplot::Model {
    let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
    let design = tuckplot::design::load(Path::new(&file)).unwrap();
    tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap()
}

fn main() {
    let pp = SheetStiffness::of(&tuckplot::profile::material("polypropylene-0.75mm").unwrap());
    let load_n = tuckplot::mechanics::strength::LOAD_N;
    println!(
        "{:<14} {:<30} {:>8} {:>10} {:>10} {:>10} {:>7}",
        "sample", "case", "s", "linear mm", "at load", "collapse N", "solves"
    );
    let line = |sample: &str,
                what: &str,
                pattern: &tuckplot::crease::CreasePattern,
                sheet: &SheetStiffness,
                feet: Feet,
                contact: bool| {
        let Ok(c) = case(pattern, sheet, PanelBending::Filipov2017, load_n, contact) else {
            println!("{sample:<14} {what:<30} does not stand");
            return;
        };
        let mut last = None;
        let s = median_s(|| last = Some(analyse(&c, feet)));
        match last.unwrap() {
            Ok(a) => {
                let opt = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.3}"));
                println!(
                    "{sample:<14} {what:<30} {s:>8.2} {:>10.3} {:>10} {:>10} {:>7}",
                    a.linear_deflection_mm,
                    opt(a.deflection_mm),
                    opt(a.collapse_load_n),
                    a.iterations
                );
            }
            Err(e) => println!("{sample:<14} {what:<30} {s:>8.2} {e}"),
        }
    };
    for sample in ["stool", "dome", "flap-quad", "hexagon-tuck", "on-surface"] {
        let m = model(sample);
        line(
            sample,
            "profile, sliding, contact",
            &m.pattern,
            &pp,
            Feet::Sliding,
            true,
        );
    }
    let stool = model("stool");
    let merlin = |k: f64| SheetStiffness {
        youngs_modulus_mpa: 1500.0,
        poisson_ratio: 0.4,
        crease_stiffness: k,
        ..pp
    };
    for (what, k, feet) in [
        ("E1500 k0.1 sliding", 0.1, Feet::Sliding),
        ("E1500 k1 sliding", 1.0, Feet::Sliding),
        ("E1500 k10 sliding", 10.0, Feet::Sliding),
        ("E1500 k1 pinned", 1.0, Feet::Pinned),
    ] {
        line("stool", what, &stool.pattern, &merlin(k), feet, false);
    }
}
