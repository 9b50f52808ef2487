//! Where a command's files go: a folder written as one step (a plot's jobs and manifest), or one
//! file, or standard output; never over one of the command's inputs.

use super::{CommandError, input};
use crate::output::{Committed, Earlier};
use std::path::{Path, PathBuf};

/// Where a one-file command (guide, export) writes.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Destination {
    /// `out/<design>/<file>` under the current folder.
    #[default]
    Default,
    /// This path.
    Path(PathBuf),
    /// Standard output: the outcome carries the bytes for the caller to write.
    Stdout,
}

/// What a command wrote.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Written {
    /// The files written, each with its folder; empty when they went to standard output.
    pub paths: Vec<PathBuf>,
    /// What the write did besides (earlier outputs removed or kept, what it left alone).
    pub committed: Committed,
    /// The bytes for standard output, for [`Destination::Stdout`].
    pub stdout: Option<Vec<u8>>,
}

/// The folder a command writes into by default: `out/<name>`.
pub fn default_folder(name: &str) -> PathBuf {
    PathBuf::from("out").join(name)
}

/// Refuse an output path that is one of the inputs (it would replace the design).
pub(crate) fn not_an_input(out: &Path, inputs: &[&Path]) -> Result<(), CommandError> {
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if inputs.iter().any(|i| same(out, i)) {
        return Err(input(format!(
            "output {}: that is an input file; choose another output",
            out.display()
        )));
    }
    Ok(())
}

/// Write one file to `destination` (`default_name` in the design's folder by default), creating
/// its folder, through a temporary file.
pub(crate) fn single(
    destination: &Destination,
    default: impl FnOnce() -> PathBuf,
    bytes: Vec<u8>,
    inputs: &[&Path],
) -> Result<Written, CommandError> {
    let path = match destination {
        Destination::Stdout => {
            return Ok(Written {
                stdout: Some(bytes),
                ..Written::default()
            });
        }
        Destination::Default => default(),
        Destination::Path(p) => p.clone(),
    };
    not_an_input(&path, inputs)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            input(format!(
                "cannot create the output folder {}: {e}",
                dir.display()
            ))
        })?;
    }
    let committed = crate::output::write_atomic(&path, &bytes)
        .map_err(|e| input(format!("cannot write {}: {e}", path.display())))?;
    Ok(Written {
        paths: vec![path],
        committed,
        stdout: None,
    })
}

/// Write `files` into `out` as one step: all of them land, or none does. Files an earlier run of
/// `producer` made there and this one does not (a sheet fewer, a format dropped) go in the same
/// step, so the folder never holds jobs of two runs; only those the user's record of the folder
/// lists and nobody changed since.
pub(crate) fn folder(
    out: &Path,
    files: &[(String, &[u8])],
    producer: &str,
    inputs: &[&Path],
) -> Result<Written, CommandError> {
    std::fs::create_dir_all(out).map_err(|e| {
        input(format!(
            "cannot create the output folder {}: {e}",
            out.display()
        ))
    })?;
    for (name, _) in files {
        not_an_input(&out.join(name), inputs)?;
    }
    let earlier = Earlier::Replace { producer, inputs };
    let committed = crate::output::commit(out, files, earlier).map_err(|e| {
        input(format!(
            "cannot write the files into {}: {e}",
            out.display()
        ))
    })?;
    Ok(Written {
        paths: files.iter().map(|(n, _)| out.join(n)).collect(),
        committed,
        stdout: None,
    })
}
