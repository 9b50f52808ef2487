//! Standard output and standard error: lines that never stop a run, and output that is refused
//! when it would go nowhere.

use anyhow::Context;
use std::io::Write;

/// A line on standard error (`warning: ...`). A closed or full standard error (`2>/dev/full`)
/// loses the line but never stops the run or its files.
pub fn to_stderr(prefix: &str, text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{prefix}: {text}").and_then(|_| err.flush());
}

/// A warning on standard error.
pub fn warn(text: &str) {
    to_stderr("warning", text);
}

/// A note on standard error.
pub fn note(text: &str) {
    to_stderr("note", text);
}

/// Whether descriptor 1 was closed when the process started (`>&-`). Rust's runtime opens
/// `/dev/null` in place of a closed descriptor before `main`, so this is read earlier, by a
/// function the loader runs from `.init_array` (as the `ctor` crate does).
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static CHECK_STDOUT_AT_START: extern "C" fn() = check_stdout_at_start;

#[cfg(target_os = "linux")]
extern "C" fn check_stdout_at_start() {
    // SAFETY: F_GETFD only reads the descriptor's flags; it fails (EBADF) on a closed one.
    if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
        STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

fn stdout_was_closed() -> bool {
    STDOUT_CLOSED.load(std::sync::atomic::Ordering::Relaxed)
}

/// Write to standard output; a closed pipe (`| head`) is not an error, a closed standard output
/// (`>&-`) or a full disk is.
pub fn write_stdout(text: &str) -> anyhow::Result<()> {
    write_stdout_bytes(text.as_bytes())
}

/// [`write_stdout`] for bytes.
pub fn write_stdout_bytes(bytes: &[u8]) -> anyhow::Result<()> {
    if bytes.is_empty() {
        return Ok(());
    }
    if stdout_was_closed() {
        anyhow::bail!(
            "writing to standard output: it was closed (`>&-`), the output would go nowhere"
        );
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing to standard output"),
    }
}
