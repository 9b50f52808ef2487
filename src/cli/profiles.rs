//! `tuckplot profiles`: the built-in profiles, or one profile's settings.

use super::common::*;
use clap::Subcommand;

/// The arguments of `tuckplot profiles`.
#[derive(clap::Args)]
pub struct ProfilesArgs {
    #[command(subcommand)]
    pub what: Option<ProfilesCommand>,
}

#[derive(Subcommand)]
pub enum ProfilesCommand {
    /// Print the settings of a profile (material or device; built-in name or file).
    Show {
        /// The profile.
        name: String,
    },
}

/// Run `tuckplot profiles`.
pub fn run(args: ProfilesArgs) -> anyhow::Result<()> {
    let text = match args.what {
        None => tuckplot::command::profiles::list(),
        Some(ProfilesCommand::Show { name }) => tuckplot::command::profiles::show(&name),
    };
    write_stdout(&text.map_err(failed)?)
}
