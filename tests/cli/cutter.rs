//! Every cutter as written (issue 27): a device with one tool holder, the layers a CAM user
//! maps, the DXF header readers print by, SVG jobs that stay registered in any importer.

use super::util::{path, s, sandbox, tomls, tuckplot};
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
    // Each rung is its own DXF layer in a colour of its own, and its force, with the level the
    // device is sent, is lettered on the material (the drawn strokes are as long as the
    // lettering of the expected texts).
    let file = |side: &str| {
        std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| p.to_string_lossy().ends_with(&format!("-{side}.dxf")))
            .unwrap()
    };
    let front = dxf::Drawing::load_file(file("front")).unwrap();
    let back = dxf::Drawing::load_file(file("back")).unwrap();
    let mut colours = std::collections::BTreeSet::new();
    for (drawing, kind) in [(&front, "MOUNTAIN"), (&back, "VALLEY")] {
        for k in 1..=5 {
            let name = format!("SCORE_{kind}_R{k}");
            let layer = drawing
                .layers()
                .find(|l| l.name == name)
                .unwrap_or_else(|| panic!("{name}"));
            assert!(
                colours.insert(layer.color.index().unwrap()),
                "{name}: a colour of its own"
            );
            assert_eq!(
                drawing
                    .entities()
                    .filter(|e| e.common.layer == name)
                    .count(),
                1,
                "{name}"
            );
        }
    }
    let drawn: f64 = front
        .entities()
        .filter(|e| e.common.layer == "CHECK_MARKS")
        .map(|e| match &e.specific {
            dxf::entities::EntityType::LwPolyline(p) => p
                .vertices
                .windows(2)
                .map(|w| ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2)).sqrt())
                .sum::<f64>(),
            _ => 0.0,
        })
        .sum();
    let texts = [
        "M 126 FS18",
        "M 153 FS22",
        "M 180 FS26",
        "M 207 FS30",
        "M 234 FS31",
        "V 140 FS20",
        "V 170 FS24",
        "V 200 FS29",
        "V 230 FS31",
        "V 260 FS31",
        // The hinge strip's lever arm: its marks and its letter.
        "20",
        "40",
        "60",
        "80",
        "K",
    ];
    let ticks = 4.0 * 2.5;
    let expected: f64 = ticks
        + texts
            .iter()
            .flat_map(|t| {
                tuckplot::stage::lettering::text_paths(t, glam::DVec2::ZERO, glam::DVec2::X, 2.0)
            })
            .map(|p| p.length())
            .sum::<f64>();
    assert!(
        (drawn - expected).abs() < 1e-3,
        "lettered {drawn} mm, the forces {expected} mm"
    );
    // A device that takes grams sends each rung its own force: no warning, no level.
    let grams = tuckplot(["testcut", "--format", "dxf", "--out", s(&dir.join("g"))]);
    grams.ok();
    assert!(!grams.stderr.contains("alike"), "{}", grams.stderr);
}

/// A segment, mm.
type Line = ([f64; 2], [f64; 2]);

/// The scored creases (mountains and valleys) of a sample, CP frame, from its FOLD export, and
/// the pattern's bounding-box minimum.
fn scored_creases(sample: &Path) -> (Vec<Line>, [f64; 2]) {
    let fold: serde_json::Value = serde_json::from_str(
        tuckplot(["export", s(sample), "--format", "fold", "--out", "-"]).ok(),
    )
    .unwrap();
    let xy = |v: &serde_json::Value| [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()];
    let coords: Vec<[f64; 2]> = fold["vertices_coords"]
        .as_array()
        .unwrap()
        .iter()
        .map(xy)
        .collect();
    let lo = coords
        .iter()
        .fold([f64::INFINITY; 2], |m, c| [m[0].min(c[0]), m[1].min(c[1])]);
    let creases = fold["edges_vertices"]
        .as_array()
        .unwrap()
        .iter()
        .zip(fold["edges_assignment"].as_array().unwrap())
        .filter(|(_, a)| a == &"M" || a == &"V")
        .map(|(e, _)| {
            (
                coords[e[0].as_u64().unwrap() as usize],
                coords[e[1].as_u64().unwrap() as usize],
            )
        })
        .collect();
    (creases, lo)
}

/// Whether segment `a b` meets the rectangle `[x0, y0, x1, y1]` (Liang-Barsky).
fn meets(a: [f64; 2], b: [f64; 2], r: [f64; 4]) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d[0], a[0] - r[0]),
        (d[0], r[2] - a[0]),
        (-d[1], a[1] - r[1]),
        (d[1], r[3] - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    t0 <= t1
}

/// Whether segments `a b` and `c d` cross or touch.
fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

/// The paths of one layer group of a cutter SVG, in the sheet frame (y up), and whether each
/// is closed.
fn svg_group(svg: &str, group: &str, height: f64) -> Vec<(Vec<[f64; 2]>, bool)> {
    let Some(start) = svg.find(&format!("<g id=\"{group}\"")) else {
        return Vec::new();
    };
    let body = &svg[start..start + svg[start..].find("</g>").unwrap()];
    body.split(" d=\"")
        .skip(1)
        .map(|d| {
            let d = &d[..d.find('"').unwrap()];
            let points = d
                .split(['M', 'L', 'Z'])
                .filter_map(|p| {
                    let (x, y) = p.trim().split_once(',')?;
                    Some([
                        x.parse::<f64>().unwrap(),
                        height - y.parse::<f64>().unwrap(),
                    ])
                })
                .collect();
            (points, d.trim_end().ends_with('Z'))
        })
        .collect()
}

#[test]
fn tiled_glue_laps_and_lettering_keep_off_the_scored_creases_on_every_sample() {
    // Every sample that plots, on 300 mm and 12 in sheets: no scored crease runs within a glue
    // lap (the manifest's pieces, in the frame of the pattern's bounding-box minimum), and no
    // drawn mark of a front (ids, ticks) crosses a crease. Before, the laps sat on the centre
    // lines, on the stool's mountains at 234.31 mm.
    let dir = sandbox("cutter-laps");
    let mut tiled = 0;
    for sample in tomls("samples") {
        let (creases, lo) = scored_creases(&sample);
        for sheet in ["300x300", "12x12in"] {
            let out = dir.join(format!(
                "{}-{sheet}",
                sample.file_stem().unwrap().to_str().unwrap()
            ));
            let run = tuckplot([
                "plot",
                s(&sample),
                "--sheet",
                sheet,
                "--format",
                "svg",
                "--out",
                s(&out),
            ]);
            if run.code == Some(2)
                && (run.stderr.contains("invalid_crease_pattern")
                    || run.stderr.contains("untucked_blank"))
            {
                continue;
            }
            run.ok();
            let m = manifest(&out);
            let pieces = m["pieces"].as_array().expect("tiled: pieces");
            assert_eq!(pieces.len(), 4, "{sample:?} {sheet}");
            tiled += 1;
            let side = m["sheet_mm"][1].as_f64().unwrap();
            let rect = |v: &serde_json::Value| -> [f64; 4] {
                let r: Vec<f64> = v
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect();
                [r[0] + lo[0], r[1] + lo[1], r[2] + lo[0], r[3] + lo[1]]
            };
            for piece in pieces {
                let id = piece["id"].as_str().unwrap();
                let laps: Vec<[f64; 4]> = piece["laps_mm"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|l| rect(&l["rect_mm"]))
                    .collect();
                for lap in &laps {
                    for (a, b) in &creases {
                        assert!(
                            !meets(*a, *b, *lap),
                            "{sample:?} {sheet}: {id}: crease {a:?}-{b:?} in lap {lap:?}"
                        );
                    }
                }
                // The front's marks, back in the CP frame: the piece's extent starts at the margin.
                let extent = laps.iter().fold(rect(&piece["rect_mm"]), |e, l| {
                    [
                        e[0].min(l[0]),
                        e[1].min(l[1]),
                        e[2].max(l[2]),
                        e[3].max(l[3]),
                    ]
                });
                let name = m["name"].as_str().unwrap();
                let front =
                    std::fs::read_to_string(out.join(format!("{name}-front-{id}.svg"))).unwrap();
                let marks = svg_group(&front, "CHECK_MARKS", side);
                assert!(!marks.is_empty(), "{sample:?} {sheet}: {id} has marks");
                let to_cp = |p: &[f64; 2]| [p[0] - 12.0 + extent[0], p[1] - 12.0 + extent[1]];
                for (points, _) in &marks {
                    for w in points.windows(2) {
                        let (p, q) = (to_cp(&w[0]), to_cp(&w[1]));
                        for (a, b) in &creases {
                            assert!(
                                !cross(p, q, *a, *b),
                                "{sample:?} {sheet}: {id}: mark {p:?}-{q:?} crosses crease {a:?}-{b:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    assert_eq!(tiled, 12, "six samples on two sheets");
}

#[test]
fn every_tiled_piece_is_cut_as_closed_loops_in_every_format() {
    // The stool on 300 mm: each piece's cut (outline and seams together) is closed loops: SVG
    // paths end in Z, DXF polylines are closed, and each HPGL pass comes back to its start and
    // runs on by the overcut.
    let dir = sandbox("cutter-closed-cuts");
    let out = dir.join("out");
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--sheet",
        "300x300",
        "--out",
        s(&out),
    ])
    .ok();
    for id in ["A1", "A2", "B1", "B2"] {
        let svg = std::fs::read_to_string(out.join(format!("stool-cut-{id}.svg"))).unwrap();
        let cuts = svg_group(&svg, "CUT", 300.0);
        assert_eq!(cuts.len(), 1, "{id}: one loop");
        assert!(
            cuts.iter().all(|(_, closed)| *closed),
            "{id}: closed in SVG"
        );
        let dxf = dxf::Drawing::load_file(out.join(format!("stool-cut-{id}.dxf"))).unwrap();
        let polylines: Vec<bool> = dxf
            .entities()
            .filter(|e| e.common.layer == "CUT")
            .map(|e| match &e.specific {
                dxf::entities::EntityType::LwPolyline(p) => p.is_closed(),
                other => panic!("{id}: a cut that is not a polyline: {other:?}"),
            })
            .collect();
        assert_eq!(polylines, vec![true], "{id}: one closed DXF polyline");
        let hpgl = std::fs::read_to_string(out.join(format!("stool-cut-{id}.hpgl"))).unwrap();
        let strokes: Vec<&str> = hpgl
            .split("PU")
            .skip(1)
            .filter(|c| c.contains("PD"))
            .collect();
        assert_eq!(strokes.len(), 2, "{id}: two passes of one stroke");
        for stroke in strokes {
            let numbers: Vec<i64> = stroke
                .split(|c: char| !(c.is_ascii_digit() || c == '-'))
                .filter(|t| !t.is_empty())
                .map(|t| t.parse().unwrap())
                .collect();
            let points: Vec<(i64, i64)> = numbers.chunks(2).map(|c| (c[0], c[1])).collect();
            let start = points[0];
            let back = points[1..]
                .iter()
                .position(|p| *p == start)
                .expect("comes back to its start");
            assert!(
                back + 2 < points.len(),
                "{id}: runs on past the start (overcut)"
            );
        }
    }
}
