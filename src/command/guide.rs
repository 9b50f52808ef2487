//! `guide`: the printable fold guide of a design, one PDF.

use super::deliver::{Destination, Written, default_folder, single};
use super::{CommandError, Remark, in_file, input, pdf_text_warning};
use crate::job::FlipAxis;
use crate::{Design, Model};

/// The smallest line a printed guide shows (a hundredth of a millimetre, under a printer's dot).
pub const GUIDE_STEP_MM: f64 = 0.01;

/// What guide to print; [`GuideRequest::new`] has the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct GuideRequest {
    /// The paper, mm (width, height).
    pub paper_mm: (f64, f64),
    /// Where the PDF goes (`out/<design>/<design>-guide.pdf` by default).
    pub out: Destination,
}

impl GuideRequest {
    /// A4, into the design's folder.
    pub fn new() -> GuideRequest {
        GuideRequest {
            paper_mm: crate::guide::A4_MM,
            out: Destination::Default,
        }
    }
}

impl Default for GuideRequest {
    fn default() -> Self {
        GuideRequest::new()
    }
}

/// What a guide run wrote.
#[derive(Debug, Clone)]
pub struct GuideOutcome {
    /// What the user should know (a name the PDF's font cannot show).
    pub remarks: Vec<Remark>,
    /// The PDF written (or its bytes for standard output).
    pub written: Written,
}

/// Print the fold guide of `design`.
pub fn run(design: &Design, request: &GuideRequest) -> Result<GuideOutcome, CommandError> {
    let (model, chosen) = super::built(design, &crate::ModelOptions::default())?;
    // A guide folds what a plot would cut: an invalid, untucked or penetrating design has no
    // guide either.
    crate::plot::check_plottable(&model).map_err(in_file(&design.file))?;
    let segs = crate::plot::segments(&model);
    crate::plot::check_resolution(&segs, GUIDE_STEP_MM, "the printed guide")
        .map_err(in_file(&design.file))?;
    let material = super::folding::material_of(design)?;
    let sheet = design.sheet_mm().unwrap_or(crate::plot::DEFAULT_SHEET_MM);
    let mut remarks = chosen;
    remarks.extend(pdf_text_warning(&design.name));
    let bytes = pdf(
        design,
        &model,
        request.paper_mm,
        &material,
        sheet,
        FlipAxis::Vertical,
        None,
    )?;
    let name = format!("{}-guide.pdf", design.name);
    let written = single(
        &request.out,
        || default_folder(&design.name).join(name),
        bytes,
        &[&design.file],
    )?;
    Ok(GuideOutcome { remarks, written })
}

/// The fold guide PDF of a built model; `plot`: the plot it goes with, whose pieces (when
/// tiled) get a page of their own and whose thickness solve places the scores (else solved here).
pub(crate) fn pdf(
    design: &Design,
    model: &Model,
    paper: (f64, f64),
    material: &crate::profile::Material,
    sheet: (f64, f64),
    flip_axis: FlipAxis,
    plot: Option<&crate::plot::Plan>,
) -> Result<Vec<u8>, CommandError> {
    let name = &design.name;
    let solved = plot.map(|p| p.thickness.clone());
    let mut info =
        crate::guide::GuideInfo::of(name, model, paper, material, sheet, flip_axis, solved);
    info.pieces = plot
        .and_then(|p| p.tiling.as_ref())
        .map_or_else(Vec::new, |t| t.0.pieces.clone());
    // The sequence shows the simulated path; a sheet that does not settle shows the folded form.
    info.path = super::folding::path_of(design, model, crate::mechanics::DEFAULT_STATES)?.ok();
    let pages = crate::guide::pages(&model.pattern, &info).map_err(in_file(&design.file))?;
    let refs: Vec<&crate::write::page::Page> = pages.iter().collect();
    crate::write::pdf::write(&refs, &format!("{} fold guide", design.name)).map_err(input)
}
