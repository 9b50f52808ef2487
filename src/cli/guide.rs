//! `tuckplot guide`: the printable fold guide of a design.

use super::args::GuideArgs;
use super::common::*;
use std::path::PathBuf;
use tuckplot::ModelOptions;
use tuckplot::job::FlipAxis;

/// Run `tuckplot guide`.
pub fn run(args: GuideArgs) -> anyhow::Result<()> {
    let GuideArgs { design, paper, out } = args;
    let paper = match paper.to_ascii_lowercase().as_str() {
        "a4" => tuckplot::guide::A4_MM,
        "a3" => (297.0, 420.0),
        "letter" => (215.9, 279.4),
        other => parse_sheet(other)
            .map_err(|_| user(format!("--paper {paper}: a4, letter, a3 or WxH in mm")))?,
    };
    let design = tuckplot::design::load(&design).map_err(user)?;
    let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
    // A guide folds what a plot would cut: an invalid, untucked or penetrating design
    // has no guide either.
    tuckplot::plot::check_plottable(&model)
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    let segs = tuckplot::plot::segments(&model);
    tuckplot::plot::check_resolution(&segs, GUIDE_STEP_MM, "the printed guide")
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    // The cover names the profile as the design writes it.
    let material = design
        .fabrication
        .as_ref()
        .and_then(|f| f.profile.clone())
        .unwrap_or_else(|| tuckplot::plot::DEFAULT_PROFILE.into());
    let sheet = design
        .sheet_mm()
        .unwrap_or(tuckplot::plot::DEFAULT_SHEET_MM);
    warn_pdf_text(&design.name);
    let bytes = guide_pdf(
        &design,
        &model,
        paper,
        &material,
        sheet,
        FlipAxis::Vertical,
        Vec::new(),
    )?;
    let path = out.unwrap_or_else(|| {
        PathBuf::from("out")
            .join(&design.name)
            .join(format!("{}-guide.pdf", design.name))
    });
    not_an_input(&path, &[&design.file])?;
    write_single(&path, &bytes)?;
    Ok(())
}

/// The fold guide PDF of a built model.
pub fn guide_pdf(
    design: &tuckplot::Design,
    model: &tuckplot::Model,
    paper: (f64, f64),
    material: &str,
    sheet: (f64, f64),
    flip_axis: FlipAxis,
    pieces: Vec<tuckplot::stage::seams::Piece>,
) -> anyhow::Result<Vec<u8>> {
    let mut info =
        tuckplot::guide::GuideInfo::of(&design.name, model, paper, material, sheet, flip_axis);
    info.pieces = pieces;
    let pages = tuckplot::guide::pages(&model.pattern, &info)
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    let refs: Vec<&tuckplot::job::Job> = pages.iter().collect();
    tuckplot::write::pdf::write(&refs, &format!("{} fold guide", design.name)).map_err(user)
}
