//! Every cutter as written (issue 27): a device with one tool holder, the layers a CAM user
//! maps, the DXF header readers print by, SVG jobs that stay registered in any importer.

use super::util::{path, s, sandbox, tuckplot};
use std::path::Path;

fn manifest(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

/// The `SP` commands of an HPGL file.
fn pens(hpgl: &str) -> Vec<String> {
    hpgl.split(';')
        .filter(|c| c.trim_start().starts_with("SP"))
        .map(|c| c.trim().to_string())
        .collect()
}

#[test]
fn a_device_with_one_holder_gets_one_file_per_tool_and_is_told_to_change_it() {
    let dir = sandbox("cutter-one-holder");
    let device = std::fs::read_to_string(path("profiles/device-generic-hpgl.toml"))
        .unwrap()
        .replace("name = \"generic-hpgl\"", "name = \"one-holder\"")
        .replace("pen_command = true", "pen_command = false");
    assert!(device.contains("pen_command = false"));
    std::fs::write(dir.join("one.toml"), device).unwrap();
    let out = dir.join("out");
    let run = tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        s(&dir.join("one.toml")),
        "--format",
        "hpgl",
        "--out",
        s(&out),
    ]);
    let stdout = run.ok();
    // The front: the blade's pin holes, then the creasing tool's mountains, in two files.
    let pins = std::fs::read_to_string(out.join("stool-front-1-tool2.hpgl")).unwrap();
    let scores = std::fs::read_to_string(out.join("stool-front-2-tool1.hpgl")).unwrap();
    assert!(!out.join("stool-front.hpgl").exists());
    assert!(
        pens(&pins).is_empty() && pens(&scores).is_empty(),
        "no SP on one holder"
    );
    assert!(
        pins.contains("FS350;") && !pins.contains("FS180;"),
        "{pins}"
    );
    assert!(
        scores.contains("FS180;") && !scores.contains("FS350;"),
        "{scores}"
    );
    // The back (marks and valleys) and the cut run with one tool each: one file each.
    assert!(out.join("stool-back.hpgl").exists() && out.join("stool-cut.hpgl").exists());
    for line in [
        "put the blade (tool 2) in the holder, then send stool-front-1-tool2.hpgl",
        "put the creasing tool (tool 1) in the holder, then send stool-front-2-tool1.hpgl",
        "put the creasing tool (tool 1) in the holder, then send stool-back.hpgl",
        "put the blade (tool 2) in the holder, then send stool-cut.hpgl",
    ] {
        assert!(stdout.contains(line), "{line}\n{stdout}");
    }
    let files = manifest(&out)["files"].as_array().unwrap().clone();
    let tool_of = |f: &str| {
        files
            .iter()
            .find(|e| e["file"] == f)
            .map(|e| e["holder_tool"].clone())
    };
    assert_eq!(
        tool_of("stool-front-1-tool2.hpgl"),
        Some(serde_json::json!("the blade (tool 2)"))
    );
    // A device with a pen command keeps one file per side, and no tool change is printed.
    let two = dir.join("two");
    let stdout = tuckplot([
        "plot",
        "samples/stool.toml",
        "--format",
        "hpgl",
        "--out",
        s(&two),
    ])
    .ok()
    .to_string();
    assert!(two.join("stool-front.hpgl").exists());
    assert!(!stdout.contains("in the holder"), "{stdout}");
}

#[test]
fn the_dxf_header_is_metric_and_limited_to_the_sheet() {
    let dir = sandbox("cutter-dxf");
    tuckplot([
        "plot",
        "samples/dome.toml",
        "--sheet",
        "500x600",
        "--format",
        "dxf",
        "--out",
        s(&dir),
    ])
    .ok();
    let dxf = std::fs::read_to_string(dir.join("dome-front.dxf")).unwrap();
    // A header variable's group values, in order.
    let values = |name: &str| -> Vec<String> {
        let lines: Vec<&str> = dxf.lines().map(str::trim).collect();
        let at = lines
            .iter()
            .position(|l| *l == name)
            .unwrap_or_else(|| panic!("{name}"));
        lines[at + 1..]
            .chunks(2)
            .take_while(|c| c[0] != "9")
            .map(|c| c[1].to_string())
            .collect()
    };
    assert_eq!(values("$MEASUREMENT"), ["1"]);
    for (var, want) in [
        ("$LIMMIN", ["0.0", "0.0"]),
        ("$LIMMAX", ["500.0", "600.0"]),
        ("$PLIMMIN", ["0.0", "0.0"]),
        ("$PLIMMAX", ["500.0", "600.0"]),
    ] {
        assert_eq!(values(var)[..2], want, "{var}");
    }
    // The pin holes on a layer of their own, apart from the back's drawn marks.
    assert!(dxf.contains("PIN_HOLES") && !dxf.contains("CHECK_MARKS"));
    let back = std::fs::read_to_string(dir.join("dome-back.dxf")).unwrap();
    assert!(back.contains("CHECK_MARKS") && !back.contains("PIN_HOLES"));
}

#[test]
fn every_svg_job_of_a_sheet_has_the_sheets_bounds() {
    let dir = sandbox("cutter-svg");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--sheet",
        "300x300",
        "--format",
        "svg",
        "--out",
        s(&dir),
    ])
    .ok();
    let mut seen = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "svg") {
            continue;
        }
        let svg = std::fs::read_to_string(&p).unwrap();
        let nums: Vec<f64> = svg
            .split("d=\"")
            .skip(1)
            .flat_map(|d| {
                d.split('"')
                    .next()
                    .unwrap()
                    .split([' ', ',', 'M', 'L', 'Z'])
                    .filter_map(|t| t.parse::<f64>().ok())
                    .collect::<Vec<_>>()
            })
            .collect();
        let (xs, ys): (Vec<f64>, Vec<f64>) = nums.chunks(2).map(|c| (c[0], c[1])).unzip();
        let bounds = [
            xs.iter().copied().fold(f64::INFINITY, f64::min),
            ys.iter().copied().fold(f64::INFINITY, f64::min),
            xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ];
        assert_eq!(bounds, [0.0, 0.0, 300.0, 300.0], "{p:?}");
        assert!(svg.contains("<g id=\"SHEET_FRAME\""), "{p:?}");
        seen += 1;
    }
    assert!(seen >= 9, "{seen} SVG jobs");
}

#[test]
fn testcut_rungs_that_a_clamped_device_sends_alike_are_said() {
    let dir = sandbox("cutter-testcut");
    let run = tuckplot([
        "testcut",
        "--device",
        "graphtec-style",
        "--clamp-forces",
        "--format",
        "dxf",
        "--out",
        s(&dir),
    ]);
    run.ok();
    assert!(
        run.stderr.contains(
            "the valley rungs of 230 g, 260 g all send FS31 on graphtec-style: they score alike"
        ),
        "{}",
        run.stderr
    );
    // The labels say what each rung sends.
    let front = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.to_string_lossy().ends_with("-front.dxf"))
        .unwrap();
    let dxf = std::fs::read_to_string(front).unwrap();
    assert!(
        dxf.contains("V 260 g FS31") && dxf.contains("V 230 g FS31"),
        "the labels"
    );
    // A device that takes grams sends each rung its own force: no warning, no level.
    let grams = tuckplot(["testcut", "--format", "dxf", "--out", s(&dir.join("g"))]);
    grams.ok();
    assert!(!grams.stderr.contains("alike"), "{}", grams.stderr);
}
