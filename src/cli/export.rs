//! `tuckplot export`: the crease pattern or the folded shape in an interchange format.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::export::ExportRequest;
use tuckplot::interchange::ExportFormat;

/// The arguments of `tuckplot export`.
#[derive(clap::Args)]
pub struct ExportArgs {
    /// The design file.
    pub design: PathBuf,
    /// What to write.
    #[arg(long, value_enum)]
    pub format: ExportFormat,
    /// Output file (default out/<name>/<name>.<ext>; `-` for standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Increments of the simulated fold path a FOLD file carries as frames (0: none).
    #[arg(long, default_value_t = tuckplot::mechanics::DEFAULT_STATES)]
    pub fold_states: usize,
}

/// Run `tuckplot export`.
pub fn run(args: ExportArgs) -> anyhow::Result<()> {
    let design = tuckplot::design::load(&args.design).map_err(user)?;
    let request = ExportRequest {
        out: destination(args.out),
        fold_states: args.fold_states,
        ..ExportRequest::new(args.format)
    };
    let done = tuckplot::command::export::run(&design, &request).map_err(failed)?;
    print_remarks(&done.remarks);
    print_written(&done.written)
}
