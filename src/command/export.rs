//! `export`: the crease pattern or the folded form in an interchange format, one file.

use super::deliver::{Destination, Written, default_folder, single};
use super::{CommandError, Remark, in_file, internal};
use crate::Design;
use crate::interchange::ExportFormat;

/// The smallest line an export keeps apart (its writers give a micrometre or finer, the SVG
/// size a micrometre).
pub const EXPORT_STEP_MM: f64 = 0.001;

/// What to export.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportRequest {
    /// The format.
    pub format: ExportFormat,
    /// Where it goes (`out/<design>/<design>.<ext>` by default).
    pub out: Destination,
    /// Increments of the fold path a FOLD file carries as frames (0: none).
    pub fold_states: usize,
}

impl ExportRequest {
    /// `format`, into the design's folder.
    pub fn new(format: ExportFormat) -> ExportRequest {
        ExportRequest {
            format,
            out: Destination::Default,
            fold_states: crate::mechanics::DEFAULT_STATES,
        }
    }
}

/// What an export did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportOutcome {
    /// What the user should know (a fold path that falls short of the folded form).
    pub remarks: Vec<Remark>,
    /// The file written (or its bytes for standard output).
    pub written: Written,
}

/// Export `design` as `request` says.
pub fn run(design: &Design, request: &ExportRequest) -> Result<ExportOutcome, CommandError> {
    if request.fold_states > crate::mechanics::MAX_STATES {
        return Err(CommandError::Input(format!(
            "a fold path has at most {} increments ({} asked)",
            crate::mechanics::MAX_STATES,
            request.fold_states
        )));
    }
    let (model, chosen) = super::built(design, &crate::ModelOptions::default())?;
    let segs = crate::plot::segments(&model);
    crate::plot::check_resolution(&segs, EXPORT_STEP_MM, "the exported numbers")
        .map_err(in_file(&design.file))?;
    let mut sheet = crate::interchange::Sheet::new(&design.name, &model.pattern);
    let mut remarks = chosen;
    // The fold path of a design a plot would cut (an untucked or invalid one is no sheet to fold).
    let foldable = crate::plot::check_plottable(&model).is_ok();
    if request.format == ExportFormat::Fold && request.fold_states > 0 && foldable {
        match super::folding::path_of(design, &model, request.fold_states)? {
            Ok(path) => {
                if !path.reaches_folded_form() {
                    remarks.push(Remark::Warning(format!(
                        "the simulated fold path does not reach the folded form ({:.1} mm off at \
                         the end, {} face crossings on the way); its frames are what the \
                         simulation found",
                        path.final_distance_mm,
                        path.states.iter().map(|s| s.crossings).sum::<usize>()
                    )));
                }
                sheet = sheet.with_path(&path);
            }
            Err(e) => remarks.push(Remark::Warning(format!("no fold path frames: {e}"))),
        }
    }
    let text = match request.format {
        ExportFormat::Fold => crate::interchange::fold(&sheet),
        ExportFormat::Svg => crate::interchange::svg(&sheet),
        ExportFormat::Cp => crate::interchange::cp(&sheet),
        ExportFormat::Obj => crate::preview::folded_obj(&model, &design.name),
        ExportFormat::Stl => crate::interchange::stl(&sheet),
        ExportFormat::Svg3d => {
            Ok(crate::render::folded_svg(&design.name, &model).map_err(in_file(&design.file))?)
        }
    };
    // A non-finite number is a bug upstream, not the user's: nothing is written.
    let text = text.map_err(|e| internal("internal error", e))?;
    let name = format!("{}.{}", design.name, request.format.extension());
    let written = single(
        &request.out,
        || default_folder(&design.name).join(name),
        text.into_bytes(),
        &[&design.file],
    )?;
    Ok(ExportOutcome { remarks, written })
}
