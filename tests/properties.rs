//! Property tests of the geometry invariants of geometry S14 over random designs and edits.

use glam::{DVec2, DVec3};
use proptest::prelude::*;
use std::collections::BTreeMap;
use tuckplot::crease::{self, CreaseKind, CreasePattern};
use tuckplot::geometry::fold::fold_angle;
use tuckplot::geometry::frame::ccw_triangle;
use tuckplot::geometry::{
    Edit, EditMode, EditWarning, ForwardSpec, GeometryError, Parity, RegionKind, Strip,
    VertexClass, angle_sums, apply_edit, classify, find_regions, forward, unfold,
};
use tuckplot::tolerance::Tolerances;
use tuckplot::tuck::Root;

/// A random forward design with `min_n..=10` radii: N, phi, radii increasing along each ray,
/// random branches.
fn arb_spec(min_n: usize) -> impl Strategy<Value = ForwardSpec> {
    (
        3usize..=24,
        20.0f64..160.0,
        min_n..=10,
        20.0f64..60.0,
        20.0f64..60.0,
    )
        .prop_flat_map(|(order, phi, n, r1, r2)| {
            (
                Just((order, phi, r1, r2)),
                prop::collection::vec(8.0f64..40.0, n - 2),
                prop::collection::vec(prop::bool::ANY, n - 1),
            )
        })
        .prop_map(|((order, phi, r1, r2), steps, branch)| {
            let mut radii = vec![r1, r2];
            for (k, d) in steps.iter().enumerate() {
                let prev = radii[k];
                radii.push(prev + d);
            }
            ForwardSpec {
                order,
                phi: phi.to_radians(),
                radii,
                branch: branch.into_iter().map(|b| if b { 1 } else { -1 }).collect(),
                free_angles: BTreeMap::new(),
            }
        })
}

/// A random design with `n >= 6` and an edit of a vertex `k` with `k + 2 <= n - 2`, so that the
/// kite `p_{k-2} p_k p_{k+2} p_k*` is closed and interior; the move is at least 0.5 mm.
fn arb_edit(mode: EditMode) -> impl Strategy<Value = (ForwardSpec, Edit)> {
    (arb_spec(6), 0usize..100, -6.0f64..6.0, -6.0f64..6.0)
        .prop_filter("a move of at least 0.5 mm", |(_, _, du, dv)| {
            du.abs() + dv.abs() > 0.5
        })
        .prop_map(move |(spec, k_pick, du, dv)| {
            let vertex = 2 + k_pick % (spec.radii.len() - 5);
            (
                spec,
                Edit {
                    vertex,
                    du,
                    dv,
                    mode,
                },
            )
        })
}

/// Errors a random design may legitimately produce (S13): such cases are rejected, not passed.
fn is_design_limit(e: &GeometryError) -> bool {
    matches!(
        e,
        GeometryError::ForwardNoSolution { .. }
            | GeometryError::PropagationNoSolution { .. }
            | GeometryError::BehindAxis { .. }
            | GeometryError::DegenerateTriangle { .. }
    )
}

macro_rules! build_or_reject {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) if is_design_limit(&e) => return Err(TestCaseError::reject(e.kind())),
            Err(e) => return Err(TestCaseError::fail(format!("unexpected error {e}"))),
        }
    };
}

fn tol() -> Tolerances {
    Tolerances::default()
}

fn check_edges(strip: &Strip) -> Result<(), TestCaseError> {
    let l = strip.scale();
    for i in 2..=strip.last() {
        for (u, w) in [(i - 2, i - 1), (i - 1, i), (i - 2, i)] {
            let cp = (strip.cp[u] - strip.cp[w]).length();
            let d3 = (strip.folded[u] - strip.folded[w]).length();
            prop_assert!(
                (cp - d3).abs() <= 1e-9 * l,
                "edge p{u}p{w}: cp {cp} vs 3D {d3}"
            );
        }
    }
    Ok(())
}

fn check_planes(strip: &Strip) -> Result<(), TestCaseError> {
    let l = strip.scale();
    for i in 1..=strip.last() {
        // P_i . n: zero by construction.
        let off = strip.folded[i].dot(strip.frame().n(Parity::of(i)));
        prop_assert!(off.abs() <= 1e-12 * l, "P{i} off its plane by {off}");
    }
    prop_assert_eq!(strip.folded[0], DVec3::ZERO);
    prop_assert_eq!(strip.cp[0], DVec2::ZERO);
    prop_assert!(
        strip.cp[1].x.abs() <= 1e-12 * l && strip.cp[1].y > 0.0,
        "p1 not on B"
    );
    Ok(())
}

fn check_unfold(strip: &Strip) -> Result<(), TestCaseError> {
    let cp = unfold(strip.frame(), &strip.folded, &tol())
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    for (i, (a, b)) in cp.iter().zip(&strip.cp).enumerate() {
        prop_assert!(
            (*a - *b).length() <= 1e-9 * strip.scale(),
            "unfold p{i}: {a} vs {b}"
        );
    }
    Ok(())
}

/// How closely angle sums from 3D and from the CP can agree (S14.4 says 1e-9 deg). A root in the
/// S1 tangency band is snapped, which moves a point by up to `sqrt(root_rel) r` and changes edge
/// lengths by up to `root_rel r / 2`; an angle then changes by up to about that over the shortest
/// edge. Without snapping they agree to ~1e-13 deg (`tangency_snapping_bounds_...` below).
fn sum_agreement_deg(strip: &Strip) -> f64 {
    let t = tol();
    let shortest = (2..=strip.last())
        .flat_map(|i| [(i - 2, i - 1), (i - 1, i), (i - 2, i)])
        .map(|(u, w)| (strip.cp[u] - strip.cp[w]).length())
        .fold(f64::INFINITY, f64::min);
    // Each vertex sum has at most 6 angles, each of two triangle corners moved.
    let bound = 12.0 * t.root_rel * strip.scale() / shortest;
    bound.to_degrees().max(1e-9)
}

fn sums_deg(strip: &Strip) -> Vec<f64> {
    angle_sums(&strip.folded, strip.frame().order())
        .iter()
        .map(|s| s.to_degrees())
        .collect()
}

fn sums_cp_deg(strip: &Strip) -> Vec<f64> {
    let lifted: Vec<DVec3> = strip.cp.iter().map(|p| p.extend(0.0)).collect();
    angle_sums(&lifted, strip.frame().order())
        .iter()
        .map(|s| s.to_degrees())
        .collect()
}

/// Crease records of the full pattern: (midpoint, endpoints, kind, fold) for matching.
fn crease_list(p: &CreasePattern) -> Vec<(DVec2, [DVec2; 2], CreaseKind, f64)> {
    p.creases
        .iter()
        .map(|c| {
            let a = p.cp[c.v[0]];
            let b = p.cp[c.v[1]];
            ((a + b) / 2.0, [a, b], c.kind, c.fold)
        })
        .collect()
}

fn find_match(
    list: &[(DVec2, [DVec2; 2], CreaseKind, f64)],
    mid: DVec2,
    eps: f64,
) -> Option<&(DVec2, [DVec2; 2], CreaseKind, f64)> {
    list.iter().find(|c| (c.0 - mid).length() <= eps)
}

fn check_pattern_symmetry(strip: &Strip, pattern: &CreasePattern) -> Result<(), TestCaseError> {
    let frame = strip.frame();
    let eps = 1e-9 * strip.scale();
    let list = crease_list(pattern);
    let rot = DVec2::from_angle(2.0 * frame.theta());
    for (mid, ends, kind, fold) in &list {
        // Rot(2 theta): same segment, kind and fold angle.
        let m = find_match(&list, rot.rotate(*mid), eps);
        prop_assert!(m.is_some(), "no rotated image of crease at {mid}");
        let m = m.unwrap();
        let r = [rot.rotate(ends[0]), rot.rotate(ends[1])];
        let same = ((m.1[0] - r[0]).length() <= eps && (m.1[1] - r[1]).length() <= eps)
            || ((m.1[0] - r[1]).length() <= eps && (m.1[1] - r[0]).length() <= eps);
        prop_assert!(same, "rotated crease at {mid} has other ends");
        prop_assert_eq!(m.2, *kind, "kind changes under rotation at {}", mid);
        prop_assert!(
            (m.3 - fold).abs() <= 1e-9,
            "fold {} vs {} under rotation",
            m.3,
            fold
        );
        // M_B: the same segment exists (geometry only).
        let mb = frame.mirror2(Parity::Odd, *mid);
        prop_assert!(
            find_match(&list, mb, eps).is_some(),
            "no mirror image of crease at {mid}"
        );
    }
    Ok(())
}

fn check_fold_formulas(pattern: &CreasePattern) -> Result<(), TestCaseError> {
    for c in &pattern.creases {
        if c.faces[0] == c.faces[1] {
            continue;
        }
        let f1 = &pattern.faces[c.faces[0]];
        let f2 = &pattern.faces[c.faces[1]];
        let e1 = (0..3)
            .find(|&e| f1.v[e] == c.v[0] && f1.v[(e + 1) % 3] == c.v[1])
            .unwrap();
        let apex1 = f1.v[(e1 + 2) % 3];
        let apex2 = (0..3)
            .map(|e| f2.v[e])
            .find(|&v| v != c.v[0] && v != c.v[1])
            .unwrap();
        let x = |v: usize| pattern.folded[v];
        let a = fold_angle(x(c.v[0]), x(c.v[1]), x(apex1), x(apex2));
        let b = fold_angle_alt(x(c.v[0]), x(c.v[1]), x(apex1), x(apex2));
        prop_assert!((a - c.fold).abs() < 1e-15);
        if a.abs().to_degrees() < 179.0 {
            prop_assert!(
                (a - b).abs().to_degrees() < 1e-9,
                "fold formulas differ: {a} vs {b}"
            );
        }
    }
    Ok(())
}

/// The crease pattern of the untucked surface.
fn full_pattern(strip: &Strip) -> CreasePattern {
    let regions = find_regions(strip, &tol());
    crease::surface_builder(strip, &tol())
        .and_then(|b| b.finish(&crease::edge_context(strip, &regions), 1f64.to_radians()))
        .expect("mesh assembles")
}

/// The second formula of S10, `rho = atan2((n2 x n1).e, n1.n2)` with `e` the unit crease
/// vector from `u` to `w`. An independent check of
/// [`fold_angle`]: agrees with it away from `|rho| = 180 deg`.
fn fold_angle_alt(u: DVec3, w: DVec3, c: DVec3, d: DVec3) -> f64 {
    let n1 = (w - u).cross(c - u).normalize();
    let n2 = (u - w).cross(d - w).normalize();
    let e = (w - u).normalize();
    n2.cross(n1).dot(e).atan2(n1.dot(n2))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, max_global_rejects: 1 << 20, ..ProptestConfig::default() })]

    #[test]
    fn forward_designs_are_consistent_and_developable(spec in arb_spec(2)) {
        let strip = build_or_reject!(forward(&spec, &tol()));
        check_edges(&strip)?;
        check_planes(&strip)?;
        check_unfold(&strip)?;
        let sums = sums_deg(&strip);
        let sums_cp = sums_cp_deg(&strip);
        for (j, (s, c)) in sums.iter().zip(&sums_cp).enumerate() {
            prop_assert!((s - 360.0).abs() <= 1e-7, "S{j} = {s}");
            prop_assert!((s - c).abs() <= sum_agreement_deg(&strip), "S{j}: 3D {s} vs CP {c}");
        }
        prop_assert!(find_regions(&strip, &tol()).is_empty());
        let pattern = full_pattern(&strip);
        prop_assert_eq!(pattern.count(CreaseKind::BlankEdge), 0);
        prop_assert_eq!(pattern.count(CreaseKind::Boundary), 2 * spec.order);
        check_pattern_symmetry(&strip, &pattern)?;
        check_fold_formulas(&pattern)?;
        let probes = crease::wedge0_faces(&pattern);
        prop_assert!(crease::face_overlaps(&pattern, &probes, 1e-9 * strip.scale()).is_empty());
    }

    #[test]
    fn propagate_edits_open_a_kite((spec, edit) in arb_edit(EditMode::Propagate)) {
        let n = spec.radii.len();
        let k = edit.vertex;
        let strip = build_or_reject!(forward(&spec, &tol()));
        let (edited, warnings) = build_or_reject!(apply_edit(&strip, &edit, &tol()));
        check_edges(&edited)?;
        check_planes(&edited)?;
        // The CP is the old one with p_k replaced.
        for i in 0..=n {
            if i != k {
                prop_assert_eq!(edited.cp[i], strip.cp[i]);
            }
        }
        if let Some(EditWarning::CpTriangleFlipped { triangles, .. }) = warnings.first() {
            // A flipped triangle: crease lines intersect, the angle-sum pattern of S4 no longer
            // holds. The warning must name exactly the non-positive triangles next to p_k.
            for i in k..=(k + 2).min(n) {
                let flipped = edited.cp_signed_area2(i) <= 0.0;
                prop_assert_eq!(flipped, triangles.contains(&i), "T{} flip status", i);
            }
            return Ok(());
        }
        for i in k..=(k + 2).min(n) {
            prop_assert!(edited.cp_signed_area2(i) > 0.0, "T{} flipped without a warning", i);
        }
        check_unfold(&edited)?;
        let t = tol();
        let sums = sums_deg(&edited);
        let sums_cp = sums_cp_deg(&edited);
        for (j, (s, c)) in sums.iter().zip(&sums_cp).enumerate() {
            prop_assert!((s - c).abs() <= sum_agreement_deg(&edited), "S{j}: 3D {s} vs CP {c}");
            if j != k && j + 2 != k && j != k + 2 {
                prop_assert!((s - 360.0).abs() <= t.dev_deg, "S{j} = {s} outside the kite");
            }
        }
        // The kite identity: exact in the CP (planar geometry) to 1e-9 deg, and from 3D within
        // the snapping bound of the three sums (see `sum_agreement_deg`).
        let kite_of = |v: &[f64]| {
            let s0 = if k == 2 { 360.0 + (v[0] - 360.0) / spec.order as f64 } else { v[k - 2] };
            s0 + v[k] + v[k + 2]
        };
        let kite_cp = kite_of(&sums_cp);
        prop_assert!((kite_cp - 1080.0).abs() <= 1e-9, "kite identity (CP): {kite_cp}");
        let kite = kite_of(&sums);
        prop_assert!((kite - 1080.0).abs() <= 1e-9 + 3.0 * sum_agreement_deg(&edited), "kite identity: {kite}");
        let s0 = if k == 2 { 360.0 + (sums[0] - 360.0) / spec.order as f64 } else { sums[k - 2] };
        // Sign pattern (S4) and the region it opens.
        let parity = Parity::of(k);
        let sigma = edited.cp[k].dot(edited.frame().m(parity));
        let on_line = t.on_line_rel * edited.scale();
        let regions = find_regions(&edited, &t);
        if sigma > on_line && (sums[k] - 360.0).abs() > t.dev_deg {
            prop_assert!(s0 < 360.0 && sums[k + 2] < 360.0 && sums[k] > 360.0, "blank sign pattern");
            prop_assert_eq!(regions.len(), 1);
            let r = &regions[0];
            prop_assert_eq!(r.kind, RegionKind::Blank);
            prop_assert_eq!((r.a, r.b, r.q.clone()), (k - 2, Some(k + 2), vec![k]));
            prop_assert_eq!(classify(sums[k].to_radians(), &t), VertexClass::Excess);
        } else if sigma < -on_line && (sums[k] - 360.0).abs() > t.dev_deg {
            prop_assert!(s0 > 360.0 && sums[k + 2] > 360.0 && sums[k] < 360.0, "overlap sign pattern");
            prop_assert_eq!(regions.len(), 1);
            prop_assert_eq!(regions[0].kind, RegionKind::Overlap);
        }
        // Blank polygons are symmetric about their line and end on it.
        for r in &regions {
            let m = edited.frame().m(r.line);
            prop_assert!(r.polygon[0].dot(m).abs() <= on_line);
            if let Some(b) = r.b {
                prop_assert!(edited.cp[b].dot(m).abs() <= on_line);
            }
            let len = r.polygon.len();
            let q = r.q.len();
            for j in 0..q {
                let a = r.polygon[1 + j];
                let b = r.polygon[len - 1 - j];
                let mirrored = edited.frame().mirror2(r.line, a);
                prop_assert!((mirrored - b).length() <= 1e-9 * edited.scale(), "polygon not symmetric");
            }
        }
        {
            let pattern = full_pattern(&edited);
            check_pattern_symmetry(&edited, &pattern)?;
            check_fold_formulas(&pattern)?;
            let blank = regions.iter().any(|r| r.kind == RegionKind::Blank);
            if blank {
                // The kite's chain edges are blank edges: two per side, 2N copies.
                prop_assert_eq!(pattern.count(CreaseKind::BlankEdge), 4 * spec.order);
                let probes = crease::wedge0_faces(&pattern);
                prop_assert!(crease::face_overlaps(&pattern, &probes, 1e-9 * edited.scale()).is_empty());
            }
        }
    }

    #[test]
    fn freeze_edits_keep_triangles_and_break_five_vertices((spec, edit) in arb_edit(EditMode::Freeze)) {
        let n = spec.radii.len();
        let k = edit.vertex;
        let strip = build_or_reject!(forward(&spec, &tol()));
        let (edited, _) = build_or_reject!(apply_edit(&strip, &edit, &tol()));
        check_edges(&edited)?;
        check_planes(&edited)?;
        for i in 0..=n {
            if i != k {
                prop_assert_eq!(edited.folded[i], strip.folded[i]);
            }
        }
        let sums = sums_deg(&edited);
        for (j, s) in sums.iter().enumerate() {
            if j + 2 < k || j > k + 2 {
                prop_assert!((s - 360.0).abs() <= 1e-7, "S{j} = {s} outside k-2..k+2");
            }
        }
        let broken = (k.saturating_sub(2)..=k + 2).filter(|&j| (sums[j] - 360.0).abs() > 1e-7).count();
        // Generically all five change; a special edit may leave some developable.
        prop_assert!(broken >= 1);
    }
}

#[test]
fn p0_triangles_follow_the_ccw_rule() {
    // A guard for the generators above: the ccw order of S2 is positive for forward designs.
    let spec = ForwardSpec {
        order: 8,
        phi: 125f64.to_radians(),
        radii: vec![40.0, 36.0, 80.0, 90.0, 120.0],
        branch: vec![],
        free_angles: BTreeMap::new(),
    };
    let strip = forward(&spec, &tol()).unwrap();
    for i in 2..=strip.last() {
        assert!(
            strip.cp_signed_area2(i) > 0.0,
            "T{i} = {:?}",
            ccw_triangle(i)
        );
    }
}

#[test]
fn a_propagate_edit_that_flips_a_cp_triangle_is_warned() {
    // Found by `propagate_edits_open_a_kite`: moving P3 folds T4 over in the crease pattern.
    let spec = ForwardSpec {
        order: 7,
        phi: 0.3901484804916993,
        radii: vec![
            58.063794360074084,
            26.352583944267387,
            79.85536998829753,
            34.35258394426739,
            87.85536998829753,
            42.35258394426739,
            95.85536998829753,
        ],
        branch: vec![1, -1, -1, -1, -1, -1],
        free_angles: BTreeMap::new(),
    };
    let strip = forward(&spec, &tol()).unwrap();
    let edit = Edit {
        vertex: 3,
        du: 5.352746725147163,
        dv: -2.37785946104859,
        mode: EditMode::Propagate,
    };
    let (edited, warnings) = apply_edit(&strip, &edit, &tol()).unwrap();
    let flipped: Vec<usize> = (3..=5)
        .filter(|&i| edited.cp_signed_area2(i) <= 0.0)
        .collect();
    assert!(!flipped.is_empty());
    assert_eq!(
        warnings,
        vec![EditWarning::CpTriangleFlipped {
            vertex: 3,
            triangles: flipped
        }]
    );
}

/// A random design with one or two propagate edits of the same parity (`k`, `k + 2`), opening a
/// closed blank region with m = 1 or 2 off-line vertices, and random t-points.
fn arb_tuck_case() -> impl Strategy<Value = (ForwardSpec, Vec<Edit>, Vec<f64>)> {
    (
        arb_spec(8),
        0usize..100,
        prop::bool::ANY,
        prop::collection::vec(-6.0f64..6.0, 4),
        0.05f64..0.95,
        0.05f64..0.95,
    )
        .prop_map(|(spec, k_pick, two, d, s1, s2)| {
            let n = spec.radii.len();
            let two = two && n >= 9;
            // The last moved vertex k_last needs k_last + 2 <= n - 2.
            let span = if two { n - 7 } else { n - 5 };
            let k = 2 + k_pick % span;
            let mut edits = vec![Edit {
                vertex: k,
                du: d[0],
                dv: d[1],
                mode: EditMode::Propagate,
            }];
            let mut s = vec![s1.min(s2)];
            if two {
                edits.push(Edit {
                    vertex: k + 2,
                    du: d[2],
                    dv: d[3],
                    mode: EditMode::Propagate,
                });
                s.push(s1.max(s2));
            }
            (spec, edits, s)
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        max_global_rejects: 1 << 20,
        ..ProptestConfig::default()
    })]

    #[test]
    fn tucked_fins_satisfy_the_invariants((spec, edits, s) in arb_tuck_case()) {
        use tuckplot::geometry::orientation::outside;
        use tuckplot::tuck::{Placement, TuckError, build_fin};
        let t = tol();
        let mut strip = build_or_reject!(forward(&spec, &t));
        for e in &edits {
            let (next, warnings) = build_or_reject!(apply_edit(&strip, e, &t));
            prop_assume!(warnings.is_empty());
            strip = next;
        }
        let regions = find_regions(&strip, &t);
        prop_assume!(regions.len() == 1 && regions[0].kind == RegionKind::Blank);
        let region = &regions[0];
        prop_assume!(region.q.len() == s.len());
        // A blank space whose vertices are barely off the line (by ~1e-9 L) gives sliver fin
        // faces whose 3D angles cannot meet 1e-7 deg from 1e-9 L accurate points; the model
        // warns about such fins (`thin_fin_face`). Here the blank is a real one.
        prop_assume!(region.offsets.iter().all(|&o| o > 1e-4 * strip.scale()));
        prop_assume!(s.len() == 1 || s[1] - s[0] > 0.02);
        let sigma = outside(&strip);
        let mut fins = Vec::new();
        for roots in [vec![Root::Plus; s.len()], vec![Root::Minus; s.len()]] {
            match build_fin(&strip, region, &Placement::S(s.clone()), &roots, sigma, &t) {
                Ok(f) => fins.push(f),
                Err(TuckError::TrilaterationNoSolution { .. } | TuckError::TrilaterationDegenerate { .. } | TuckError::InvalidTuck { .. }) => {
                    return Err(TestCaseError::reject("fin not buildable"));
                }
                Err(e) => return Err(TestCaseError::fail(e.to_string())),
            }
        }
        let l = strip.scale();
        for fin in &fins {
            // Every fin edge has its CP length in 3D (S14.1, S14.7).
            for face in &fin.faces {
                for e in 0..3 {
                    let (a, b) = (e, (e + 1) % 3);
                    let cp = (face.cp[a] - face.cp[b]).length();
                    let d3 = (face.folded[a] - face.folded[b]).length();
                    prop_assert!((cp - d3).abs() <= 1e-9 * l, "fin edge {cp} vs {d3}");
                }
            }
        }
        // T_1 always (and every T for m = 1): the two roots are mirror images in the plane.
        let frame = *strip.frame();
        let mirrored = frame.mirror3(region.line, fins[0].big_t[0]);
        prop_assert!((mirrored - fins[1].big_t[0]).length() <= 1e-9 * l, "T1 roots not mirror images");
        if s.len() == 1 {
            prop_assert_eq!(fins[0].class, fins[1].class, "m = 1 roots of different class");
        }
        // The stacking rule (S10) agrees with the wedge test (S8): with the front outside a
        // flap's tip is M and a tuck's V, the other way round when the back is outside; the
        // seams disagree exactly for mixed fins (S13).
        for f in &fins {
            use tuckplot::tuck::{FinClass, Tip};
            prop_assert_eq!(f.tip_consistent, f.class != FinClass::Mixed, "{:?} fin, tip consistent {}", f.class, f.tip_consistent);
            if matches!(f.class, FinClass::Flap | FinClass::Tuck) {
                let expect_m = (f.class == FinClass::Flap) == (sigma == tuckplot::crease::Side::Front);
                prop_assert_eq!(f.tip == Tip::Mountain, expect_m, "tip of a {:?} with the {:?} outside", f.class, sigma);
            }
        }
        // The tucked mesh: developable interior vertices, no CP overlap, D_N symmetry.
        let fin = &fins[0];
        let mut builder = crease::surface_builder(&strip, &t).unwrap();
        crease::add_fin(&mut builder, &strip, 0, fin).unwrap();
        let mut pattern = builder.finish(&crease::edge_context(&strip, &regions), 1f64.to_radians()).unwrap();
        crease::apply_fin_folds(&mut pattern, &[fin], sigma, 1f64.to_radians());
        prop_assert_eq!(pattern.count(CreaseKind::BlankEdge), 0);
        // Every fold the fin rules set (tips, seams in the surface) is the angle between the
        // two faces' normals, 0 or 180 deg where they lie in one plane (S10).
        for c in pattern.creases.iter().filter(|c| c.faces[0] != c.faces[1]) {
            let [n1, n2] = c.faces.map(|f| {
                let [a, b, c] = pattern.face3(f);
                (b - a).cross(c - a).normalize()
            });
            let dihedral = n1.cross(n2).length().atan2(n1.dot(n2));
            prop_assert!((c.fold.abs() - dihedral).abs() <= 1e-6, "fold {} vs dihedral {}", c.fold.to_degrees(), dihedral.to_degrees());
        }
        for (v, cp_sum, sum3) in crease::interior_vertex_sums(&pattern) {
            prop_assert!((cp_sum.to_degrees() - 360.0).abs() <= 1e-7, "CP sum at {} = {}", v, cp_sum.to_degrees());
            prop_assert!((sum3.to_degrees() - 360.0).abs() <= 1e-7, "3D sum at {} = {}", v, sum3.to_degrees());
        }
        let probes = crease::wedge0_faces(&pattern);
        prop_assert!(crease::face_overlaps(&pattern, &probes, 1e-9 * l).is_empty(), "CP faces overlap");
        check_pattern_symmetry(&strip, &pattern)?;
    }
}

#[test]
fn a_sharp_fold_at_a_seam_gives_the_outside_wedge_next_to_s() {
    // Found by the tuck property test. At seam p3p5 the surface faces S and S* meet at 54 deg on
    // the side that S's outward normal faces, so the normal *ray* passes S* and lands in the
    // other wedge; taking "the wedge the normal points into" literally called the fin a flap
    // whose tips disagreed. The outside wedge is the one next to S on its normal's side: the
    // seam is inside, the fin is mixed, and its tips disagree as S13 says they must.
    use tuckplot::geometry::orientation::outside;
    use tuckplot::tuck::{FinClass, Placement, SeamSide, build_fin, penetration_free};
    let spec = ForwardSpec {
        order: 9,
        phi: 0.3490658503988659,
        radii: vec![
            40.90847766442408,
            23.63292315947587,
            59.126762911178254,
            60.41010843573744,
            88.62157532304788,
            94.3882787673557,
            96.62157532304788,
            132.63867286773012,
            104.62157532304788,
            140.63867286773012,
        ],
        branch: vec![-1, 1, -1, -1, -1, -1, -1, -1, -1],
        free_angles: BTreeMap::new(),
    };
    let t = tol();
    let strip = forward(&spec, &t).unwrap();
    let edit = Edit {
        vertex: 3,
        du: -1.6106465584145282,
        dv: -4.479359046646025,
        mode: EditMode::Propagate,
    };
    let (strip, _) = apply_edit(&strip, &edit, &t).unwrap();
    let regions = find_regions(&strip, &t);
    let sigma = outside(&strip);
    let fin = build_fin(
        &strip,
        &regions[0],
        &Placement::S(vec![0.5732117684601781]),
        &[Root::Plus],
        sigma,
        &t,
    )
    .unwrap();
    let sides: Vec<SeamSide> = fin.seams.iter().map(|s| s.side).collect();
    assert_eq!(sides, vec![SeamSide::Outside, SeamSide::Inside]);
    assert_eq!(fin.class, FinClass::Mixed);
    assert!(!fin.tip_consistent);
    assert!(!penetration_free(&[&fin], &[]));
}

#[test]
fn tangency_snapping_bounds_the_3d_cp_sum_agreement() {
    // Found by `propagate_edits_open_a_kite` (100 000 cases): a re-derived vertex whose step is
    // a near-tangent is snapped (S1), and S1 of the edited strip differs between 3D and CP by
    // 3.8e-9 deg, above the 1e-9 deg of S14.4. With root_rel = 0 (no snapping) the difference is
    // 3e-13 deg, so it is the band, not an error; the property tests use the derived bound.
    let spec = ForwardSpec {
        order: 23,
        phi: 0.49525710597081346,
        radii: vec![
            45.484810394705285,
            46.41536248756672,
            53.484810394705285,
            54.41536248756672,
            61.484810394705285,
            62.41536248756672,
        ],
        branch: vec![1, -1, -1, -1, -1],
        free_angles: BTreeMap::new(),
    };
    let edit = Edit {
        vertex: 2,
        du: 4.056692947527533,
        dv: -4.953544091174809,
        mode: EditMode::Propagate,
    };
    let difference = |root_rel: f64| {
        let t = Tolerances {
            root_rel,
            ..Tolerances::default()
        };
        let strip = forward(&spec, &t).unwrap();
        let (e, _) = apply_edit(&strip, &edit, &t).unwrap();
        let (a, b) = (sums_deg(&e), sums_cp_deg(&e));
        (a[1] - b[1]).abs()
    };
    let banded = difference(1e-10);
    assert!(banded > 1e-9, "{banded}");
    let strip = apply_edit(&forward(&spec, &tol()).unwrap(), &edit, &tol())
        .unwrap()
        .0;
    assert!(
        banded <= sum_agreement_deg(&strip),
        "{banded} vs bound {}",
        sum_agreement_deg(&strip)
    );
    assert!(difference(0.0) < 1e-11);
}
