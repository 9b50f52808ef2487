//! `export` and `guide`: every format of every sample, papers, page budgets, names the PDF
//! font cannot show.

use super::inspect::report;
use super::util::{path, temp_dir, tomls, tuckplot};
use serde_json::Value;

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
    let manifest = std::fs::read_to_string(plot.join("manifest.json")).unwrap();
    assert!(manifest.contains("flap-quad-guide.pdf"));
    // The plot's guide draws the scores where the plot's own thickness solve put them: the
    // same guide, to the byte, as `guide` solving it again.
    let alone = out.join("alone.pdf");
    tuckplot([
        "guide",
        "samples/flap-quad.toml",
        "--out",
        alone.to_str().unwrap(),
    ])
    .ok();
    let with_plot = std::fs::read(plot.join("flap-quad-guide.pdf")).unwrap();
    assert!(with_plot.starts_with(b"%PDF"));
    assert_eq!(with_plot, std::fs::read(&alone).unwrap());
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
