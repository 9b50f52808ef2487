//! `tuckplot inspect`: the report of a design (table or JSON), the search, the OBJ.

use super::args::InspectArgs;
use super::common::*;
use tuckplot::Tolerances;
use tuckplot::command::inspect::{InspectRequest, SearchRequest};
use tuckplot::tuck::Prefer;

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
    };
    let done = tuckplot::command::inspect::run(&design, &request).map_err(failed)?;
    if let Some(obj) = &done.obj {
        report_commit(&obj.committed)?;
    }
    write_stdout(&done.text)?;
    print_remarks(&done.remarks);
    Ok(())
}
