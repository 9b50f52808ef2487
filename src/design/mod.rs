//! Design files (`shared/design/design-file.md`): TOML text -> validated [`Design`].
//!
//! Parsing is strict: unknown keys are errors, `format` must be 1, every number is checked
//! (finite, in range) and every message names the file, the line and column and the field.
//! Degrees become radians here; nothing past this module sees a degree.

pub mod error;

pub use error::DesignError;

use crate::geometry::{Edit, EditMode, ForwardSpec};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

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

/// How the t-points of a tuck are placed (geometry S8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TMode {
    /// `t_j = p_a + s_j (p_b - p_a)`.
    #[default]
    S,
    /// `t_j` on the extension of `p_{idx(q_j)-1} q_j` (the paper's Sec. 3.2).
    Extend,
}

/// Which fin class an automatic search ranks first (geometry S12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Prefer {
    /// Tucks inside first.
    Tuck,
    /// Flaps outside first.
    Flap,
}

/// One `[[tuck]]` table, checked for form (the region is resolved by the tucking stage).
#[derive(Debug, Clone, PartialEq)]
pub struct TuckSpec {
    /// Region id, e.g. `B:3-7`.
    pub region: String,
    /// Increasing parameters in `[0, 1]` (empty: default `j / (m + 1)`, or searched).
    pub s: Vec<f64>,
    /// `+1/-1` per t-point (empty: all `+1`).
    pub roots: Vec<i8>,
    /// Placement of the t-points.
    pub t_mode: TMode,
    /// Choose `s` and `roots` automatically.
    pub search: bool,
    /// Class ranked first by the search.
    pub prefer: Option<Prefer>,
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
    pub tucks: Vec<TuckSpec>,
    /// `[fabrication]`, if present.
    pub fabrication: Option<Fabrication>,
}

impl Design {
    /// The material profile `[fabrication]` names, if any: a built-in name as written, a
    /// relative file found beside the design (not in the working folder: designs are shared).
    pub fn profile(&self) -> Option<String> {
        let name = self.fabrication.as_ref()?.profile.clone()?;
        let is_file = name.ends_with(".toml") || name.contains('/');
        match self.file.parent() {
            Some(dir) if is_file && Path::new(&name).is_relative() => {
                Some(dir.join(&name).to_string_lossy().into_owned())
            }
            _ => Some(name),
        }
    }

    /// The stock sheet `[fabrication]` names, if any.
    pub fn sheet_mm(&self) -> Option<(f64, f64)> {
        self.fabrication.as_ref()?.sheet_mm
    }
}

#[derive(Deserialize)]
struct FormatProbe {
    format: Option<Spanned<toml::Value>>,
    shape: Option<Spanned<toml::Value>>,
    fabrication: Option<Spanned<toml::Value>>,
    edit: Option<Spanned<toml::Value>>,
    tuck: Option<Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    #[allow(dead_code)]
    format: toml::Value,
    name: Option<Spanned<String>>,
    shape: RawShape,
    #[serde(default)]
    edit: Vec<RawEdit>,
    #[serde(default)]
    tuck: Vec<RawTuck>,
    fabrication: Option<RawFabrication>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    order: Spanned<i64>,
    phi_deg: Spanned<f64>,
    radii_mm: Spanned<Vec<Spanned<f64>>>,
    branch: Option<Spanned<Vec<Spanned<i64>>>>,
    free_angles_deg: Option<Spanned<BTreeMap<String, Spanned<f64>>>>,
    #[serde(default)]
    outside: OutsideChoice,
    #[serde(default)]
    flat_centre: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEdit {
    vertex: Spanned<i64>,
    du_mm: Option<Spanned<f64>>,
    dv_mm: Option<Spanned<f64>>,
    mode: Option<Spanned<String>>,
    to: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTuck {
    region: Spanned<String>,
    s: Option<Spanned<Vec<Spanned<f64>>>>,
    roots: Option<Spanned<Vec<Spanned<i64>>>>,
    #[serde(default)]
    t_mode: TMode,
    #[serde(default)]
    search: bool,
    prefer: Option<Prefer>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFabrication {
    profile: Option<Spanned<String>>,
    sheet_mm: Option<Spanned<Vec<Spanned<f64>>>>,
}

/// Reads and validates design files; carries the file and its text for messages.
struct Checker<'a> {
    file: &'a Path,
    source: &'a str,
    /// Byte offsets where lines start: a place is found by bisection, so validating many
    /// tables stays linear in the file.
    line_starts: Vec<usize>,
}

impl Checker<'_> {
    fn error(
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

    fn line_of(&self, span: &Range<usize>) -> usize {
        self.place(span.start).0
    }

    fn finite(&self, v: &Spanned<f64>, field: &str) -> Result<f64, DesignError> {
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
    let ck = Checker {
        file,
        source,
        line_starts: std::iter::once(0)
            .chain(source.match_indices('\n').map(|(k, _)| k + 1))
            .collect(),
    };
    let toml_error = |e: toml::de::Error, kind: &'static str| {
        // A missing key is reported at its table, whose first line names some other key.
        let field = match e.span() {
            Some(s) if !e.message().starts_with("missing field") => key_at(source, s.start),
            _ => String::new(),
        };
        ck.error(e.span(), field, kind, e.message().trim().to_string())
    };
    // The format comes first: a future format must not be judged by this one's rules.
    let probe: FormatProbe = toml::from_str(source).map_err(|e| toml_error(e, "toml_syntax"))?;
    match probe.format {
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
    let raw: RawDesign = toml::from_str(source).map_err(|e| toml_error(e, "invalid_field"))?;
    let name = match &raw.name {
        Some(n) => {
            let s = n.get_ref().trim().to_string();
            if let Err(why) = crate::name::check(&s) {
                return Err(ck.error(
                    Some(n.span()),
                    "name",
                    "invalid_input",
                    format!("name {s:?} {why}: it names the output files"),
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
    };
    let shape = shape(&ck, &raw.shape)?;
    let n = shape.radii.len();
    let mut edits = Vec::with_capacity(raw.edit.len());
    for (e, r) in raw.edit.iter().enumerate() {
        let field = format!("edit[{}]", e + 1);
        let k = *r.vertex.get_ref();
        if k < 2 || k as usize > n {
            return Err(ck.error(
                Some(r.vertex.span()),
                format!("{field}.vertex"),
                "invalid_edit",
                format!("vertex {k} cannot move: only P_2..P_{n} can be edited (P_0 and P_1 are fixed, n = {n})"),
            ));
        }
        let du = r
            .du_mm
            .as_ref()
            .map(|v| ck.finite(v, &format!("{field}.du_mm")))
            .transpose()?
            .unwrap_or(0.0);
        let dv = r
            .dv_mm
            .as_ref()
            .map(|v| ck.finite(v, &format!("{field}.dv_mm")))
            .transpose()?
            .unwrap_or(0.0);
        let mode = match r.mode.as_ref().map(|m| (m.get_ref().as_str(), m.span())) {
            None | Some(("propagate", _)) => EditMode::Propagate,
            Some(("freeze", _)) => EditMode::Freeze,
            Some((other, span)) => {
                return Err(ck.error(
                    Some(span),
                    format!("{field}.mode"),
                    "invalid_edit",
                    format!(
                        "mode = \"{other}\" is unknown; use \"propagate\" (default) or \"freeze\""
                    ),
                ));
            }
        };
        let to_midpoint = match r.to.as_ref() {
            None => false,
            Some(t) if t.get_ref() == "midpoint" => {
                if r.du_mm.is_some() || r.dv_mm.is_some() {
                    return Err(ck.error(
                        Some(t.span()),
                        format!("{field}.to"),
                        "invalid_edit",
                        "to = \"midpoint\" sets the move itself; remove du_mm and dv_mm",
                    ));
                }
                true
            }
            Some(t) => {
                return Err(ck.error(
                    Some(t.span()),
                    format!("{field}.to"),
                    "invalid_edit",
                    format!(
                        "to = \"{}\" is unknown; the only target is \"midpoint\"",
                        t.get_ref()
                    ),
                ));
            }
        };
        edits.push(EditSpec {
            edit: Edit {
                vertex: k as usize,
                du,
                dv,
                mode,
            },
            line: ck.line_of(&r.vertex.span()),
            to_midpoint,
        });
    }
    let tucks = raw
        .tuck
        .iter()
        .enumerate()
        .map(|(t, r)| tuck(&ck, t + 1, r))
        .collect::<Result<Vec<_>, _>>()?;
    let fabrication = raw
        .fabrication
        .as_ref()
        .map(|f| fabrication(&ck, f))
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

fn shape(ck: &Checker<'_>, raw: &RawShape) -> Result<ForwardSpec, DesignError> {
    let order = *raw.order.get_ref();
    if order < 3 || order as usize > MAX_ORDER {
        return Err(ck.error(
            Some(raw.order.span()),
            "shape.order",
            "invalid_input",
            format!("order N = {order} must be between 3 and {MAX_ORDER}"),
        ));
    }
    let phi = ck.finite(&raw.phi_deg, "shape.phi_deg")?;
    // In radians too: 5e-324 deg is 0 rad.
    let rad = phi.to_radians();
    if !(phi > 0.0 && phi < 180.0 && rad > 0.0 && rad < std::f64::consts::PI) {
        return Err(ck.error(
            Some(raw.phi_deg.span()),
            "shape.phi_deg",
            "invalid_input",
            format!(
                "phi = {} deg must lie strictly between 0 and 180 (the angle of P0P1 from +z)",
                num(phi)
            ),
        ));
    }
    let radii_raw = raw.radii_mm.get_ref();
    if radii_raw.len() < 2 || radii_raw.len() > MAX_RADII {
        return Err(ck.error(
            Some(raw.radii_mm.span()),
            "shape.radii_mm",
            "invalid_input",
            format!(
                "{} radii given; a design needs between 2 and {MAX_RADII} (rho_1..rho_n)",
                radii_raw.len()
            ),
        ));
    }
    if order as usize * radii_raw.len() > MAX_ORDER_TIMES_RADII {
        return Err(ck.error(
            Some(raw.radii_mm.span()),
            "shape.radii_mm",
            "design_too_large",
            format!(
                "order N = {order} with {} radii is N x n = {} ring steps; the size budget is {MAX_ORDER_TIMES_RADII} (about {} crease segments)",
                radii_raw.len(),
                order as usize * radii_raw.len(),
                3 * MAX_ORDER_TIMES_RADII
            ),
        ));
    }
    let mut radii = Vec::with_capacity(radii_raw.len());
    for (k, r) in radii_raw.iter().enumerate() {
        let i = k + 1;
        let field = format!("shape.radii_mm[{k}] (rho_{i})");
        let v = ck.finite(r, &field)?;
        if v <= 0.0 {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {} mm must be positive", num(v)),
            ));
        }
        if i >= 3 && v <= radii[k - 2] {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {v} mm must be greater than rho_{} = {} mm (radii along each ray increase)", i - 2, radii[k - 2]),
            ));
        }
        if v > MAX_RADIUS_MM {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {} mm exceeds {MAX_RADIUS_MM} mm", num(v)),
            ));
        }
        radii.push(v);
    }
    // Every tolerance is relative to the largest radius (S1): a radius below
    // MIN_RADIUS_RATIO of it is lost in the tolerances and would give a misleading error.
    let largest = radii.iter().copied().fold(0.0, f64::max);
    if let Some(k) = radii.iter().position(|&v| v < MIN_RADIUS_RATIO * largest) {
        return Err(ck.error(
            Some(radii_raw[k].span()),
            format!("shape.radii_mm[{k}] (rho_{})", k + 1),
            "invalid_input",
            format!(
                "rho_{} = {} mm is below {MIN_RADIUS_RATIO:e} of the largest radius ({largest} mm); the geometry's tolerances cannot resolve it",
                k + 1,
                radii[k]
            ),
        ));
    }
    if raw.flat_centre {
        // S3 flat centre: the step for P3 is degenerate only if rho_2 = rho_1 / cos(theta)
        // holds to merge_rel L, far tighter than anyone types; snap a value close to it.
        let field = "shape.flat_centre";
        if phi != 90.0 {
            return Err(ck.error(
                Some(raw.phi_deg.span()),
                field,
                "invalid_input",
                format!("flat_centre = true needs phi_deg = 90, got {phi}"),
            ));
        }
        let exact = radii[0] / (std::f64::consts::PI / order as f64).cos();
        if (radii[1] - exact).abs() > FLAT_CENTRE_SNAP_MM {
            return Err(ck.error(
                Some(radii_raw[1].span()),
                "shape.radii_mm[1] (rho_2)",
                "invalid_input",
                format!(
                    "flat_centre = true needs rho_2 = rho_1 / cos(180/N) = {exact:.6} mm (within {FLAT_CENTRE_SNAP_MM} mm), got {}",
                    radii[1]
                ),
            ));
        }
        radii[1] = exact;
        if radii.len() >= 3 && radii[2] <= radii[0] {
            return Err(ck.error(
                Some(radii_raw[2].span()),
                "shape.radii_mm[2] (rho_3)",
                "invalid_input",
                "rho_3 must exceed rho_1",
            ));
        }
    }
    let n = radii.len();
    let mut branch = Vec::new();
    if let Some(b) = &raw.branch {
        if b.get_ref().len() != n - 1 {
            return Err(ck.error(
                Some(b.span()),
                "shape.branch",
                "invalid_input",
                format!(
                    "branch has {} entries; it needs n - 1 = {} (one per step i = 2..{n})",
                    b.get_ref().len(),
                    n - 1
                ),
            ));
        }
        for (k, x) in b.get_ref().iter().enumerate() {
            match *x.get_ref() {
                1 => branch.push(1),
                -1 => branch.push(-1),
                other => {
                    return Err(ck.error(
                        Some(x.span()),
                        format!("shape.branch[{k}] (step {})", k + 2),
                        "invalid_input",
                        format!("branch entries are +1 or -1, got {other}"),
                    ));
                }
            }
        }
    }
    let mut free_angles = BTreeMap::new();
    if let Some(fa) = &raw.free_angles_deg {
        for (key, v) in fa.get_ref() {
            let field = format!("shape.free_angles_deg.{key}");
            let i: usize = match key.parse() {
                Ok(i) if (2..=n).contains(&i) => i,
                _ => {
                    return Err(ck.error(
                        Some(fa.span()),
                        field,
                        "invalid_input",
                        format!("key `{key}` must be a step vertex between 2 and {n}"),
                    ));
                }
            };
            let a = ck.finite(v, &field)?;
            // An angle is meant once round: beyond that the number only loses precision.
            if a.abs() > 360.0 {
                return Err(ck.error(
                    Some(v.span()),
                    field,
                    "invalid_input",
                    if a.abs() < 1e6 {
                        format!("{a} deg must be in [-360, 360]")
                    } else {
                        format!("{a:e} deg must be in [-360, 360]")
                    },
                ));
            }
            free_angles.insert(i, a.to_radians());
        }
    }
    Ok(ForwardSpec {
        order: order as usize,
        phi: phi.to_radians(),
        radii,
        branch,
        free_angles,
    })
}

/// The key of the `key = value` line holding byte `offset` (empty if the line has none), so
/// that serde's type errors name the field as well as the place.
fn key_at(source: &str, offset: usize) -> String {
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

/// Whether `id` has the form of a region id: `B:a-b`, `R:a-b` or `X:a-end`.
fn region_id_form(id: &str) -> bool {
    let Some((line, rest)) = id.split_once(':') else {
        return false;
    };
    let Some((a, b)) = rest.split_once('-') else {
        return false;
    };
    (line == "B" || line == "R")
        && a.parse::<usize>().is_ok()
        && (b == "end" || b.parse::<usize>().is_ok())
}

fn tuck(ck: &Checker<'_>, t: usize, raw: &RawTuck) -> Result<TuckSpec, DesignError> {
    let field = format!("tuck[{t}]");
    let region = raw.region.get_ref().trim().to_string();
    if !region_id_form(&region) {
        return Err(ck.error(
            Some(raw.region.span()),
            format!("{field}.region"),
            "invalid_tuck",
            format!("`{region}` is not a region id (expected B:a-b or R:a-b, as `inspect` prints)"),
        ));
    }
    let mut s = Vec::new();
    if let Some(list) = &raw.s {
        if raw.t_mode == TMode::Extend {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.s"),
                "invalid_tuck",
                "s is not used with t_mode = \"extend\"; remove it",
            ));
        }
        if list.get_ref().is_empty() {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.s"),
                "invalid_tuck",
                "s is empty; give m values or omit it",
            ));
        }
        for (j, v) in list.get_ref().iter().enumerate() {
            let f = format!("{field}.s[{j}]");
            let x = ck.finite(v, &f)?;
            if !(0.0..=1.0).contains(&x) {
                return Err(ck.error(
                    Some(v.span()),
                    f,
                    "invalid_tuck",
                    format!("s = {} must lie in [0, 1]", num(x)),
                ));
            }
            if let Some(&prev) = s.last()
                && x < prev
            {
                return Err(ck.error(
                    Some(v.span()),
                    f,
                    "invalid_tuck",
                    format!("s must not decrease: {x} follows {prev}"),
                ));
            }
            s.push(x);
        }
    }
    let mut roots = Vec::new();
    if let Some(list) = &raw.roots {
        for (j, v) in list.get_ref().iter().enumerate() {
            match *v.get_ref() {
                1 => roots.push(1),
                -1 => roots.push(-1),
                other => {
                    return Err(ck.error(
                        Some(v.span()),
                        format!("{field}.roots[{j}]"),
                        "invalid_tuck",
                        format!("roots are +1 or -1, got {other}"),
                    ));
                }
            }
        }
        if !s.is_empty() && roots.len() != s.len() {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.roots"),
                "invalid_tuck",
                format!(
                    "{} roots for {} values of s; give one per t-point",
                    roots.len(),
                    s.len()
                ),
            ));
        }
    }
    if raw.prefer.is_some() && !raw.search {
        return Err(ck.error(
            Some(raw.region.span()),
            format!("{field}.prefer"),
            "invalid_tuck",
            "prefer only applies with search = true",
        ));
    }
    Ok(TuckSpec {
        region,
        s,
        roots,
        t_mode: raw.t_mode,
        search: raw.search,
        prefer: raw.prefer,
        line: ck.line_of(&raw.region.span()),
    })
}

fn fabrication(ck: &Checker<'_>, raw: &RawFabrication) -> Result<Fabrication, DesignError> {
    let profile = match &raw.profile {
        Some(p) if p.get_ref().trim().is_empty() => {
            return Err(ck.error(
                Some(p.span()),
                "fabrication.profile",
                "invalid_input",
                "profile name is empty",
            ));
        }
        Some(p) => Some(p.get_ref().trim().to_string()),
        None => None,
    };
    let sheet_mm = match &raw.sheet_mm {
        None => None,
        Some(list) => {
            let v = list.get_ref();
            if v.len() != 2 {
                return Err(ck.error(
                    Some(list.span()),
                    "fabrication.sheet_mm",
                    "invalid_input",
                    format!("sheet_mm needs [width, height], got {} values", v.len()),
                ));
            }
            let mut wh = [0.0; 2];
            for (j, x) in v.iter().enumerate() {
                let f = format!("fabrication.sheet_mm[{j}]");
                let val = ck.finite(x, &f)?;
                if !(val > 0.0 && val <= MAX_SHEET_MM) {
                    return Err(ck.error(
                        Some(x.span()),
                        f,
                        "invalid_input",
                        format!("sheet side {} mm must be in (0, {MAX_SHEET_MM}]", num(val)),
                    ));
                }
                wh[j] = val;
            }
            Some((wh[0], wh[1]))
        }
    };
    Ok(Fabrication { profile, sheet_mm })
}

/// A number for a message: plain where it reads well, in exponent form when it is huge or tiny
/// (a typed `1e308` is echoed as `1e308`, not as 309 digits).
fn num(x: f64) -> String {
    if x == 0.0 || (1e-4..1e9).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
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
}
