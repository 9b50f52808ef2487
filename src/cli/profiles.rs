//! `tuckplot profiles`: the built-in profiles, or one profile's settings.

use super::args::{ProfilesArgs, ProfilesCommand};
use super::common::*;

/// Run `tuckplot profiles`.
pub fn run(args: ProfilesArgs) -> anyhow::Result<()> {
    let text = match args.what {
        None => tuckplot::command::profiles::list(),
        Some(ProfilesCommand::Show { name }) => tuckplot::command::profiles::show(&name),
    };
    write_stdout(&text.map_err(failed)?)
}
