//! `tuckplot inspect`: the report of a design (table or JSON), the search, the OBJ.

use super::args::InspectArgs;
use super::common::*;
use anyhow::Context;
use tuckplot::tuck::Prefer;
use tuckplot::{ModelOptions, Report, Tolerances};

/// Run `tuckplot inspect`.
pub fn run(args: InspectArgs) -> anyhow::Result<()> {
    let InspectArgs {
        design,
        json,
        segments,
        search,
        prefer,
        extend,
        obj,
        flat_deg,
    } = args;
    if !(0.0..180.0).contains(&flat_deg) {
        return Err(UserError(format!("--flat-deg {flat_deg}: must be in [0, 180)")).into());
    }
    let design = tuckplot::design::load(&design).map_err(|e| UserError(e.to_string()))?;
    let options = ModelOptions {
        tol: Tolerances {
            flat_deg,
            ..Tolerances::default()
        },
    };
    let model = tuckplot::build(&design, &options).map_err(|e| UserError(e.to_string()))?;
    if let Some(region) = search {
        let prefer = prefer.as_deref().map(|p| {
            if p == "tuck" {
                Prefer::Tuck
            } else {
                Prefer::Flap
            }
        });
        let result = tuckplot::model::search_region(&model, &region, extend, prefer)
            .map_err(|e| UserError(format!("{}: --search {region}: {e}", design.file.display())))?;
        let text = if json {
            let mut s = serde_json::to_string_pretty(&result).context("serialising the search")?;
            s.push('\n');
            s
        } else {
            tuckplot::report::search_table(&result)
        };
        write_stdout(&text)?;
        return Ok(());
    }
    if let Some(path) = &obj {
        not_an_input(path, &[&design.file])?;
        let text =
            tuckplot::preview::obj(&model.pattern, &design.name).context("internal error")?;
        let done = tuckplot::output::write_atomic(path, text.as_bytes())
            .map_err(|e| user(format!("cannot write {}: {e}", path.display())))?;
        report_commit(&done)?;
    }
    let mut report = Report::new(&design, &model);
    if segments {
        report = report.with_segments(&model);
    }
    let text = if json {
        let mut s = serde_json::to_string_pretty(&report).context("serialising the report")?;
        s.push('\n');
        s
    } else {
        report.to_table(&model)
    };
    write_stdout(&text)?;
    if json {
        // The table lists its warnings; with --json they also go to stderr for people.
        for w in &report.warnings {
            warn(&w.message);
        }
    }
    Ok(())
}
