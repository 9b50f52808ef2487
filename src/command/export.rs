//! `export`: the crease pattern or the folded form in an interchange format, one file.

use super::deliver::{Destination, Written, default_folder, single};
use super::{CommandError, in_file, input, internal};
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
}

impl ExportRequest {
    /// `format`, into the design's folder.
    pub fn new(format: ExportFormat) -> ExportRequest {
        ExportRequest {
            format,
            out: Destination::Default,
        }
    }
}

/// Export `design` as `request` says.
pub fn run(design: &Design, request: &ExportRequest) -> Result<Written, CommandError> {
    let model = crate::build(design, &crate::ModelOptions::default()).map_err(input)?;
    let segs = crate::plot::segments(&model);
    crate::plot::check_resolution(&segs, EXPORT_STEP_MM, "the exported numbers")
        .map_err(in_file(&design.file))?;
    let sheet = crate::interchange::Sheet::new(&design.name, &model.pattern);
    let text = match request.format {
        ExportFormat::Fold => crate::interchange::fold(&sheet),
        ExportFormat::Svg => crate::interchange::svg(&sheet),
        ExportFormat::Cp => crate::interchange::cp(&sheet),
        ExportFormat::Obj => crate::preview::obj(&model.pattern, &design.name),
        ExportFormat::Stl => crate::interchange::stl(&sheet),
        ExportFormat::Svg3d => {
            Ok(crate::render::folded_svg(&design.name, &model).map_err(in_file(&design.file))?)
        }
    };
    // A non-finite number is a bug upstream, not the user's: nothing is written.
    let text = text.map_err(|e| internal("internal error", e))?;
    let name = format!("{}.{}", design.name, request.format.extension());
    single(
        &request.out,
        || default_folder(&design.name).join(name),
        text.into_bytes(),
        &[&design.file],
    )
}
