//! What the studio's buttons run and what comes back: the seam between the page's requests
//! and the commands (the binary runs them; tests run stand-ins).

use crate::interchange::ExportFormat;
use std::path::PathBuf;

/// What the studio's buttons run: a command of the binary on the saved design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// `plot` into the design's output folder, as the command line runs it.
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

/// A button's command, run as the command line runs it (its defaults), into the usual folder.
pub fn run(design: &std::path::Path, action: Action) -> Outcome {
    use crate::command::{self, CommandError};
    let loaded = crate::design::load(design).map_err(|e| CommandError::Input(e.to_string()));
    let name = loaded.as_ref().map(|d| d.name.clone()).unwrap_or_default();
    let folder = command::deliver::default_folder(&name);
    let files = loaded.and_then(|d| match action {
        Action::Plot => command::plot::run(&d, &command::plot::PlotRequest::new()).map(|done| {
            let mut files: Vec<String> =
                done.manifest.files.iter().map(|e| e.file.clone()).collect();
            files.push("manifest.json".into());
            files
        }),
        Action::Guide => command::guide::run(&d, &command::guide::GuideRequest::new())
            .map(|_| vec![format!("{name}-guide.pdf")]),
        Action::Export(f) => command::export::run(&d, &command::export::ExportRequest::new(f))
            .map(|_| vec![format!("{name}.{}", f.extension())]),
    });
    match files {
        Ok(files) => Outcome {
            ok: true,
            message: String::new(),
            folder,
            files,
        },
        Err(e) => Outcome {
            ok: false,
            message: e.to_string(),
            folder,
            files: Vec::new(),
        },
    }
}
