//! What the studio's buttons run and what comes back: the seam between the page's requests
//! and the commands (the binary runs them; tests run stand-ins).

use crate::interchange::ExportFormat;
use std::path::PathBuf;

/// What the studio's buttons run: a command of the binary on the saved design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// `plot` (with the guide) into the design's output folder.
    Plot,
    /// `guide`: the fold guide PDF.
    Guide,
    /// `export` in one format.
    Export(ExportFormat),
}

/// What a command run by a button did: its files (in `folder`) or why it refused.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Whether it succeeded.
    pub ok: bool,
    /// The command's message (its error, or what it wrote).
    pub message: String,
    /// Where its files are.
    pub folder: PathBuf,
    /// The files written, by name.
    pub files: Vec<String>,
}

/// Runs a button's command on the design file.
pub type Runner<'a> = dyn Fn(&std::path::Path, Action) -> Outcome + Sync + 'a;
