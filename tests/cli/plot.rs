//! `plot` and `profiles`: every sample's jobs, the manifest, run order, sheets, forces and
//! options, and the testcut.

use super::util::{inspect, listed_files, manifest_of, path, run_steps, temp_dir, tuckplot};
use serde_json::Value;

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
        let steps = run_steps(&manifest);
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
    let steps = run_steps(&manifest);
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
    let files = listed_files(&manifest);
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
fn a_profile_with_relief_holes_cuts_one_where_the_thick_sheet_bends() {
    // polypropylene-0.75mm with relief_holes = true: the stool's cut job gains one closed hole
    // per vertex that inspect counts as bending, each cut before the outline round it.
    let dir = temp_dir("relief");
    let text = std::fs::read_to_string(path("profiles/polypropylene-0.75mm.toml"))
        .unwrap()
        .replace("relief_holes = false", "relief_holes = true")
        .replace(
            "name = \"polypropylene-0.75mm\"",
            "name = \"polypropylene-0.75mm-relief\"",
        );
    let profile = dir.join("relief.toml");
    std::fs::write(&profile, text).unwrap();
    let count_cuts = |out: &std::path::Path| {
        let svg = std::fs::read_to_string(out.join("stool-cut.svg")).unwrap();
        svg.matches("<path").count() + svg.matches("<polygon").count()
    };
    let plain = dir.join("plain");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--format",
        "svg",
        "--out",
        plain.to_str().unwrap(),
    ])
    .ok();
    let relieved = dir.join("relieved");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--format",
        "svg",
        "--profile",
        profile.to_str().unwrap(),
        "--out",
        relieved.to_str().unwrap(),
    ])
    .ok();
    let report: Value =
        serde_json::from_str(inspect(&path("samples/stool.toml"), &["--json"]).ok()).unwrap();
    let bending = report["thickness"]["after"]["bending"].as_u64().unwrap() as usize;
    assert!(bending > 0);
    assert_eq!(count_cuts(&relieved), count_cuts(&plain) + bending);
}
