//! The thickness stage against closed forms and the samples.

use super::closure::{CreaseHinges, around};
use super::sheet::Sheet;
use super::*;
use crate::crease::CreaseKind;
use std::f64::consts::PI;

/// A Miura vertex at the origin: creases at 0, pi - a, pi and pi + a (sectors pi - a, a, a,
/// pi - a), 50 mm long, the four triangles closed by the paper's edge.
fn miura(a: f64, folds: [f64; 4]) -> Vec<Segment> {
    let dirs = [0.0, PI - a, PI, PI + a];
    let ends: Vec<DVec2> = dirs.iter().map(|&d| DVec2::from_angle(d) * 50.0).collect();
    let kind = |f: f64| {
        if f > 0.0 {
            CreaseKind::Valley
        } else {
            CreaseKind::Mountain
        }
    };
    let mut s: Vec<Segment> = (0..4)
        .map(|k| Segment {
            a: DVec2::ZERO,
            b: ends[k],
            kind: kind(folds[k]),
            fold: folds[k],
        })
        .collect();
    for k in 0..4 {
        s.push(Segment {
            a: ends[k],
            b: ends[(k + 1) % 4],
            kind: CreaseKind::Boundary,
            fold: 0.0,
        });
    }
    s
}

/// The Miura vertex's folds for the zigzag creases folded by `rho` (mountains): the collinear
/// pair's `2 atan(tan(rho / 2) cos a)`, a mountain and a valley (the valley is the odd crease).
fn miura_folds(a: f64, rho: f64) -> [f64; 4] {
    let minor = 2.0 * ((rho / 2.0).tan() * a.cos()).atan();
    [-minor, -rho, minor, -rho]
}

fn scored_once(segments: &[Segment], t: f64) -> Vec<CreaseHinges> {
    segments
        .iter()
        .map(|s| match s.kind {
            CreaseKind::Boundary => CreaseHinges::none(),
            _ => CreaseHinges {
                z: if s.fold > 0.0 { 0.0 } else { -t },
                lines: vec![(0.0, s.fold)],
            },
        })
        .collect()
}

#[test]
fn a_miura_vertex_misses_by_two_t_sin_half_the_odd_fold() {
    // Zero thickness: the loop closes (the folds are a folded state); thickness t with the
    // hinges on the crease lines: the gap is 2 t sin(|rho_odd| / 2), the rotation still closes.
    for a_deg in [45.0, 60.0, 75.0] {
        for rho in [0.2, 1.0, 2.5] {
            let a = f64::to_radians(a_deg);
            let folds = miura_folds(a, rho);
            let segments = miura(a, folds);
            let sheet = Sheet::new(&segments);
            assert_eq!(sheet.rings.len(), 1);
            let ring = &sheet.rings[0];
            let (flat, _) = around(&sheet, ring, &scored_once(&segments, 0.0), 0.0);
            assert!(flat.mm() < 1e-12 && flat.rotation < 1e-12, "{flat:?}");
            for t in [0.2, 0.75] {
                let (thick, _) = around(&sheet, ring, &scored_once(&segments, t), t);
                let expected = 2.0 * t * (folds[2].abs() / 2.0).sin();
                assert!(
                    (thick.mm() - expected).abs() < 1e-12,
                    "a {a_deg} rho {rho} t {t}: {} against {expected}",
                    thick.mm()
                );
                assert!(thick.rotation < 1e-12);
            }
        }
    }
}

#[test]
fn the_gap_s_derivative_is_exact() {
    // The gap is linear in the hinge offsets: a finite step of every offset moves it by exactly
    // the derivative times the step.
    let a = 1.0;
    let segments = miura(a, miura_folds(a, 1.3));
    let sheet = Sheet::new(&segments);
    let ring = &sheet.rings[0];
    let hinges = scored_once(&segments, 0.75);
    let (base, gradient) = around(&sheet, ring, &hinges, 0.75);
    for (k, &i) in ring.creases.iter().enumerate() {
        let mut moved = hinges.clone();
        moved[i].lines[0].0 += 0.37;
        let (m, _) = around(&sheet, ring, &moved, 0.75);
        let predicted = base.gap + gradient[k][0] * 0.37;
        assert!((m.gap - predicted).length() < 1e-12, "crease {i}");
    }
}

#[test]
fn parallel_shifts_cannot_reach_a_lone_miura_vertex_s_gap() {
    // The collinear mountain and valley of a Miura vertex hinge on opposite surfaces; moving
    // any of its four hinges parallel to itself moves the gap at right angles to it (J^T r0 =
    // 0), so the stage leaves it: a degree-4 vertex must bend, whatever the scores.
    let m = crate::profile::material("polypropylene-0.75mm").unwrap();
    let a = 60f64.to_radians();
    let folds = miura_folds(a, 1.2);
    let segments = miura(a, folds);
    let sheet = Sheet::new(&segments);
    let (gap, gradient) = around(&sheet, &sheet.rings[0], &scored_once(&segments, 0.75), 0.75);
    for g in &gradient {
        assert!(
            g[0].length() > 0.1 && g[0].dot(gap.gap).abs() < 1e-12,
            "{g:?}"
        );
    }
    let th = Thickness::new(&segments, &m);
    let v = th.vertices()[0];
    assert!((v.before.mm() - 2.0 * 0.75 * (folds[2] / 2.0).sin()).abs() < 1e-12);
    assert!((v.after.mm() - v.before.mm()).abs() < 1e-12);
}

#[test]
fn the_stage_closes_mixed_vertices_of_degree_six_exactly() {
    // The dome's 24 mixed degree-6 vertices (three mountains and three valleys round each)
    // miss as plotted; 8 of them, the ones whose shifts the rest of the pattern leaves free,
    // close exactly.
    let m = crate::profile::material("polypropylene-0.75mm").unwrap();
    let segments = crate::plot::segments(&sample("dome"));
    let th = Thickness::new(&segments, &m);
    let mut closed = 0;
    for (v, ring) in th.vertices().iter().zip(&th.sheet().rings) {
        let mixed = ring.creases.iter().any(|&i| segments[i].fold > 0.0)
            && ring.creases.iter().any(|&i| segments[i].fold < 0.0);
        if ring.creases.len() == 6 && mixed && v.before.mm() > 0.1 && v.after.mm() < 1e-9 {
            closed += 1;
        }
    }
    assert_eq!(closed, 8);
}

fn sample(name: &str) -> crate::Model {
    let file = format!("{}/samples/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let design = crate::design::load(std::path::Path::new(&file)).unwrap();
    crate::build(&design, &crate::ModelOptions::default()).unwrap()
}

fn worst_and_median(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    (*v.last().unwrap(), v[v.len() / 2])
}

#[test]
fn every_sample_s_closure_before_and_after() {
    // Polypropylene 0.75 mm, mm: (worst, median) with the scores on the crease lines (double
    // scores as two hinges) and as the stage places them (benches/thickness.rs prints them).
    let m = crate::profile::material("polypropylene-0.75mm").unwrap();
    let table = [
        ("stool", 105, (5.172, 0.807), (0.411, 0.130)),
        ("hexagon-tuck", 105, (2.685, 0.302), (0.539, 0.189)),
        ("on-surface", 157, (6.205, 1.528), (1.725, 0.323)),
        ("flap-quad", 73, (2.151, 0.276), (0.830, 0.117)),
        ("dome", 57, (1.380, 0.000), (0.813, 0.000)),
        ("search-rescue", 73, (3.449, 1.381), (1.049, 0.355)),
    ];
    for (name, vertices, before, after) in table {
        let th = Thickness::new(&crate::plot::segments(&sample(name)), &m);
        assert_eq!(th.vertices().len(), vertices, "{name}");
        let b = worst_and_median(th.vertices().iter().map(|v| v.before.mm()));
        let a = worst_and_median(th.vertices().iter().map(|v| v.after.mm()));
        let near =
            |x: (f64, f64), y: (f64, f64)| (x.0 - y.0).abs() < 1e-3 && (x.1 - y.1).abs() < 1e-3;
        assert!(near(b, before), "{name}: before {b:?}");
        assert!(near(a, after), "{name}: after {a:?}");
        // The goals: at most 0.8 of the worst as plotted (the stool: 0.5 mm worst, 0.2 mm
        // median), no score moved more than 2 mm, no face under half its area, the solve at
        // its optimum.
        assert!(a.0 <= 0.8 * b.0, "{name}");
        let moved = (0..th.sheet().ends.len())
            .flat_map(|i| th.shifts(i))
            .fold(0.0, |m: f64, d| m.max(d.abs()));
        assert!(moved <= MAX_SHIFT_MM + 1e-9, "{name}: {moved}");
        assert!(
            th.face_share().1 >= MIN_AREA_SHARE - 1e-9,
            "{name}: {:?}",
            th.face_share()
        );
        assert!(th.optimal(), "{name}");
        for v in th.vertices() {
            assert!(
                v.after.rotation < 1e-9,
                "{name}: parallel shifts keep the rotations"
            );
        }
    }
    let stool = Thickness::new(&crate::plot::segments(&sample("stool")), &m);
    let (worst, median) = worst_and_median(stool.vertices().iter().map(|v| v.after.mm()));
    assert!(worst <= 0.5 && median <= 0.2, "{worst} {median}");
}

/// Whether segments `ab` and `cd` cross at a point inside both.
fn cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let side = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2) = (side(a, b, c), side(a, b, d));
    let (d3, d4) = (side(c, d, a), side(c, d, b));
    d1 * d2 < -1e-12 && d3 * d4 < -1e-12
}

/// The bundled samples with scores, as the regression table lists them.
const SAMPLES: [&str; 6] = [
    "stool",
    "hexagon-tuck",
    "on-surface",
    "flap-quad",
    "dome",
    "search-rescue",
];

#[test]
fn shifted_scores_never_cross_on_one_side() {
    for name in SAMPLES {
        for profile in ["polypropylene-0.75mm", "paper-160gsm"] {
            let m = crate::profile::material(profile).unwrap();
            let segments = crate::plot::segments(&sample(name));
            let (front, back, _) = crate::stage::scored_split(
                &segments,
                &m,
                name,
                DVec2::splat(500.0),
                crate::job::FlipAxis::Vertical,
            );
            for job in [front, back] {
                let scores: Vec<(DVec2, DVec2)> = job
                    .layers
                    .iter()
                    .flat_map(|l| l.paths.iter())
                    .filter(|p| p.fold.is_some())
                    .map(|p| p.ends())
                    .collect();
                for (i, s) in scores.iter().enumerate() {
                    for t in &scores[i + 1..] {
                        assert!(
                            !cross(s.0, s.1, t.0, t.1),
                            "{name} {profile}: {s:?} crosses {t:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn each_score_of_a_double_moves_by_its_own_line_s_shift() {
    let m = crate::profile::material("polypropylene-0.75mm").unwrap();
    let segments = crate::plot::segments(&sample("stool"));
    let th = Thickness::new(&segments, &m);
    let (i, shifts) = (0..segments.len())
        .map(|i| (i, th.shifts(i)))
        .find(|(_, s)| s.len() == 2 && (s[0] - s[1]).abs() > 1e-3)
        .expect("a double score whose lines moved apart");
    let s = segments[i];
    let n = (s.b - s.a).perp().normalize();
    let fold = crate::job::Fold {
        crease: i,
        kind: s.kind,
        angle: s.fold,
    };
    let h = th.plotted()[i].lines[0].0;
    let job = crate::test_support::TestJob::new("t", DVec2::splat(500.0))
        .layer(
            crate::job::Role::Mountain,
            crate::test_support::tool(1, 100.0),
            // The two scores as double_score draws them, the second one reversed.
            vec![
                Path::score(s.a + n * h, s.b + n * h, fold),
                Path::score(s.b - n * h, s.a - n * h, fold),
            ],
        )
        .build();
    let done = th.apply(vec![job]).remove(0);
    let offset = |p: &Path| n.dot(p.points[0] - s.a);
    let moved = &done.layers[0].paths;
    assert!((offset(&moved[0]) - (h + shifts[0])).abs() < 1e-12);
    assert!((offset(&moved[1]) - (-h + shifts[1])).abs() < 1e-12);
    // The reversed score still runs from the crease's far end.
    assert!(moved[1].points[0].distance(s.b) < moved[1].points[0].distance(s.a));
}

#[test]
fn relief_holes_where_the_sheet_bends_when_the_profile_asks() {
    let mut m = crate::profile::material("polypropylene-0.75mm").unwrap();
    let segments = crate::plot::segments(&sample("stool"));
    let cut = |m: &Material| {
        crate::stage::scored_split(
            &segments,
            m,
            "s",
            DVec2::splat(500.0),
            crate::job::FlipAxis::Vertical,
        )
        .2
    };
    let plain = cut(&m);
    m.relief_holes = true;
    let relieved = cut(&m);
    let th = Thickness::new(&segments, &m);
    let bends = th.bends();
    assert!(!bends.is_empty());
    let extra: Vec<&Path> = relieved.layers[0].paths[plain.layers[0].paths.len()..]
        .iter()
        .collect();
    assert_eq!(extra.len(), bends.len());
    for v in bends {
        let hole = extra
            .iter()
            .find(|p| {
                (p.points.iter().sum::<DVec2>() / p.points.len() as f64 - v.at).length() < 1e-9
            })
            .expect("a hole at every bending vertex");
        assert!(hole.closed);
        let d = 2.0 * (hole.points[0] - v.at).length();
        assert!((d - relief_diameter(v.after.mm())).abs() < 1e-9);
        assert!(d >= RELIEF_MIN_DIAMETER_MM && v.after.mm() > BEND_ABOVE_MM);
    }
}

#[test]
fn every_profile_gets_the_same_treatment() {
    // Paper, cardstock and both polypropylenes: the solve reaches its optimum on every sample,
    // within the bounds, and ends no worse than 0.8 of the worst vertex on the crease lines.
    for profile in [
        "paper-160gsm",
        "cardstock-300gsm",
        "polypropylene-0.5mm",
        "polypropylene-0.75mm",
    ] {
        let m = crate::profile::material(profile).unwrap();
        for name in SAMPLES {
            let th = Thickness::new(&crate::plot::segments(&sample(name)), &m);
            assert!(th.optimal(), "{profile} {name}");
            let worst =
                |f: fn(&VertexClosure) -> f64| th.vertices().iter().map(f).fold(0.0, f64::max);
            assert!(
                worst(|v| v.after.mm()) <= 0.8 * worst(|v| v.before.mm()),
                "{profile} {name}"
            );
            assert!(
                th.face_share().1 >= MIN_AREA_SHARE - 1e-9,
                "{profile} {name}"
            );
        }
    }
}
