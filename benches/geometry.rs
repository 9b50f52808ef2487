//! Benchmarks of the geometry core (run with `cargo bench`; figures go in the notes, never in
//! tests). Plain `Instant` timing, minimum and median over repetitions:
//!
//! * `inspect` of a design with N = 64 and 200 radii, two edits included: parse, build (forward,
//!   edits, sums, regions, full mesh of 25 472 faces, overlap test, orientation), report, JSON.
//! * one propagate edit plus re-classification (angle sums, classes, regions) of that design:
//!   what an interactive editor does per mouse move.
//! * the full S12 search on the stool's hexagonal region R:2-8 (m = 2, 144 entries: every
//!   entry trilaterated, classified and tested for penetration against the whole surface).
//! * the studio's answer to one drag update of the stool: its document with P_6's edit moved,
//!   as design text, parsed, built (tucks and penetration test included), the page's view made
//!   and written as JSON, on one core.

use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};
use tuckplot::geometry::{Edit, EditMode, angle_sums, apply_edit, classify, find_regions};
use tuckplot::{ModelOptions, Report, Tolerances};

mod support;

fn design_text() -> String {
    support::generated(
        "bench-64x200",
        64,
        200,
        "[[edit]]\nvertex = 60\ndu_mm = -0.4\n[[edit]]\nvertex = 121\ndv_mm = 0.3\n",
    )
}

fn measure<F: FnMut()>(reps: usize, mut f: F) -> (Duration, Duration) {
    let mut times: Vec<Duration> = (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    (times[0], times[reps / 2])
}

fn main() {
    let text = design_text();
    let options = ModelOptions::default();
    let path = Path::new("bench-64x200.toml");
    let design = tuckplot::design::parse(path, &text).expect("bench design parses");
    let model = tuckplot::build(&design, &options).expect("bench design builds");
    println!(
        "design: N = 64, n = {}, {} faces, {} edges, regions {:?}",
        model.strip.last(),
        model.pattern.faces.len(),
        model.pattern.creases.len(),
        model.regions.iter().map(|r| r.id()).collect::<Vec<_>>()
    );
    let (min, med) = measure(30, || {
        let design = tuckplot::design::parse(path, black_box(&text)).unwrap();
        let model = tuckplot::build(&design, &options).unwrap();
        let report = Report::new(&design, &model);
        black_box(serde_json::to_string(&report).unwrap());
    });
    println!("inspect (parse + build + report + JSON): min {min:?}, median {med:?}");

    let tol = Tolerances::default();
    let strip = model.strip.clone();
    let edit = Edit {
        vertex: 100,
        du: -0.3,
        dv: 0.2,
        mode: EditMode::Propagate,
    };
    let (min, med) = measure(2000, || {
        let (edited, warnings) = apply_edit(black_box(&strip), &edit, &tol).unwrap();
        let sums = angle_sums(&edited.folded, edited.frame().order());
        let classes: Vec<_> = sums.iter().map(|&s| classify(s, &tol)).collect();
        let regions = find_regions(&edited, &tol);
        black_box((classes, regions, warnings));
    });
    println!("one propagate edit + re-classification: min {min:?}, median {med:?}");

    let stool = tuckplot::design::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/samples/stool.toml"
    )))
    .expect("the stool sample parses");
    let stool_model = tuckplot::build(&stool, &options).expect("the stool builds");
    let (min, med) = measure(30, || {
        let result =
            tuckplot::model::search_region(black_box(&stool_model), "R:2-8", false, None).unwrap();
        assert_eq!(result.tried, 144);
        black_box(result);
    });
    println!("S12 search of the stool's hexagon R:2-8 (144 entries): min {min:?}, median {med:?}");

    let stool_text = std::fs::read_to_string(&stool.file).expect("the stool sample reads");
    let mut doc = tuckplot::studio::doc::DesignDoc::of_text(&stool_text).expect("a document");
    let mut k = 0u32;
    let (min, med) = measure(300, || {
        k += 1;
        let e = doc
            .edit
            .iter_mut()
            .find(|e| e.vertex == tuckplot::studio::doc::Whole::Int(6))
            .expect("the stool edits P6");
        e.du_mm = Some(15.29 + 0.001 * f64::from(k % 100));
        // The text a save would write: the user's file with the edit rewritten.
        let text = tuckplot::studio::doc::updated_text(&stool_text, &doc);
        let (_, _, view) =
            tuckplot::studio::view::build_view(&stool.file, black_box(&text)).unwrap();
        black_box(serde_json::to_vec(&view).unwrap());
    });
    println!(
        "studio drag update of the stool (text, build, view, JSON): min {min:?}, median {med:?}"
    );
}
