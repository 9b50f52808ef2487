//! Fuzz harness (proptest): hostile design text and random designs through the whole pipeline
//! in process: parse -> build -> plottable check -> plan (split .. order) -> render (DXF, HPGL,
//! PDF) -> interchange (FOLD, SVG, CP, STL) -> the inspect report. Every input must either
//! give a typed error or valid output; a panic fails the case (proptest shrinks it).
//!
//! CI runs the default case counts; the long run is
//! `FUZZ_CASES=100000 cargo test --release --test fuzz` (figures in the notes).

use proptest::prelude::*;

fn cases(default: u32) -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

// The pipeline under test, shared with the cargo-fuzz target (`fuzz/`).
include!("../fuzz/pipeline.rs");

const STOOL: &str = include_str!("../samples/stool.toml");
const FLAP: &str = include_str!("../samples/flap-quad.toml");
const HEXAGON: &str = include_str!("../samples/hexagon-tuck.toml");

/// A hostile value for a number slot.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("0".to_string()),
        Just("0.0".to_string()),
        Just("-0.0".to_string()),
        Just("1e-300".to_string()),
        Just("\"12\"".to_string()),
        Just("[]".to_string()),
        Just("true".to_string()),
        (-1e4f64..1e4).prop_map(|x| format!("{x:?}")),
        (-3i64..400).prop_map(|x| x.to_string()),
    ]
}

/// One edit of a sample's text.
#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the k-th number token.
    Number(usize, String),
    /// Delete line k.
    DeleteLine(usize),
    /// Duplicate line k.
    DuplicateLine(usize),
    /// Insert arbitrary characters at byte k (clamped to a char boundary).
    Insert(usize, String),
    /// Cut the text at byte k.
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (0usize..200, number()).prop_map(|(k, v)| Mutation::Number(k, v)),
        1 => (0usize..60).prop_map(Mutation::DeleteLine),
        1 => (0usize..60).prop_map(Mutation::DuplicateLine),
        1 => (0usize..4000, "[\\[\\]{}=\",.#a-z0-9 \n\t-]{1,8}")
            .prop_map(|(k, s)| Mutation::Insert(k, s)),
        1 => (0usize..4000).prop_map(Mutation::Truncate),
    ]
}

fn boundary(text: &str, k: usize) -> usize {
    let mut k = k.min(text.len());
    while !text.is_char_boundary(k) {
        k -= 1;
    }
    k
}

fn apply(text: &str, m: &Mutation) -> String {
    match m {
        Mutation::Number(k, v) => {
            // Number tokens: maximal runs of digits, '.', '-', 'e' starting with a digit or '-'.
            let bytes = text.as_bytes();
            let mut spans = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit()
                    || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
                {
                    let start = i;
                    i += 1;
                    while i < bytes.len()
                        && (bytes[i].is_ascii_digit() || matches!(bytes[i], b'.' | b'e' | b'-'))
                    {
                        i += 1;
                    }
                    spans.push((start, i));
                } else {
                    i += 1;
                }
            }
            if spans.is_empty() {
                return text.to_string();
            }
            let (a, b) = spans[k % spans.len()];
            format!("{}{}{}", &text[..a], v, &text[b..])
        }
        Mutation::DeleteLine(k) => {
            let lines: Vec<&str> = text.lines().collect();
            let k = k % lines.len().max(1);
            lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n")
        }
        Mutation::DuplicateLine(k) => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let k = k % lines.len();
                lines.insert(k, lines[k]);
            }
            lines.join("\n")
        }
        Mutation::Insert(k, s) => {
            let k = boundary(text, *k);
            format!("{}{}{}", &text[..k], s, &text[k..])
        }
        Mutation::Truncate(k) => text[..boundary(text, *k)].to_string(),
    }
}

/// A random design written as a file: order, phi, radii (sometimes unsorted), branches, edits
/// and tucks on region ids that may or may not exist.
fn design_text() -> impl Strategy<Value = String> {
    (
        3i64..24,
        1.0f64..179.0,
        prop::collection::vec(5.0f64..200.0, 2..9),
        any::<bool>(),
        prop::collection::vec((2usize..10, -15.0f64..15.0, -15.0f64..15.0), 0..3),
        prop::collection::vec(
            (
                1usize..10,
                1usize..10,
                prop::collection::vec(-0.2f64..1.2, 1..4),
                prop::collection::vec(prop_oneof![Just(1i64), Just(-1)], 0..4),
                any::<bool>(),
            ),
            0..2,
        ),
    )
        .prop_map(|(order, phi, mut radii, sorted, edits, tucks)| {
            if sorted {
                radii.sort_by(f64::total_cmp);
            }
            let list: Vec<String> = radii.iter().map(|r| format!("{r:.3}")).collect();
            let mut t = format!(
                "format = 1\nname = \"fuzz\"\n[shape]\norder = {order}\nphi_deg = {phi:.3}\nradii_mm = [{}]\n",
                list.join(", ")
            );
            for (v, du, dv) in edits {
                t += &format!("[[edit]]\nvertex = {v}\ndu_mm = {du:.3}\ndv_mm = {dv:.3}\n");
            }
            for (a, b, s, roots, search) in tucks {
                let s: Vec<String> = s.iter().map(|x| format!("{x:.3}")).collect();
                let r: Vec<String> = roots.iter().map(i64::to_string).collect();
                t += &format!(
                    "[[tuck]]\nregion = \"R:{a}-{b}\"\ns = [{}]\nroots = [{}]\nsearch = {search}\n",
                    s.join(", "),
                    r.join(", ")
                );
            }
            t
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(64), ..ProptestConfig::default() })]

    #[test]
    fn mutated_samples_never_panic(
        base in prop_oneof![Just(STOOL), Just(FLAP), Just(HEXAGON)],
        edits in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut text = base.to_string();
        for m in &edits {
            text = apply(&text, m);
        }
        pipeline(&text);
    }

    #[test]
    fn random_designs_never_panic(text in design_text()) {
        pipeline(&text);
    }

    /// Near the tangency band: phi a hair from 90 deg (where every step is a double root) and
    /// rho_2 a hair from rho_1 / cos(theta) (the flat centre), by 1e-15 .. 1e-3 relative.
    /// The design builds within the S1 tolerances or fails with an S13 kind; no NaN anywhere.
    #[test]
    fn near_tangent_designs_build_or_fail_cleanly(
        order in 3usize..20,
        dphi in prop_oneof![Just(0.0), -15.0f64..-3.0, -15.0f64..-3.0],
        sign_phi in any::<bool>(),
        drho in prop_oneof![Just(0.0), -15.0f64..-3.0],
        sign_rho in any::<bool>(),
        rest in prop::collection::vec(1.0f64..60.0, 0..5),
    ) {
        let theta = std::f64::consts::PI / order as f64;
        let phi = 90.0 + if dphi == 0.0 { 0.0 } else if sign_phi { 10f64.powf(dphi) } else { -(10f64.powf(dphi)) };
        let rho1 = 50.0;
        let rel = if drho == 0.0 { 0.0 } else if sign_rho { 10f64.powf(drho) } else { -(10f64.powf(drho)) };
        let mut radii = vec![rho1, rho1 / theta.cos() * (1.0 + rel)];
        for (k, d) in rest.iter().enumerate() {
            let prev = radii[radii.len() - 2];
            radii.push(prev + d + k as f64);
        }
        let list: Vec<String> = radii.iter().map(|r| format!("{r:?}")).collect();
        let text = format!(
            "format = 1\n[shape]\norder = {order}\nphi_deg = {phi:?}\nradii_mm = [{}]\n",
            list.join(", ")
        );
        pipeline(&text);
    }

    /// Trilateration with nearly collinear centres: t-points a hair from the ends of the
    /// stool's hexagon or from each other.
    #[test]
    fn near_collinear_trilateration_builds_or_fails_cleanly(
        a in prop_oneof![Just(1e-12), Just(1e-9), Just(1e-6), 0.0f64..1.0, 0.2f64..0.4, 0.2f64..0.4],
        gap in prop_oneof![Just(0.0), Just(1e-12), Just(1e-9), Just(1e-6), 0.0f64..0.5, 0.2f64..0.45],
        roots in (prop_oneof![Just(1i64), Just(-1)], prop_oneof![Just(1i64), Just(-1)]),
    ) {
        let b = (a + gap).min(1.0);
        let text = STOOL
            .replace("s = [0.3, 0.7]", &format!("s = [{a:?}, {b:?}]"))
            .replace("roots = [1, 1]", &format!("roots = [{}, {}]", roots.0, roots.1));
        pipeline(&text);
    }
}

/// The harness is not vacuous: unmutated samples go all the way to files.
#[test]
fn the_samples_reach_the_writers() {
    for s in [STOOL, FLAP, HEXAGON] {
        assert!(pipeline(s));
    }
}
