//! `tuckplot profiles`: the built-in profiles, or one profile's settings.

use super::args::ProfilesArgs;
use super::args::ProfilesCommand;
use super::common::*;

/// Run `tuckplot profiles`.
pub fn run(args: ProfilesArgs) -> anyhow::Result<()> {
    let ProfilesArgs { what } = args;
    match what {
        None => {
            let mut text = String::from("material profiles:\n");
            for (n, _) in tuckplot::profile::MATERIALS {
                let m = tuckplot::profile::material(n).map_err(user)?;
                text.push_str(&format!("  {n:<24} {}\n", m.description));
            }
            text.push_str("device profiles:\n");
            for (n, _) in tuckplot::profile::DEVICES {
                let d = tuckplot::profile::device(n).map_err(user)?;
                text.push_str(&format!("  {n:<24} {}\n", d.description));
            }
            write_stdout(&text)?;
        }
        Some(ProfilesCommand::Show { name }) => {
            let text = tuckplot::profile::show(&name).map_err(user)?;
            write_stdout(&text)?;
        }
    }
    Ok(())
}
