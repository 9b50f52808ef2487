//! `tuckplot testcut`: the calibration pattern for tuning a profile.

use super::args::*;
use super::common::*;
use tuckplot::command::testcut::TestcutRequest;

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
