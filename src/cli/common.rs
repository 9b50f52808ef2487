//! What the commands share: printing what a library command did, and (re-exported) the
//! user error, the values clap does not parse and the standard streams.

use tuckplot::command::{CommandError, Remark, Written};

/// Tell what a commit did besides writing: earlier outputs removed (standard output), the ones
/// kept and what it found and left alone (standard error).
pub fn report_commit(done: &tuckplot::output::Committed) -> anyhow::Result<()> {
    for w in &done.warnings {
        warn(w);
    }
    for k in &done.kept {
        note(k);
    }
    let mut text = String::new();
    for r in &done.removed {
        text.push_str(&format!(
            "removed {}: an earlier plot's output that this plot does not make\n",
            r.display()
        ));
    }
    write_stdout(&text)
}

/// A library command's failure: the user's mistake exits 2, our fault 1.
pub fn failed(e: CommandError) -> anyhow::Error {
    match e {
        CommandError::Input(m) => UserError(m).into(),
        CommandError::Internal(m) => anyhow::anyhow!(m),
    }
}

/// Print a command's warnings and notes, in order.
pub fn print_remarks(remarks: &[Remark]) {
    for r in remarks {
        match r {
            Remark::Warning(w) => warn(w),
            Remark::Note(n) => note(n),
        }
    }
}

/// Print what a one-file command wrote: its bytes for `--out -`, else what the write did and
/// `wrote PATH`.
pub fn print_written(written: &Written) -> anyhow::Result<()> {
    if let Some(bytes) = &written.stdout {
        return write_stdout_bytes(bytes);
    }
    report_commit(&written.committed)?;
    for p in &written.paths {
        write_stdout(&format!("wrote {}\n", p.display()))?;
    }
    Ok(())
}

pub use super::error::*;
pub use super::stdout::*;
pub use super::values::*;
