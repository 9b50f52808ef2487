//! `tuckplot plot`: a design to plotter jobs (front, back, cut per sheet) and a manifest.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::plot::PlotRequest;
use tuckplot::job::FlipAxis;
use tuckplot::plot::Format;

/// The arguments of `tuckplot plot`.
#[derive(clap::Args)]
pub struct PlotArgs {
    /// The design file.
    pub design: PathBuf,
    /// Material profile: a built-in name (see `tuckplot profiles`) or a TOML file.
    #[arg(long)]
    pub profile: Option<String>,
    /// Device profile: a built-in name or a TOML file.
    #[arg(long)]
    pub device: Option<String>,
    /// Stock sheet: WxH in mm (500x500), in inches (12x12in, 12x24in: cutter mats) or a4,
    /// a3, a2.
    #[arg(long, value_name = "WxH")]
    pub sheet: Option<String>,
    /// The line the sheet is turned over for the back.
    #[arg(long, value_enum, default_value_t = FlipAxis::Vertical)]
    pub flip_axis: FlipAxis,
    /// Formats to write, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = Format::ALL)]
    pub format: Vec<Format>,
    /// Output folder (default out/<name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Margin on every side of the sheet, mm.
    #[arg(long, default_value_t = tuckplot::plot::DEFAULT_MARGIN_MM)]
    pub margin_mm: f64,
    /// Also write the fold guide PDF (A4) beside the jobs.
    #[arg(long)]
    pub guide: bool,
    /// Send the nearest force the device has where the profile's is out of its range (a
    /// warning), instead of refusing.
    #[arg(long)]
    pub clamp_forces: bool,
    /// Leave this many micro-tabs uncut in every closed outline (the profile's `tabs`
    /// otherwise; 0 for none), so the part stays in the sheet until snipped.
    #[arg(long, value_name = "N")]
    pub tabs: Option<usize>,
}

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
