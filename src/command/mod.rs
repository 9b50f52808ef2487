//! The commands as library calls. Each takes a request, built by its constructor with the
//! defaults in one place, runs the pipeline, writes its files and returns what it did; the
//! binary only turns arguments into requests and outcomes into lines, and the studio's buttons
//! build the same requests.
//!
//! * `plot.rs`, `testcut.rs`: jobs for the cutter, a folder per run;
//! * `guide.rs`, `export.rs`: one file (or standard output);
//! * `fit.rs`: a design from a target size; `inspect.rs`: the report of a design;
//! * `profiles.rs`: the built-in profiles; `folding.rs`: a design's fold path;
//! * `load.rs`: the folded part under a load;
//! * `deliver.rs`: where the files go, and the checks that keep them there.

pub mod deliver;
pub mod export;
pub mod fit;
pub mod folding;
pub mod guide;
pub mod inspect;
pub mod load;
pub mod plot;
pub mod profiles;
pub mod testcut;

pub use deliver::{Destination, Written};

use std::fmt::Display;
use std::path::Path;

/// Why a command did not finish; it wrote nothing.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CommandError {
    /// A mistake in the user's input: a design, a profile, a value, an output path.
    #[error("{0}")]
    Input(String),
    /// A fault of ours (a number that is not finite reached a writer).
    #[error("{0}")]
    Internal(String),
}

/// What a command tells the user besides its files, in the order it found them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Remark {
    /// Something the user should act on or know before using the files.
    Warning(String),
    /// Something done on the user's behalf.
    Note(String),
}

/// Build `design` as the commands do, its `prefer = "strong"` tucks chosen for strength, with a
/// note per such tuck saying what was chosen and how it compares.
pub(crate) fn built(
    design: &crate::Design,
    options: &crate::ModelOptions,
) -> Result<(crate::Model, Vec<Remark>), CommandError> {
    let built = crate::strong::build(design, options).map_err(input)?;
    let notes = built
        .strong
        .iter()
        .map(|t| {
            Remark::Note(format!(
                "tuck {} chosen for strength under {:.1} N: {}",
                t.region,
                crate::mechanics::strength::LOAD_N,
                t.summary()
            ))
        })
        .collect();
    Ok((built.model, notes))
}

/// A mistake in the input, as its own message.
pub(crate) fn input(e: impl Display) -> CommandError {
    CommandError::Input(e.to_string())
}

/// A mistake in the input, named by the file it is in.
pub(crate) fn in_file<E: Display>(file: &Path) -> impl Fn(E) -> CommandError + '_ {
    move |e| CommandError::Input(format!("{}: {e}", file.display()))
}

/// A fault of ours, with what was being done.
pub(crate) fn internal(what: &str, e: impl Display) -> CommandError {
    CommandError::Internal(format!("{what}: {e}"))
}

/// The warning for a name the PDFs' font cannot show (they write it as U+XXXX), if it is one.
pub(crate) fn pdf_text_warning(name: &str) -> Option<Remark> {
    (!name.chars().all(crate::write::pdf::shows)).then(|| {
        Remark::Warning(format!(
            "the PDFs' font (Helvetica, Latin-1) cannot show every character of {name:?}; the PDFs write it as {:?}",
            crate::write::pdf::printable(name)
        ))
    })
}

#[cfg(test)]
mod tests;
