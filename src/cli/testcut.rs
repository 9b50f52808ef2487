//! `tuckplot testcut`: the calibration pattern for tuning a profile.

use super::args::*;
use super::common::*;
use std::path::PathBuf;
use tuckplot::job::FlipAxis;
use tuckplot::plot::{Format, Manifest, PlotOptions};

/// Run `tuckplot testcut`.
pub fn run(args: TestcutArgs) -> anyhow::Result<()> {
    let TestcutArgs {
        profile,
        device,
        format,
        out,
        clamp_forces,
    } = args;
    not_stdout(out.as_deref(), "a testcut (a folder of files)")?;
    let inputs = [PathBuf::from(&profile), PathBuf::from(&device)];
    let material = tuckplot::profile::material(&profile).map_err(user)?;
    let device = tuckplot::profile::device(&device).map_err(user)?;
    let name = format!("testcut-{}-{}", material.name, device.name);
    let options = PlotOptions {
        material,
        device,
        sheet_mm: glam::DVec2::splat(tuckplot::testcut::TESTCUT_SHEET_MM),
        flip_axis: FlipAxis::Vertical,
        margin_mm: tuckplot::plot::DEFAULT_MARGIN_MM,
        overlap_mm: tuckplot::plot::OVERLAP_MM,
        clamp_forces,
        max_strokes: tuckplot::plot::MAX_STROKES,
    };
    let formats = formats_of(&format);
    if formats.contains(&Format::Pdf) {
        warn_pdf_text(&name);
    }
    let plan = tuckplot::testcut::testcut_plan(&name, &options).map_err(user)?;
    for w in &plan.warnings {
        warn(&w.to_string());
    }
    for n in &plan.notes {
        note(&n.to_string());
    }
    let files = tuckplot::plot::render(&plan, &name, &formats, &options).map_err(user)?;
    let manifest = Manifest::new(&name, &options, &plan, &files);
    let out = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    write_plot(&out, &files, &manifest, &[&inputs[0], &inputs[1]])?;
    Ok(())
}
