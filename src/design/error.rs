//! Errors in a design file: always the file, the place and the field.

use std::path::PathBuf;
use thiserror::Error;

/// A mistake in a design file. Displayed as `file:line:column: field: kind: message`
/// (line and column when the place is known).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}{}: {kind}: {message}", place(file, *line, *column), field_part(field))]
pub struct DesignError {
    /// The design file.
    pub file: PathBuf,
    /// 1-based line, if known.
    pub line: Option<usize>,
    /// 1-based column, if known.
    pub column: Option<usize>,
    /// The field path, e.g. `shape.radii_mm[3]` or `edit[2].vertex`.
    pub field: String,
    /// `toml_syntax`, `unsupported_format`, `invalid_input`, `invalid_edit`, `invalid_tuck`, ...
    pub kind: &'static str,
    /// What is wrong and what is expected.
    pub message: String,
}

fn place(file: &std::path::Path, line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!("{}:{l}:{c}", file.display()),
        (Some(l), None) => format!("{}:{l}", file.display()),
        _ => file.display().to_string(),
    }
}

fn field_part(field: &str) -> String {
    if field.is_empty() {
        String::new()
    } else {
        format!(": {field}")
    }
}
