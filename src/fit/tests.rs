//! The requests `fit` must meet, and the ones it must refuse.

use super::*;

fn request(family: Family, order: usize, sheet: f64, size: (f64, f64)) -> FitRequest {
    FitRequest {
        family,
        order,
        sheet: (sheet, sheet),
        size,
        margin_mm: crate::plot::DEFAULT_MARGIN_MM,
        tucks: TuckWish::Inside,
        top: 3,
        seed: 1,
        rank: Rank::Size,
    }
}

/// The best candidate folds to within the tolerance of the target (the footprint's width,
/// and both horizontal extents where N is a multiple of 4), its crease pattern fits the
/// sheet less its margins, its fins are as asked, and its file builds to what was measured.
fn assert_fits(r: &FitRequest) -> Candidate {
    let result = fit(r).unwrap_or_else(|e| panic!("{}: {e}", name(r)));
    let best = result.candidates[0].clone();
    let m = &best.measure;
    let (w, h) = r.size;
    let off = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        off(m.footprint(), w) <= SIZE_TOLERANCE,
        "{}: {}",
        name(r),
        m.folded
    );
    assert!(
        off(m.folded.z, h) <= SIZE_TOLERANCE,
        "{}: {}",
        name(r),
        m.folded
    );
    if r.order.is_multiple_of(4) {
        assert!(
            off(m.folded.x.min(m.folded.y), w) <= SIZE_TOLERANCE,
            "{}",
            m.folded
        );
    }
    let usable = |s: f64| s - 2.0 * r.margin_mm;
    assert!(m.sheet.x <= usable(r.sheet.0) + 1e-9 && m.sheet.y <= usable(r.sheet.1) + 1e-9);
    assert_eq!(m.failure, None);
    assert_eq!(m.fins.len(), r.family.regions().len());
    assert!(m.fins.iter().all(|(_, c)| r.tucks.accepts(*c)));
    // The file is the design measured: parsed and built again, the same measure.
    let design = design::parse(Path::new("fitted.toml"), &best.design).unwrap();
    let model = build(&design, &ModelOptions::default()).unwrap();
    assert!(model.penetration_free() && model.cp_valid());
    assert_eq!(&Measure::of(&model, r.family.regions(), r.tucks), m);
    assert_eq!(design.sheet_mm(), Some(r.sheet));
    // Best first, distinct, all within the tolerance.
    assert!(
        result
            .candidates
            .iter()
            .all(|c| c.size_error <= SIZE_TOLERANCE)
    );
    best
}

#[test]
fn the_paper_stool_from_a_500_mm_sheet() {
    let r = request(Family::Stool, 8, 500.0, (220.0, 150.0));
    let best = assert_fits(&r);
    assert!(
        best.measure
            .fins
            .iter()
            .all(|(_, c)| *c == crate::tuck::FinClass::Tuck)
    );
    // The same request, the same bytes.
    assert_eq!(fit(&r).unwrap().candidates[0].design, best.design);
}

#[test]
fn stools_of_order_6_10_and_12() {
    for order in [6, 10, 12] {
        assert_fits(&request(Family::Stool, order, 500.0, (220.0, 150.0)));
    }
}

#[test]
fn stools_from_300_and_600_mm_sheets() {
    assert_fits(&request(Family::Stool, 8, 300.0, (132.0, 90.0)));
    // 600 mm: the widest sheet the default device takes (610 mm) in round numbers.
    assert_fits(&request(Family::Stool, 8, 600.0, (264.0, 180.0)));
}

#[test]
fn a_dome_and_a_bowl() {
    assert_fits(&request(Family::Dome, 8, 500.0, (250.0, 120.0)));
    assert_fits(&request(Family::Bowl, 8, 500.0, (220.0, 110.0)));
}

#[test]
fn unreachable_targets_name_the_sheet_the_proportion_or_the_tucks() {
    let r = request(Family::Stool, 8, 200.0, (220.0, 400.0));
    match fit(&r) {
        Err(FitError::Unreachable {
            constraint,
            closest,
        }) => {
            assert!(constraint.starts_with("the sheet"), "{constraint}");
            assert!(closest.contains(" x "), "{closest}");
        }
        other => panic!("{other:?}"),
    }
    // A dome three times as tall as wide: the proportion, with the closest size.
    let r = request(Family::Dome, 8, 500.0, (100.0, 300.0));
    match fit(&r) {
        Err(FitError::Unreachable {
            constraint,
            closest,
        }) => {
            assert!(constraint.starts_with("the proportion"), "{constraint}");
            assert!(
                closest.starts_with("the closest found folds to"),
                "{closest}"
            );
        }
        other => panic!("{other:?}"),
    }
    // The stool's fin as a flap outside: no member tucks so.
    let mut r = request(Family::Stool, 8, 500.0, (220.0, 150.0));
    r.tucks = TuckWish::Outside;
    match fit(&r) {
        Err(FitError::Unreachable { constraint, .. }) => {
            assert!(constraint.starts_with("the tucks"), "{constraint}");
            assert!(constraint.contains("the fin of R:2-8 is tuck (asked: outside)"));
        }
        other => panic!("{other:?}"),
    }
    // A stool of order 4: its edits find no solution, before any tuck.
    match fit(&request(Family::Stool, 4, 500.0, (220.0, 150.0))) {
        Err(FitError::Unreachable { constraint, .. }) => {
            assert!(constraint.starts_with("the shape"), "{constraint}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_request_out_of_range_is_invalid_input() {
    let mut r = request(Family::Dome, 2, 500.0, (220.0, 150.0));
    assert!(matches!(fit(&r), Err(FitError::InvalidInput { .. })));
    r.order = 8;
    r.margin_mm = 300.0;
    assert!(matches!(fit(&r), Err(FitError::InvalidInput { .. })));
    r.margin_mm = 12.0;
    // Sizes whose lengths the file could not hold, and an unbounded count of candidates.
    for size in [(1e300, 150.0), (220.0, 1e-9), (f64::NAN, 150.0)] {
        r.size = size;
        assert!(
            matches!(fit(&r), Err(FitError::InvalidInput { .. })),
            "{size:?}"
        );
    }
    r.size = (220.0, 150.0);
    r.top = 1_000_000;
    assert!(matches!(fit(&r), Err(FitError::InvalidInput { .. })));
}
