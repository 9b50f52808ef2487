//! Integration tests: the `tuckplot` binary on every sample and on bad inputs.

mod cutter;
mod fit;
mod hostile;
mod names;
mod studio;
mod util;

use serde_json::Value;
use util::{inspect, path, snapshot, tomls, tuckplot, tuckplot_env, tuckplot_unprivileged};

fn report(sample: &str) -> Value {
    let run = inspect(&path(sample), &["--json"]);
    serde_json::from_str(run.ok()).expect("the report is JSON")
}

fn region_ids(r: &Value) -> Vec<(String, String)> {
    r["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            (
                x["id"].as_str().unwrap().to_string(),
                x["kind"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn every_sample_inspects_as_table_and_json() {
    // The report of every sample, as reviewed (a change to any figure is a change of the
    // geometry and must show here): name, N, cp_valid, creases M / V / F / boundary, the fins'
    // classes, the CP's width in mm.
    type Expected = (
        &'static str,
        u64,
        bool,
        [u64; 4],
        &'static [&'static str],
        f64,
    );
    const EXPECTED: &[Expected] = &[
        ("dome", 8, true, [80, 40, 64, 16], &[], 359.00),
        ("flap-quad", 8, true, [112, 104, 16, 16], &["flap"], 359.00),
        (
            "hexagon-tuck",
            8,
            true,
            [120, 176, 32, 16],
            &["tuck"],
            330.00,
        ),
        ("invalid-overlap", 8, false, [88, 48, 32, 16], &[], 359.00),
        (
            "on-surface",
            12,
            true,
            [180, 240, 72, 24],
            &["flap"],
            299.40,
        ),
        ("quad-blank-even", 8, true, [80, 72, 16, 16], &[], 359.00),
        ("quad-blank-odd", 8, true, [88, 48, 32, 16], &[], 359.00),
        (
            "search-rescue",
            8,
            true,
            [112, 104, 16, 16],
            &["flap"],
            359.00,
        ),
        ("stool", 8, true, [168, 136, 24, 16], &["tuck"], 468.62),
    ];
    let samples = tomls("samples");
    assert_eq!(
        samples.len(),
        EXPECTED.len(),
        "a sample without an expectation"
    );
    for s in samples {
        let json: Value =
            serde_json::from_str(inspect(&s, &["--json", "--segments"]).ok()).unwrap();
        let name = json["name"].as_str().unwrap();
        let &(_, order, valid, kinds, classes, width) = EXPECTED
            .iter()
            .find(|e| e.0 == name)
            .unwrap_or_else(|| panic!("{name}: no expectation"));
        assert_eq!(json["order"], order, "{name}");
        assert_eq!(json["cp_valid"], valid, "{name}");
        let c = &json["creases"];
        let counts = ["M", "V", "F", "boundary"].map(|k| c[k].as_u64().unwrap());
        assert_eq!(counts, kinds, "{name}: creases M V F boundary");
        let fins: Vec<&str> = json["fins"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["class"].as_str().unwrap())
            .collect();
        assert_eq!(fins, classes, "{name}: fin classes");
        let size = json["size_cp_mm"][0].as_f64().unwrap();
        assert!((size - width).abs() < 0.005, "{name}: CP width {size}");
        // The D_N symmetry: every kind comes in N (on a mirror line) or 2N copies.
        for (k, n) in counts.iter().enumerate() {
            assert_eq!(
                n % order,
                0,
                "{name}: kind {k} count {n} not a multiple of N"
            );
        }
        // The counts are those of the listed segments, and the CP's box is theirs.
        let segments = json["segments"].as_array().unwrap();
        for (k, kind) in ["M", "V", "F", "boundary"].iter().enumerate() {
            let listed = segments.iter().filter(|g| g[4] == *kind).count() as u64;
            assert_eq!(listed, counts[k], "{name}: {kind} segments");
        }
        let xs = segments
            .iter()
            .flat_map(|g| [g[0].as_f64().unwrap(), g[2].as_f64().unwrap()]);
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        assert!(
            (hi - lo - size).abs() < 0.01,
            "{name}: box {lo}..{hi} vs {size}"
        );
        // The table says the same.
        let table = inspect(&s, &[]).ok().to_string();
        let line = format!(
            "M {}  V {}  F {} (|fold| < 1 deg)  boundary {}",
            counts[0], counts[1], counts[2], counts[3]
        );
        assert!(table.contains(&line), "{name}: the table lacks `{line}`");
        let verdict = if valid {
            "crease pattern: valid"
        } else {
            "crease pattern: INVALID"
        };
        assert!(
            table.contains(verdict),
            "{name}: the table lacks `{verdict}`"
        );
    }
}

#[test]
fn dome_is_developable_everywhere() {
    let r = report("samples/dome.toml");
    assert_eq!(r["cp_valid"], true);
    assert!(r["regions"].as_array().unwrap().is_empty());
    let vertices = r["vertices"].as_array().unwrap();
    let n = vertices.len() - 1;
    for v in &vertices[..n - 1] {
        assert_eq!(v["class"], "developable", "{v}");
        assert!((v["angle_sum_deg"].as_f64().unwrap() - 360.0).abs() <= 1e-7);
    }
    for v in &vertices[n - 1..] {
        assert_eq!(v["class"], "boundary");
    }
    assert_eq!(r["creases"]["blank_edge"], 0);
    assert_eq!(r["creases"]["boundary"], 16);
}

#[test]
fn even_edit_opens_a_kite_between_wedges() {
    let r = report("samples/quad-blank-even.toml");
    assert_eq!(
        region_ids(&r),
        vec![("R:2-6".to_string(), "blank".to_string())]
    );
    assert_eq!(r["cp_valid"], true);
    let v = r["vertices"].as_array().unwrap();
    assert_eq!(v[2]["class"], "gap");
    assert_eq!(v[4]["class"], "excess");
    assert_eq!(v[6]["class"], "gap");
    let kite: f64 = [2, 4, 6]
        .iter()
        .map(|&i| v[i]["angle_sum_deg"].as_f64().unwrap())
        .sum();
    assert!((kite - 1080.0).abs() < 1e-6, "kite identity: {kite}");
    assert_eq!(r["regions"][0]["polygon"].as_array().unwrap().len(), 4);
}

#[test]
fn odd_edit_opens_a_kite_along_the_bisector() {
    let r = report("samples/quad-blank-odd.toml");
    assert_eq!(
        region_ids(&r),
        vec![("B:3-7".to_string(), "blank".to_string())]
    );
    assert_eq!(r["cp_valid"], true);
}

#[test]
fn overlap_is_reported_invalid() {
    let run = inspect(&path("samples/invalid-overlap.toml"), &[]);
    let table = run.ok();
    assert!(table.contains("INVALID: crease lines intersect"), "{table}");
    assert!(table.contains("crease pattern: INVALID"), "{table}");
    let r = report("samples/invalid-overlap.toml");
    assert_eq!(
        region_ids(&r),
        vec![("B:3-7".to_string(), "overlap".to_string())]
    );
    assert_eq!(r["cp_valid"], false);
    assert!(r["cp_face_overlaps"].as_u64().unwrap() > 0);
    let v = r["vertices"].as_array().unwrap();
    assert!(v[3]["angle_sum_deg"].as_f64().unwrap() > 360.0);
    assert!(v[7]["angle_sum_deg"].as_f64().unwrap() > 360.0);
}

#[test]
fn stool_is_the_papers_piece() {
    let r = report("samples/stool.toml");
    assert_eq!(r["cp_valid"], true);
    let sheet = &r["size_cp_mm"];
    assert!(
        sheet[0].as_f64().unwrap() <= 500.0 && sheet[1].as_f64().unwrap() <= 500.0,
        "{sheet}"
    );
    let size = &r["size_3d_mm"];
    let within = |x: &Value, target: f64| (x.as_f64().unwrap() - target).abs() <= 0.1 * target;
    assert!(
        within(&size[0], 220.0) && within(&size[1], 220.0),
        "width/depth {size}"
    );
    assert!(within(&size[2], 150.0), "height {size}");
    // A flat seat: P0, P1, P2 at the top, in one plane.
    let v = r["vertices"].as_array().unwrap();
    let top = r["bbox_3d_mm"][1][2].as_f64().unwrap();
    for (i, vertex) in v.iter().take(3).enumerate() {
        assert!(
            (vertex["P"][2].as_f64().unwrap() - top).abs() < 1e-9,
            "P{i} is not on the seat"
        );
    }
    assert_eq!(
        region_ids(&r),
        vec![("R:2-8".to_string(), "blank".to_string())]
    );
    assert_eq!(
        r["regions"][0]["polygon"].as_array().unwrap().len(),
        6,
        "a hexagonal blank space"
    );
}

#[test]
fn segments_list_every_edge_with_kind_and_fold() {
    let run = inspect(
        &path("samples/quad-blank-even.toml"),
        &["--json", "--segments"],
    );
    let r: Value = serde_json::from_str(run.ok()).unwrap();
    let segs = r["segments"].as_array().unwrap();
    assert_eq!(segs.len() as u64, r["mesh"]["edges"].as_u64().unwrap());
    for kind in ["M", "V", "F", "boundary", "blank_edge"] {
        let n = segs.iter().filter(|s| s[4] == kind).count() as u64;
        assert_eq!(n, r["creases"][kind].as_u64().unwrap(), "{kind}");
    }
    for s in segs {
        let fold = s[5].as_f64().unwrap();
        match s[4].as_str().unwrap() {
            "M" => assert!(fold <= -1.0),
            "V" => assert!(fold >= 1.0),
            "F" => assert!(fold.abs() < 1.0),
            _ => assert_eq!(fold, 0.0),
        }
    }
    // Without --segments the list is absent.
    assert!(
        report("samples/quad-blank-even.toml")
            .get("segments")
            .is_none()
    );
}

#[test]
fn reports_are_deterministic() {
    let a = inspect(&path("samples/stool.toml"), &["--json"]);
    let b = inspect(&path("samples/stool.toml"), &["--json"]);
    assert_eq!(a.ok(), b.ok());
}

#[test]
fn flat_threshold_is_configurable() {
    let strict = report("samples/dome.toml");
    let run = inspect(&path("samples/dome.toml"), &["--json", "--flat-deg", "0"]);
    let none: Value = serde_json::from_str(run.ok()).unwrap();
    assert_eq!(none["creases"]["F"], 0);
    let total = |r: &Value| {
        ["M", "V", "F"]
            .iter()
            .map(|k| r["creases"][k].as_u64().unwrap())
            .sum::<u64>()
    };
    assert_eq!(total(&strict), total(&none));
    assert!(
        inspect(&path("samples/dome.toml"), &["--flat-deg", "nan"])
            .user_error()
            .contains("--flat-deg")
    );
}

/// (file in tests/bad, substrings the message must contain).
const BAD: &[(&str, &[&str])] = &[
    ("malformed.toml", &["malformed.toml:6", "toml_syntax"]),
    (
        "profile-absolute.toml",
        &[
            "profile-absolute.toml:10",
            "fabrication.profile",
            "\"/etc/shadow\"",
            "a relative path without `..`",
        ],
    ),
    (
        "profile-dotdot.toml",
        &[
            "profile-dotdot.toml:10",
            "fabrication.profile",
            "without `..`",
        ],
    ),
    (
        "profile-dev-stdin.toml",
        &[
            "profile-dev-stdin.toml:10",
            "fabrication.profile",
            "\"/dev/stdin\"",
        ],
    ),
    (
        "design-name-300-bytes.toml",
        &[
            "design-name-300-bytes.toml:3",
            "longer than 200 bytes in UTF-8",
        ],
    ),
    (
        "design-name-dotdot.toml",
        &["design-name-dotdot.toml:3", "name \"..\" starts with a dot"],
    ),
    (
        "free-angle-1e308.toml",
        &[
            "free-angle-1e308.toml:7",
            "shape.free_angles_deg.3",
            "must be in [-360, 360]",
        ],
    ),
    ("unknown-key.toml", &["unknown-key.toml:6", "radius_mm"]),
    (
        "unknown-table-key.toml",
        &["unknown-table-key.toml:9", "du"],
    ),
    (
        "format-2.toml",
        &["format-2.toml:2", "unsupported_format", "format = 2"],
    ),
    ("format-missing.toml", &["unsupported_format", "format = 1"]),
    (
        "order-2.toml",
        &["order-2.toml:4", "shape.order", "invalid_input"],
    ),
    (
        "phi-0.toml",
        &["phi-0.toml:4", "shape.phi_deg", "invalid_input"],
    ),
    ("phi-180.toml", &["phi-180.toml:4", "shape.phi_deg"]),
    ("phi-nan.toml", &["shape.phi_deg", "finite"]),
    (
        "radius-negative.toml",
        &["radius-negative.toml:5", "rho_2", "positive"],
    ),
    (
        "radius-not-increasing.toml",
        &["radius-not-increasing.toml:6", "rho_3", "rho_1"],
    ),
    ("radius-nan.toml", &["rho_2", "finite"]),
    ("radius-inf.toml", &["rho_3", "finite"]),
    ("one-radius.toml", &["shape.radii_mm", "between 2"]),
    (
        "edit-vertex-1.toml",
        &[
            "edit-vertex-1.toml:8",
            "edit[1].vertex",
            "invalid_edit",
            "P_2..P_4",
        ],
    ),
    (
        "edit-vertex-n-plus-1.toml",
        &["edit-vertex-n-plus-1.toml:8", "invalid_edit", "vertex 5"],
    ),
    (
        "edit-bad-mode.toml",
        &[
            "edit-bad-mode.toml:9",
            "edit[1].mode",
            "invalid_edit",
            "stretch",
            "propagate",
        ],
    ),
    ("radius-huge.toml", &["rho_2", "exceeds"]),
    ("radius-tiny.toml", &["rho_1", "largest radius"]),
    ("branch-length.toml", &["shape.branch", "n - 1 = 2"]),
    ("branch-value.toml", &["shape.branch[1]", "+1 or -1"]),
    (
        "underdetermined.toml",
        &["underdetermined_step", "P3", "free_angles_deg.3"],
    ),
    ("behind-axis.toml", &["behind_axis", "P3"]),
    (
        "propagation-no-solution.toml",
        &[
            "propagation_no_solution",
            "P7",
            "circles_disjoint",
            "edit[1] (vertex 5)",
        ],
    ),
    ("flat-centre-wrong-rho2.toml", &["rho_2", "54.1196"]),
    (
        "wrong-type.toml",
        &["wrong-type.toml:3", ": order:", "string"],
    ),
    ("missing-shape.toml", &["shape"]),
    ("tuck-bad-s.toml", &["tuck[1].s[1]", "invalid_tuck"]),
    ("tuck-bad-region-id.toml", &["tuck[1].region", "Q:2-6"]),
    ("sheet-zero.toml", &["fabrication.sheet_mm[0]"]),
    (
        "tuck-overlap.toml",
        &[
            "tuck-overlap.toml:12",
            "tuck[1] (region B:3-7)",
            "not_a_closed_blank_polygon",
            "overlap",
        ],
    ),
    (
        "tuck-open.toml",
        &["not_a_closed_blank_polygon", "open_blank"],
    ),
    (
        "tuck-crossing.toml",
        &["not_a_closed_blank_polygon", "B:3-end"],
    ),
    ("tuck-no-region.toml", &["invalid_tuck", "no blank region"]),
    (
        "tuck-wrong-region.toml",
        &["invalid_tuck", "R:4-8", "R:2-6 (blank)"],
    ),
    (
        "tuck-no-solution.toml",
        &["trilateration_no_solution", "t1 of region R:2-6", "z^2 = -"],
    ),
    ("tuck-s-zero.toml", &["invalid_tuck", "zero area"]),
    ("tuck-s-count.toml", &["invalid_tuck", "m = 1"]),
    (
        "tuck-search-none.toml",
        &["search_no_solution", "38 entries tried", "mixed 4"],
    ),
    ("tuck-twice.toml", &["tuck[2]", "already tucked by tuck[1]"]),
    ("tuck-bad-root.toml", &["tuck[1].roots[0]", "+1 or -1"]),
    (
        "edit-midpoint-with-du.toml",
        &["edit[1].to", "invalid_edit", "du_mm"],
    ),
    // Hardening corpus (issue 7): sizes, types, non-finite and out-of-range values.
    (
        "radii-empty.toml",
        &["radii-empty.toml:5", "shape.radii_mm", "0 radii"],
    ),
    (
        "phi-negative.toml",
        &["phi-negative.toml:4", "shape.phi_deg", "-30"],
    ),
    ("phi-200.toml", &["phi-200.toml:4", "shape.phi_deg", "200"]),
    (
        "phi-just-above-180.toml",
        &["phi-just-above-180.toml:4", "shape.phi_deg", "180.000001"],
    ),
    (
        "phi-inf.toml",
        &["phi-inf.toml:4", "shape.phi_deg", "not a finite number"],
    ),
    (
        "phi-1e308.toml",
        &["phi-1e308.toml:4", "shape.phi_deg", "phi = 1e308 deg"],
    ),
    ("order-3.toml", &["order-3.toml:5", "behind_axis", "P2"]),
    (
        "order-100000.toml",
        &[
            "order-100000.toml:3",
            "shape.order",
            "100000",
            "between 3 and 360",
        ],
    ),
    (
        "order-negative.toml",
        &["order-negative.toml:3", "shape.order", "-8"],
    ),
    ("order-float.toml", &["order-float.toml:3", "order", "8.5"]),
    (
        "radius-1e308.toml",
        &["radius-1e308.toml:5", "rho_4", "1e308"],
    ),
    (
        "radius-zero.toml",
        &["radius-zero.toml:5", "rho_1", "must be positive"],
    ),
    (
        "radius-string.toml",
        &["radius-string.toml:5", "radii_mm", "string"],
    ),
    (
        "edit-vertex-0.toml",
        &[
            "edit-vertex-0.toml:7",
            "edit[1].vertex",
            "vertex 0 cannot move",
        ],
    ),
    (
        "edit-du-nan.toml",
        &["edit-du-nan.toml:8", "edit[1].du_mm", "NaN"],
    ),
    (
        "tuck-s-above-one.toml",
        &["tuck-s-above-one.toml:8", "tuck[1].s[1]", "1.2"],
    ),
    (
        "tuck-s-negative.toml",
        &["tuck-s-negative.toml:8", "tuck[1].s[0]", "-0.1"],
    ),
    (
        "tuck-root-zero.toml",
        &["tuck-root-zero.toml:9", "tuck[1].roots[0]", "got 0"],
    ),
    (
        "tuck-s-nan.toml",
        &["tuck-s-nan.toml:8", "tuck[1].s[0]", "NaN"],
    ),
    (
        "sheet-10km.toml",
        &["sheet-10km.toml:7", "fabrication.sheet_mm[0]", "10000000"],
    ),
    (
        "sheet-negative.toml",
        &["sheet-negative.toml:7", "fabrication.sheet_mm[0]", "-500"],
    ),
    ("empty-file.toml", &["unsupported_format", "format = 1"]),
    (
        "shape-not-table.toml",
        &["shape-not-table.toml:2", "shape", "integer"],
    ),
    (
        "phi-denormal.toml",
        &[
            "phi-denormal.toml:7:11",
            "shape.phi_deg",
            "phi = 5e-324 deg",
        ],
    ),
    (
        "shape-array-of-tables.toml",
        &[
            "shape-array-of-tables.toml:3:1",
            "`shape` must be one table `[shape]`, not array",
        ],
    ),
    (
        "edit-not-tables.toml",
        &[
            "edit-not-tables.toml:3",
            "`edit` must be tables `[[edit]]`, not integer",
        ],
    ),
    (
        "duplicate-key.toml",
        &["duplicate-key.toml:5", "phi_deg", "duplicate key"],
    ),
    (
        "binary-garbage.toml",
        &["cannot read the design file", "UTF-8"],
    ),
    (
        "design-too-large.toml",
        &[
            "design-too-large.toml:7",
            "design_too_large",
            "N x n = 720000",
        ],
    ),
];

#[test]
fn bad_inputs_exit_2_with_a_message_naming_the_problem() {
    for (file, needles) in BAD {
        let p = path(&format!("tests/bad/{file}"));
        for extra in [&[][..], &["--json"][..]] {
            let run = inspect(&p, extra);
            let err = run.user_error();
            assert!(
                err.contains(file),
                "{file}: message does not name the file:\n{err}"
            );
            for n in *needles {
                assert!(err.contains(n), "{file}: message lacks `{n}`:\n{err}");
            }
        }
    }
}

#[test]
fn every_bad_file_is_in_the_table() {
    // A file added to tests/bad without an entry above would go untested.
    for p in tomls("tests/bad") {
        let name = p.file_name().unwrap().to_str().unwrap();
        assert!(
            BAD.iter().any(|(f, _)| *f == name) || BAD_PROFILES.iter().any(|(f, _, _)| *f == name),
            "tests/bad/{name} has no expectation"
        );
    }
}

#[test]
fn missing_file_and_bad_arguments() {
    let run = inspect(&path("samples/no-such-file.toml"), &[]);
    assert!(run.user_error().contains("no-such-file.toml"));
    let run = tuckplot(["inspect"]);
    assert_eq!(run.code, Some(2));
    let run = tuckplot(["--help"]);
    assert!(run.ok().contains("inspect"));
}

#[test]
fn an_unused_free_angle_is_a_warning() {
    let run = inspect(&path("tests/designs/free-angle-unused.toml"), &["--json"]);
    let r: Value = serde_json::from_str(run.ok()).unwrap();
    assert_eq!(r["warnings"][0]["kind"], "free_angle_unused");
    assert!(
        run.stderr.contains("free_angles_deg.3 is ignored"),
        "{}",
        run.stderr
    );
    assert_eq!(r["cp_valid"], true);
    let table = inspect(&path("tests/designs/free-angle-unused.toml"), &[]);
    assert!(table.ok().contains("warning: free_angle_unused"));
    assert!(
        table.stderr.is_empty(),
        "the table carries its warnings: {}",
        table.stderr
    );
}

#[test]
fn a_freeze_edit_breaks_five_vertices() {
    let r = report("tests/designs/freeze-edit.toml");
    let v = r["vertices"].as_array().unwrap();
    let broken: Vec<u64> = v
        .iter()
        .filter(|x| x["class"] == "gap" || x["class"] == "excess")
        .map(|x| x["index"].as_u64().unwrap())
        .collect();
    assert_eq!(broken, vec![2, 3, 4, 5, 6]);
    // The rest of the strip beyond T6 is a rigid motion of the old CP: the even chain leaves R.
    let kinds: Vec<&str> = r["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["kind"].as_str().unwrap())
        .collect();
    assert!(!kinds.is_empty());
    assert!(kinds.iter().all(|k| *k != "blank"), "{kinds:?}");
}

fn fin(r: &Value) -> &Value {
    &r["fins"][0]
}

#[test]
fn stool_tucks_inside_without_penetration() {
    let r = report("samples/stool.toml");
    let f = fin(&r);
    assert_eq!(f["region"], "R:2-8");
    assert_eq!(f["class"], "tuck");
    assert_eq!(r["outside"], "front");
    assert_eq!(
        f["tip"], "V",
        "front outside: a tuck's tip is a valley (S10)"
    );
    assert_eq!(r["penetration_free"], true);
    assert_eq!(r["surface_ok"], true);
    assert_eq!(
        r["creases"]["blank_edge"], 0,
        "the fins close every blank edge"
    );
    assert!(r["max_interior_defect_deg"].as_f64().unwrap() <= 1e-7);
    assert_eq!(f["T"].as_array().unwrap().len(), 2);
}

#[test]
fn quadrilateral_flap_outside_with_mirror_roots() {
    let r = report("samples/flap-quad.toml");
    let f = fin(&r);
    assert_eq!(f["class"], "flap");
    assert_eq!(
        f["tip"], "M",
        "front outside: a flap's tip is a mountain (S10)"
    );
    assert_eq!(r["penetration_free"], true);
    // m = 1: the other root is the mirror image of T in Pi2, of the same class.
    let alt = &f["alternatives"][0];
    assert_eq!(alt["class"], "flap");
    let t: Vec<f64> = f["T"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let a: Vec<f64> = alt["T"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let theta = std::f64::consts::PI / 8.0;
    let n = [theta.cos(), theta.sin(), 0.0];
    let dot = t[0] * n[0] + t[1] * n[1];
    let mirrored = [t[0] - 2.0 * dot * n[0], t[1] - 2.0 * dot * n[1], t[2]];
    for k in 0..3 {
        assert!((mirrored[k] - a[k]).abs() < 1e-6, "{mirrored:?} vs {a:?}");
    }
}

#[test]
fn hexagonal_tuck_and_on_surface_flap() {
    let r = report("samples/hexagon-tuck.toml");
    assert_eq!(fin(&r)["class"], "tuck");
    assert_eq!(r["outside"], "back");
    assert_eq!(
        fin(&r)["tip"],
        "M",
        "back outside: a tuck's tip is a mountain"
    );
    assert_eq!(fin(&r)["T"].as_array().unwrap().len(), 2);
    assert_eq!(r["penetration_free"], true);
    let r = report("samples/on-surface.toml");
    let f = fin(&r);
    let sides: Vec<&str> = f["seams"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["side"].as_str().unwrap())
        .collect();
    assert_eq!(
        sides,
        vec!["on", "on", "outside"],
        "the faces next to p5 lie in the surface"
    );
    assert_eq!(f["touches_surface"], true);
    assert_eq!(f["class"], "flap");
    assert_eq!(r["outside"], "back");
    assert_eq!(f["tip"], "V", "back outside: a flap's tip is a valley");
    assert_eq!(r["penetration_free"], true);
    assert!(
        r["contacts"]["fin_coplanar"].as_u64().unwrap() > 0,
        "coplanar contacts are reported"
    );
    // The seams p3p5 and p5p7 are folded back (M -180: against the back, the outside); their
    // 24 mirrored creases p3'p5', p5'p7' continue the surface flat (F, 0 deg).
    let creases = &r["creases"];
    assert_eq!(
        [
            &creases["M"],
            &creases["V"],
            &creases["F"],
            &creases["boundary"]
        ],
        [180, 240, 72, 24]
    );
}

#[test]
fn the_mirrored_seam_of_an_on_surface_fin_is_flat() {
    let r = report("tests/designs/on-seam-fin.toml");
    let sides: Vec<&str> = fin(&r)["seams"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["side"].as_str().unwrap())
        .collect();
    assert_eq!(sides, ["on", "on", "outside"]);
    let creases = &r["creases"];
    assert_eq!(
        [&creases["M"], &creases["V"], &creases["F"]],
        [152, 128, 72]
    );
    // The crease p3'p5' of wedge 0 (from (0, 80) to (9.58, 95.86) mm) is flat, p3p5 a valley.
    let run = inspect(
        &path("tests/designs/on-seam-fin.toml"),
        &["--json", "--segments"],
    );
    let segs: Value = serde_json::from_str(run.ok()).unwrap();
    let fold_of = |x: f64, y: f64| {
        segs["segments"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| {
                let [x1, y1, x2, y2] = [0, 1, 2, 3].map(|k| s[k].as_f64().unwrap());
                let near = |a: f64, b: f64, c: f64, d: f64| (a - c).hypot(b - d) < 0.01;
                (near(x1, y1, 0.0, 80.0) && near(x2, y2, x, y))
                    || (near(x2, y2, 0.0, 80.0) && near(x1, y1, x, y))
            })
            .map(|s| (s[4].as_str().unwrap().to_string(), s[5].as_f64().unwrap()))
            .unwrap()
    };
    assert_eq!(fold_of(9.578, 95.857), ("F".to_string(), 0.0));
    assert_eq!(fold_of(-9.578, 95.857), ("V".to_string(), 180.0));
}

/// Unit normal of the triangle `t` (counter-clockwise in the CP).
fn normal(t: [[f64; 3]; 3]) -> [f64; 3] {
    let (u, v) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let n = cross(u, v);
    let len = dot(n, n).sqrt();
    n.map(|x| x / len)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[test]
fn every_fold_angle_in_a_fold_export_is_the_dihedral_of_its_faces() {
    // geometry S10: |fold| is the angle between the two faces' normals in the folded frame, and
    // away from 0 and 180 deg its sign is the side the second face turns to (valley > 0). At 180
    // the faces lie on each other and the sign is the stacking rule's, which this cannot check.
    let out = temp_dir("dihedral");
    let mut designs = tomls("samples");
    designs.push(path("tests/designs/on-seam-fin.toml"));
    for design in designs {
        let stem = design.file_stem().unwrap().to_str().unwrap().to_string();
        let file = out.join(format!("{stem}.fold"));
        tuckplot([
            "export",
            design.to_str().unwrap(),
            "--format",
            "fold",
            "--out",
            file.to_str().unwrap(),
        ])
        .ok();
        let fold: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        let xyz: Vec<[f64; 3]> = fold["file_frames"][0]["vertices_coords"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [0, 1, 2].map(|k| p[k].as_f64().unwrap()))
            .collect();
        let faces: Vec<[usize; 3]> = fold["faces_vertices"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| [0, 1, 2].map(|k| f[k].as_u64().unwrap() as usize))
            .collect();
        let mut faces_of = std::collections::HashMap::<(usize, usize), Vec<usize>>::new();
        for (k, f) in faces.iter().enumerate() {
            for e in 0..3 {
                let (a, b) = (f[e], f[(e + 1) % 3]);
                faces_of.entry((a.min(b), a.max(b))).or_default().push(k);
            }
        }
        let edges = fold["edges_vertices"].as_array().unwrap();
        let mut checked = 0;
        for (k, e) in edges.iter().enumerate() {
            let assignment = fold["edges_assignment"][k].as_str().unwrap();
            let angle = fold["edges_foldAngle"][k].as_f64().unwrap();
            let (a, b) = (
                e[0].as_u64().unwrap() as usize,
                e[1].as_u64().unwrap() as usize,
            );
            let on = &faces_of[&(a.min(b), a.max(b))];
            if assignment == "B" {
                assert_eq!(on.len(), 1, "{stem}: edge {k}");
                continue;
            }
            assert_eq!(on.len(), 2, "{stem}: crease {k}");
            let (f1, f2) = (faces[on[0]], faces[on[1]]);
            let (n1, n2) = (normal(f1.map(|v| xyz[v])), normal(f2.map(|v| xyz[v])));
            let dihedral = dot(cross(n1, n2), cross(n1, n2))
                .sqrt()
                .atan2(dot(n1, n2))
                .to_degrees();
            assert!(
                (angle.abs() - dihedral).abs() < 1e-3,
                "{stem}: crease {k} ({assignment}) is {angle} deg where its faces are {dihedral} deg apart"
            );
            if dihedral > 1e-2 && dihedral < 180.0 - 1e-2 {
                let d = f2.into_iter().find(|v| *v != a && *v != b).unwrap();
                let valley = dot(n1, sub(xyz[d], xyz[a])) > 0.0;
                assert_eq!(angle > 0.0, valley, "{stem}: crease {k} has the wrong sign");
            }
            let kind = if angle.abs() < 1.0 {
                "F"
            } else if angle > 0.0 {
                "V"
            } else {
                "M"
            };
            assert_eq!(assignment, kind, "{stem}: crease {k}");
            checked += 1;
        }
        assert!(checked > 0, "{stem}");
    }
}

#[test]
fn search_rescues_a_design_whose_s_has_no_solution() {
    let run = inspect(&path("samples/search-rescue.toml"), &["--json"]);
    let r: Value = serde_json::from_str(run.ok()).unwrap();
    assert_eq!(r["penetration_free"], true);
    assert_eq!(fin(&r)["search"]["tried"], 38);
    assert_eq!(r["warnings"][0]["kind"], "tuck_replaced_by_search");
    assert!(run.stderr.contains("trilateration_no_solution"));
    // Without search the same s is an error.
    let text = std::fs::read_to_string(path("samples/search-rescue.toml")).unwrap();
    let dir = std::env::temp_dir().join(format!("tuckplot-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let no_search = dir.join("no-search.toml");
    std::fs::write(&no_search, text.replace("search = true", "search = false")).unwrap();
    let err = inspect(&no_search, &[]).user_error().to_string();
    assert!(err.contains("trilateration_no_solution"), "{err}");
    // The search table.
    let table = inspect(&path("samples/search-rescue.toml"), &["--search", "R:2-6"]);
    let t = table.ok();
    assert!(t.contains("38 entries"), "{t}");
    assert!(
        t.lines().any(|l| l.starts_with(" *") && l.contains("flap")),
        "{t}"
    );
    assert!(
        inspect(&path("samples/dome.toml"), &["--search", "R:2-6"])
            .user_error()
            .contains("invalid_tuck")
    );
}

#[test]
fn obj_preview_has_groups_and_is_written_whole() {
    let dir = std::env::temp_dir().join(format!("tuckplot-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("stool.obj");
    inspect(
        &path("samples/stool.toml"),
        &["--obj", out.to_str().unwrap()],
    )
    .ok();
    let text = std::fs::read_to_string(&out).unwrap();
    for group in ["g surface", "g fin1", "g mountain", "g valley"] {
        assert!(text.lines().any(|l| l == group), "missing {group}");
    }
    let r = report("samples/stool.toml");
    let v = text.lines().filter(|l| l.starts_with("v ")).count() as u64;
    let f = text.lines().filter(|l| l.starts_with("f ")).count() as u64;
    assert_eq!(v, r["mesh"]["vertices"].as_u64().unwrap());
    assert_eq!(f, r["mesh"]["faces"].as_u64().unwrap());
    // Same input, same bytes; no temporary file left behind.
    inspect(
        &path("samples/stool.toml"),
        &["--obj", out.to_str().unwrap()],
    )
    .ok();
    assert_eq!(std::fs::read_to_string(&out).unwrap(), text);
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    // A failing build writes nothing.
    let bad = dir.join("bad.obj");
    inspect(
        &path("tests/bad/tuck-no-solution.toml"),
        &["--obj", bad.to_str().unwrap()],
    )
    .user_error();
    assert!(!bad.exists());
}

#[test]
fn a_barely_open_blank_space_warns_of_thin_fin_faces() {
    let r = report("tests/designs/thin-fin.toml");
    let kinds: Vec<&str> = r["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, vec!["thin_fin_face"]);
    // The samples' fins are not thin.
    for s in [
        "samples/stool.toml",
        "samples/flap-quad.toml",
        "samples/hexagon-tuck.toml",
    ] {
        assert!(report(s)["warnings"].as_array().unwrap().is_empty(), "{s}");
    }
}

/// The manifest of a plot folder.
fn manifest_of(dir: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("tuckplot-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn every_tucked_sample_plots_with_a_manifest() {
    for sample in [
        "stool",
        "flap-quad",
        "hexagon-tuck",
        "on-surface",
        "search-rescue",
        "dome",
    ] {
        let out = temp_dir(&format!("plot-{sample}"));
        let run = tuckplot([
            "plot",
            &format!("samples/{sample}.toml"),
            "--out",
            out.to_str().unwrap(),
        ]);
        let text = run.ok().to_string();
        assert!(
            text.contains("strokes") && text.contains("manifest.json"),
            "{text}"
        );
        let manifest = manifest_of(&out);
        let files = manifest["files"].as_array().unwrap();
        assert_eq!(
            files.len(),
            13,
            "{sample}: front, back and cut in DXF, HPGL, PDF, SVG + interchange DXF"
        );
        for f in files {
            let name = f["file"].as_str().unwrap();
            let bytes = std::fs::metadata(out.join(name)).unwrap().len();
            assert_eq!(bytes, f["bytes"].as_u64().unwrap(), "{name}");
        }
        let steps: Vec<&str> = manifest["run_order"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["step"].as_str().unwrap())
            .collect();
        assert_eq!(steps, ["front", "back", "cut"], "{sample}");
        assert_run_order(&out, &manifest, sample);
        let entry = |file: String| {
            files
                .iter()
                .find(|f| f["file"] == file.as_str())
                .unwrap()
                .clone()
        };
        let front = entry(format!("{sample}-front.hpgl"));
        // Every HPGL job's figures are its file's: one pen-down run a stroke, the drawn and the
        // pen-up lengths (to the plotter's 0.025 mm steps), the drawn length with the device's
        // 1 mm overcut on every closed cut (the cut tool, pen 2, cuts only closed paths: the
        // outline and the pin holes).
        for side in ["front", "back", "cut"] {
            let name = format!("{sample}-{side}.hpgl");
            let e = entry(name.clone());
            let text = std::fs::read_to_string(out.join(&name)).unwrap();
            let (down, up, runs) = hpgl_lengths(&text);
            let closed_cuts = hpgl_tool_runs(&text)
                .iter()
                .filter(|(t, _)| *t == 2)
                .count();
            let drawn = ["scored_mm", "cut_mm", "marked_mm"]
                .iter()
                .map(|k| e[*k].as_f64().unwrap())
                .sum::<f64>()
                + closed_cuts as f64;
            assert_eq!(runs as u64, e["strokes"].as_u64().unwrap(), "{name}");
            let steps = 0.04 * text.matches(',').count() as f64 / 2.0;
            assert!(
                (down - drawn).abs() < steps,
                "{name}: {down} mm drawn in the file, {drawn} by the manifest"
            );
            // A closed cut ends 1 mm past its start: its next leg is at most 1 mm longer or
            // shorter.
            let travel = e["travel_mm"].as_f64().unwrap();
            assert!(
                (up - travel).abs() < steps + closed_cuts as f64,
                "{name}: {up} mm pen-up in the file, {travel} by the manifest"
            );
        }
        // The cut job cuts the paper outline, every pass (no tabs in the samples' profile):
        // its length from the crease pattern's boundary edges.
        let design = path(&format!("samples/{sample}.toml"));
        let report: Value =
            serde_json::from_str(inspect(&design, &["--json", "--segments"]).ok()).unwrap();
        let outline: f64 = report["segments"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|s| s[4] == "boundary")
            .map(|s| {
                (s[2].as_f64().unwrap() - s[0].as_f64().unwrap())
                    .hypot(s[3].as_f64().unwrap() - s[1].as_f64().unwrap())
            })
            .sum();
        let cut_passes = 2.0;
        let cut_mm = entry(format!("{sample}-cut.hpgl"))["cut_mm"]
            .as_f64()
            .unwrap();
        assert!(
            (cut_mm - cut_passes * outline).abs() < 0.01 * outline,
            "{sample}: the cut job cuts {cut_mm} mm of a {outline} mm outline"
        );
        // The scores and the cut are apart: the front cuts only its four pin holes.
        let pins = 4.0 * std::f64::consts::TAU * 1.5 * (std::f64::consts::PI / 24.0).sin()
            / (std::f64::consts::PI / 24.0);
        let front_cut = front["cut_mm"].as_f64().unwrap();
        assert!(
            (front_cut - pins * 2.0).abs() < 0.01,
            "{sample}: front cut {front_cut}"
        );
        let cut = entry(format!("{sample}-cut.hpgl"));
        assert_eq!(cut["scored_mm"].as_f64().unwrap(), 0.0);
        assert!(cut["cut_mm"].as_f64().unwrap() > 100.0);
        // The time estimate counts the lifts (0.15 s each in the shipped device profiles).
        let lifts = front["tool_lifts"].as_f64().unwrap();
        assert!(front["estimated_s"].as_f64().unwrap() > 0.15 * lifts);
    }
}

/// Pen-down and pen-up lengths (mm, at 40 units a mm) of an HPGL file and its pen-down runs.
fn hpgl_lengths(text: &str) -> (f64, f64, usize) {
    let runs = hpgl_runs(text);
    let mm = |a: (i64, i64), b: (i64, i64)| ((b.0 - a.0) as f64).hypot((b.1 - a.1) as f64) / 40.0;
    let down = runs
        .iter()
        .flat_map(|r| r.windows(2).map(|w| mm(w[0], w[1])))
        .sum();
    // Pen up: from the origin to each run's start, from each run's end to the next, and to
    // the last PU position (the park).
    let mut up = 0.0;
    let mut at = (0, 0);
    for r in &runs {
        up += mm(at, r[0]);
        at = *r.last().unwrap();
    }
    let park = text
        .rsplit(';')
        .filter_map(|c| c.trim().strip_prefix("PU"))
        .find(|c| c.contains(','))
        .map(|c| {
            let v: Vec<i64> = c.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .unwrap_or((0, 0));
    up += mm(at, park);
    (down, up, runs.len())
}

/// Pen-down runs of an HPGL file (plotter units), each as its points.
fn hpgl_runs(text: &str) -> Vec<Vec<(i64, i64)>> {
    hpgl_tool_runs(text)
        .into_iter()
        .map(|(_, run)| run)
        .collect()
}

/// Pen-down runs of an HPGL file with the tool (`SP`) that runs them.
fn hpgl_tool_runs(text: &str) -> Vec<(u32, Vec<(i64, i64)>)> {
    let mut runs = Vec::new();
    let mut at = (0, 0);
    let mut tool = 0;
    for command in text.split(';') {
        let command = command.trim();
        if let Some(pen) = command.strip_prefix("SP") {
            tool = pen.parse().unwrap();
            continue;
        }
        let nums = |s: &str| -> Vec<i64> {
            s.split(',')
                .filter(|v| !v.is_empty())
                .map(|v| v.parse().unwrap())
                .collect()
        };
        if let Some(rest) = command.strip_prefix("PU") {
            let n = nums(rest);
            if n.len() >= 2 {
                at = (n[n.len() - 2], n[n.len() - 1]);
            }
        } else if let Some(rest) = command.strip_prefix("PD") {
            let n = nums(rest);
            let mut run = vec![at];
            run.extend(n.chunks(2).map(|c| (c[0], c[1])));
            at = *run.last().unwrap();
            runs.push((tool, run));
        }
    }
    runs
}

/// On every sheet (tile) the through-cuts that free the part (cut-tool runs longer than 20 mm
/// at 40 units/mm, that is not the 3 mm pin holes) come only after its last valley score, in the
/// files of the run order (HPGL and cutter SVG).
fn assert_run_order(out: &std::path::Path, manifest: &Value, sample: &str) {
    let files = manifest["files"].as_array().unwrap();
    let mut last_valley = std::collections::BTreeMap::new();
    let mut first_cut = std::collections::BTreeMap::new();
    for (k, r) in manifest["run_order"].as_array().unwrap().iter().enumerate() {
        let job = r["job"].as_str().unwrap();
        let svg_name = format!("{job}.svg");
        let tile = files
            .iter()
            .find(|f| f["file"] == svg_name.as_str())
            .unwrap()["tile"]
            .to_string();
        let svg = std::fs::read_to_string(out.join(&svg_name)).unwrap();
        if svg.contains("id=\"SCORE_VALLEY\"") {
            last_valley.insert(tile.clone(), k);
        }
        let svg_cut = svg.contains("id=\"CUT\"");
        let hpgl = std::fs::read_to_string(out.join(format!("{job}.hpgl"))).unwrap();
        // The cut tool (SP2 in the shipped profiles) on more than the pin holes' 9.4 mm.
        let hpgl_cut = hpgl_tool_runs(&hpgl).iter().any(|(tool, run)| {
            let length: f64 = run
                .windows(2)
                .map(|w| ((w[1].0 - w[0].0) as f64).hypot((w[1].1 - w[0].1) as f64))
                .sum();
            *tool == 2 && length > 20.0 * 40.0
        });
        assert_eq!(
            svg_cut, hpgl_cut,
            "{sample}: {job}: SVG and HPGL agree on the cut"
        );
        // Each tool in one run: once a job leaves a tool it does not come back to it.
        let mut tools: Vec<u32> = hpgl_tool_runs(&hpgl).into_iter().map(|(t, _)| t).collect();
        tools.dedup();
        let mut seen = tools.clone();
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(tools.len(), seen.len(), "{sample}: {job}: tools {tools:?}");
        if svg_cut {
            first_cut.entry(tile).or_insert(k);
        }
    }
    assert!(
        !first_cut.is_empty(),
        "{sample}: nothing cuts the part free"
    );
    for (tile, c) in &first_cut {
        if let Some(v) = last_valley.get(tile) {
            assert!(
                c > v,
                "{sample} {tile}: cut free (job {c}) before the last valley score (job {v})"
            );
        }
    }
}

#[test]
fn sheet_sizes_in_mm_inches_and_paper_names() {
    for (arg, mm) in [
        ("500x500", [500.0, 500.0]),
        ("480x480mm", [480.0, 480.0]),
        ("12x12in", [304.8, 304.8]),
        ("12x24in", [304.8, 609.6]),
        ("a2", [420.0, 594.0]),
    ] {
        let out = temp_dir(&format!("sheet-{arg}"));
        tuckplot([
            "plot",
            "samples/dome.toml",
            "--sheet",
            arg,
            "--format",
            "svg",
            "--out",
            out.to_str().unwrap(),
        ])
        .ok();
        let manifest = manifest_of(&out);
        assert_eq!(manifest["sheet_mm"], serde_json::json!(mm), "{arg}");
        let first = manifest["files"][0]["file"].as_str().unwrap();
        let svg = std::fs::read_to_string(out.join(first)).unwrap();
        assert!(
            svg.contains(&format!("width=\"{}mm\" height=\"{}mm\"", mm[0], mm[1])),
            "{arg}"
        );
    }
    for bad in ["12x12ft", "a5", "0x10in"] {
        assert!(
            tuckplot(["plot", "samples/dome.toml", "--sheet", bad])
                .user_error()
                .contains(&format!("--sheet {bad}")),
            "{bad}"
        );
    }
}

#[test]
fn the_tiled_stool_and_the_testcut_run_in_order() {
    let tiled = temp_dir("order-tiled");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--sheet",
        "300x300",
        "--out",
        tiled.to_str().unwrap(),
    ])
    .ok();
    let manifest = manifest_of(&tiled);
    assert_run_order(&tiled, &manifest, "stool tiled");
    let testcut = temp_dir("order-testcut");
    tuckplot([
        "testcut",
        "--format",
        "dxf,hpgl,pdf,svg",
        "--out",
        testcut.to_str().unwrap(),
    ])
    .ok();
    let manifest = manifest_of(&testcut);
    let steps: Vec<&str> = manifest["run_order"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["step"].as_str().unwrap())
        .collect();
    assert_eq!(steps, ["front", "back", "cut"]);
    assert_run_order(&testcut, &manifest, "testcut");
}

#[test]
fn the_stools_outline_is_one_closed_path_per_pass_with_an_overcut() {
    let out = temp_dir("outline");
    let run = tuckplot(["plot", "samples/stool.toml", "--out", out.to_str().unwrap()]);
    run.ok();
    // The stool fills its sheet: no corner for the reference square, and the run says so.
    assert!(
        run.stderr
            .contains("note: stool-front: no corner of the sheet is free"),
        "{}",
        run.stderr
    );
    let hpgl = std::fs::read_to_string(out.join("stool-cut.hpgl")).unwrap();
    let runs = hpgl_runs(&hpgl);
    assert_eq!(runs.len(), 2, "two passes, each one pen-down run");
    for run in &runs {
        let n = run.len();
        // Round once (back to the start), then 1 mm (40 units) on along the first edge.
        assert_eq!(run[n - 2], run[0]);
        let over = ((run[n - 1].0 - run[0].0) as f64).hypot((run[n - 1].1 - run[0].1) as f64);
        assert!((over - 40.0).abs() <= 1.0, "overcut {over} units");
        // The start is not a corner: the path goes straight on through it.
        let (a, b, c) = (run[n - 3], run[0], run[1]);
        let cross = (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0);
        assert!(
            cross.abs() <= 2 * 40 * 40,
            "the start is a corner ({cross})"
        );
    }
    let svg = std::fs::read_to_string(out.join("stool-cut.svg")).unwrap();
    assert!(svg.contains("width=\"500mm\" height=\"500mm\" viewBox=\"0 0 500 500\""));
    // The outline, and the sheet's frame (not cut) after it.
    assert_eq!(svg.matches("<path ").count(), 2);
    assert!(svg.contains("<g id=\"SHEET_FRAME\""));
    assert!(svg.contains(" Z\"/>"), "the outline is Z-closed");
    let dxf = std::fs::read_to_string(out.join("stool-cut.dxf")).unwrap();
    assert_eq!(
        dxf.matches("\nLWPOLYLINE\r\n").count() + dxf.matches("\nLWPOLYLINE\n").count(),
        1,
        "one outline entity"
    );
}

#[test]
fn a_format_asked_twice_is_written_once() {
    let out = temp_dir("dup-format");
    tuckplot([
        "plot",
        "samples/dome.toml",
        "--format",
        "hpgl,dxf,hpgl",
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    let manifest = manifest_of(&out);
    let files: Vec<&str> = manifest["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["file"].as_str().unwrap())
        .collect();
    let unique: std::collections::BTreeSet<&&str> = files.iter().collect();
    assert_eq!(unique.len(), files.len(), "{files:?}");
    assert_eq!(
        files.len(),
        3 * 2 + 1,
        "front, back, cut in HPGL and DXF + interchange"
    );
}

#[test]
fn names_are_escaped_in_xml_and_a_bad_obj_path_is_a_user_error() {
    let dir = temp_dir("xml-name");
    let design = dir.join("rd.toml");
    let text = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    std::fs::write(
        &design,
        text.replace("name = \"dome\"", "name = \"R&D <dome>\""),
    )
    .unwrap();
    let svg = dir.join("rd.svg");
    tuckplot([
        "export",
        design.to_str().unwrap(),
        "--format",
        "svg",
        "--out",
        svg.to_str().unwrap(),
    ])
    .ok();
    let svg = std::fs::read_to_string(svg).unwrap();
    assert!(
        svg.contains("<title>R&amp;D &lt;dome&gt; crease pattern</title>"),
        "{svg}"
    );
    let run = tuckplot([
        "inspect",
        "samples/dome.toml",
        "--obj",
        "/nonexistent/x.obj",
    ]);
    assert!(run.user_error().contains("/nonexistent/x.obj"));
}

#[test]
fn a_file_stem_becomes_a_safe_name() {
    // Designs without `name` take their file's stem: `...toml` (stem "..") and a stem with a
    // newline must neither leave the output folder nor inject lines into the OBJ.
    let dir = temp_dir("stems");
    let text = std::fs::read_to_string(path("samples/dome.toml"))
        .unwrap()
        .replace("name = \"dome\"\n", "");
    for stem in ["..", "a\nv 1 2 3"] {
        let design = dir.join(format!("{stem}.toml"));
        std::fs::write(&design, &text).unwrap();
        let obj = dir.join("out.obj");
        let run = inspect(&design, &["--json", "--obj", obj.to_str().unwrap()]);
        let r: Value = serde_json::from_str(run.ok()).unwrap();
        let name = r["name"].as_str().unwrap();
        assert!(
            !name.starts_with('.') && !name.contains('\n'),
            "{stem:?} -> {name:?}"
        );
        let obj = std::fs::read_to_string(&obj).unwrap();
        assert!(
            !obj.lines().any(|l| l == "v 1 2 3"),
            "{stem:?}: injected OBJ line"
        );
    }
}

#[test]
fn margins_hold_the_marks_sheets_are_budgeted_and_inputs_are_never_outputs() {
    let out = temp_dir("margins");
    let o = out.to_str().unwrap();
    // The glyph (8 mm) is centred half a margin in: 5 mm put it off the sheet.
    let err = tuckplot(["plot", "samples/dome.toml", "--margin-mm", "5", "--out", o])
        .user_error()
        .to_string();
    assert!(err.contains("--margin-mm 5: at least 8 mm"), "{err}");
    tuckplot(["plot", "samples/dome.toml", "--margin-mm", "8", "--out", o]).ok();
    for f in manifest_of(&out)["files"].as_array().unwrap() {
        let name = f["file"].as_str().unwrap();
        if name.ends_with(".hpgl") {
            let text = std::fs::read_to_string(out.join(name)).unwrap();
            for run in hpgl_runs(&text) {
                assert!(
                    run.iter()
                        .all(|&(x, y)| (0..=20_000).contains(&x) && (0..=20_000).contains(&y)),
                    "{name}: off the 500 mm sheet"
                );
            }
        }
    }
    // A margin that leaves 20 mm of a sheet would need 8 281 sheets: refused before the work.
    let err = tuckplot([
        "plot",
        "samples/stool.toml",
        "--margin-mm",
        "240",
        "--out",
        o,
    ])
    .user_error()
    .to_string();
    assert!(
        err.contains("too_many_sheets") && err.contains("limit of 100"),
        "{err}"
    );
    // An output that is the input is refused, and the design stays as it was.
    let design = out.join("d.toml");
    std::fs::copy(path("samples/dome.toml"), &design).unwrap();
    let before = std::fs::read(&design).unwrap();
    let d = design.to_str().unwrap();
    for args in [
        vec!["export", d, "--format", "svg", "--out", d],
        vec!["guide", d, "--out", d],
        vec!["inspect", d, "--obj", d],
    ] {
        let err = tuckplot(&args).user_error().to_string();
        assert!(err.contains("that is an input file"), "{args:?}: {err}");
        assert_eq!(std::fs::read(&design).unwrap(), before, "{args:?}");
    }
}

#[test]
fn micro_tabs_keep_the_part_in_the_sheet() {
    let cut_mm = |dir: &std::path::Path| {
        let manifest = manifest_of(dir);
        manifest["files"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["file"] == "stool-cut.hpgl")
            .unwrap()["cut_mm"]
            .as_f64()
            .unwrap()
    };
    let (whole, tabbed) = (temp_dir("tabs-0"), temp_dir("tabs-6"));
    for (dir, tabs) in [(&whole, "0"), (&tabbed, "6")] {
        tuckplot([
            "plot",
            "samples/stool.toml",
            "--format",
            "hpgl",
            "--tabs",
            tabs,
            "--out",
            dir.to_str().unwrap(),
        ])
        .ok();
    }
    let runs = hpgl_runs(&std::fs::read_to_string(tabbed.join("stool-cut.hpgl")).unwrap());
    assert_eq!(runs.len(), 12, "six runs between six tabs, two passes");
    // Six 0.8 mm tabs (the profile's width), two passes.
    let less = cut_mm(&whole) - cut_mm(&tabbed);
    assert!((less - 6.0 * 0.8 * 2.0).abs() < 1e-6, "{less}");
}

#[test]
fn forces_are_what_the_profile_says_or_the_plot_is_refused() {
    let out = temp_dir("forces");
    let o = out.to_str().unwrap();
    let err = tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        "graphtec-style",
        "--out",
        o,
    ])
    .user_error()
    .to_string();
    assert!(
        err.contains("cut force of 350 g") && err.contains("217 g"),
        "{err}"
    );
    assert!(!out.join("manifest.json").exists(), "nothing written");
    let run = tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        "graphtec-style",
        "--clamp-forces",
        "--out",
        o,
    ]);
    run.ok();
    assert!(
        run.stderr.contains("warning: the cut force of 350 g"),
        "{}",
        run.stderr
    );
    let manifest = manifest_of(&out);
    let cut = manifest["files"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["file"] == "stool-cut.hpgl")
        .unwrap();
    assert_eq!(cut["forces"][0]["sent"], "FS31");
    // A device that takes no force command gets one file per force setting, in run order.
    let roland = temp_dir("roland");
    let text = tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        "roland-style",
        "--format",
        "hpgl",
        "--out",
        roland.to_str().unwrap(),
    ])
    .ok()
    .to_string();
    let mut names: Vec<String> = std::fs::read_dir(&roland)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "manifest.json",
            "stool-back-1-80g.hpgl",
            "stool-back-2-200g.hpgl",
            "stool-cut.hpgl",
            "stool-front-1-350g.hpgl",
            "stool-front-2-80g.hpgl",
            "stool-front-3-180g.hpgl",
        ]
    );
    assert!(
        text.contains("set 180 g on the panel, then send stool-front-3-180g.hpgl"),
        "{text}"
    );
    assert!(
        !std::fs::read_to_string(roland.join("stool-front-3-180g.hpgl"))
            .unwrap()
            .contains("FS")
    );
}

#[test]
fn plot_is_deterministic() {
    let (a, b) = (temp_dir("det-a"), temp_dir("det-b"));
    for d in [&a, &b] {
        tuckplot(["plot", "samples/stool.toml", "--out", d.to_str().unwrap()]).ok();
    }
    for e in std::fs::read_dir(&a).unwrap() {
        let name = e.unwrap().file_name();
        assert_eq!(
            std::fs::read(a.join(&name)).unwrap(),
            std::fs::read(b.join(&name)).unwrap(),
            "{name:?}"
        );
    }
}

#[test]
fn plot_options_change_the_output() {
    let out = temp_dir("opts");
    let o = out.to_str().unwrap();
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--out",
        o,
        "--format",
        "hpgl",
        "--device",
        "graphtec-style",
        "--profile",
        "cardstock-300gsm",
    ])
    .ok();
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert!(
        names
            .iter()
            .all(|n| n.ends_with(".hpgl") || n == "manifest.json"),
        "{names:?}"
    );
    let hpgl = std::fs::read_to_string(out.join("stool-front.hpgl")).unwrap();
    assert!(
        hpgl.contains("FS6;"),
        "cardstock mountain 40 g / 7 g per level = level 6: {}",
        &hpgl[..80]
    );
    // A sheet too small for the pattern tiles it.
    let tiled = temp_dir("tiled");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--out",
        tiled.to_str().unwrap(),
        "--sheet",
        "300x300",
    ])
    .ok();
    let manifest = manifest_of(&tiled);
    assert_eq!(manifest["tiles"], serde_json::json!([2, 2]));
    assert!(tiled.join("stool-front-A1.hpgl").exists() && tiled.join("stool-back-B2.pdf").exists());
}

/// (file in tests/bad, which option it is given to, substrings of the message).
const BAD_PROFILES: &[(&str, &str, &[&str])] = &[
    (
        "profile-negative-force.toml",
        "--profile",
        &["profile-negative-force.toml:10:1", "mountain.force_g = -20"],
    ),
    (
        "profile-zero-speed.toml",
        "--profile",
        &[
            "profile-zero-speed.toml:",
            "mountain.speed_mm_s = 0 must be in [1, 2000]",
        ],
    ),
    (
        "radii-collapsed.toml",
        "",
        &[
            "radii-collapsed.toml",
            "collapsed_geometry",
            "shorter than the resolution of generic-hpgl (0.025 mm)",
        ],
    ),
    (
        "too-many-segments.toml",
        "",
        &[
            "too-many-segments.toml",
            "too_many_segments",
            "31680 segments",
            "limit of 20000",
        ],
    ),
    (
        "no-seam-placement.toml",
        "",
        &[
            "no-seam-placement.toml",
            "no_seam_placement",
            "pieces C1 and C2 10 mm of glue lap",
            "(the most: 0.0 mm)",
        ],
    ),
    (
        "too-many-dashes.toml",
        "--profile",
        &[
            "samples/stool.toml",
            "too_many_strokes",
            "88673 strokes",
            "1 sheet(s)",
            "limit of 20000",
        ],
    ),
    (
        "profile-unknown-key.toml",
        "--profile",
        &["profile-unknown-key.toml:10", "pressure"],
    ),
    (
        "device-small-range.toml",
        "--device",
        &[
            "sheet_outside_device",
            "a sheet of 500 x 500 mm does not fit device small (300 x 300 mm)",
        ],
    ),
    (
        "profile-nan-force.toml",
        "--profile",
        &["mountain.force_g = NaN"],
    ),
    (
        "profile-zero-thickness.toml",
        "--profile",
        &["thickness_mm = 0"],
    ),
    (
        "profile-bad-enum.toml",
        "--profile",
        &["profile-bad-enum.toml:5", "both"],
    ),
    (
        "profile-truncated.toml",
        "--profile",
        &["profile-truncated.toml:8", "missing field `tool`"],
    ),
    (
        "device-zero-units.toml",
        "--device",
        &["device-zero-units.toml:4:1", "units_per_mm = 0"],
    ),
    (
        "device-units-collapse.toml",
        "--device",
        &[
            "device-units-collapse.toml:4:1",
            "units_per_mm = 1e-9 must be in [1, 1000]",
        ],
    ),
    (
        "profile-name-escape.toml",
        "--profile",
        &["name \"/../../x\" holds a control character or a path separator"],
    ),
    (
        "profile-force-below-1g.toml",
        "--profile",
        &["mountain force of 0.3 g is below what device generic-hpgl can send"],
    ),
    (
        "device-park-off.toml",
        "--device",
        &[
            "device-park-off.toml:16:1",
            "park_mm = [900, 10] lies outside the device range 610 x 2000 mm",
        ],
    ),
    (
        "device-max-level-0.toml",
        "--device",
        &[
            "device-max-level-0.toml:9:1",
            "max_force_level must be at least 1",
        ],
    ),
    (
        "device-negative-travel.toml",
        "--device",
        &[
            "device-negative-travel.toml:11:1",
            "travel_speed_mm_s = -300 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "device-denormal-travel.toml",
        "--device",
        &[
            "device-denormal-travel.toml:11:1",
            "travel_speed_mm_s = 5e-324 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "profile-denormal-speed.toml",
        "--profile",
        &[
            "profile-denormal-speed.toml:11:1",
            "mountain.speed_mm_s = 5e-324 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "profile-slow-speed.toml",
        "--profile",
        &[
            "speed_out_of_range",
            "the mountain speed of 5 mm/s is below what device generic-hpgl can send (VS1 = 10 mm/s",
        ],
    ),
    (
        "profile-builtin-name.toml",
        "--profile",
        &[
            "profile-builtin-name.toml:3:1",
            "name \"polypropylene-0.75mm\" is a built-in profile's",
        ],
    ),
    // Not a profile: a design that builds (inspect exits 0) but must not be plotted.
    (
        "tuck-penetrating.toml",
        "",
        &["penetrating_fin", "region R:2-6 is mixed", "1 crossing"],
    ),
];

#[test]
fn plot_errors_exit_2_and_write_nothing() {
    for (file, option, needles) in BAD_PROFILES {
        let out = temp_dir("bad-profile");
        let p = format!("tests/bad/{file}");
        let run = if option.is_empty() {
            tuckplot(["plot", &p, "--out", out.to_str().unwrap()])
        } else {
            tuckplot([
                "plot",
                "samples/stool.toml",
                option,
                &p,
                "--out",
                out.to_str().unwrap(),
            ])
        };
        let err = run.user_error();
        for n in *needles {
            assert!(err.contains(n), "{file}: lacks `{n}`: {err}");
        }
        assert_eq!(
            std::fs::read_dir(&out).unwrap().count(),
            0,
            "{file}: files were written"
        );
    }
    let out = temp_dir("bad-misc");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "plot",
                "samples/stool.toml",
                "--profile",
                "balsa",
                "--out",
                o,
            ],
            "unknown profile `balsa`",
        ),
        (
            &[
                "plot",
                "samples/stool.toml",
                "--device",
                "plotter9000",
                "--out",
                o,
            ],
            "unknown device `plotter9000`",
        ),
        (
            &["plot", "samples/stool.toml", "--sheet", "20x20", "--out", o],
            "too small",
        ),
        (
            &["plot", "samples/stool.toml", "--sheet", "0x500", "--out", o],
            "--sheet 0x500",
        ),
        (
            &["plot", "samples/quad-blank-even.toml", "--out", o],
            "untucked_blank",
        ),
        (
            &["plot", "samples/invalid-overlap.toml", "--out", o],
            "invalid_crease_pattern",
        ),
    ];
    for (args, needle) in cases {
        let run = tuckplot(*args);
        assert!(
            run.user_error().contains(needle),
            "{args:?}: {}",
            run.stderr
        );
    }
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
    // An output folder that cannot be created (a file is in the way).
    let blocker = out.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let target = blocker.join("sub");
    let run = tuckplot([
        "plot",
        "samples/stool.toml",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(run.user_error().contains("cannot create the output folder"));
}

#[test]
fn profiles_list_show_and_testcut() {
    let list = tuckplot(["profiles"]);
    let text = list.ok();
    for n in [
        "paper-160gsm",
        "cardstock-300gsm",
        "polypropylene-0.5mm",
        "polypropylene-0.75mm",
        "generic-hpgl",
        "graphtec-style",
        "roland-style",
    ] {
        assert!(text.contains(n), "{n}");
    }
    let show = tuckplot(["profiles", "show", "polypropylene-0.75mm"]);
    assert!(show.ok().contains("thickness_mm = 0.75"));
    let show = tuckplot(["profiles", "show", "roland-style"]);
    assert!(show.ok().contains("force_command = false"));
    assert!(
        tuckplot(["profiles", "show", "nope"])
            .user_error()
            .contains("unknown")
    );
    let out = temp_dir("testcut");
    tuckplot([
        "testcut",
        "--profile",
        "paper-160gsm",
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    let front =
        std::fs::read_to_string(out.join("testcut-paper-160gsm-generic-hpgl-front.hpgl")).unwrap();
    assert!(front.starts_with("IN;") && front.trim_end().ends_with("PU;SP0;PU0,0;"));
    // A ladder per kind: the mountain rungs at 70 % .. 130 % of the profile's 20 g, each with
    // its own force command, in the manifest too.
    for fs in ["FS14;", "FS17;", "FS20;", "FS23;", "FS26;"] {
        assert!(front.contains(fs), "{fs} in\n{front}");
    }
    let back =
        std::fs::read_to_string(out.join("testcut-paper-160gsm-generic-hpgl-back.hpgl")).unwrap();
    for fs in ["FS18;", "FS21;", "FS25;", "FS29;", "FS33;"] {
        assert!(back.contains(fs), "{fs} (valley 25 g ladder)");
    }
    let manifest = manifest_of(&out);
    let forces: Vec<f64> = manifest["files"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["file"] == "testcut-paper-160gsm-generic-hpgl-front.hpgl")
        .unwrap()["forces"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["layer"] == "mountain")
        .map(|f| f["force_g"].as_f64().unwrap())
        .collect();
    assert_eq!(
        forces,
        [20.0, 14.0, 17.0, 20.0, 23.0, 26.0],
        "the 180 deg crease, then the ladder"
    );
    // Per device: the default folder and the names carry the device.
    let graphtec = temp_dir("testcut-graphtec");
    tuckplot([
        "testcut",
        "--profile",
        "paper-160gsm",
        "--device",
        "graphtec-style",
        "--out",
        graphtec.to_str().unwrap(),
    ])
    .ok();
    assert!(
        graphtec
            .join("testcut-paper-160gsm-graphtec-style-front.hpgl")
            .exists()
    );
}

#[test]
fn every_sample_exports_and_has_a_guide() {
    for sample in tomls("samples") {
        let stem = sample.file_stem().unwrap().to_str().unwrap().to_string();
        let out = temp_dir(&format!("export-{stem}"));
        for format in ["fold", "svg", "cp", "obj", "stl"] {
            let file = out.join(format!("{stem}.{format}"));
            tuckplot([
                "export",
                sample.to_str().unwrap(),
                "--format",
                format,
                "--out",
                file.to_str().unwrap(),
            ])
            .ok();
            let text = std::fs::read_to_string(&file).unwrap();
            assert!(
                !text.is_empty() && !text.contains("NaN") && !text.contains("inf"),
                "{stem}.{format}"
            );
        }
        let fold: Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{stem}.fold"))).unwrap(),
        )
        .unwrap();
        let r = report(sample.to_str().unwrap());
        assert_eq!(
            fold["vertices_coords"].as_array().unwrap().len() as u64,
            r["mesh"]["vertices"].as_u64().unwrap()
        );
        assert_eq!(
            fold["file_frames"][0]["vertices_coords"][0]
                .as_array()
                .unwrap()
                .len(),
            3
        );
        let cp = std::fs::read_to_string(out.join(format!("{stem}.cp"))).unwrap();
        assert_eq!(
            cp.lines().count() as u64,
            r["mesh"]["edges"].as_u64().unwrap()
        );
        let stl = std::fs::read_to_string(out.join(format!("{stem}.stl"))).unwrap();
        assert_eq!(
            stl.matches("facet normal").count() as u64,
            r["mesh"]["faces"].as_u64().unwrap()
        );
        let guide = out.join(format!("{stem}-guide.pdf"));
        let run = tuckplot([
            "guide",
            sample.to_str().unwrap(),
            "--out",
            guide.to_str().unwrap(),
        ]);
        // Only a design that can be plotted has a guide.
        if ["invalid-overlap", "quad-blank-even", "quad-blank-odd"].contains(&stem.as_str()) {
            let err = run.user_error().to_string();
            assert!(
                err.contains("invalid_crease_pattern") || err.contains("untucked_blank"),
                "{stem}: {err}"
            );
            assert!(!guide.exists(), "{stem}: no guide written");
        } else {
            run.ok();
            assert!(std::fs::read(&guide).unwrap().starts_with(b"%PDF"));
        }
    }
}

#[test]
fn guide_papers_and_plot_guide() {
    let out = temp_dir("guide");
    for paper in ["a4", "letter", "a3", "300x400"] {
        let f = out.join(format!("g-{paper}.pdf"));
        tuckplot([
            "guide",
            "samples/flap-quad.toml",
            "--paper",
            paper,
            "--out",
            f.to_str().unwrap(),
        ])
        .ok();
    }
    assert!(
        tuckplot(["guide", "samples/flap-quad.toml", "--paper", "b5"])
            .user_error()
            .contains("--paper b5")
    );
    assert!(
        tuckplot(["guide", "samples/flap-quad.toml", "--paper", "50x50"])
            .user_error()
            .contains("at least")
    );
    let plot = out.join("plot");
    tuckplot([
        "plot",
        "samples/flap-quad.toml",
        "--guide",
        "--out",
        plot.to_str().unwrap(),
    ])
    .ok();
    assert!(plot.join("flap-quad-guide.pdf").exists());
    let manifest = std::fs::read_to_string(plot.join("manifest.json")).unwrap();
    assert!(manifest.contains("flap-quad-guide.pdf"));
}

#[test]
fn a_million_radii_is_refused_quickly_by_count() {
    // Generated here (8 MB) rather than kept in tests/bad.
    let dir = temp_dir("huge-array");
    let p = dir.join("million-radii.toml");
    let radii: Vec<String> = (1..=1_000_000).map(|i| format!("{}.0", 40 + i)).collect();
    std::fs::write(
        &p,
        format!(
            "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [{}]\n",
            radii.join(", ")
        ),
    )
    .unwrap();
    let err = inspect(&p, &[]).user_error().to_string();
    assert!(err.contains("million-radii.toml:5"), "{err}");
    assert!(
        err.contains("1000000 radii given; a design needs between 2 and 2000"),
        "{err}"
    );
}

#[test]
fn a_profile_named_in_the_design_is_found_beside_it() {
    let dir = temp_dir("beside");
    let profile = std::fs::read_to_string(path("profiles/paper-160gsm.toml"))
        .unwrap()
        .replace("name = \"paper-160gsm\"", "name = \"my-paper\"");
    std::fs::write(dir.join("my-paper.toml"), profile).unwrap();
    let mut design = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    design.push_str("\n[fabrication]\nprofile = \"my-paper.toml\"\n");
    let file = dir.join("d.toml");
    std::fs::write(&file, design).unwrap();
    let out = dir.join("out");
    // The binary runs in the repository root, not beside the design.
    tuckplot([
        "plot",
        file.to_str().unwrap(),
        "--format",
        "hpgl",
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    assert_eq!(manifest_of(&out)["profile"], "my-paper");
}

#[test]
fn input_files_are_read_only_up_to_their_limits() {
    // A device that never ends is not a regular file; a design file over 16 MiB is refused
    // before validation, naming the file and the limit.
    let err = tuckplot(["plot", "samples/dome.toml", "--profile", "/dev/zero"])
        .user_error()
        .to_string();
    assert!(
        err.contains("/dev/zero") && err.contains("it is a device, not a regular file"),
        "{err}"
    );
    let dir = temp_dir("huge-design");
    let p = dir.join("huge.toml");
    let mut text = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    text.push_str(&format!("# {}\n", "x".repeat(17 << 20)));
    std::fs::write(&p, text).unwrap();
    let err = inspect(&p, &[]).user_error().to_string();
    assert!(
        err.contains("huge.toml") && err.contains("over the limit of 16777216 bytes"),
        "{err}"
    );
}

#[test]
fn a_full_disk_leaves_the_output_folder_as_it_was() {
    let out = temp_dir("disk-full");
    let o = out.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--out", o]).ok();
    let before = snapshot(&out);
    assert!(before.len() > 5);
    // A different run (other device) would replace every file; the disk fills after 0 bytes,
    // inside the first file, and well into the set.
    for limit in ["0", "1000", "200000"] {
        let run = tuckplot_env(
            &[
                "plot",
                "samples/stool.toml",
                "--device",
                "roland-style",
                "--out",
                o,
            ],
            &[("TUCKPLOT_TEST_DISK_FULL_AFTER", limit)],
        );
        let err = run.user_error();
        assert!(err.contains("No space left on device"), "{limit}: {err}");
        assert!(snapshot(&out) == before, "{limit}: the folder changed");
    }
    // Single-file writers (export, inspect --obj) too.
    let fold = out.join("stool.fold");
    let f = fold.to_str().unwrap();
    tuckplot([
        "export",
        "samples/stool.toml",
        "--format",
        "fold",
        "--out",
        f,
    ])
    .ok();
    let before = snapshot(&out);
    for args in [
        &[
            "export",
            "samples/flap-quad.toml",
            "--format",
            "fold",
            "--out",
            f,
        ][..],
        &["inspect", "samples/flap-quad.toml", "--obj", f][..],
    ] {
        let run = tuckplot_env(args, &[("TUCKPLOT_TEST_DISK_FULL_AFTER", "100")]);
        assert_ne!(run.code, Some(0), "{args:?}");
        assert!(
            run.stderr.contains("No space left on device"),
            "{}",
            run.stderr
        );
        assert!(!run.stderr.contains("panicked"));
        assert!(snapshot(&out) == before, "{args:?}: the folder changed");
    }
    // Without the fault the same run replaces the files.
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        "roland-style",
        "--out",
        o,
    ])
    .ok();
    assert!(snapshot(&out) != before);
}

#[test]
fn a_read_only_folder_is_left_as_it_was() {
    use std::os::unix::fs::PermissionsExt;
    let out = temp_dir("read-only");
    let o = out.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--out", o]).ok();
    let before = snapshot(&out);
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o555)).unwrap();
    let plot = tuckplot_unprivileged(&["plot", "samples/flap-quad.toml", "--out", o]);
    let export = tuckplot_unprivileged(&[
        "export",
        "samples/flap-quad.toml",
        "--format",
        "svg",
        "--out",
        &format!("{o}/stool-front.hpgl"),
    ]);
    let after = snapshot(&out);
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert!(
        plot.user_error().contains("Permission denied"),
        "{}",
        plot.stderr
    );
    assert!(
        export.user_error().contains("Permission denied"),
        "{}",
        export.stderr
    );
    assert!(after == before, "the read-only folder changed");
}

/// Plot the stool in `formats` into `out` (the run must succeed).
fn plot_stool(formats: &str, out: &str) {
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--format",
        formats,
        "--out",
        out,
    ])
    .ok();
}

/// Put a folder back to the old plot, written by a run of ours (so its record lists it, as a
/// plot a user made would), and check it is the snapshot.
fn restore(dir: &std::path::Path, snap: &[(String, Vec<u8>)]) {
    let _ = std::fs::remove_dir_all(dir);
    plot_stool("hpgl,svg", dir.to_str().unwrap());
    assert!(
        snapshot(dir) == snap,
        "the old plot is made again byte for byte"
    );
}

#[test]
fn a_run_killed_at_any_step_leaves_the_old_set_or_the_new() {
    // Old: the stool as HPGL + SVG for the generic device. New: HPGL + PDF for another device,
    // so files are replaced (HPGL, manifest), added (PDF) and removed (SVG) in one commit.
    let old_dir = temp_dir("killed-old");
    let new_dir = temp_dir("killed-new");
    let out = temp_dir("killed");
    let o = out.to_str().unwrap();
    plot_stool("hpgl,svg", old_dir.to_str().unwrap());
    let new_args = [
        "plot",
        "samples/stool.toml",
        "--device",
        "roland-style",
        "--format",
        "hpgl,pdf",
        "--out",
    ];
    let mut args: Vec<&str> = new_args.to_vec();
    args.push(new_dir.to_str().unwrap());
    tuckplot_env(&args, &[]).ok();
    let old = snapshot(&old_dir);
    let new = snapshot(&new_dir);
    assert!(
        old.iter().any(|(n, _)| n.ends_with(".svg"))
            && new.iter().any(|(n, _)| n.ends_with(".pdf"))
    );
    let mut args: Vec<&str> = new_args.to_vec();
    args.push(o);
    let (mut olds, mut news) = (0, 0);
    for k in 1.. {
        restore(&out, &old);
        let kill_at = k.to_string();
        let run = tuckplot_env(&args, &[("TUCKPLOT_TEST_KILL_AT_STEP", &kill_at)]);
        if run.code == Some(0) {
            assert!(snapshot(&out) == new, "step {k}: a run that was not killed");
            assert!(k > 10, "only {k} steps");
            break;
        }
        assert_eq!(run.code, None, "step {k}: {}", run.stderr);
        // At every instant each output holds its old or its new content (or is not there
        // when only one of the sets has it).
        let now = snapshot(&out);
        for (name, bytes) in now.iter().filter(|(n, _)| !n.starts_with('.')) {
            let in_old = old.iter().find(|(n, _)| n == name).map(|(_, b)| b);
            let in_new = new.iter().find(|(n, _)| n == name).map(|(_, b)| b);
            assert!(
                in_old == Some(bytes) || in_new == Some(bytes),
                "step {k}: {name} is neither"
            );
        }
        for (name, _) in old.iter().filter(|(n, _)| new.iter().any(|(m, _)| m == n)) {
            assert!(
                now.iter().any(|(n, _)| n == name),
                "step {k}: {name} missing"
            );
        }
        // The next run plays the journal back: exactly the old set or the new one.
        let left = now
            .iter()
            .any(|(n, _)| n == ".tuckplot-journal" || n.ends_with(".lock"));
        assert!(left, "step {k}: no journal");
        // The killed run was this user's: its journal is played back, nothing left alone.
        assert_eq!(
            tuckplot::output::recover(&out).unwrap(),
            Vec::<String>::new(),
            "step {k}"
        );
        let after = snapshot(&out);
        if after == old {
            assert_eq!(news, 0, "step {k}: old again after new");
            olds += 1;
        } else {
            assert!(
                after == new,
                "step {k}: a mix: {:?}",
                after.iter().map(|(n, _)| n).collect::<Vec<_>>()
            );
            news += 1;
        }
        // And a plain run after a kill ends with the new set and no leftovers.
        if k % 7 == 3 {
            restore(&out, &old);
            let run = tuckplot_env(&args, &[("TUCKPLOT_TEST_KILL_AT_STEP", &kill_at)]);
            assert_eq!(run.code, None);
            tuckplot_env(&args, &[]).ok();
            let got = snapshot(&out);
            let names = |s: &[(String, Vec<u8>)]| {
                s.iter()
                    .map(|(n, b)| format!("{n}:{}", b.len()))
                    .collect::<Vec<_>>()
            };
            assert!(
                got == new,
                "step {k}: the run after a kill: {:?} vs {:?}",
                names(&got),
                names(&new)
            );
        }
    }
    assert!(olds > 5 && news > 0, "{olds} old, {news} new");
}

#[test]
fn outputs_never_go_through_links_fifos_or_devices() {
    let dir = temp_dir("special-out");
    let d = dir.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--format", "hpgl", "--out", d]).ok();
    // A planted link where a job goes: refused, and the file it points at is untouched.
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    let job = dir.join("stool-front.hpgl");
    std::fs::remove_file(&job).unwrap();
    std::os::unix::fs::symlink(&victim, &job).unwrap();
    let err = tuckplot(["plot", "samples/stool.toml", "--format", "hpgl", "--out", d])
        .user_error()
        .to_string();
    assert!(err.contains("stool-front.hpgl is a symbolic link"), "{err}");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert!(job.symlink_metadata().unwrap().file_type().is_symlink());
    // --out onto a FIFO or a device, and onto a link, for the single-file commands.
    let fifo = dir.join("pipe.fold");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let link = dir.join("link.svg");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    for (args, what) in [
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "fold",
                "--out",
                fifo.to_str().unwrap(),
            ],
            "a FIFO",
        ),
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "svg",
                "--out",
                link.to_str().unwrap(),
            ],
            "a symbolic link",
        ),
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "fold",
                "--out",
                "/dev/null",
            ],
            "a device",
        ),
        (
            vec![
                "guide",
                "samples/stool.toml",
                "--out",
                link.to_str().unwrap(),
            ],
            "a symbolic link",
        ),
        (
            vec![
                "inspect",
                "samples/stool.toml",
                "--obj",
                fifo.to_str().unwrap(),
            ],
            "a FIFO",
        ),
    ] {
        let err = tuckplot_env(&args, &[]).user_error().to_string();
        assert!(
            err.contains(&format!("is {what}, not a regular file")),
            "{args:?}: {err}"
        );
    }
    assert!(fifo.symlink_metadata().unwrap().file_type().is_fifo());
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    use std::os::unix::fs::FileTypeExt;
}

#[test]
fn a_new_plot_removes_the_jobs_of_the_last_one_it_does_not_make_again() {
    let dir = temp_dir("stale-jobs");
    let d = dir.to_str().unwrap();
    plot_stool("hpgl,svg", d);
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    plot_stool("hpgl", d);
    let names: Vec<String> = snapshot(&dir).into_iter().map(|(n, _)| n).collect();
    assert!(!names.iter().any(|n| n.ends_with(".svg")), "{names:?}");
    assert!(
        names.contains(&"notes.txt".to_string()),
        "a file not listed stays: {names:?}"
    );
    let listed: Vec<String> = manifest_of(&dir)["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["file"].as_str().unwrap().to_string())
        .collect();
    let mut on_disk: Vec<String> = names
        .into_iter()
        .filter(|n| n != "manifest.json" && n != "notes.txt")
        .collect();
    on_disk.sort();
    let mut listed_sorted = listed.clone();
    listed_sorted.sort();
    assert_eq!(on_disk, listed_sorted);
}

#[test]
fn a_plot_whose_output_would_be_an_input_is_refused() {
    // A design file called manifest.json, plotted into its own folder.
    let dir = temp_dir("out-is-input");
    let design = dir.join("manifest.json");
    std::fs::copy(path("samples/stool.toml"), &design).unwrap();
    let before = std::fs::read(&design).unwrap();
    let err = tuckplot([
        "plot",
        design.to_str().unwrap(),
        "--format",
        "hpgl",
        "--out",
        dir.to_str().unwrap(),
    ])
    .user_error()
    .to_string();
    assert!(err.contains("that is an input file"), "{err}");
    assert_eq!(std::fs::read(&design).unwrap(), before);
}

#[test]
fn an_unwritable_standard_output_is_exit_1_and_a_closed_pipe_is_not_an_error() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["inspect", "samples/stool.toml"])
        .current_dir(path(""))
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("writing to standard output"), "{err}");
    // A reader that stops early (`| head -1`).
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["inspect", "samples/stool.toml", "--json", "--segments"])
        .current_dir(path(""))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    assert_eq!(child.wait().unwrap().code(), Some(0));
}

/// The dome's design text (no edits, no tucks) with every radius multiplied by `k`.
fn dome_scaled(k: f64) -> String {
    let text = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    text.lines()
        .map(|l| match l.strip_prefix("radii_mm = [") {
            Some(rest) => {
                let radii: Vec<String> = rest
                    .trim_end_matches(']')
                    .split(',')
                    .map(|r| format!("{}", r.trim().parse::<f64>().unwrap() * k))
                    .collect();
                format!("radii_mm = [{}]", radii.join(", "))
            }
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_guide_over_its_page_budget_is_refused_before_any_page_is_drawn() {
    let dir = temp_dir("guide-budget");
    let design = dir.join("big.toml");
    // 2 872 mm across: on A4 (178 x 265 mm a page past the 12 mm overlap) 17 x 11 pages a
    // side: 17 x 11 x 2 + 4 = 378 with the cover, the map (its own page), the fold steps (one
    // page: no fins) and the overview.
    std::fs::write(&design, dome_scaled(8.0)).unwrap();
    let out = dir.join("g.pdf");
    let args = [
        "guide",
        design.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    let err = tuckplot(args).user_error().to_string();
    assert!(
        err.contains("big.toml")
            && err.contains("too_many_pages")
            && err.contains("378 pages")
            && err.contains("limit of 200")
            && err.contains("--paper"),
        "{err}"
    );
    assert!(!out.exists());
    // On A2 the same pattern fits the budget.
    let mut a2 = args.to_vec();
    a2.extend(["--paper", "420x594"]);
    tuckplot(a2).ok();
    assert!(out.exists());
}

#[test]
fn profiles_show_reads_device_and_material_files() {
    let d = tuckplot(["profiles", "show", "profiles/device-roland-style.toml"]);
    assert!(d.ok().contains("units_per_mm = "), "{}", d.stdout);
    let m = tuckplot(["profiles", "show", "profiles/paper-160gsm.toml"]);
    assert!(m.ok().contains("thickness_mm = "), "{}", m.stdout);
    let bad = tuckplot(["profiles", "show", "tests/bad/device-max-level-0.toml"]);
    assert!(
        bad.user_error().contains("device-max-level-0.toml:9:1"),
        "{}",
        bad.stderr
    );
    let unknown = tuckplot(["profiles", "show", "balsa"]);
    let err = unknown.user_error();
    assert!(
        err.contains("polypropylene-0.75mm") && err.contains("roland-style"),
        "{err}"
    );
}

#[test]
fn a_name_the_pdf_font_cannot_show_is_written_as_code_points_with_a_warning() {
    let dir = temp_dir("pdf-name");
    let design = dir.join("jp.toml");
    let text = std::fs::read_to_string(path("samples/flap-quad.toml"))
        .unwrap()
        .replace("name = \"flap-quad\"", "name = \"テスト Hocker\"");
    std::fs::write(&design, text).unwrap();
    let out = dir.join("g.pdf");
    let run = tuckplot([
        "guide",
        design.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    run.ok();
    assert!(
        run.stderr
            .contains("cannot show every character of \"テスト Hocker\"")
            && run.stderr.contains("<U+30C6><U+30B9><U+30C8> Hocker"),
        "{}",
        run.stderr
    );
    // A Latin-1 name says nothing.
    let run = tuckplot([
        "guide",
        "samples/flap-quad.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!run.stderr.contains("warning"), "{}", run.stderr);
}

#[test]
fn a_design_with_too_many_edit_tables_is_refused_at_the_first_of_them() {
    let dir = temp_dir("many-edits");
    let design = dir.join("edits.toml");
    let head = std::fs::read_to_string(path("samples/flap-quad.toml")).unwrap();
    let head = head.split("[[edit]]").next().unwrap().to_string();
    let text = head + &"[[edit]]\nvertex = 4\ndu_mm = -0.0001\n".repeat(10_001);
    std::fs::write(&design, text).unwrap();
    let err = inspect(&design, &[]).user_error().to_string();
    assert!(
        err.contains("edits.toml:21:1") && err.contains("10001 [[edit]] tables; at most 10000"),
        "{err}"
    );
}
