//! The `tuckplot` command line: parse arguments, call the library, map errors to exit codes
//! (0 success, 2 a mistake in the input, 1 anything else).

use anyhow::Context;
use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use tuckplot::tuck::PreferClass;
use tuckplot::{ModelOptions, Report, Tolerances};

/// Fabrication pipeline for tucked axisymmetric origami on cutting plotters.
#[derive(Parser)]
#[command(name = "tuckplot", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build a design and print its vertices, regions, creases and sizes.
    Inspect {
        /// The design file (TOML, format = 1).
        design: PathBuf,
        /// Print the JSON report instead of the table.
        #[arg(long)]
        json: bool,
        /// With --json: add every edge of the full crease pattern as
        /// [x1, y1, x2, y2, kind, fold_deg] under "segments".
        #[arg(long, requires = "json")]
        segments: bool,
        /// Run the automatic search (S12) on this region and print its table (with --json: the
        /// search as JSON) instead of the report.
        #[arg(long, value_name = "REGION")]
        search: Option<String>,
        /// With --search: rank this class first ("tuck" or "flap").
        #[arg(long, value_name = "CLASS", requires = "search", value_parser = ["tuck", "flap"])]
        prefer: Option<String>,
        /// With --search: place the t-points by `extend` (only the roots vary).
        #[arg(long, requires = "search")]
        extend: bool,
        /// Write the folded mesh (surface and fins; creases grouped by kind) as Wavefront OBJ.
        #[arg(long, value_name = "FILE")]
        obj: Option<PathBuf>,
        /// Creases with |fold angle| below this many degrees count as almost flat (F).
        #[arg(long, default_value_t = 1.0, value_name = "DEG")]
        flat_deg: f64,
    },
}

/// A mistake in the user's input: exit code 2.
#[derive(Debug)]
struct UserError(String);

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UserError {}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Inspect {
            design,
            json,
            segments,
            search,
            prefer,
            extend,
            obj,
            flat_deg,
        } => {
            if !(0.0..180.0).contains(&flat_deg) {
                return Err(
                    UserError(format!("--flat-deg {flat_deg}: must be in [0, 180)")).into(),
                );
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
                        PreferClass::Tuck
                    } else {
                        PreferClass::Flap
                    }
                });
                let result = tuckplot::model::search_region(&model, &region, extend, prefer)
                    .map_err(|e| {
                        UserError(format!("{}: --search {region}: {e}", design.file.display()))
                    })?;
                let text = if json {
                    let mut s =
                        serde_json::to_string_pretty(&result).context("serialising the search")?;
                    s.push('\n');
                    s
                } else {
                    tuckplot::report::search_table(&result)
                };
                write_stdout(&text)?;
                return Ok(());
            }
            if let Some(path) = &obj {
                let text = tuckplot::preview::obj(&model.pattern, &design.name);
                tuckplot::output::write_atomic(path, text.as_bytes())
                    .with_context(|| format!("writing {}", path.display()))?;
            }
            let mut report = Report::new(&design, &model);
            if segments {
                report = report.with_segments(&model);
            }
            let text = if json {
                let mut s =
                    serde_json::to_string_pretty(&report).context("serialising the report")?;
                s.push('\n');
                s
            } else {
                report.to_table(&model)
            };
            write_stdout(&text)?;
            if json {
                // The table lists its warnings; with --json they also go to stderr for people.
                for w in &report.warnings {
                    eprintln!("warning: {}", w.message);
                }
            }
        }
    }
    Ok(())
}

/// Write to standard output; a closed pipe (`| head`) is not an error.
fn write_stdout(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing to standard output"),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.downcast_ref::<UserError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
