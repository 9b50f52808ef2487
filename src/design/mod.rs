//! Design files (`shared/design/design-file.md`): TOML text -> validated [`Design`].
//!
//! Parsing is strict: unknown keys are errors, `format` must be 1, every number is checked
//! (finite, in range) and every message names the file, the line and column and the field.
//! Degrees become radians here; nothing past this module sees a degree.

mod checker;
pub mod error;
mod raw;
mod shape;
mod tables;

pub use error::DesignError;

use crate::geometry::{Edit, ForwardSpec};
use crate::tuck::TuckSpec;
use checker::{Checker, key_at};
use raw::{FormatProbe, RawDesign};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Largest order of symmetry accepted (a size budget: the mesh has `2 N (n - 1)` faces).
pub const MAX_ORDER: usize = 360;
/// Most `[[edit]]` (and, separately, `[[tuck]]`) tables accepted: a size budget (each edit is
/// applied to the whole strip in turn).
pub const MAX_TABLES: usize = 10_000;
/// Largest number of radii accepted (size budget, see [`MAX_ORDER`]).
pub const MAX_RADII: usize = 2000;
/// Largest `N x n` accepted (size budget: about 3 N n crease segments before fins; the figures
/// behind it are in `docs/measurements.md`).
pub const MAX_ORDER_TIMES_RADII: usize = 200_000;
/// With `flat_centre = true`, `rho_2` within this distance of `rho_1 / cos theta` is snapped.
pub const FLAT_CENTRE_SNAP_MM: f64 = 0.01;
/// Largest radius accepted, mm (1 km).
pub const MAX_RADIUS_MM: f64 = 1e6;
/// Smallest radius accepted, relative to the largest one.
pub const MIN_RADIUS_RATIO: f64 = 1e-6;
/// Largest sheet side accepted, mm.
pub const MAX_SHEET_MM: f64 = 10_000.0;

/// Which side of the sheet is the outside of the folded shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutsideChoice {
    /// Decide by the orientation rule of geometry S8.
    #[default]
    Auto,
    /// The front (CP seen from +z) is the outside.
    Front,
    /// The back is the outside.
    Back,
}

/// One `[[tuck]]` table, checked for form (the region is resolved by the tucking stage): the
/// tucking stage's request and the table's line in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct TuckTable {
    /// What the tucking stage is asked.
    pub spec: TuckSpec,
    /// Line of the table in the file.
    pub line: usize,
}

/// One edit with the line of its table.
#[derive(Debug, Clone, PartialEq)]
pub struct EditSpec {
    /// The edit in internal units.
    pub edit: Edit,
    /// Line of the `[[edit]]` table's `vertex` key.
    pub line: usize,
    /// `to = "midpoint"`: move `P_k` exactly to the midpoint of `P_{k-1}` and its mirror image
    /// in `P_k`'s plane (the paper's Sec. 3.2 special case); `du_mm` / `dv_mm` are then not given.
    pub to_midpoint: bool,
}

/// Defaults for the plot command.
#[derive(Debug, Clone, PartialEq)]
pub struct Fabrication {
    /// Material profile name or file.
    pub profile: Option<String>,
    /// Stock sheet (width, height) in mm.
    pub sheet_mm: Option<(f64, f64)>,
}

/// A validated design: everything later stages need, in mm and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The file it came from.
    pub file: PathBuf,
    /// `name`, or the file stem.
    pub name: String,
    /// The forward design of `[shape]`.
    pub shape: ForwardSpec,
    /// `[shape] outside`.
    pub outside: OutsideChoice,
    /// Line of `[shape] radii_mm` (forward-design errors point here).
    pub shape_line: usize,
    /// `[[edit]]` tables in order.
    pub edits: Vec<EditSpec>,
    /// `[[tuck]]` tables in order.
    pub tucks: Vec<TuckTable>,
    /// `[fabrication]`, if present.
    pub fabrication: Option<Fabrication>,
}

impl Design {
    /// The material profile `[fabrication]` names, if any: a built-in name as written, or a
    /// file found beside the design (not in the working folder: designs are shared), reached
    /// through no symbolic link (a link in a shared kit could point anywhere).
    pub fn profile(&self) -> Result<Option<String>, DesignError> {
        let Some(name) = self.fabrication.as_ref().and_then(|f| f.profile.clone()) else {
            return Ok(None);
        };
        let is_file = name.ends_with(".toml") || name.contains('/');
        if !is_file {
            return Ok(Some(name));
        }
        let mut path = self
            .file
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf();
        for part in Path::new(&name).components() {
            path.push(part);
            if path
                .symlink_metadata()
                .is_ok_and(|m| m.file_type().is_symlink())
            {
                return Err(DesignError {
                    file: self.file.clone(),
                    line: None,
                    column: None,
                    field: "fabrication.profile".into(),
                    kind: "invalid_input",
                    message: format!(
                        "profile {}: {} is a symbolic link; a design's profile is read only from a file beside it (give another file with --profile)",
                        crate::shown::text(&name),
                        path.display()
                    ),
                });
            }
        }
        Ok(Some(path.to_string_lossy().into_owned()))
    }

    /// The stock sheet `[fabrication]` names, if any.
    pub fn sheet_mm(&self) -> Option<(f64, f64)> {
        self.fabrication.as_ref()?.sheet_mm
    }
}

/// Read and validate a design file.
pub fn load(file: &Path) -> Result<Design, DesignError> {
    let source = crate::input::read_capped(file, crate::input::MAX_DESIGN_BYTES).map_err(|e| {
        DesignError {
            file: file.to_path_buf(),
            line: None,
            column: None,
            field: String::new(),
            kind: "io",
            message: format!("cannot read the design file: {e}"),
        }
    })?;
    parse(file, &source)
}

/// Validate design text; `file` is used for messages and the default name.
pub fn parse(file: &Path, source: &str) -> Result<Design, DesignError> {
    let ck = Checker::new(file, source);
    let toml_error = |e: toml::de::Error, kind: &'static str| {
        // A missing key is reported at its table, whose first line names some other key.
        let field = match e.span() {
            Some(s) if !e.message().starts_with("missing field") => key_at(source, s.start),
            _ => String::new(),
        };
        ck.error(e.span(), field, kind, plain_message(e.message().trim()))
    };
    // The format comes first: a future format must not be judged by this one's rules.
    let probe: FormatProbe = toml::from_str(source).map_err(|e| toml_error(e, "toml_syntax"))?;
    check_format(&ck, &probe)?;
    check_table_forms(&ck, &probe)?;
    let raw: RawDesign = toml::from_str(source).map_err(|e| toml_error(e, "invalid_field"))?;
    let name = name(&ck, file, raw.name.as_ref())?;
    let shape = shape::shape(&ck, &raw.shape)?;
    let n = shape.radii.len();
    let edits = raw
        .edit
        .iter()
        .enumerate()
        .map(|(e, r)| tables::edit(&ck, e + 1, r, n))
        .collect::<Result<Vec<_>, _>>()?;
    let tucks = raw
        .tuck
        .iter()
        .enumerate()
        .map(|(t, r)| tables::tuck(&ck, t + 1, r))
        .collect::<Result<Vec<_>, _>>()?;
    let fabrication = raw
        .fabrication
        .as_ref()
        .map(|f| tables::fabrication(&ck, f))
        .transpose()?;
    let shape_line = ck.line_of(&raw.shape.radii_mm.span());
    Ok(Design {
        file: file.to_path_buf(),
        name,
        shape,
        outside: raw.shape.outside,
        shape_line,
        edits,
        tucks,
        fabrication,
    })
}

/// serde's type errors in the file's words: "invalid type: floating point `2.5`, expected
/// i64" is "must be a whole number, not 2.5". Other messages are kept as they are.
fn plain_message(message: &str) -> String {
    let Some((got, want)) = message
        .strip_prefix("invalid type: ")
        .and_then(|rest| rest.split_once(", expected "))
    else {
        return message.to_string();
    };
    let want = match want.trim() {
        "i8" | "i16" | "i32" | "i64" | "u8" | "u16" | "u32" | "u64" | "usize" => "a whole number",
        "f32" | "f64" => "a number",
        "a boolean" => "true or false",
        "a sequence" => "an array",
        other => other,
    };
    let value = |prefix: &str| got.strip_prefix(prefix).map(|v| v.trim_matches('`'));
    let got = if let Some(v) = value("floating point ").or_else(|| value("integer ")) {
        v.to_string()
    } else if let Some(v) = value("boolean ") {
        v.to_string()
    } else if let Some(v) = got.strip_prefix("string ") {
        format!("the string {v}")
    } else {
        match got {
            "sequence" => "an array".to_string(),
            "map" => "a table".to_string(),
            other => other.to_string(),
        }
    };
    format!("must be {want}, not {got}")
}

/// `format = 1`, first of all.
fn check_format(ck: &Checker<'_>, probe: &FormatProbe) -> Result<(), DesignError> {
    match &probe.format {
        None => {
            return Err(ck.error(
                None,
                "format",
                "unsupported_format",
                "missing `format = 1` at the top of the file",
            ));
        }
        Some(f) => match f.get_ref() {
            toml::Value::Integer(1) => {}
            other => {
                return Err(ck.error(
                    Some(f.span()),
                    "format",
                    "unsupported_format",
                    format!("format = {other} is not supported; this version of tuckplot reads format = 1"),
                ));
            }
        },
    }
    Ok(())
}

/// Tables written as tables, arrays of tables as arrays, and not too many of them.
fn check_table_forms(ck: &Checker<'_>, probe: &FormatProbe) -> Result<(), DesignError> {
    // A table written as an array of tables (or the other way round) would otherwise be read
    // field by field in order and reported as a type error of some unnamed field.
    for (key, value, table) in [
        ("shape", &probe.shape, true),
        ("fabrication", &probe.fabrication, true),
        ("edit", &probe.edit, false),
        ("tuck", &probe.tuck, false),
    ] {
        let Some(v) = value else { continue };
        let ok = match v.get_ref() {
            toml::Value::Table(_) => table,
            toml::Value::Array(items) => !table && items.iter().all(|i| i.is_table()),
            _ => false,
        };
        if !ok {
            let want = if table {
                format!("one table `[{key}]`")
            } else {
                format!("tables `[[{key}]]`")
            };
            return Err(ck.error(
                Some(v.span()),
                key,
                "invalid_field",
                format!("`{key}` must be {want}, not {}", v.get_ref().type_str()),
            ));
        }
    }
    for (key, value) in [("edit", &probe.edit), ("tuck", &probe.tuck)] {
        if let Some(v) = value
            && let toml::Value::Array(items) = v.get_ref()
            && items.len() > MAX_TABLES
        {
            return Err(ck.error(
                Some(v.span()),
                key,
                "invalid_input",
                format!(
                    "{} [[{key}]] tables; at most {MAX_TABLES} are accepted (a size budget)",
                    items.len()
                ),
            ));
        }
    }
    Ok(())
}

/// The design's name: `name`, or the file's cleaned stem.
fn name(
    ck: &Checker<'_>,
    file: &Path,
    name: Option<&toml::Spanned<String>>,
) -> Result<String, DesignError> {
    Ok(match name {
        Some(n) => {
            let s = n.get_ref().trim().to_string();
            if let Err(why) = crate::name::check(&s) {
                return Err(ck.error(
                    Some(n.span()),
                    "name",
                    "invalid_input",
                    format!(
                        "name {} {why}: it names the output files",
                        crate::shown::text(&s)
                    ),
                ));
            }
            s
        }
        // The file's own name is the user's, not the design's author's: cleaned, not refused.
        None => crate::name::from_stem(
            &file
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_str(s: &str) -> Result<Design, DesignError> {
        parse(Path::new("t.toml"), s)
    }

    const GOOD: &str =
        "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [40.0, 36.0, 80.0]\n";

    #[test]
    fn a_minimal_design_parses() {
        let d = parse_str(GOOD).unwrap();
        assert_eq!(d.name, "t");
        assert_eq!(d.shape.order, 8);
        assert!((d.shape.phi - 125f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn integers_are_accepted_where_floats_are_expected() {
        let d = parse_str("format = 1\n[shape]\norder = 8\nphi_deg = 90\nradii_mm = [40, 50]\n")
            .unwrap();
        assert_eq!(d.shape.radii, vec![40.0, 50.0]);
    }

    #[test]
    fn errors_name_line_and_field() {
        let e = parse_str(
            "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [40.0, 36.0, 30.0]\n",
        )
        .unwrap_err();
        assert_eq!(e.line, Some(5));
        assert!(e.field.contains("radii_mm[2]"), "{e}");
        let e = parse_str("format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii = [40.0]\n")
            .unwrap_err();
        assert_eq!(e.line, Some(5), "{e}");
        assert!(e.to_string().contains("radii"), "{e}");
        let e = parse_str("format = 2\n").unwrap_err();
        assert_eq!(e.kind, "unsupported_format");
    }

    /// A value of the wrong type is named in the file's words, at its line and field.
    #[test]
    fn type_errors_say_what_the_field_takes() {
        for (from, to, message) in [
            (
                "order = 8",
                "order = 2.5",
                "must be a whole number, not 2.5",
            ),
            (
                "order = 8",
                "order = \"8\"",
                "must be a whole number, not the string \"8\"",
            ),
            (
                "phi_deg = 125.0",
                "phi_deg = true",
                "must be a number, not true",
            ),
            (
                "phi_deg = 125.0",
                "phi_deg = [1]",
                "must be a number, not an array",
            ),
        ] {
            let e = parse_str(&GOOD.replace(from, to)).unwrap_err();
            assert_eq!(e.kind, "invalid_field", "{e}");
            assert!(e.message.ends_with(message), "{to}: {e}");
            assert!(!e.to_string().contains("expected"), "{e}");
            let line = GOOD.lines().position(|l| l == from).unwrap() + 1;
            assert_eq!(e.line, Some(line), "{e}");
        }
        assert_eq!(
            plain_message("missing field `order`"),
            "missing field `order`"
        );
    }
}
