//! `tuckplot inspect`: the report of a design (table or JSON), the search, the OBJ.

use super::common::*;
use std::path::PathBuf;
use tuckplot::Tolerances;
use tuckplot::command::inspect::{InspectRequest, SearchRequest};
use tuckplot::tuck::Prefer;

/// The arguments of `tuckplot inspect`.
#[derive(clap::Args)]
pub struct InspectArgs {
    /// The design file (TOML, format = 1).
    pub design: PathBuf,
    /// Print the JSON report instead of the table.
    #[arg(long)]
    pub json: bool,
    /// With --json: add every edge of the full crease pattern as
    /// [x1, y1, x2, y2, kind, fold_deg] under "segments".
    #[arg(long, requires = "json")]
    pub segments: bool,
    /// Run the automatic search (S12) on this region and print its table (with --json: the
    /// search as JSON) instead of the report.
    #[arg(long, value_name = "REGION")]
    pub search: Option<String>,
    /// With --search: rank this class first ("tuck" or "flap").
    #[arg(long, value_name = "CLASS", requires = "search", value_parser = ["tuck", "flap"])]
    pub prefer: Option<String>,
    /// With --search: place the t-points by `extend` (only the roots vary).
    #[arg(long, requires = "search")]
    pub extend: bool,
    /// Write the folded mesh (surface and fins; creases grouped by kind) as Wavefront OBJ.
    #[arg(long, value_name = "FILE")]
    pub obj: Option<PathBuf>,
    /// The material profile (a built-in's name or a TOML file) whose thickness the report's
    /// closure is for; default: the design's profile, else polypropylene-0.75mm.
    #[arg(long, value_name = "NAME|FILE")]
    pub profile: Option<String>,
    /// Creases with |fold angle| below this many degrees count as almost flat (F).
    #[arg(long, default_value_t = tuckplot::tolerance::DEFAULT_FLAT_DEG, value_name = "DEG")]
    pub flat_deg: f64,
}

/// Run `tuckplot inspect`.
pub fn run(args: InspectArgs) -> anyhow::Result<()> {
    if !(0.0..180.0).contains(&args.flat_deg) {
        return Err(user(format!(
            "--flat-deg {}: must be in [0, 180)",
            args.flat_deg
        )));
    }
    let design = tuckplot::design::load(&args.design).map_err(user)?;
    let request = InspectRequest {
        json: args.json,
        segments: args.segments,
        search: args.search.map(|region| SearchRequest {
            region,
            extend: args.extend,
            prefer: args.prefer.map(|p| match p.as_str() {
                "tuck" => Prefer::Tuck,
                _ => Prefer::Flap,
            }),
        }),
        obj: args.obj,
        tol: Tolerances {
            flat_deg: args.flat_deg,
            ..Tolerances::default()
        },
        profile: args.profile,
    };
    let done = tuckplot::command::inspect::run(&design, &request).map_err(failed)?;
    if let Some(obj) = &done.obj {
        report_commit(&obj.committed)?;
    }
    write_stdout(&done.text)?;
    print_remarks(&done.remarks);
    Ok(())
}
