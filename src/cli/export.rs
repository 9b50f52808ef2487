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
}

/// Run `tuckplot export`.
pub fn run(args: ExportArgs) -> anyhow::Result<()> {
    let design = tuckplot::design::load(&args.design).map_err(user)?;
    let request = ExportRequest {
        out: destination(args.out),
        ..ExportRequest::new(args.format)
    };
    let written = tuckplot::command::export::run(&design, &request).map_err(failed)?;
    print_written(&written)
}
