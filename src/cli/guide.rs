//! `tuckplot guide`: the printable fold guide of a design.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::guide::GuideRequest;

/// The arguments of `tuckplot guide`.
#[derive(clap::Args)]
pub struct GuideArgs {
    /// The design file.
    pub design: PathBuf,
    /// Paper: a4, letter, a3 or WxH in mm.
    #[arg(long, default_value = "a4")]
    pub paper: String,
    /// Output file (default out/<name>/<name>-guide.pdf; `-` for standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Run `tuckplot guide`.
pub fn run(args: GuideArgs) -> anyhow::Result<()> {
    let GuideArgs { design, paper, out } = args;
    let paper_mm = match paper.to_ascii_lowercase().as_str() {
        "a4" => tuckplot::guide::A4_MM,
        "a3" => (297.0, 420.0),
        "letter" => (215.9, 279.4),
        other => parse_sheet(other)
            .map_err(|_| user(format!("--paper {paper}: a4, letter, a3 or WxH in mm")))?,
    };
    let design = tuckplot::design::load(&design).map_err(user)?;
    let request = GuideRequest {
        paper_mm,
        out: destination(out),
    };
    let done = tuckplot::command::guide::run(&design, &request).map_err(failed)?;
    print_remarks(&done.remarks);
    print_written(&done.written)
}
