//! `tuckplot testcut`: the calibration pattern for tuning a profile.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::testcut::TestcutRequest;
use tuckplot::plot::Format;

/// The arguments of `tuckplot testcut`.
#[derive(clap::Args)]
pub struct TestcutArgs {
    /// Material profile to tune.
    #[arg(long, default_value = tuckplot::plot::DEFAULT_PROFILE)]
    pub profile: String,
    /// Device profile.
    #[arg(long, default_value = tuckplot::plot::DEFAULT_DEVICE)]
    pub device: String,
    /// Formats to write.
    #[arg(long, value_delimiter = ',', default_values_t = Format::ALL)]
    pub format: Vec<Format>,
    /// Output folder (default out/testcut-<profile>-<device>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Send the nearest force the device has where the profile's is out of its range.
    #[arg(long)]
    pub clamp_forces: bool,
}

/// Run `tuckplot testcut`.
pub fn run(args: TestcutArgs) -> anyhow::Result<()> {
    not_stdout(args.out.as_deref(), "a testcut (a folder of files)")?;
    let request = TestcutRequest {
        profile: args.profile,
        device: args.device,
        formats: args.format,
        clamp_forces: args.clamp_forces,
        out: args.out,
    };
    let done = tuckplot::command::testcut::run(&request).map_err(failed)?;
    print_remarks(&done.remarks);
    report_commit(&done.written.committed)?;
    write_stdout(&done.summary())
}
