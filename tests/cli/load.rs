//! `tuckplot load`: the folded stool under the paper's child, its files and its refusals.

use crate::util::*;
use serde_json::Value;

fn load(dir: &std::path::Path, extra: &[&str]) -> Value {
    let out = dir.join("out");
    let mut args = vec!["load", "samples/stool.toml", "--json", "--out", s(&out)];
    args.extend_from_slice(extra);
    serde_json::from_str(tuckplot(&args).ok()).unwrap()
}

fn close(v: &Value, want: f64, rel: f64) -> bool {
    (v.as_f64().unwrap() - want).abs() <= rel * want.abs()
}

#[test]
fn the_stool_on_sliding_feet_collapses_and_says_where() {
    let dir = sandbox("load-sliding");
    let case = dir.join("case.json");
    let r = load(
        &dir,
        &[
            "--no-contact",
            "--crease-stiffness",
            "1",
            "--case",
            s(&case),
        ],
    );
    // 13 kg of standard gravity; the profile's polypropylene with k = 1 N mm/rad per mm.
    assert!(close(&r["load_n"], 13.0 * 9.80665, 1e-12));
    assert_eq!(r["youngs_modulus_mpa"], 1300.0);
    assert_eq!(r["kf_per_mm"], 1.0);
    assert_eq!(r["feet"], "sliding");
    assert_eq!(r["holds"], false);
    assert!(r["deflection_mm"].is_null());
    // As measured when it was built (and by .ci/merlin_reference.py, to 1e-6 %).
    assert!(close(&r["linear_deflection_mm"], 9.41498, 1e-5), "{r}");
    assert!(close(&r["collapse_load_n"], 96.9348, 1e-5), "{r}");
    let path = r["path"].as_array().unwrap();
    assert_eq!(path[0], serde_json::json!([0.0, 0.0]));
    let top = path
        .iter()
        .map(|p| p[0].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert_eq!(top, r["collapse_load_n"].as_f64().unwrap());
    assert_eq!(r["most_turned_creases"].as_array().unwrap().len(), 5);
    for name in [
        "stool.load.json",
        "stool.load-curve.svg",
        "stool.load-energy.svg",
    ] {
        assert!(dir.join("out").join(name).is_file(), "{name}");
    }
    // Each picture also as PNG, 1200 px wide, in the SVG's proportion (its width and height in mm).
    for name in ["stool.load-curve", "stool.load-energy"] {
        let png = std::fs::read(dir.join("out").join(format!("{name}.png"))).unwrap();
        let picture = resvg::tiny_skia::Pixmap::decode_png(&png).unwrap();
        let svg = std::fs::read_to_string(dir.join("out").join(format!("{name}.svg"))).unwrap();
        let mm = |attr: &str| -> f64 {
            let at = svg.find(&format!("{attr}=\"")).unwrap() + attr.len() + 2;
            svg[at..].split("mm").next().unwrap().parse().unwrap()
        };
        assert_eq!(picture.width(), 1200, "{name}");
        let height = (1200.0 * mm("height") / mm("width")).ceil() as u32;
        assert!(
            picture.height().abs_diff(height) <= 1,
            "{name}: {}",
            picture.height()
        );
        let drawn = picture.pixels().iter().filter(|c| c.red() < 200).count();
        assert!(drawn > 1000, "{name}: {drawn} pixels drawn");
    }
    let written: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/stool.load.json")).unwrap())
            .unwrap();
    assert_eq!(written, r);
    let curve = std::fs::read_to_string(dir.join("out/stool.load-curve.svg")).unwrap();
    assert!(curve.contains("collapse: 96.9 N") && curve.contains("load asked for: 127.5 N"));
    // The case: the folded stool's 121 nodes, its load summing to the weight, 8 feet.
    let c: Value = serde_json::from_str(&std::fs::read_to_string(&case).unwrap()).unwrap();
    assert_eq!(c["nodes"].as_array().unwrap().len(), 121);
    assert_eq!(c["triangles"].as_array().unwrap().len(), 224);
    assert_eq!(c["kb_per_mm"], "filipov2017");
    assert_eq!(c["C_B"], 1.0);
    assert_eq!(c["supports"].as_array().unwrap().len(), 8);
    let total: f64 = c["loads"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l[3].as_f64().unwrap())
        .sum();
    assert!((total + 13.0 * 9.80665).abs() < 1e-9, "{total}");
    // Two feet hold the part still sideways: 3 + 2 + 8 fixed coordinates in all.
    let held: u64 = c["supports"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| (1..4).map(|k| s[k].as_u64().unwrap()).sum::<u64>())
        .sum();
    assert_eq!(held, 11);
    assert!(c["contact"].is_null());
}

#[test]
fn pinned_feet_hold_the_child_and_a_lighter_load_holds_on_sliding_feet() {
    let dir = sandbox("load-pinned");
    let r = load(
        &dir,
        &[
            "--no-contact",
            "--crease-stiffness",
            "1",
            "--feet",
            "pinned",
        ],
    );
    assert_eq!(r["holds"], true);
    assert!(r["collapse_load_n"].is_null());
    assert!(close(&r["deflection_mm"], 0.652696, 1e-5), "{r}");
    let light = load(
        &dir,
        &["--no-contact", "--crease-stiffness", "1", "--newton", "50"],
    );
    assert_eq!(light["holds"], true);
    let last = light["path"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(last[0], 50.0);
    assert_eq!(last[1], light["deflection_mm"]);
    // --kg 13 is the default load, to the byte.
    let a = load(&dir, &["--no-contact", "--feet", "pinned", "--kg", "13"]);
    let b = load(&dir, &["--no-contact", "--feet", "pinned"]);
    assert_eq!(a, b);
}

#[test]
fn friction_between_sliding_and_pinned() {
    let dir = sandbox("load-friction");
    let k = ["--no-contact", "--crease-stiffness", "1"];
    let rubbed = load(&dir, &[&k[..], &["--friction", "0.05"]].concat());
    assert_eq!(rubbed["feet"], "friction");
    assert_eq!(rubbed["friction"], 0.05);
    assert_eq!(rubbed["slip_load_n"], 0.0);
    // Sliding against friction holds more than sliding free (96.9 N).
    assert!(
        rubbed["collapse_load_n"].as_f64().unwrap() > 100.0,
        "{rubbed}"
    );
    let held = load(&dir, &[&k[..], &["--friction", "0.3"]].concat());
    assert!(held["slip_load_n"].is_null());
    assert!(close(&held["deflection_mm"], 0.652696, 1e-5), "{held}");
}

#[test]
fn load_refuses_what_it_cannot_analyse() {
    let dir = sandbox("load-refused");
    let out = dir.join("out");
    for (extra, says) in [
        (&["--newton", "-3"][..], "positive number of newtons"),
        (&["--kg", "0"][..], "positive number of newtons"),
        (&["--friction", "-1"][..], "friction coefficient"),
        (&["--crease-stiffness", "0"][..], "crease stiffness"),
        (&["--panel-stiffness", "nan"][..], "panel stiffness"),
        (&["--case", "-"][..], "--case"),
    ] {
        let mut args = vec!["load", "samples/stool.toml", "--out", s(&out)];
        args.extend_from_slice(extra);
        let e = tuckplot(&args).user_error().to_string();
        assert!(e.contains(says), "{extra:?}: {e}");
    }
    let e = tuckplot(["load", "samples/invalid-overlap.toml", "--out", s(&out)])
        .user_error()
        .to_string();
    assert!(e.contains("invalid-overlap.toml"), "{e}");
    assert!(!out.exists(), "nothing is written");
}
