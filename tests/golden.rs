//! Golden files of the writers: the testcut pattern on a unit-scale device (1 plotter unit per
//! mm) so every HPGL number can be checked by hand. `UPDATE_GOLDEN=1 cargo test --test golden`
//! rewrites them; look at the diff (and render the PDF) before committing.

use glam::DVec2;
use std::path::PathBuf;
use tuckplot::plot::{Format, PlotOptions, render};
use tuckplot::profile::{self, Origin};
use tuckplot::testcut::{TESTCUT_SHEET_MM, testcut_plan};

fn options() -> PlotOptions {
    let mut device = profile::device("generic-hpgl").unwrap();
    device.motion.units_per_mm = 1.0;
    device.motion.origin = Origin::LowerLeft;
    PlotOptions {
        sheet_mm: DVec2::splat(TESTCUT_SHEET_MM),
        ..PlotOptions::new(profile::material("paper-160gsm").unwrap(), device)
    }
}

fn outputs() -> Vec<(String, Vec<u8>)> {
    let o = options();
    let p = testcut_plan("golden", &o).unwrap();
    render(&p, "golden", &[Format::Dxf, Format::Hpgl, Format::Pdf], &o)
        .unwrap()
        .into_iter()
        .map(|f| (f.name, f.bytes))
        .collect()
}

#[test]
fn writers_match_their_golden_files() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let update = std::env::var("UPDATE_GOLDEN").is_ok_and(|v| v == "1");
    let files = outputs();
    assert_eq!(
        files.len(),
        10,
        "front, back and cut in three formats, and the interchange DXF"
    );
    for (name, bytes) in &files {
        let path = dir.join(name);
        if update {
            std::fs::write(&path, bytes).unwrap();
            continue;
        }
        let golden = std::fs::read(&path)
            .unwrap_or_else(|_| panic!("missing golden file {name}; run with UPDATE_GOLDEN=1"));
        assert!(
            golden == *bytes,
            "{name} differs from its golden file (UPDATE_GOLDEN=1 to regenerate, then review the diff)"
        );
    }
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    assert_eq!(outputs(), outputs());
}

#[test]
fn the_golden_comparison_can_fail() {
    // A changed setting must change the bytes, or the golden test proves nothing.
    let mut o = options();
    o.material.mountain.force_g += 1.0;
    let p = testcut_plan("golden", &o).unwrap();
    let changed: Vec<(String, Vec<u8>)> = render(&p, "golden", &[Format::Hpgl], &o)
        .unwrap()
        .into_iter()
        .map(|f| (f.name, f.bytes))
        .collect();
    let base: Vec<(String, Vec<u8>)> = outputs()
        .into_iter()
        .filter(|(n, _)| n.ends_with(".hpgl"))
        .collect();
    assert_ne!(changed, base);
}

#[test]
fn exporters_match_their_golden_files() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let update = std::env::var("UPDATE_GOLDEN").is_ok_and(|v| v == "1");
    let design = tuckplot::design::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("samples/flap-quad.toml"),
    )
    .unwrap();
    let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
    let sheet = tuckplot::interchange::Sheet::new(&design.name, &model.pattern);
    let files = [
        (
            "flap-quad.fold",
            tuckplot::interchange::fold(&sheet).unwrap(),
        ),
        ("flap-quad.svg", tuckplot::interchange::svg(&sheet).unwrap()),
        ("flap-quad.cp", tuckplot::interchange::cp(&sheet).unwrap()),
    ];
    for (name, text) in files {
        let path = dir.join(name);
        if update {
            std::fs::write(&path, &text).unwrap();
            continue;
        }
        let golden =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("missing golden file {name}"));
        assert!(
            golden == text,
            "{name} differs from its golden file (UPDATE_GOLDEN=1 to regenerate)"
        );
    }
}
