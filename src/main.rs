//! The `tuckplot` command line: parse the arguments, run the subcommand, map errors to exit
//! codes (0 success, 2 a mistake in the input, 1 anything else). The commands are in `cli/`.

mod cli;

use clap::Parser;
use cli::args::{Cli, Command};
use std::process::ExitCode;

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Plot(args) => cli::plot::run(args),
        Command::Guide(args) => cli::guide::run(args),
        Command::Export(args) => cli::export::run(args),
        Command::Profiles(args) => cli::profiles::run(args),
        Command::Testcut(args) => cli::testcut::run(args),
        Command::Inspect(args) => cli::inspect::run(args),
        Command::Studio(args) => cli::studio::run(args),
        Command::Fit(args) => cli::fit::run(args),
        Command::Load(args) => cli::load::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            cli::common::to_stderr("error", &format!("{e:#}"));
            if e.downcast_ref::<cli::common::UserError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
