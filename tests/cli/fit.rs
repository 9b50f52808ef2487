//! `tuckplot fit`: the design it writes is what its table says, and what inspect and plot
//! take; a target out of reach is exit 2 naming the constraint.

use super::util::temp_dir;
use super::util::{inspect, tuckplot};
use serde_json::Value;

/// The numbers of the table's first row: folded x, y, z and the pattern's w, h (mm).
fn first_row(table: &str) -> Vec<f64> {
    let row = table
        .lines()
        .find(|l| l.trim_start().starts_with("1 "))
        .expect("a first candidate");
    let cells: Vec<&str> = row.split_whitespace().collect();
    [1, 2, 3, 5, 6]
        .iter()
        .map(|&k| cells[k].parse().unwrap())
        .collect()
}

#[test]
fn the_fitted_stool_is_the_design_written_and_plots_on_one_sheet() {
    let dir = temp_dir("fit-stool");
    let file = dir.join("stool.toml");
    let args = [
        "fit", "--family", "stool", "--order", "8", "--sheet", "500x500", "--size", "220x150",
        "--out",
    ];
    let run = tuckplot(args.iter().copied().chain([file.to_str().unwrap()]));
    let table = run.ok().to_string();
    let first = std::fs::read(&file).unwrap();
    // The report of the written file: the figures of the table's first row.
    let report: Value = serde_json::from_str(inspect(&file, &["--json"]).ok()).unwrap();
    let size: Vec<f64> = report["size_3d_mm"]
        .as_array()
        .unwrap()
        .iter()
        .chain(report["size_cp_mm"].as_array().unwrap())
        .map(|v| v.as_f64().unwrap())
        .collect();
    for (shown, measured) in first_row(&table).iter().zip(&size) {
        assert!(
            (shown - measured).abs() <= 0.05 + 1e-9,
            "{shown} against {measured}"
        );
    }
    for (k, want) in [(0, 220.0), (1, 220.0), (2, 150.0)] {
        assert!((size[k] / want - 1.0).abs() <= 0.05, "{size:?}");
    }
    assert!(
        size[3] <= 476.0 && size[4] <= 476.0,
        "inside the margins: {size:?}"
    );
    assert_eq!(report["cp_valid"], true);
    assert_eq!(report["penetration_free"], true);
    let fins = report["fins"].as_array().unwrap();
    assert_eq!(fins.len(), 1);
    assert_eq!(fins[0]["class"], "tuck");
    // plot takes it, on one sheet.
    let out = dir.join("plot");
    tuckplot([
        "plot",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    let manifest: Value =
        serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["tiles"], serde_json::json!([1, 1]), "one sheet");
    // The same request, the same table and the same bytes.
    let again = tuckplot(args.iter().copied().chain([file.to_str().unwrap()]));
    assert_eq!(again.ok(), table);
    assert_eq!(std::fs::read(&file).unwrap(), first);
}

#[test]
fn a_target_out_of_reach_is_exit_2_with_the_constraint_and_no_file() {
    let dir = temp_dir("fit-unreachable");
    let file = dir.join("tall.toml");
    let run = tuckplot([
        "fit",
        "--family",
        "stool",
        "--order",
        "8",
        "--sheet",
        "200x200",
        "--size",
        "220x400",
        "--out",
        file.to_str().unwrap(),
    ]);
    let err = run.user_error();
    assert!(err.contains("unreachable: the sheet"), "{err}");
    assert!(err.contains("the closest found folds to"), "{err}");
    assert!(!file.exists());
    for (flag, value, says) in [
        ("--size", "0x150", "--size 0x150"),
        ("--order", "2", "--order 2"),
        ("--sheet", "20x20", "--sheet 20x20"),
    ] {
        let mut args = vec![
            "fit", "--family", "dome", "--order", "8", "--size", "220x150", "--sheet", "500x500",
        ];
        let at = args.iter().position(|a| *a == flag).unwrap();
        args[at + 1] = value;
        args.extend(["--out", file.to_str().unwrap()]);
        let err = tuckplot(&args).user_error().to_string();
        assert!(err.contains(says), "{flag} {value}: {err}");
        assert!(!file.exists());
    }
}

#[test]
fn ranked_by_strength_the_candidates_come_strongest_first_as_load_measures_them() {
    let dir = temp_dir("fit-strength");
    let file = dir.join("stool.toml");
    let run = tuckplot([
        "fit",
        "--family",
        "stool",
        "--order",
        "8",
        "--size",
        "220x150",
        "--rank",
        "strength",
        "--out",
        file.to_str().unwrap(),
    ]);
    let table = run.ok().to_string();
    // "holds 127.5 N at 4.75 mm" per row: every fitted stool holds, the stiffest first.
    let deflections: Vec<f64> = table
        .lines()
        .filter_map(|l| l.split(" holds 127.5 N at ").nth(1))
        .map(|rest| rest.split(" mm").next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(deflections.len(), 5, "{table}");
    assert!(
        deflections.windows(2).all(|w| w[0] <= w[1]),
        "{deflections:?}"
    );
    // The design written is the first, and `load` measures what the table says of it.
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(
        text.contains(&format!("it holds 127.5 N at {:.2} mm.", deflections[0])),
        "{text}"
    );
    let out = dir.join("load");
    let load = tuckplot([
        "load",
        file.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let report: Value = serde_json::from_str(load.ok()).unwrap();
    let measured = report["deflection_mm"].as_f64().unwrap();
    assert!((measured - deflections[0]).abs() <= 0.005, "{measured}");
    // Ranked by size, the first is another: the note says how much stiffer this one is.
    assert!(
        run.stderr
            .contains("ranked by strength, the first: it holds 127.5 N at")
            && run.stderr.contains("times as stiff at the load"),
        "{}",
        run.stderr
    );
}
