//! Messages that name the file, the line and column and the field, for every check of the
//! design module.

use super::DesignError;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// Reads and validates design files; carries the file and its text for messages.
pub(super) struct Checker<'a> {
    pub(super) file: &'a Path,
    pub(super) source: &'a str,
    /// Byte offsets where lines start: a place is found by bisection, so validating many
    /// tables stays linear in the file.
    pub(super) line_starts: Vec<usize>,
}

impl Checker<'_> {
    pub(super) fn new<'a>(file: &'a Path, source: &'a str) -> Checker<'a> {
        Checker {
            file,
            source,
            line_starts: std::iter::once(0)
                .chain(source.match_indices('\n').map(|(k, _)| k + 1))
                .collect(),
        }
    }

    pub(super) fn error(
        &self,
        span: Option<Range<usize>>,
        field: impl Into<String>,
        kind: &'static str,
        message: impl Into<String>,
    ) -> DesignError {
        let (line, column) = match span {
            Some(s) => {
                let (l, c) = self.place(s.start);
                (Some(l), Some(c))
            }
            None => (None, None),
        };
        DesignError {
            file: self.file.to_path_buf(),
            line,
            column,
            field: field.into(),
            kind,
            message: message.into(),
        }
    }

    /// Line and column (1-based, the column in characters) of a byte offset.
    fn place(&self, offset: usize) -> (usize, usize) {
        let offset = self
            .source
            .floor_char_boundary(offset.min(self.source.len()));
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let start = self.line_starts[line - 1];
        (line, self.source[start..offset].chars().count() + 1)
    }

    pub(super) fn line_of(&self, span: &Range<usize>) -> usize {
        self.place(span.start).0
    }

    pub(super) fn finite(&self, v: &Spanned<f64>, field: &str) -> Result<f64, DesignError> {
        let x = *v.get_ref();
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.error(
                Some(v.span()),
                field,
                "invalid_input",
                format!("{x} is not a finite number"),
            ))
        }
    }
}

/// The key of the `key = value` line holding byte `offset` (empty if the line has none), so
/// that serde's type errors name the field as well as the place.
pub(super) fn key_at(source: &str, offset: usize) -> String {
    let offset = source.floor_char_boundary(offset.min(source.len()));
    let start = source[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = source[offset..]
        .find('\n')
        .map_or(source.len(), |i| offset + i);
    let line = &source[start..end];
    match line.split_once('=') {
        Some((key, _)) if !key.trim_start().starts_with(['#', '[']) => key.trim().to_string(),
        _ => String::new(),
    }
}
