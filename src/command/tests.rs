use super::export::ExportRequest;
use super::guide::GuideRequest;
use super::plot::PlotRequest;
use super::*;
use crate::interchange::ExportFormat;
use crate::plot::Format;

fn sample(name: &str) -> crate::Design {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("samples")
        .join(format!("{name}.toml"));
    crate::design::load(&path).unwrap()
}

fn folder(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("tuckplot-command-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn a_plot_writes_every_file_its_manifest_lists_and_nothing_else() {
    let out = folder("plot");
    let request = PlotRequest {
        formats: vec![Format::Svg, Format::Hpgl, Format::Svg],
        out: Some(out.clone()),
        ..PlotRequest::new()
    };
    let done = plot::run(&sample("dome"), &request).unwrap();
    let mut listed: Vec<String> = done.manifest.files.iter().map(|e| e.file.clone()).collect();
    listed.push("manifest.json".into());
    let written: Vec<String> = done
        .written
        .paths
        .iter()
        .map(|p| p.strip_prefix(&out).unwrap().display().to_string())
        .collect();
    assert_eq!(written, listed);
    let mut on_disk: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    on_disk.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    assert_eq!(on_disk, sorted);
    // A format asked twice is written once; the dome's front, back and cut in SVG and HPGL.
    assert_eq!(listed.iter().filter(|n| n.ends_with(".svg")).count(), 3);
    assert_eq!(listed.iter().filter(|n| n.ends_with(".hpgl")).count(), 3);
    assert!(done.summary().contains("run order:\n  1. dome-front:"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_request_out_of_range_is_the_users_mistake_and_writes_nothing() {
    let out = folder("refused");
    let request = PlotRequest {
        margin_mm: 1.0,
        out: Some(out.clone()),
        ..PlotRequest::new()
    };
    let err = plot::run(&sample("dome"), &request).unwrap_err();
    assert!(
        matches!(&err, CommandError::Input(m) if m.starts_with("margin 1 mm: at least")),
        "{err}"
    );
    let request = PlotRequest {
        tabs: Some(plot::MAX_TABS + 1),
        out: Some(out.clone()),
        ..PlotRequest::new()
    };
    assert_eq!(
        plot::run(&sample("dome"), &request).unwrap_err(),
        CommandError::Input("tabs 65: at most 64".into())
    );
    assert!(!out.exists());
}

#[test]
fn standard_output_gets_the_bytes_and_no_file_is_written() {
    let design = sample("dome");
    let request = ExportRequest {
        out: Destination::Stdout,
        ..ExportRequest::new(ExportFormat::Cp)
    };
    let written = export::run(&design, &request).unwrap().written;
    assert!(written.paths.is_empty());
    let text = String::from_utf8(written.stdout.unwrap()).unwrap();
    // ORIPA lines: a kind and four coordinates, one per crease of the pattern.
    let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
    assert_eq!(text.lines().count(), model.pattern.creases.len());
    let request = GuideRequest {
        out: Destination::Stdout,
        ..GuideRequest::new()
    };
    let done = guide::run(&design, &request).unwrap();
    assert!(done.written.stdout.unwrap().starts_with(b"%PDF-"));
}

#[test]
fn an_output_that_is_an_input_is_refused() {
    let design = sample("dome");
    let request = ExportRequest {
        out: Destination::Path(design.file.clone()),
        ..ExportRequest::new(ExportFormat::Fold)
    };
    let err = export::run(&design, &request).unwrap_err();
    assert!(
        matches!(&err, CommandError::Input(m) if m.contains("that is an input file")),
        "{err}"
    );
}
