//! The gallery (README, "Samples"): every bundled sample, the figure of the paper it shows and
//! what it must do. Those that fold are plotted and read back in CI (`.ci/run`); here their
//! reports are checked, and the others are refused by `plot` with their message.

use super::util::{inspect, path, temp_dir, tomls, tuckplot};
use serde_json::Value;

/// What a sample must do.
enum Outcome {
    /// Valid, penetration-free, every blank space tucked, with these fins (region, class).
    Folds(&'static [(&'static str, &'static str)]),
    /// `plot` refuses it (exit 2) with a message holding each of these.
    Refused(&'static [&'static str]),
}
use Outcome::{Folds, Refused};

/// Every sample: its file under `samples/` (the paper's other figures in `samples/gallery/`), the
/// figure(s) it shows ("-" for none), its outcome.
const GALLERY: &[(&str, &str, Outcome)] = &[
    ("dome", "3a, 5a", Folds(&[])),
    (
        "gallery/fig5b-u-plus",
        "5b",
        Refused(&[
            "invalid_crease_pattern",
            "region R:2-6 is an overlap",
            "S2 = 365.42 deg, S6 = 364.31 deg",
        ]),
    ),
    (
        "quad-blank-even",
        "5c",
        Refused(&["untucked_blank: region R:2-6"]),
    ),
    (
        "gallery/fig5d-v-plus",
        "5d",
        Refused(&[
            "invalid_crease_pattern",
            "region R:2-6 is an overlap",
            "S2 = 377.60 deg, S6 = 368.88 deg",
        ]),
    ),
    (
        "gallery/fig5e-v-minus",
        "5e",
        Refused(&["untucked_blank: region R:2-6"]),
    ),
    ("flap-quad", "6c, 10a", Folds(&[("R:2-6", "flap")])),
    (
        "gallery/fig6d-other-root",
        "6d",
        Folds(&[("R:2-6", "flap")]),
    ),
    (
        "gallery/fig7b-penetrating",
        "7b",
        Refused(&[
            "penetrating_fin",
            "the first: fin R:2-6 face 0 (copy 0) crosses surface T6 (copy 0) at (-21.5, 52.8, -27.7) mm",
        ]),
    ),
    ("gallery/fig7c-t-point", "7c", Folds(&[("R:2-6", "flap")])),
    ("gallery/fig7d-t-point", "7d", Folds(&[("R:2-6", "flap")])),
    ("hexagon-tuck", "8, 10c", Folds(&[("B:3-9", "tuck")])),
    ("on-surface", "9, 10d", Folds(&[("B:3-9", "flap")])),
    (
        "gallery/fig10b-flat-centre-flaps",
        "10b",
        Folds(&[("R:2-6", "flap")]),
    ),
    ("gallery/fig10e-open-blanks", "10e", Folds(&[])),
    (
        "gallery/fig10f-two-fins",
        "10f",
        Folds(&[("R:2-6", "flap"), ("B:5-9", "tuck")]),
    ),
    ("stool", "10g, 11", Folds(&[("R:2-8", "tuck")])),
    (
        "gallery/fig10h-hexagonal-stool",
        "10h",
        Folds(&[("R:2-8", "tuck")]),
    ),
    (
        "quad-blank-odd",
        "-",
        Refused(&["untucked_blank: region B:3-7"]),
    ),
    (
        "invalid-overlap",
        "-",
        Refused(&["invalid_crease_pattern", "region B:3-7 is an overlap"]),
    ),
    ("search-rescue", "-", Folds(&[("R:2-6", "flap")])),
];

fn report(name: &str) -> Value {
    let run = inspect(&path(&format!("samples/{name}.toml")), &["--json"]);
    serde_json::from_str(run.ok()).expect("inspect --json is JSON")
}

#[test]
fn every_sample_is_in_the_gallery_with_its_row_and_picture() {
    let readme = std::fs::read_to_string(path("README.md")).unwrap();
    let stem = |p: &std::path::PathBuf| p.file_stem().unwrap().to_string_lossy().into_owned();
    let mut files: Vec<String> = tomls("samples").iter().map(stem).collect();
    files.extend(
        tomls("samples/gallery")
            .iter()
            .map(|p| format!("gallery/{}", stem(p))),
    );
    files.sort();
    let mut listed: Vec<String> = GALLERY.iter().map(|(n, _, _)| n.to_string()).collect();
    listed.sort();
    assert_eq!(files, listed, "samples/ and the gallery table differ");
    for (name, figure, _) in GALLERY {
        let row = format!("| `samples/{name}.toml` |");
        let line = readme
            .lines()
            .find(|l| l.starts_with(&row))
            .unwrap_or_else(|| panic!("README has no row for {name}"));
        if *figure != "-" {
            assert!(line.contains(&format!("Fig. {figure}")), "{line}");
            let picture = format!("docs/gallery/{}.png", name.trim_start_matches("gallery/"));
            assert!(path(&picture).is_file(), "{picture} is missing");
            assert!(
                readme.contains(&picture),
                "the README gallery misses {picture}"
            );
        }
    }
}

#[test]
fn the_gallery_folds_or_is_refused_as_the_paper_shows() {
    for (name, _, outcome) in GALLERY {
        match outcome {
            // The bundled samples' reports are checked in `inspect.rs` (its EXPECTED table):
            // here only the gallery's own, so CI inspects each once.
            Folds(_) if !name.starts_with("gallery/") => {}
            Folds(fins) => {
                let r = report(name);
                assert_eq!(r["cp_valid"], true, "{name}");
                assert_eq!(r["penetration_free"], true, "{name}");
                assert_eq!(r["penetrations"].as_array().unwrap().len(), 0, "{name}");
                let got: Vec<(String, String)> = r["fins"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|f| {
                        (
                            f["region"].as_str().unwrap().to_string(),
                            f["class"].as_str().unwrap().to_string(),
                        )
                    })
                    .collect();
                let want: Vec<(String, String)> = fins
                    .iter()
                    .map(|(r, c)| (r.to_string(), c.to_string()))
                    .collect();
                assert_eq!(got, want, "{name}");
                let blanks = r["regions"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .filter(|g| g["kind"] == "blank")
                    .count();
                assert_eq!(blanks, fins.len(), "{name}: an untucked blank space");
                // Folded, not flat: at least a fifth as high as wide.
                let size = &r["size_3d_mm"];
                let (w, h) = (size[0].as_f64().unwrap(), size[2].as_f64().unwrap());
                assert!(h > 0.2 * w, "{name}: {w} x {h} mm");
            }
            Refused(says) => {
                let out = temp_dir(&format!("gallery-{}", name.replace('/', "-")));
                let file = format!("samples/{name}.toml");
                let run = tuckplot(["plot", &file, "--out", out.to_str().unwrap()]);
                let err = run.user_error();
                for s in *says {
                    assert!(err.contains(s), "{name}: {err}");
                }
                assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
            }
        }
    }
}

#[test]
fn the_open_blank_spaces_of_fig_10e_are_cut_away() {
    let r = report("gallery/fig10e-open-blanks");
    let regions = r["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 1);
    assert_eq!(regions[0]["id"], "R:6-end");
    assert_eq!(regions[0]["kind"], "open_blank");
}

#[test]
fn fig_10b_grows_its_flat_centre_and_keeps_it_flat() {
    // The P2 edit moved the rim to rho_2 = 43.296 + 5 and P1 with it (rho_1 = rho_2 cos theta),
    // both at z = 0; the rest still folds (82.4 mm high).
    let r = report("gallery/fig10b-flat-centre-flaps");
    let p = |i: usize| -> Vec<f64> {
        r["vertices"][i]["P"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (p1, p2) = (p(1), p(2));
    let rho2 = (p2[0] * p2[0] + p2[1] * p2[1]).sqrt();
    let rho2_design = 40.0 / (std::f64::consts::PI / 8.0).cos() + 5.0;
    assert!((rho2 - rho2_design).abs() < 1e-6, "rho_2 {rho2}");
    assert!((p1[1] - p2[1]).abs() < 1e-6, "P1P2 is perpendicular to Pi1");
    assert!(p1[2] == 0.0 && p2[2] == 0.0);
    let h = r["size_3d_mm"][2].as_f64().unwrap();
    assert!((h - 82.4).abs() < 0.1, "height {h}");
    assert!(
        r["warnings"].as_array().unwrap().is_empty(),
        "{}",
        r["warnings"]
    );
}

/// An OBJ face: its vertices and its group line.
type ObjFace = ([usize; 3], String);

/// The OBJ's vertices and faces.
fn obj_mesh(text: &str) -> (Vec<[f64; 3]>, Vec<ObjFace>) {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    let mut group = String::new();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("v") => {
                let x: Vec<f64> = w.map(|t| t.parse().unwrap()).collect();
                v.push([x[0], x[1], x[2]]);
            }
            Some("g") => group = w.collect::<Vec<_>>().join(" "),
            Some("f") => {
                let i: Vec<usize> = w.map(|t| t.parse::<usize>().unwrap() - 1).collect();
                f.push(([i[0], i[1], i[2]], group.clone()));
            }
            _ => {}
        }
    }
    (v, f)
}

#[test]
fn a_penetration_is_located_on_both_of_its_faces() {
    // Fig. 7b: the point the report gives lies in both faces it names, read back from the OBJ
    // (whose faces keep the mesh's order), and both faces are in the group `penetrating`.
    let out = temp_dir("gallery-located");
    let obj = out.join("fig7b.obj");
    let design = path("samples/gallery/fig7b-penetrating.toml");
    let run = inspect(&design, &["--json", "--obj", obj.to_str().unwrap()]);
    let r: Value = serde_json::from_str(run.ok()).unwrap();
    let (v, faces) = obj_mesh(&std::fs::read_to_string(&obj).unwrap());
    let list = r["penetrations"].as_array().unwrap();
    assert_eq!(
        list.len(),
        r["contacts"]["fin_cross"].as_u64().unwrap() as usize
    );
    assert!(!list.is_empty());
    let vec3 = |x: &Value| -> [f64; 3] { [0, 1, 2].map(|k| x[k].as_f64().unwrap()) };
    for p in list {
        let at = vec3(&p["point_mm"]);
        assert_eq!(p["faces"][0]["kind"], "fin");
        for face in p["faces"].as_array().unwrap() {
            let (tri, group) = &faces[face["mesh_face"].as_u64().unwrap() as usize];
            assert!(group.ends_with("penetrating"), "group {group}");
            let [a, b, c] = tri.map(|k| v[k]);
            let sub = |x: [f64; 3], y: [f64; 3]| [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
            let cross = |x: [f64; 3], y: [f64; 3]| {
                [
                    x[1] * y[2] - x[2] * y[1],
                    x[2] * y[0] - x[0] * y[2],
                    x[0] * y[1] - x[1] * y[0],
                ]
            };
            let dot = |x: [f64; 3], y: [f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
            let n = cross(sub(b, a), sub(c, a));
            let off = dot(n, sub(at, a)) / dot(n, n).sqrt();
            // The OBJ has 6 decimals.
            assert!(off.abs() < 1e-4, "{}: {off} mm off its plane", p["message"]);
            for (p0, p1) in [(a, b), (b, c), (c, a)] {
                let side = dot(cross(sub(p1, p0), sub(at, p0)), n);
                assert!(side > -1e-6, "{}: outside the face", p["message"]);
            }
        }
    }
    let table = inspect(&design, &[]);
    assert!(
        table
            .ok()
            .contains("fin R:2-6 face 0 (copy 0) crosses surface T6 (copy 0) at (-21.5, 52.8, -27.7) mm [mesh faces 128, 4; segment 14.9 mm]"),
        "{}",
        table.stdout
    );
}

#[test]
fn a_design_that_folds_flat_is_warned_about() {
    let file = temp_dir("gallery-flat").join("flat.toml");
    std::fs::write(
        &file,
        "format = 1\n[shape]\norder = 8\nphi_deg = 90.0\nradii_mm = [40.0, 50.0, 80.0, 90.0, 120.0]\nbranch = [1, 1, 1, 1]\n",
    )
    .unwrap();
    let r: Value = serde_json::from_str(inspect(&file, &["--json"]).ok()).unwrap();
    let w = &r["warnings"][0];
    assert_eq!(w["kind"], "flat_shape", "{}", r["warnings"]);
    assert!(
        w["message"]
            .as_str()
            .unwrap()
            .contains("folds to 0.0 mm high over 240.0 mm"),
        "{w}"
    );
}

#[test]
fn an_edit_that_lifts_the_rim_of_a_flat_centre_is_refused() {
    let text = std::fs::read_to_string(path("samples/gallery/fig10b-flat-centre-flaps.toml"))
        .unwrap()
        .replace(
            "vertex = 2                  # the rim of the flat centre: the centre grows by 5 mm\ndu_mm = 5.0",
            "vertex = 2\ndv_mm = 3.0",
        );
    assert!(text.contains("dv_mm = 3.0"));
    let file = temp_dir("gallery-lifted").join("lifted.toml");
    std::fs::write(&file, text).unwrap();
    let err = inspect(&file, &[]).user_error().to_string();
    assert!(
        err.contains("edit[1] (vertex 2): invalid_edit: vertex 2"),
        "{err}"
    );
    assert!(err.contains("it moves only along u"), "{err}");
}
