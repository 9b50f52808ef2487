//! `tuckplot export`: the crease pattern or the folded shape in an interchange format.

use super::args::*;
use super::common::*;
use tuckplot::command::export::ExportRequest;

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
