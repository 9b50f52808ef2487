//! `tuckplot plot`: a design to plotter jobs (front, back, cut per sheet) and a manifest.

use super::args::*;
use super::common::*;
use tuckplot::command::plot::PlotRequest;

/// Run `tuckplot plot`.
pub fn run(args: PlotArgs) -> anyhow::Result<()> {
    not_stdout(args.out.as_deref(), "a plot (a folder of files)")?;
    let design = tuckplot::design::load(&args.design).map_err(user)?;
    let request = PlotRequest {
        profile: args.profile,
        device: args.device,
        sheet_mm: args.sheet.as_deref().map(parse_sheet).transpose()?,
        flip_axis: args.flip_axis,
        formats: args.format,
        margin_mm: margin(args.margin_mm)?,
        guide: args.guide,
        clamp_forces: args.clamp_forces,
        tabs: args.tabs,
        out: args.out,
    };
    let done = tuckplot::command::plot::run(&design, &request).map_err(failed)?;
    print_remarks(&done.remarks);
    report_commit(&done.written.committed)?;
    write_stdout(&done.summary())
}
