//! What the commands share: the user-error type (exit 2), argument parsing helpers, and
//! printing what a library command did.

use tuckplot::command::{CommandError, Remark, Written};

/// A mistake in the user's input: exit code 2.
#[derive(Debug)]
pub struct UserError(pub String);

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UserError {}

pub fn user<E: std::fmt::Display>(e: E) -> anyhow::Error {
    UserError(e.to_string()).into()
}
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

pub use super::stdout::*;
pub use super::values::*;
