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
        ExportFormat::Svg3d => Ok(shaded_svg(&design.name, &model)),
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

/// The folded form shaded and seen obliquely, 160 mm wide.
fn shaded_svg(name: &str, model: &tuckplot::Model) -> String {
    let classes: Vec<&str> = model.fins.iter().map(|f| f.fin.class.as_str()).collect();
    let view = tuckplot::render::View::oblique(35f64.to_radians(), 30f64.to_radians());
    let picture = tuckplot::render::picture(&model.pattern, &classes, view);
    tuckplot::render::svg(&picture, 160.0, &format!("{name}, folded"))
}
