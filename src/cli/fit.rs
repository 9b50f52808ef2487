//! `tuckplot fit`: search a family for a design that folds to a target size from a sheet;
//! print the best candidates and write the best as a design file.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::fit::{FitCommand, FitRunError};
use tuckplot::fit::FitRequest;

/// The arguments of `tuckplot fit`.
#[derive(clap::Args)]
pub struct FitArgs {
    /// The shape family.
    #[arg(long, value_enum)]
    pub family: tuckplot::fit::Family,
    /// Order of symmetry N.
    #[arg(long)]
    pub order: usize,
    /// Stock sheet: WxH in mm, in inches (12x12in) or a4, a3, a2 (default 500x500, as plot's).
    #[arg(long, value_name = "WxH")]
    pub sheet: Option<String>,
    /// The device the design will be plotted on (as `plot --device`): the usable sheet is the
    /// smaller of the sheet and the device's range.
    #[arg(long, value_name = "NAME|FILE", default_value = tuckplot::plot::DEFAULT_DEVICE)]
    pub device: String,
    /// Folded size WIDTHxHEIGHT in mm: the footprint's width (its larger extent) and the height.
    #[arg(long)]
    pub size: String,
    /// Kept clear on every side of the sheet, mm (as `plot` keeps it).
    #[arg(long, default_value_t = tuckplot::plot::DEFAULT_MARGIN_MM)]
    pub margin_mm: f64,
    /// Which class every fin must be: tucked inside, a flap outside, or any that does not pass
    /// through the surface.
    #[arg(long, value_enum, default_value = "inside")]
    pub tucks: tuckplot::fit::TuckWish,
    /// The design file written (default out/<name>/<name>.toml).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Candidates shown.
    #[arg(long, default_value_t = tuckplot::fit::DEFAULT_TOP)]
    pub top: usize,
    /// Seed of the search's sampled start (the same seed gives the same result).
    #[arg(long, default_value_t = tuckplot::fit::DEFAULT_SEED)]
    pub seed: u64,
    /// Order the candidates by their size error, or by their strength under the default load
    /// (13 kg on sliding feet, as `tuckplot load`; each candidate takes seconds).
    #[arg(long, value_enum, default_value = "size")]
    pub rank: tuckplot::fit::Rank,
}

/// Run `tuckplot fit`.
pub fn run(args: FitArgs) -> anyhow::Result<()> {
    not_stdout(
        args.out.as_deref(),
        "the fitted design (standard output has the table)",
    )?;
    let size = parse_size(&args.size)?;
    let mut request = FitRequest {
        margin_mm: args.margin_mm,
        tucks: args.tucks,
        top: args.top,
        seed: args.seed,
        rank: args.rank,
        ..FitRequest::new(args.family, args.order, size)
    };
    if let Some(sheet) = &args.sheet {
        request.sheet = parse_sheet(sheet)?;
    }
    let command = FitCommand {
        device: args.device,
        out: args.out,
        ..FitCommand::new(request)
    };
    let done = tuckplot::command::fit::run(&command).map_err(|e| match e {
        // A field is named as the user gave it: `--margin-mm 0: ...`.
        FitRunError::Field { field, problem } => {
            user(format!("--{} {problem}", field.name().replace('_', "-")))
        }
        FitRunError::Command(e) => failed(e),
    })?;
    print_remarks(&done.remarks);
    write_stdout(&done.table())?;
    print_written(&done.written)
}
