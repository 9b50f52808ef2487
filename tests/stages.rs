//! Property tests of the fabrication stages on random crease patterns.

use glam::DVec2;
use proptest::prelude::*;
use tuckplot::crease::CreaseKind;
use tuckplot::job::{FlipAxis, Job, Path, Role, Segment, Side, Step};
use tuckplot::plot::{PlotOptions, plan};
use tuckplot::profile::{self, Material};
use tuckplot::stage;

fn plain_material() -> Material {
    // No stop-short, no double scores, no perforation, and a sheet of no thickness (its hinges
    // close on the crease lines, so the thickness stage moves nothing): lengths must be kept
    // exactly.
    let mut m = profile::material("polypropylene-0.75mm").unwrap();
    m.thickness_mm = 0.0;
    m.double_score_above_deg = 180.0;
    m.mountain.stop_short_mm = 0.0;
    m.valley.stop_short_mm = 0.0;
    m.flat.perforation = None;
    m.flat.stop_short_mm = 0.0;
    m.flat_creases = profile::FlatCreases::Light;
    m
}

fn arb_segments() -> impl Strategy<Value = Vec<Segment>> {
    prop::collection::vec(
        (
            -140.0f64..140.0,
            -140.0f64..140.0,
            -140.0f64..140.0,
            -140.0f64..140.0,
            0usize..4,
            1.5f64..179.0,
        ),
        1..40,
    )
    .prop_map(|v| {
        v.into_iter()
            .filter(|(x1, y1, x2, y2, ..)| (x1 - x2).abs() + (y1 - y2).abs() > 0.5)
            .map(|(x1, y1, x2, y2, k, f)| {
                let (kind, fold) = match k {
                    0 => (CreaseKind::Mountain, -f),
                    1 => (CreaseKind::Valley, f),
                    2 => (CreaseKind::Flat, 0.3),
                    _ => (CreaseKind::Boundary, 0.0),
                };
                Segment {
                    a: DVec2::new(x1, y1),
                    b: DVec2::new(x2, y2),
                    kind,
                    fold: fold.to_radians(),
                }
            })
            .collect()
    })
}

/// The crease segments of a bundled sample.
fn sample_segments(sample: &str) -> Vec<Segment> {
    let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
    let design = tuckplot::design::load(std::path::Path::new(&file)).unwrap();
    let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
    tuckplot::plot::segments(&model)
}

fn length_of(segs: &[Segment], kind: CreaseKind) -> f64 {
    segs.iter()
        .filter(|s| s.kind == kind)
        .map(|s| (s.b - s.a).length())
        .sum()
}

fn layer_length(job: &Job, role: Role) -> f64 {
    job.layers
        .iter()
        .filter(|l| l.role == role)
        .map(|l| l.length())
        .sum()
}

fn options(material: Material, sheet: f64) -> PlotOptions {
    PlotOptions {
        sheet_mm: DVec2::splat(sheet),
        ..PlotOptions::new(material, profile::device("generic-hpgl").unwrap())
    }
}

/// Is `p` on one of the segments (within `tol`)?
fn on_some(p: DVec2, segs: &[(DVec2, DVec2)], tol: f64) -> bool {
    segs.iter().any(|&(a, b)| {
        let d = b - a;
        let t = ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
        (a + d * t - p).length() <= tol
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn split_partitions_the_pattern(segs in arb_segments()) {
        let m = plain_material();
        let (front, back, cut) = stage::scored_split(&segs, &m, "t", DVec2::splat(500.0), FlipAxis::Vertical);
        prop_assert_eq!(front.step, Step::Front);
        prop_assert_eq!(cut.step, Step::Cut);
        prop_assert!((layer_length(&front, Role::Mountain) - length_of(&segs, CreaseKind::Mountain)).abs() < 1e-9);
        prop_assert!((layer_length(&back, Role::Valley) - length_of(&segs, CreaseKind::Valley)).abs() < 1e-9);
        // Through-cuts are their own job, chained into outlines of the same length.
        prop_assert!((layer_length(&cut, Role::Cut) - length_of(&segs, CreaseKind::Boundary)).abs() < 1e-9);
        prop_assert_eq!(layer_length(&front, Role::Cut), 0.0);
        prop_assert!((layer_length(&front, Role::Flat) - length_of(&segs, CreaseKind::Flat)).abs() < 1e-9);
        prop_assert_eq!(layer_length(&back, Role::Mountain), 0.0);
        prop_assert_eq!(layer_length(&front, Role::Valley), 0.0);
    }

    #[test]
    fn mirroring_twice_is_the_identity(segs in arb_segments(), horizontal in prop::bool::ANY) {
        let axis = if horizontal { FlipAxis::Horizontal } else { FlipAxis::Vertical };
        let (_, back, _) = stage::scored_split(&segs, &plain_material(), "t", DVec2::new(500.0, 400.0), axis);
        let back = stage::place(back, DVec2::new(250.0, 200.0));
        let twice = stage::mirror(stage::mirror(back.clone()));
        for (p, q) in back.points().zip(twice.points()) {
            prop_assert!((p - q).length() < 1e-12);
        }
    }

    #[test]
    fn back_scores_land_on_the_valley_creases_after_the_flip(segs in arb_segments()) {
        let o = options(plain_material(), 500.0);
        let p = plan(&segs, "t", &o).unwrap();
        prop_assume!(p.grid == (1, 1));
        let (lo, hi) = segs.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b)));
        let offset = stage::place::centring(lo, hi, o.sheet_mm);
        let valleys: Vec<(DVec2, DVec2)> = segs.iter().filter(|s| s.kind == CreaseKind::Valley).map(|s| (s.a, s.b)).collect();
        let back = p.jobs.iter().find(|j| j.step == Step::Back).unwrap();
        // Turn the sheet back over and undo the placement: every score point is on a valley.
        let flipped = stage::mirror(back.clone());
        for l in flipped.layers.iter().filter(|l| l.role == Role::Valley) {
            for path in &l.paths {
                for q in &path.points {
                    prop_assert!(on_some(*q - offset, &valleys, 0.01), "back point {} off every valley", q);
                }
            }
        }
        prop_assert!((layer_length(back, Role::Valley) - length_of(&segs, CreaseKind::Valley)).abs() < 1e-6);
    }

    #[test]
    fn tiling_keeps_every_line_and_stays_inside(segs in arb_segments(), sheet in 90.0f64..200.0) {
        let m = plain_material();
        let (front, _, _) = stage::scored_split(&segs, &m, "t", DVec2::splat(sheet), FlipAxis::Vertical);
        let (lo, hi) = segs.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b)));
        let margin = 12.0;
        // Without an overlap band the pieces add up to the whole; every piece is on its sheet.
        let tiles = stage::tile(&front, lo, hi, margin, 0.0);
        let total: f64 = tiles.iter().map(|t| layer_length(t, Role::Mountain)).sum();
        prop_assert!((total - length_of(&segs, CreaseKind::Mountain)).abs() < 1e-6, "{} vs {}", total, length_of(&segs, CreaseKind::Mountain));
        for t in &tiles {
            for l in t.layers.iter().filter(|l| l.role != Role::Reference) {
                for q in l.paths.iter().flat_map(|p| p.points.iter()) {
                    prop_assert!(q.x >= margin - 1e-9 && q.y >= margin - 1e-9 && q.x <= sheet - margin + 1e-9 && q.y <= sheet - margin + 1e-9);
                }
            }
        }
        // With a band, every line is still covered (content repeated in the overlap).
        let banded = stage::tile(&front, lo, hi, margin, 15.0);
        let total_banded: f64 = banded.iter().map(|t| layer_length(t, Role::Mountain)).sum();
        prop_assert!(total_banded >= length_of(&segs, CreaseKind::Mountain) - 1e-6);
        // For plotting each piece carries its own share of the pattern: the pieces' scores add
        // up to the whole again, each line scored once, and no piece is wider than the sheet.
        let usable = DVec2::splat(sheet - 2.0 * margin);
        let (cols, rows, _) = stage::tile::grid(lo, hi, usable, 15.0);
        if let Ok(tiling) = stage::seams::layout(&segs, &[], (lo, hi), (cols, rows), usable, 15.0) {
            let plotted = stage::tile::tile_sheet(&front, &tiling, margin, stage::tile::TileJob::Back, &[]);
            let total_plotted: f64 = plotted.iter().map(|t| layer_length(t, Role::Mountain)).sum();
            prop_assert!((total_plotted - length_of(&segs, CreaseKind::Mountain)).abs() < 1e-6, "{} vs {}", total_plotted, length_of(&segs, CreaseKind::Mountain));
            prop_assert!(cols * rows == plotted.len());
            for p in &tiling.pieces {
                let e = p.extent();
                prop_assert!((e.hi - e.lo).cmple(usable + 1e-9).all(), "piece {} is {:?}", p.id.name(), e.hi - e.lo);
            }
        }
    }

    #[test]
    fn perforation_keeps_its_lengths(len in 1.0f64..300.0, on in 0.5f64..8.0, off in 0.5f64..8.0) {
        let path = Path::open(vec![DVec2::ZERO, DVec2::new(len, 0.0)]);
        let dashes = stage::perforate::dash(&path, on, off);
        // lyon walks in f32: its accumulated distance drifts by up to about 4e-6 of the path
        // length (measured: 5.2e-3 mm over a 1200 mm line with 1053 dashes of 0.62 / 0.52 mm),
        // a fifth of the 0.025 mm plotter grid. Dash lengths and gaps hold to 1e-3 mm + 1e-5 len.
        let tol = 1e-3 + 1e-5 * len;
        for (k, d) in dashes.iter().enumerate() {
            let start = d.points[0].x;
            prop_assert!((start - k as f64 * (on + off)).abs() < tol, "dash {} starts at {}", k, start);
            let expect = on.min(len - start);
            prop_assert!((d.length() - expect).abs() < tol, "dash {} of {} mm", k, d.length());
        }
        for w in dashes.windows(2) {
            let gap = w[1].points[0].x - w[0].points.last().unwrap().x;
            prop_assert!((gap - off).abs() < tol, "gap {}", gap);
        }
        let covered: f64 = dashes.iter().map(Path::length).sum();
        let full = (len / (on + off)).floor();
        let rest = len - full * (on + off);
        prop_assert!((covered - (full * on + rest.min(on))).abs() < 1e-2);
    }
}

#[test]
fn registration_coincides_after_the_flip() {
    let segs = tuckplot::testcut::testcut_segments();
    for axis in [FlipAxis::Vertical, FlipAxis::Horizontal] {
        let mut o = options(plain_material(), 300.0);
        o.flip_axis = axis;
        let p = plan(&segs, "t", &o).unwrap();
        let centre = |job: &Job| -> Vec<DVec2> {
            let l = job
                .layers
                .iter()
                .find(|l| matches!(l.role, Role::Pins | Role::Registration))
                .unwrap();
            let mut pts: Vec<DVec2> = if job.side() == Side::Front {
                l.paths
                    .iter()
                    .map(|p| p.points.iter().copied().sum::<DVec2>() / p.points.len() as f64)
                    .collect()
            } else {
                // Each check mark is two strokes through its centre.
                l.paths
                    .chunks(2)
                    .map(|c| (c[0].points[0] + c[0].points[1]) / 2.0)
                    .collect()
            };
            pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
            pts
        };
        let front = centre(&p.jobs[0]);
        let back = centre(&stage::mirror(p.jobs[1].clone()));
        assert_eq!(front.len(), 4);
        for (f, b) in front.iter().zip(&back) {
            assert!((*f - *b).length() < 1e-9, "{axis:?}: {f} vs {b}");
        }
    }
}

#[test]
fn double_scores_are_one_thickness_apart() {
    let m = profile::material("polypropylene-0.75mm").unwrap();
    let segs = vec![Segment {
        a: DVec2::new(0.0, 0.0),
        b: DVec2::new(50.0, 0.0),
        kind: CreaseKind::Mountain,
        fold: -std::f64::consts::PI,
    }];
    let (front, _, _) =
        stage::scored_split(&segs, &m, "t", DVec2::splat(200.0), FlipAxis::Vertical);
    let l = front
        .layers
        .iter()
        .find(|l| l.role == Role::Mountain)
        .unwrap();
    assert_eq!(l.paths.len(), 2);
    let gap = (l.paths[0].points[0] - l.paths[1].points[0]).length();
    assert!((gap - 0.75).abs() < 1e-12);
    // Paper (0.2 mm) is not scored twice in one groove: the scores keep the minimum spacing.
    let paper = profile::material("paper-160gsm").unwrap();
    let (front, _, _) =
        stage::scored_split(&segs, &paper, "t", DVec2::splat(200.0), FlipAxis::Vertical);
    let l = front
        .layers
        .iter()
        .find(|l| l.role == Role::Mountain)
        .unwrap();
    let gap = (l.paths[0].points[0] - l.paths[1].points[0]).length();
    assert!(
        (gap - stage::double_score::DOUBLE_SCORE_MIN_MM).abs() < 1e-12,
        "{gap}"
    );
}

#[test]
fn stop_short_at_busy_vertices_only() {
    let m = profile::material("polypropylene-0.75mm").unwrap();
    // Six creases meet at the origin; the far ends are free.
    let segs: Vec<Segment> = (0..6)
        .map(|k| {
            let d = DVec2::from_angle(k as f64);
            Segment {
                a: DVec2::ZERO,
                b: d * 40.0,
                kind: CreaseKind::Mountain,
                fold: -1.0,
            }
        })
        .collect();
    let (front, _, _) =
        stage::scored_split(&segs, &m, "t", DVec2::splat(200.0), FlipAxis::Vertical);
    let l = front
        .layers
        .iter()
        .find(|l| l.role == Role::Mountain)
        .unwrap();
    for p in &l.paths {
        assert!((p.points[0].length() - m.mountain.stop_short_mm).abs() < 1e-12);
        assert!((p.points[1].length() - 40.0).abs() < 1e-12);
    }
}

#[test]
fn many_score_ends_at_a_vertex_are_spread_a_millimetre_apart() {
    // On-surface's centre: 24 scores meet there. At the 1 mm stop-short their ends were 0.26 mm
    // apart (a tear point); now they stop where the nearest two are 1 mm apart, and no further.
    // A sheet of no thickness, scored once per crease, keeps every score on its crease: the ends
    // on one circle. The 0.75 mm sheet's scores move (the thickness stage), and their ends stay
    // as far apart.
    let mut thin = profile::material("polypropylene-0.75mm").unwrap();
    thin.thickness_mm = 0.0;
    thin.double_score_above_deg = 180.0;
    let segs = sample_segments("on-surface");
    let thick = profile::material("polypropylene-0.75mm").unwrap();
    // The score ends within `radius` of the centre, both sides.
    let centre_ends = |m: &Material, radius: f64| -> Vec<DVec2> {
        let (front, back, _) =
            stage::scored_split(&segs, m, "t", DVec2::splat(500.0), FlipAxis::Vertical);
        [&front, &back]
            .iter()
            .flat_map(|j| j.layers.iter().filter(|l| l.cut_by_device))
            .flat_map(|l| l.paths.clone())
            .flat_map(|p| [p.points[0], *p.points.last().unwrap()])
            .filter(|q| q.length() < radius)
            .collect()
    };
    let ends = centre_ends(&thick, 8.0);
    assert_eq!(ends.len(), 24, "24 ends at the centre");
    for (i, a) in ends.iter().enumerate() {
        for b in &ends[i + 1..] {
            assert!(a.distance(*b) >= tuckplot::stage::stop_short::MIN_END_GAP_MM - 1e-6);
        }
    }
    let ends = centre_ends(&thin, 6.0);
    assert_eq!(ends.len(), 24, "24 ends at the centre");
    let mut nearest = f64::INFINITY;
    for (i, a) in ends.iter().enumerate() {
        for b in &ends[i + 1..] {
            nearest = nearest.min(a.distance(*b));
        }
    }
    assert!(
        nearest >= tuckplot::stage::stop_short::MIN_END_GAP_MM - 1e-6,
        "{nearest}"
    );
    assert!(
        nearest < tuckplot::stage::stop_short::MIN_END_GAP_MM + 0.05,
        "no further: {nearest}"
    );
    let r = ends[0].length();
    assert!(
        ends.iter().all(|q| (q.length() - r).abs() < 1e-9),
        "on one circle"
    );
    assert!(
        (r - 0.5 / (std::f64::consts::PI / 24.0).sin()).abs() < 1e-9,
        "{r}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn ordering_keeps_the_strokes(segs in arb_segments()) {
        let (front, _, _) = stage::scored_split(&segs, &plain_material(), "t", DVec2::splat(500.0), FlipAxis::Vertical);
        let placed = stage::place(front, DVec2::splat(250.0));
        let ordered = stage::order(placed.clone());
        for (a, b) in placed.layers.iter().zip(&ordered.layers) {
            prop_assert_eq!(a.role, b.role, "layer order kept");
            prop_assert!((a.length() - b.length()).abs() < 1e-9, "length kept");
            // Every original segment lies on an ordered stroke.
            let strokes: Vec<(DVec2, DVec2)> = b.paths.iter().flat_map(|p| p.drawn_points().windows(2).map(|w| (w[0], w[1])).collect::<Vec<_>>()).collect();
            for p in &a.paths {
                for q in &p.points {
                    prop_assert!(on_some(*q, &strokes, 1e-9));
                }
            }
        }
    }

    /// The lower bound (Held-Karp, moats, both) never exceeds the travel of the order found.
    #[test]
    fn the_travel_bound_is_below_the_order(segs in arb_segments()) {
        let (front, _, _) = stage::scored_split(&segs, &plain_material(), "t", DVec2::splat(500.0), FlipAxis::Vertical);
        let ordered = stage::order(stage::place(front, DVec2::splat(250.0)));
        let device: Vec<_> = ordered.layers.iter().filter(|l| l.cut_by_device).collect();
        let layers: Vec<Vec<_>> = device.iter().map(|l| l.paths.clone()).collect();
        let bound = travel_bound::travel_lower_bound(&layers, DVec2::ZERO, DVec2::ZERO);
        let mut at = DVec2::ZERO;
        let mut travel = 0.0;
        for p in device.iter().flat_map(|l| &l.paths) {
            let (a, b) = p.ends();
            travel += at.distance(a);
            at = b;
        }
        travel += at.length();
        prop_assert!(bound <= travel * (1.0 + 1e-9) + 1e-9, "bound {} above the order's {}", bound, travel);
    }
}

#[test]
fn ordering_cuts_the_stools_pen_up_travel() {
    // Nearest neighbour is a heuristic (it can lose to a lucky input order), so travel is
    // checked on the real piece, not as a property.
    let segs = sample_segments("stool");
    let (front, back, _) = stage::scored_split(
        &segs,
        &profile::material("polypropylene-0.75mm").unwrap(),
        "stool",
        DVec2::splat(500.0),
        FlipAxis::Vertical,
    );
    for job in [front, back] {
        let placed = stage::place(job, DVec2::splat(250.0));
        let before = stage::summarize(&placed, 300.0).travel_mm;
        let after = stage::summarize(&stage::order(placed), 300.0).travel_mm;
        assert!(
            after < 0.5 * before,
            "travel {after} mm after ordering vs {before} mm before"
        );
    }
}

#[test]
fn unfolded_creases_are_never_scored() {
    // The on-surface sample's 72 F creases are exactly flat (among them the 24 mirrored seams
    // p3'p5', p5'p7' of its fins, S10): even with light scores of almost flat creases
    // (polypropylene), no score of either side runs along one of them.
    let segs = sample_segments("on-surface");
    let unfolded: Vec<(DVec2, DVec2)> = segs
        .iter()
        .filter(|s| s.kind == CreaseKind::Flat && s.fold.abs() < 1e-12)
        .map(|s| (s.a, s.b))
        .collect();
    assert_eq!(unfolded.len(), 72);
    let mut material = profile::material("polypropylene-0.75mm").unwrap();
    material.flat_creases = profile::FlatCreases::Light;
    let (front, back, _) = stage::scored_split(
        &segs,
        &material,
        "on-surface",
        DVec2::splat(500.0),
        FlipAxis::Vertical,
    );
    let mut scores = 0;
    for job in [&front, &back] {
        for l in job.layers.iter().filter(|l| l.role != Role::Cut) {
            for path in &l.paths {
                let (a, b) = path.ends();
                let mid = 0.5 * (a + b);
                assert!(
                    !on_some(mid, &unfolded, 0.01),
                    "a {:?} score at {mid} runs along an unfolded crease",
                    l.role
                );
                scores += 1;
            }
        }
    }
    assert!(scores > 0);
    // An almost flat crease that does bend is still scored lightly.
    let bent = [Segment {
        a: DVec2::ZERO,
        b: DVec2::new(50.0, 0.0),
        kind: CreaseKind::Flat,
        fold: 0.3f64.to_radians(),
    }];
    let (front, _, _) = stage::scored_split(
        &bent,
        &material,
        "t",
        DVec2::splat(500.0),
        FlipAxis::Vertical,
    );
    assert!(layer_length(&front, Role::Flat) > 49.0);
}

#[test]
fn the_reference_square_keeps_clear_of_the_part_on_every_sheet() {
    // Every tucked sample, whole and tiled: the square (on the non-plotted reference layer) keeps
    // 3 mm from every score and cut of its job's sheet, and no two labels' boxes overlap.
    let mut placed = 0;
    for sample in [
        "stool",
        "flap-quad",
        "hexagon-tuck",
        "on-surface",
        "search-rescue",
        "dome",
    ] {
        let segs = sample_segments(sample);
        for sheet in [500.0, 300.0] {
            let p = plan(
                &segs,
                sample,
                &options(profile::material("polypropylene-0.75mm").unwrap(), sheet),
            )
            .unwrap();
            // The part of each sheet in the front's frame: front scores, back scores and cuts
            // turned back over.
            for (k, job) in p.jobs.iter().enumerate() {
                let Some(square) = job
                    .layers
                    .iter()
                    .filter(|l| l.role == Role::Reference)
                    .flat_map(|l| &l.paths)
                    .find(|path| path.closed && (path.length() - 400.0).abs() < 1e-9)
                else {
                    continue;
                };
                placed += 1;
                let sheet_jobs = p.jobs.iter().filter(|j| j.tile == job.tile);
                let part: Vec<(DVec2, DVec2)> = sheet_jobs
                    .flat_map(|j| {
                        let j = if j.side() == job.side() {
                            j.clone()
                        } else {
                            stage::mirror(j.clone())
                        };
                        j.layers
                            .into_iter()
                            .filter(|l| {
                                l.cut_by_device
                                    && !matches!(
                                        l.role,
                                        Role::Pins | Role::Registration | Role::Orientation
                                    )
                            })
                            .flat_map(|l| l.paths)
                            .flat_map(|path| {
                                path.drawn_points()
                                    .windows(2)
                                    .map(|w| (w[0], w[1]))
                                    .collect::<Vec<_>>()
                            })
                            .collect::<Vec<_>>()
                    })
                    .collect();
                let corners = square.drawn_points();
                for w in corners.windows(2) {
                    for t in 0..=100 {
                        let q = w[0] + (w[1] - w[0]) * (t as f64 / 100.0);
                        assert!(
                            !on_some(q, &part, 3.0 - 1e-6),
                            "{sample} {sheet}: job {k}: the square at {q} is within 3 mm of the part"
                        );
                    }
                }
                let labels: Vec<(DVec2, DVec2)> = job
                    .layers
                    .iter()
                    .flat_map(|l| &l.labels)
                    .map(|l| {
                        (
                            l.at,
                            l.at + DVec2::new(0.56 * l.height * l.text.len() as f64, l.height),
                        )
                    })
                    .collect();
                for (i, a) in labels.iter().enumerate() {
                    for b in &labels[i + 1..] {
                        let apart =
                            a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y;
                        assert!(
                            apart,
                            "{sample} {sheet}: job {k}: labels {a:?} and {b:?} overlap"
                        );
                    }
                }
            }
        }
    }
    assert!(placed > 10, "squares placed: {placed}");
}

#[test]
fn every_tiled_piece_of_the_stool_is_cut_free_along_its_seams() {
    // On 480 mm, 300 mm and 12 in sheets: each piece's cut is closed loops, outline and seams
    // together, that hold exactly its share of the part and its glue laps (the areas add up to
    // the part's and the laps'); every piece letters its id; no scored crease comes within the
    // clearance of a lap.
    let segs = sample_segments("stool");
    let area = |p: &Path| {
        let n = p.points.len();
        0.5 * (0..n)
            .map(|i| p.points[i].perp_dot(p.points[(i + 1) % n]))
            .sum::<f64>()
    };
    let cut_area = |jobs: &[Job]| -> f64 {
        jobs.iter()
            .filter(|j| j.step == Step::Cut)
            .flat_map(|j| j.layers.iter().filter(|l| l.role == Role::Cut))
            .flat_map(|l| &l.paths)
            .map(|p| {
                assert!(p.closed, "a closed cut");
                area(p).abs()
            })
            .sum()
    };
    let material = || profile::material("polypropylene-0.75mm").unwrap();
    let whole = plan(&segs, "stool", &options(material(), 600.0)).unwrap();
    assert!(whole.tiling.is_none());
    let part = cut_area(&whole.jobs);
    for sheet in [480.0, 300.0, 304.8] {
        let p = plan(&segs, "stool", &options(material(), sheet)).unwrap();
        let (tiling, _) = p.tiling.as_ref().expect("tiled");
        assert_eq!(tiling.grid, (2, 2), "{sheet}");
        let laps: f64 = tiling
            .laps()
            .map(|l| (l.rect.hi - l.rect.lo).element_product())
            .sum();
        let cuts = cut_area(&p.jobs);
        assert!(
            (cuts - part - laps).abs() < 1e-6,
            "{sheet}: cut {cuts} = part {part} + laps {laps}"
        );
        for piece in &tiling.pieces {
            let front = p
                .jobs
                .iter()
                .find(|j| j.step == Step::Front && j.tile == Some(piece.id))
                .unwrap();
            // Its marks are more than its ticks: the id's letters.
            let marks: usize = front
                .layers
                .iter()
                .filter(|l| l.role == Role::Registration)
                .map(|l| l.paths.len())
                .sum();
            let ticks: usize = tiling
                .laps()
                .filter(|l| l.owner == piece.id || l.under == piece.id)
                .map(|l| l.ticks.len())
                .sum();
            assert!(
                marks > ticks,
                "{sheet}: {} letters its id ({marks} marks, {ticks} ticks)",
                piece.id.name()
            );
        }
        for lap in tiling.laps() {
            let c = tuckplot::stage::seams::CLEARANCE_MM - 1e-9;
            for s in segs
                .iter()
                .filter(|s| matches!(s.kind, CreaseKind::Mountain | CreaseKind::Valley))
            {
                let near =
                    tuckplot::stage::tile::clip_segment(s.a, s.b, lap.rect.lo - c, lap.rect.hi + c);
                assert!(
                    near.is_none(),
                    "{sheet}: a crease {:?}-{:?} in lap {:?}",
                    s.a,
                    s.b,
                    lap.rect
                );
            }
        }
    }
}
