//! `tuckplot plot`: a design to plotter jobs (front, back, cut per sheet) and a manifest.

use super::args::*;
use super::common::*;
use super::guide::guide_pdf;
use std::path::PathBuf;
use tuckplot::ModelOptions;
use tuckplot::job::FlipAxis;
use tuckplot::plot::{Format, Manifest, PlotOptions};

/// Run `tuckplot plot`.
pub fn run(args: PlotArgs) -> anyhow::Result<()> {
    let PlotArgs {
        design,
        profile,
        device,
        sheet,
        flip_axis,
        format,
        out,
        margin_mm,
        guide,
        clamp_forces,
        tabs,
    } = args;
    not_stdout(out.as_deref(), "a plot (a folder of files)")?;
    let design = tuckplot::design::load(&design).map_err(user)?;
    let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
    tuckplot::plot::check_plottable(&model)
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    // The command line's profile is the user's own (relative to where they are); the design's
    // is found beside the design.
    let profile_name = match profile {
        Some(p) => p,
        None => design
            .profile()
            .map_err(user)?
            .unwrap_or_else(|| tuckplot::plot::DEFAULT_PROFILE.into()),
    };
    let device_name = device.unwrap_or_else(|| tuckplot::plot::DEFAULT_DEVICE.into());
    let mut material = tuckplot::profile::material(&profile_name).map_err(user)?;
    if let Some(n) = tabs {
        if n > 64 {
            return Err(user(format!("--tabs {n}: at most 64")));
        }
        material.tabs = n;
    }
    let device = tuckplot::profile::device(&device_name).map_err(user)?;
    let (w, h) = match sheet {
        Some(s) => parse_sheet(&s)?,
        None => design
            .sheet_mm()
            .unwrap_or(tuckplot::plot::DEFAULT_SHEET_MM),
    };
    let min_margin = tuckplot::stage::register::min_margin_mm();
    if !(margin_mm.is_finite() && margin_mm >= min_margin) {
        return Err(user(format!(
            "--margin-mm {}: at least {min_margin} mm (the pin holes, check marks and the orientation glyph live in it)",
            tuckplot::shown::number(margin_mm)
        )));
    }
    let options = PlotOptions {
        material,
        device,
        sheet_mm: glam::DVec2::new(w, h),
        flip_axis: match flip_axis {
            FlipArg::Vertical => FlipAxis::Vertical,
            FlipArg::Horizontal => FlipAxis::Horizontal,
        },
        margin_mm,
        overlap_mm: tuckplot::plot::OVERLAP_MM,
        clamp_forces,
        max_strokes: tuckplot::plot::MAX_STROKES,
    };
    let formats = formats_of(&format);
    if formats.contains(&Format::Hpgl) {
        tuckplot::plot::check_sheet_fits(options.sheet_mm, &options.device).map_err(user)?;
    }
    if guide || formats.contains(&Format::Pdf) {
        warn_pdf_text(&design.name);
    }
    let segs = tuckplot::plot::segments(&model);
    let in_file = |e| user(format!("{}: {e}", design.file.display()));
    tuckplot::plot::check_size(&segs).map_err(in_file)?;
    let step = 1.0 / options.device.units_per_mm;
    tuckplot::plot::check_resolution(&segs, step, &options.device.name).map_err(in_file)?;
    let plan = tuckplot::plot::plan(&segs, &design.name, &options).map_err(|e| match e {
        e @ (tuckplot::plot::PlotError::TooManyStrokes { .. }
        | tuckplot::plot::PlotError::NoSeamPlacement { .. }) => in_file(e),
        e => user(e),
    })?;
    for w in &plan.warnings {
        warn(&w.to_string());
    }
    for n in &plan.notes {
        note(&n.to_string());
    }
    let files = tuckplot::plot::render(&plan, &design.name, &formats, &options).map_err(user)?;
    let manifest = Manifest::new(&design.name, &options, &plan, &files);
    let out = out.unwrap_or_else(|| PathBuf::from("out").join(&design.name));
    let mut files = files;
    let mut manifest = manifest;
    if guide {
        let bytes = guide_pdf(
            &design,
            &model,
            tuckplot::guide::A4_MM,
            &options.material.name,
            (w, h),
            options.flip_axis,
            plan.tiling
                .as_ref()
                .map_or_else(Vec::new, |t| t.0.pieces.clone()),
        )?;
        let file = tuckplot::plot::OutputFile::guide(format!("{}-guide.pdf", design.name), bytes);
        manifest.files.push(file.entry.clone());
        files.push(file);
    }
    let inputs = [
        design.file.as_path(),
        std::path::Path::new(&profile_name),
        std::path::Path::new(&device_name),
    ];
    write_plot(&out, &files, &manifest, &inputs)?;
    Ok(())
}
