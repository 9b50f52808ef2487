//! `inspect`: the table and the JSON report of every sample, edits, tucks, fold angles.

use super::util::{inspect, path, temp_dir, tomls, tuckplot};
use serde_json::Value;

pub fn report(sample: &str) -> Value {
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

#[test]
fn the_stool_folds_along_a_simulated_path_in_its_report_and_its_fold_export() {
    let stool = path("samples/stool.toml");
    let report: Value = serde_json::from_str(inspect(&stool, &["--json"]).ok()).unwrap();
    let p = &report["fold_path"];
    assert_eq!(p["order"], "fins last");
    assert_eq!(p["states"], 21);
    assert_eq!(p["reaches_folded_form"], true);
    assert_eq!(p["crossings"], 0);
    let strain = p["max_strain_percent"].as_f64().unwrap();
    assert!(strain > 0.0 && strain < 1.0, "{strain}");
    assert!(p["final_distance_mm"].as_f64().unwrap() < 0.1);
    let by_state = p["by_state"].as_array().unwrap();
    assert_eq!(by_state.len(), 21);
    assert_eq!(by_state[0]["max_strain_percent"], 0.0);
    let worst = by_state
        .iter()
        .map(|s| s["max_strain_percent"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert_eq!(worst, strain);
    assert!(by_state.iter().all(|s| s["crossings"] == 0));
    // The FOLD file: the folded form, then a frame a state, 0 to 100 % by 5.
    let out = temp_dir("fold-path");
    let file = out.join("stool.fold");
    let export = |extra: &[&str]| {
        let mut args = vec!["export", stool.to_str().unwrap(), "--format", "fold"];
        args.extend(["--out", file.to_str().unwrap()]);
        args.extend(extra);
        tuckplot(args)
    };
    export(&[]).ok();
    let fold: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let frames = fold["file_frames"].as_array().unwrap();
    assert_eq!(frames.len(), 22);
    for (k, f) in frames[1..].iter().enumerate() {
        assert_eq!(f["tuckplot:fold_percent"], 5.0 * k as f64);
        assert_eq!(f["frame_classes"][0], "foldedForm");
    }
    // The flat frame is the crease pattern (z = 0 there, the sheet moved as a whole), the last
    // the folded form.
    let coords = |f: &Value| -> Vec<[f64; 3]> {
        f["vertices_coords"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [0, 1, 2].map(|k| p[k].as_f64().unwrap()))
            .collect()
    };
    let (folded, last) = (coords(&frames[0]), coords(&frames[21]));
    let off = folded
        .iter()
        .zip(&last)
        .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    assert!(off < 1e-5, "{off}");
    // No path asked for: the folded form alone; too many states: a user error.
    export(&["--fold-states", "0"]).ok();
    let fold: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(fold["file_frames"].as_array().unwrap().len(), 1);
    let run = export(&["--fold-states", "500"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr.contains("at most 200 increments"),
        "{}",
        run.stderr
    );
}

#[test]
fn a_path_that_falls_short_of_the_folded_form_says_so() {
    // on-surface's path ends 44 mm from its folded form with faces crossing (measured): the
    // report says it does not get there and the export warns.
    let design = path("samples/on-surface.toml");
    let report: Value = serde_json::from_str(inspect(&design, &["--json"]).ok()).unwrap();
    assert_eq!(report["fold_path"]["reaches_folded_form"], false);
    let file = temp_dir("fold-short").join("on-surface.fold");
    let run = tuckplot([
        "export",
        design.to_str().unwrap(),
        "--format",
        "fold",
        "--out",
        file.to_str().unwrap(),
    ]);
    run.ok();
    assert!(
        run.stderr.contains("does not reach the folded form"),
        "{}",
        run.stderr
    );
}

#[test]
fn a_strong_tuck_reports_its_choice_and_the_search_s_first_under_the_load() {
    let dir = super::util::temp_dir("inspect-strong");
    let file = dir.join("flap-quad-strong.toml");
    let text = std::fs::read_to_string(super::util::path("samples/flap-quad.toml"))
        .unwrap()
        .replace(
            "s = [0.3]\nroots = [1]",
            "search = true\nprefer = \"strong\"",
        );
    std::fs::write(&file, text).unwrap();
    let report: serde_json::Value =
        serde_json::from_str(super::util::inspect(&file, &["--json"]).ok()).unwrap();
    let fin = &report["fins"][0];
    let strength = &fin["strength"];
    assert_eq!(strength["chosen"]["s"], fin["s"]);
    assert_eq!(strength["chosen"]["roots"], fin["roots"]);
    let deflection = |w: &serde_json::Value| w["strength"]["deflection_mm"].as_f64().unwrap();
    let (chosen, default) = (
        deflection(&strength["chosen"]),
        deflection(&strength["default"]),
    );
    assert!(chosen <= default, "{chosen} vs {default}");
    let load_n = strength["chosen"]["strength"]["load_n"].as_f64().unwrap();
    assert!((load_n - 13.0 * 9.80665).abs() < 1e-9, "{load_n}");
    let summary = strength["summary"].as_str().unwrap();
    assert!(
        summary.contains(&format!("holds 127.5 N at {chosen:.2} mm"))
            && summary.contains(&format!("holds 127.5 N at {default:.2} mm")),
        "{summary}"
    );
    // Every command builds it so, and says so: plot notes the choice.
    let out = dir.join("plot");
    let plot = super::util::tuckplot([
        "plot",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    plot.ok();
    assert!(
        plot.stderr.contains(&format!(
            "tuck R:2-6 chosen for strength under 127.5 N: {summary}"
        )),
        "{}",
        plot.stderr
    );
}

/// An N = 48 design of 20 rings: its thickness solve stops at the work budget (a count, so
/// at the same point in every build), and inspect and plot say so.
#[test]
fn a_thickness_solve_past_its_budget_is_said_to_stop() {
    let radii: Vec<String> = (1..=20)
        .map(|i| {
            format!(
                "{:.3}",
                20.0 + 1.5 * i as f64 + if i % 2 == 1 { 0.6 } else { 0.0 }
            )
        })
        .collect();
    let text = format!(
        "format = 1\nname = \"big\"\n[shape]\norder = 48\nphi_deg = 120.0\nradii_mm = [{}]\nbranch = [{}]\n",
        radii.join(", "),
        vec!["1"; 19].join(", ")
    );
    let dir = temp_dir("budget");
    let file = dir.join("big.toml");
    std::fs::write(&file, text).unwrap();
    let table = inspect(&file, &[]);
    assert!(
        table
            .ok()
            .contains("(the solve of the shifts stopped at its work budget before its optimum"),
        "{}",
        table.stdout
    );
    let out = dir.join("out");
    let plot = tuckplot([
        "plot".as_ref(),
        file.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    plot.ok();
    let warning = plot
        .stderr
        .lines()
        .find(|l| l.contains("thickness solve"))
        .unwrap_or_else(|| panic!("{}", plot.stderr));
    assert!(
        warning.starts_with(
            "warning: the thickness solve of this pattern stopped at its work budget (4e9 multiply-adds)"
        ),
        "{warning}"
    );
    // The two misfits it names: shifted, and on the crease lines (the shifted one is smaller).
    let mm: Vec<f64> = warning
        .split(" mm")
        .filter_map(|p| p.rsplit(' ').next()?.parse().ok())
        .collect();
    assert!(mm.len() == 2 && mm[0] < mm[1], "{warning}");
}

#[test]
fn inspect_reports_the_thick_sheet_s_closure_for_the_profile() {
    // The stool in its own profile (0.75 mm polypropylene) and in paper: every interior
    // vertex's misfit with the scores on the crease lines and as plotted, the table's line.
    let pp = report("samples/stool.toml");
    let t = &pp["thickness"];
    assert_eq!(t["profile"], "polypropylene-0.75mm");
    assert_eq!(t["vertices"].as_array().unwrap().len(), 105);
    let f = |v: &Value| v.as_f64().unwrap();
    assert!((f(&t["before"]["worst_mm"]) - 5.172).abs() < 1e-3, "{t}");
    assert!((f(&t["before"]["median_mm"]) - 0.807).abs() < 1e-3);
    assert!(f(&t["after"]["worst_mm"]) <= 0.5 && f(&t["after"]["median_mm"]) <= 0.2);
    assert!(f(&t["max_shift_mm"]) <= 2.0 + 1e-9);
    assert!(f(&t["face_share"][1]) >= 0.5 - 1e-9);
    assert_eq!(t["optimal"], true);
    let worst = t["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| f(&v["after_mm"]))
        .fold(0.0, f64::max);
    assert_eq!(worst, f(&t["after"]["worst_mm"]));
    let bending = t["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|v| f(&v["after_mm"]) > 0.2)
        .count();
    assert_eq!(bending as f64, f(&t["after"]["bending"]));
    // The thick part is larger than the design's folded shape, and says so.
    let size = &t["shape"]["size_mm"];
    assert!(f(&size[2]) > f(&pp["size_3d_mm"][2]));
    let paper = inspect(
        &path("samples/stool.toml"),
        &["--json", "--profile", "paper-160gsm"],
    );
    let paper: Value = serde_json::from_str(paper.ok()).unwrap();
    assert_eq!(paper["thickness"]["thickness_mm"], 0.2);
    assert!((f(&paper["thickness"]["before"]["worst_mm"]) - 2.315).abs() < 1e-3);
    let table = inspect(&path("samples/stool.toml"), &[]);
    assert!(
        table
            .ok()
            .contains("thickness (polypropylene-0.75mm, 0.75 mm): misfit worst 5.17 -> 0.41 mm"),
        "{}",
        table.ok()
    );
}
