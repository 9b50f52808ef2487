//! Pipeline benchmarks (`cargo bench --bench pipeline`; figures go in the notes, not in tests):
//!
//! * every sample: build, plan (split .. order), render (DXF + HPGL + PDF), the whole `plot`;
//! * a scale sweep of generated designs from about 10^3 to 5 x 10^5 crease segments (N and
//!   the number of rings growing; the design size budget stops it there), each size in its own
//!   process so its peak memory (VmHWM) is its own: time per stage and peak memory; then the
//!   ordering stage alone on the largest design's 1.08 x 10^6 strokes;
//! * with `TUCKPLOT_TRAVEL_DIR=DIR`: the scored strokes of the front jobs of the samples and of
//!   the generated designs as SVG (perforated as `plot` does), in our order and the same
//!   strokes shuffled for vpype, with our figures as JSON (with the lower bound of
//!   the travel, minutes on the largest case), for `benches/vs_vpype.sh`. `ONLY=CASE` writes
//!   one case; `NOBOUND=1` skips the bound (0 in the JSON), for quick runs while tuning.

use glam::DVec2;
use std::path::Path;
use std::time::Instant;
use tuckplot::plot::{Format, PlotOptions, plan, render, segments};
use tuckplot::profile;
use tuckplot::stage;

fn options(sheet: f64) -> PlotOptions {
    let mut device = profile::device("generic-hpgl").unwrap();
    device.motion.range_mm = [sheet, sheet];
    // Light scores of almost flat creases, as the shipped profiles had when the travel tables
    // were measured: gen-32x120's 8 512 light strokes stay in its ordering case.
    let mut material = profile::material("polypropylene-0.75mm").unwrap();
    material.flat_creases = profile::FlatCreases::Light;
    PlotOptions {
        sheet_mm: DVec2::splat(sheet),
        max_strokes: usize::MAX,
        ..PlotOptions::new(material, device)
    }
}

mod support;

fn generated(order: usize, rings: usize) -> String {
    support::generated(&format!("gen-{order}x{rings}"), order, rings, "")
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// One size of the sweep, in this process: prints one table row.
fn child(order: usize, rings: usize) {
    let text = generated(order, rings);
    let t = Instant::now();
    let design = tuckplot::design::parse(Path::new("gen.toml"), &text).unwrap();
    let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
    let build = ms(t);
    let segs = segments(&model);
    let (lo, hi) = segs
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
        });
    let sheet = ((hi - lo).max_element() + 40.0).min(10_000.0);
    let o = options(sheet);
    let t = Instant::now();
    let p = plan(&segs, &design.name, &o).unwrap();
    let planned = ms(t);
    let t = Instant::now();
    let files = render(
        &p,
        &design.name,
        &[Format::Dxf, Format::Hpgl, Format::Pdf],
        &o,
    )
    .unwrap();
    let rendered = ms(t);
    // Ordering alone, on the front job's strokes as they come from the earlier stages.
    // The front's scores and the outline in one job (as the front was before the cut became
    // its own job: the sweep stays comparable with earlier runs).
    let (mut front, _, cut) =
        stage::scored_split(&segs, &o.material, "gen", o.sheet_mm, o.flip_axis);
    front.layers.extend(cut.layers);
    let front = stage::place(front, o.sheet_mm / 2.0 - (lo + hi) / 2.0);
    let strokes: usize = front.layers.iter().map(|l| l.paths.len()).sum();
    let t = Instant::now();
    let ordered = stage::order(front);
    let ordering = ms(t);
    std::hint::black_box((ordered, files.len()));
    println!(
        "{:>9} {:>5} {:>6} {:>10.1} {:>10.1} {:>10.1} {:>12.1} {:>10} {:>9.0}",
        segs.len(),
        order,
        rings,
        build,
        planned,
        rendered,
        ordering,
        strokes,
        peak_rss_mb()
    );
}

/// Ordering alone at a given size (the 10^6-segment target), in this process.
fn order_only(order: usize, rings: usize) {
    let design = tuckplot::design::parse(Path::new("gen.toml"), &generated(order, rings)).unwrap();
    let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
    let segs = segments(&model);
    let (lo, hi) = segs
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
        });
    let o = options(((hi - lo).max_element() + 40.0).min(10_000.0));
    let (mut front, back, cut) =
        stage::scored_split(&segs, &o.material, "gen", o.sheet_mm, o.flip_axis);
    front.layers.extend(cut.layers);
    let offset = o.sheet_mm / 2.0 - (lo + hi) / 2.0;
    let (front, back) = (stage::place(front, offset), stage::place(back, offset));
    let strokes: usize = front
        .layers
        .iter()
        .chain(back.layers.iter())
        .map(|l| l.paths.len())
        .sum();
    let t = Instant::now();
    let a = stage::order(front);
    let b = stage::order(back);
    println!(
        "ordering {} segments ({strokes} strokes, front and back, one thread): {:.2} s, peak {:.0} MB",
        segs.len(),
        t.elapsed().as_secs_f64(),
        peak_rss_mb()
    );
    std::hint::black_box((a, b));
}

/// Our strokes (dashes included) for vpype's input: in each layer a fixed pseudo-random order of
/// the strokes in a canonical order and direction (so it does not depend on ours: vpype's
/// linesort result moves by up to 10 % with its input order), except that the stroke with the
/// end nearest the origin comes first, from that end (linesort starts at the first line).
fn shuffled(job: &tuckplot::job::Job) -> tuckplot::job::Job {
    let mut job = job.clone();
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    for layer in &mut job.layers {
        let paths = &mut layer.paths;
        // A canonical order and direction first, so vpype's input does not depend on ours.
        for p in paths.iter_mut() {
            let (a, b) = p.ends();
            if (b.x, b.y) < (a.x, a.y) {
                p.points.reverse();
            }
        }
        paths.sort_by(|p, q| {
            let key = |p: &tuckplot::job::Path| {
                let (a, b) = p.ends();
                [a.x, a.y, b.x, b.y]
            };
            let (kp, kq) = (key(p), key(q));
            kp.iter()
                .zip(&kq)
                .map(|(x, y)| x.total_cmp(y))
                .find(|o| o.is_ne())
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        for i in (1..paths.len()).rev() {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            paths.swap(i, (state % (i as u64 + 1)) as usize);
        }
        let near = |p: &tuckplot::job::Path| {
            let (a, b) = p.ends();
            a.length().min(b.length())
        };
        if let Some(k) =
            (0..paths.len()).min_by(|&x, &y| near(&paths[x]).total_cmp(&near(&paths[y])))
        {
            paths.swap(0, k);
            let (a, b) = paths[0].ends();
            if b.length() < a.length() {
                paths[0].points.reverse();
            }
        }
    }
    job
}

fn travel_export(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let mut cases: Vec<(String, String)> = Vec::new();
    for s in ["stool", "flap-quad", "hexagon-tuck", "on-surface", "dome"] {
        cases.push((
            s.into(),
            std::fs::read_to_string(format!("{}/samples/{s}.toml", env!("CARGO_MANIFEST_DIR")))
                .unwrap(),
        ));
    }
    for (n, r) in [(16usize, 60usize), (32, 120), (64, 200)] {
        cases.push((format!("gen-{n}x{r}"), generated(n, r)));
    }
    for (name, text) in cases {
        if std::env::var("ONLY").is_ok_and(|o| o != name) {
            continue;
        }
        let design = tuckplot::design::parse(Path::new(&format!("{name}.toml")), &text).unwrap();
        let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
        let segs = segments(&model);
        let (lo, hi) = segs
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
            });
        let sheet = ((hi - lo).max_element() + 40.0).min(10_000.0);
        let o = options(sheet);
        let (front, _, _) = stage::scored_split(&segs, &o.material, &name, o.sheet_mm, o.flip_axis);
        let front = stage::perforate(stage::place(front, o.sheet_mm / 2.0 - (lo + hi) / 2.0));
        // Only the score layers: the same strokes for both tools.
        let mut scored = front.clone();
        scored
            .layers
            .retain(|l| l.cut_by_device && l.role != tuckplot::job::Role::Cut);
        let t = Instant::now();
        let ours = stage::order(scored.clone());
        let ours_ms = ms(t);
        // The lower bound, layer by layer, from the origin to the park at the origin.
        let t = Instant::now();
        let layers: Vec<Vec<tuckplot::job::Path>> =
            ours.layers.iter().map(|l| l.paths.clone()).collect();
        let lower = if std::env::var("NOBOUND").is_ok() {
            0.0
        } else {
            travel_bound::travel_lower_bound(&layers, DVec2::ZERO, DVec2::ZERO)
        };
        let bound_s = t.elapsed().as_secs_f64();
        // A pen may turn at joins: lifts for the pen-device comparison.
        let pen = stage::order::order_with(
            scored.clone(),
            &stage::order::OrderOptions {
                max_join_turn_deg: 180.0,
                ..Default::default()
            },
        );
        let pen_lifts = stage::summarize(&pen, 300.0).tool_lifts;
        std::fs::write(
            dir.join(format!("{name}.svg")),
            stroke_svg(&shuffled(&ours)),
        )
        .unwrap();
        std::fs::write(dir.join(format!("{name}-ours.svg")), stroke_svg(&ours)).unwrap();
        let s = stage::summarize(&ours, 300.0);
        std::fs::write(
            dir.join(format!("{name}.json")),
            format!(
                "{{\"case\": \"{name}\", \"ours_ms\": {ours_ms:.3}, \"ours_travel\": {:.3}, \"ours_lifts\": {}, \"lower_bound\": {lower:.3}, \"bound_s\": {bound_s:.1}, \"pen_lifts\": {pen_lifts}}}\n",
                s.travel_mm, s.tool_lifts
            ),
        )
        .unwrap();
    }
    println!("travel cases written to {}", dir.display());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--child") {
        child(args[i + 1].parse().unwrap(), args[i + 2].parse().unwrap());
        return;
    }
    if let Some(i) = args.iter().position(|a| a == "--order-only") {
        order_only(args[i + 1].parse().unwrap(), args[i + 2].parse().unwrap());
        return;
    }
    if let Ok(dir) = std::env::var("TUCKPLOT_TRAVEL_DIR") {
        travel_export(Path::new(&dir));
        return;
    }
    println!(
        "samples (median of 9, ms): build, plan (split..order), render (dxf+hpgl+pdf), whole plot"
    );
    for s in [
        "stool",
        "flap-quad",
        "hexagon-tuck",
        "on-surface",
        "search-rescue",
        "dome",
    ] {
        let path = format!("{}/samples/{s}.toml", env!("CARGO_MANIFEST_DIR"));
        let (mut b, mut p, mut r, mut w) = (vec![], vec![], vec![], vec![]);
        for _ in 0..9 {
            let t0 = Instant::now();
            let design = tuckplot::design::load(Path::new(&path)).unwrap();
            let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
            b.push(ms(t0));
            let o = options(500.0);
            let t = Instant::now();
            let pl = plan(&segments(&model), &design.name, &o).unwrap();
            p.push(ms(t));
            let t = Instant::now();
            let files = render(
                &pl,
                &design.name,
                &[Format::Dxf, Format::Hpgl, Format::Pdf],
                &o,
            )
            .unwrap();
            r.push(ms(t));
            w.push(ms(t0));
            std::hint::black_box(files);
        }
        println!(
            "  {s:<14} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
            median(b),
            median(p),
            median(r),
            median(w)
        );
    }
    println!("scale sweep (one process per size; ms; peak RSS in MB):");
    println!(
        "{:>9} {:>5} {:>6} {:>10} {:>10} {:>10} {:>12} {:>10} {:>9}",
        "segments", "N", "rings", "build", "plan", "render", "order(front)", "strokes", "peak MB"
    );
    for (n, r) in [
        (16usize, 21usize),
        (16, 105),
        (64, 261),
        (128, 420),
        (256, 652),
    ] {
        let status = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--child", &n.to_string(), &r.to_string()])
            .status()
            .unwrap();
        assert!(status.success());
    }
    // The whole pipeline stops at the design size budget (N x n <= 200 000, about 6e5
    // segments); the ordering stage alone past 10^6 strokes (front and back of the largest).
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--order-only", "300", "660"])
        .status()
        .unwrap();
    assert!(status.success());
}

/// The device layers of a job as plain SVG (sheet coordinates, one path per stroke, in order):
/// what `vs_vpype.sh` and `vs_lkh*.py` read.
fn stroke_svg(job: &tuckplot::job::Job) -> String {
    use std::fmt::Write;
    let (w, h) = (job.sheet_mm.x, job.sheet_mm.y);
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"0 0 {w} {h}\">"
    );
    for (k, layer) in job.layers.iter().filter(|l| l.cut_by_device).enumerate() {
        let _ = writeln!(
            o,
            "<g inkscape:groupmode=\"layer\" inkscape:label=\"{:?}\" id=\"layer{}\">",
            layer.role,
            k + 1
        );
        for p in &layer.paths {
            let pts = p.drawn_points();
            let mut d = format!("M{:.4},{:.4}", pts[0].x, pts[0].y);
            for q in &pts[1..] {
                let _ = write!(d, " L{:.4},{:.4}", q.x, q.y);
            }
            let _ = writeln!(o, "<path d=\"{d}\" fill=\"none\" stroke=\"black\"/>");
        }
        o.push_str("</g>\n");
    }
    o.push_str("</svg>\n");
    o
}
