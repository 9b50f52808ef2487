//! `tuckplot export`: the crease pattern or the folded shape in an interchange format.

use super::args::*;
use super::common::*;
use anyhow::Context;
use std::path::PathBuf;
use tuckplot::ModelOptions;
use tuckplot::interchange::ExportFormat;

/// Run `tuckplot export`.
pub fn run(args: ExportArgs) -> anyhow::Result<()> {
    let ExportArgs {
        design,
        format,
        out,
    } = args;
    let design = tuckplot::design::load(&design).map_err(user)?;
    let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
    let segs = tuckplot::plot::segments(&model);
    tuckplot::plot::check_resolution(&segs, EXPORT_STEP_MM, "the exported numbers")
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    let sheet = tuckplot::interchange::Sheet::new(&design.name, &model.pattern);
    let ext = format.extension();
    let text = match format {
        ExportFormat::Fold => tuckplot::interchange::fold(&sheet),
        ExportFormat::Svg => tuckplot::interchange::svg(&sheet),
        ExportFormat::Cp => tuckplot::interchange::cp(&sheet),
        ExportFormat::Obj => tuckplot::preview::obj(&model.pattern, &design.name),
        ExportFormat::Stl => tuckplot::interchange::stl(&sheet),
        ExportFormat::Svg3d => Ok(tuckplot::render::folded_svg(&design.name, &model)
            .map_err(|e| user(format!("{}: {e}", design.file.display())))?),
    };
    // A non-finite number is a bug upstream, not the user's: exit 1, nothing written.
    let text = text.context("internal error")?;
    let path = out.unwrap_or_else(|| {
        PathBuf::from("out")
            .join(&design.name)
            .join(format!("{}.{ext}", design.name))
    });
    not_an_input(&path, &[&design.file])?;
    write_single(&path, text.as_bytes())?;
    Ok(())
}
