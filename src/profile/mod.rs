//! Material and device profiles (TOML, `format = 1`, unknown keys rejected).
//!
//! Built-in profiles are the files of `profiles/`, compiled in so the binary works anywhere;
//! `--profile` / `--device` take a built-in name or a path to a TOML file. Settings layer as
//! built-in or file, then the command line (sheet size, flip axis).

use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

mod device;
mod place;

pub use device::{DEFAULT_MAX_FORCE_LEVEL, Device, ForceClamped, HpglDialect, Motion, device};

/// The slowest speed a profile may ask for, mm/s (a device with a speed command sends at least
/// 10; see [`crate::plot::check_speeds`]).
pub const MIN_SPEED_MM_S: f64 = 1.0;
/// The fastest, mm/s.
pub const MAX_SPEED_MM_S: f64 = 2000.0;

/// The built-in material profiles: (name, TOML text).
pub const MATERIALS: &[(&str, &str)] = &[
    (
        "paper-160gsm",
        include_str!("../../profiles/paper-160gsm.toml"),
    ),
    (
        "cardstock-300gsm",
        include_str!("../../profiles/cardstock-300gsm.toml"),
    ),
    (
        "polypropylene-0.5mm",
        include_str!("../../profiles/polypropylene-0.5mm.toml"),
    ),
    (
        "polypropylene-0.75mm",
        include_str!("../../profiles/polypropylene-0.75mm.toml"),
    ),
];

/// The built-in device profiles: (name, TOML text).
pub const DEVICES: &[(&str, &str)] = &[
    (
        "generic-hpgl",
        include_str!("../../profiles/device-generic-hpgl.toml"),
    ),
    (
        "graphtec-style",
        include_str!("../../profiles/device-graphtec-style.toml"),
    ),
    (
        "roland-style",
        include_str!("../../profiles/device-roland-style.toml"),
    ),
];

/// A profile that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProfileError {
    /// No built-in of that name and no such file.
    #[error("unknown {what} `{name}`: built-in ones are {known}; or give a path to a .toml file")]
    Unknown {
        /// `profile` or `device`.
        what: &'static str,
        /// The name asked for.
        name: String,
        /// The built-in names.
        known: String,
    },
    /// The file is not valid (syntax, unknown key, bad value).
    #[error("{source_name}{place}: {message}")]
    Invalid {
        /// The file or built-in name.
        source_name: String,
        /// `:line:column` where known.
        place: String,
        /// What is wrong.
        message: String,
    },
}

/// How a perforated score is dashed: `on_mm` cut, `off_mm` left.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Perforation {
    /// Cut length, mm.
    pub on_mm: f64,
    /// Gap length, mm.
    pub off_mm: f64,
}

/// Settings of one operation (mountain score, valley score, light score, cut).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Operation {
    /// Tool / pen number.
    pub tool: u32,
    /// Force, in grams.
    pub force_g: f64,
    /// Speed, mm/s.
    pub speed_mm_s: f64,
    /// Passes.
    #[serde(default = "one")]
    pub passes: u32,
    /// Dashed scoring (perforation), or continuous when absent.
    pub perforation: Option<Perforation>,
    /// Stop this far short of vertices where `stop_short_min_creases` or more creases meet, mm.
    #[serde(default)]
    pub stop_short_mm: f64,
}

fn one() -> u32 {
    1
}

/// Which side a crease is scored from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ScoringSide {
    /// On its convex side: mountains on the front, valleys on the back (default).
    Convex,
    /// On its concave side (packaging practice): mountains on the back, valleys on the front.
    Concave,
}

/// What happens to almost flat (F) creases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FlatCreases {
    /// Not scored.
    Skip,
    /// Scored lightly on the front with the `[flat]` operation, except creases the folded form
    /// leaves unbent (0 deg), which are never scored.
    Light,
}

/// A material profile.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Must be 1.
    pub format: u32,
    /// Profile name.
    pub name: String,
    /// A line for people.
    #[serde(default)]
    pub description: String,
    /// Sheet thickness, mm.
    pub thickness_mm: f64,
    /// Young's modulus of the sheet, MPa (N/mm^2); polypropylene's when absent.
    #[serde(default = "polypropylene_modulus")]
    pub youngs_modulus_mpa: f64,
    /// Poisson's ratio of the sheet; polypropylene's when absent.
    #[serde(default = "polypropylene_poisson")]
    pub poisson_ratio: f64,
    /// Fold stiffness of a scored crease per mm of its length, N mm / rad / mm;
    /// polypropylene's when absent.
    #[serde(default = "polypropylene_crease")]
    pub crease_stiffness: f64,
    /// Where creases are scored from.
    pub scoring_side: ScoringSide,
    /// Almost flat creases.
    pub flat_creases: FlatCreases,
    /// Creases folded beyond this (degrees) get two parallel scores one thickness apart.
    pub double_score_above_deg: f64,
    /// Cut a relief hole at every interior vertex where the thick sheet still misses closing
    /// by more than the thickness stage's `BEND_ABOVE_MM` (off by default).
    #[serde(default)]
    pub relief_holes: bool,
    /// Vertices where at least this many creases meet get `stop_short_mm`.
    #[serde(default = "six")]
    pub stop_short_min_creases: usize,
    /// Micro-tabs left uncut in every closed outline, evenly spaced (0: none, the default): they
    /// keep the part in the sheet until the user snips them.
    #[serde(default)]
    pub tabs: usize,
    /// Width of a micro-tab, mm.
    #[serde(default = "tab_width")]
    pub tab_width_mm: f64,
    /// Mountain scores.
    pub mountain: Operation,
    /// Valley scores.
    pub valley: Operation,
    /// Light scores of flat creases.
    pub flat: Operation,
    /// Through cuts (outline, pin holes).
    pub cut: Operation,
}

impl Material {
    /// The four operations with their names, in the order profiles list them.
    pub fn operations(&self) -> [(&'static str, &Operation); 4] {
        [
            ("mountain", &self.mountain),
            ("valley", &self.valley),
            ("flat", &self.flat),
            ("cut", &self.cut),
        ]
    }
}

fn polypropylene_modulus() -> f64 {
    1300.0
}

fn polypropylene_poisson() -> f64 {
    0.42
}

fn polypropylene_crease() -> f64 {
    0.55
}

fn tab_width() -> f64 {
    0.8
}

fn six() -> usize {
    6
}

/// Where the device's origin is on the sheet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Origin {
    /// Lower left corner, Y up (HPGL convention).
    LowerLeft,
    /// Upper left corner, Y down (some vinyl cutters).
    UpperLeft,
}

fn invalid(source_name: &str, text: &str, e: toml::de::Error) -> ProfileError {
    let place = match e.span() {
        Some(s) => {
            let (l, c) = crate::input::line_column(text, s.start);
            format!(":{l}:{c}")
        }
        None => String::new(),
    };
    ProfileError::Invalid {
        source_name: source_name.into(),
        place,
        message: e.message().trim().to_string(),
    }
}

fn bad(source_name: &str, message: String) -> ProfileError {
    ProfileError::Invalid {
        source_name: source_name.into(),
        place: String::new(),
        message,
    }
}

/// A profile's text and what to call it in messages.
struct Source {
    name: String,
    text: String,
    /// Whether it is one of ours (a file may not take a built-in's name).
    builtin: bool,
}

impl Source {
    /// A bad value, placed at the line of `key` (`table.key` for a key of a table).
    fn bad(&self, key: &str, message: String) -> ProfileError {
        let place = place::line_of(&self.text, key)
            .map(|(l, c)| format!(":{l}:{c}"))
            .unwrap_or_default();
        ProfileError::Invalid {
            source_name: self.name.clone(),
            place,
            message,
        }
    }
}

fn text_of(
    what: &'static str,
    name_or_path: &str,
    builtins: &[(&str, &str)],
) -> Result<Source, ProfileError> {
    if let Some((n, t)) = builtins.iter().find(|(n, _)| *n == name_or_path) {
        return Ok(Source {
            name: format!("built-in {what} {n}"),
            text: t.to_string(),
            builtin: true,
        });
    }
    let path = Path::new(name_or_path);
    if path.extension().is_some_and(|e| e == "toml") || name_or_path.contains('/') {
        let text = crate::input::read_capped(path, crate::input::MAX_PROFILE_BYTES)
            .map_err(|e| bad(name_or_path, format!("cannot read: {e}")))?;
        return Ok(Source {
            name: name_or_path.to_string(),
            text,
            builtin: false,
        });
    }
    Err(ProfileError::Unknown {
        what,
        name: name_or_path.into(),
        known: builtins
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// A profile's name names the testcut's files and folder: the path-name rule of [`crate::name`].
/// A profile file may not take a built-in's name unless it is that built-in's file
/// (`profiles/*.toml`): the testcut would write into the built-in's folder, and the manifest
/// would name a profile that is not the one used.
fn check_name(src: &Source, name: &str) -> Result<(), ProfileError> {
    let shown = crate::shown::text(name);
    crate::name::check(name).map_err(|why| src.bad("name", format!("name {shown} {why}")))?;
    let taken = MATERIALS
        .iter()
        .chain(DEVICES)
        .any(|(n, text)| *n == name && *text != src.text);
    if taken && !src.builtin {
        return Err(src.bad(
            "name",
            format!("name {shown} is a built-in profile's; a profile file needs a name of its own"),
        ));
    }
    Ok(())
}

fn check_operation(src: &Source, label: &str, op: &Operation) -> Result<(), ProfileError> {
    if !(op.force_g.is_finite() && op.force_g > 0.0 && op.force_g <= 10_000.0) {
        return Err(src.bad(
            &format!("{label}.force_g"),
            format!(
                "{label}.force_g = {} must be in (0, 10000] g",
                crate::shown::number(op.force_g)
            ),
        ));
    }
    if !(op.speed_mm_s.is_finite() && (MIN_SPEED_MM_S..=MAX_SPEED_MM_S).contains(&op.speed_mm_s)) {
        return Err(src.bad(
            &format!("{label}.speed_mm_s"),
            format!(
                "{label}.speed_mm_s = {} must be in [{MIN_SPEED_MM_S}, {MAX_SPEED_MM_S}] mm/s",
                crate::shown::number(op.speed_mm_s)
            ),
        ));
    }
    if op.passes == 0 || op.passes > 20 {
        return Err(src.bad(
            &format!("{label}.passes"),
            format!("{label}.passes = {} must be 1..20", op.passes),
        ));
    }
    if !(op.stop_short_mm.is_finite() && (0.0..=20.0).contains(&op.stop_short_mm)) {
        return Err(src.bad(
            &format!("{label}.stop_short_mm"),
            format!(
                "{label}.stop_short_mm = {} must be in [0, 20]",
                crate::shown::number(op.stop_short_mm)
            ),
        ));
    }
    if let Some(p) = op.perforation
        && !(p.on_mm.is_finite()
            && p.off_mm.is_finite()
            && p.on_mm > 0.0
            && p.off_mm > 0.0
            && p.on_mm + p.off_mm >= 0.1)
    {
        return Err(src.bad(
            &format!("{label}.perforation"),
            format!(
                "{label}.perforation needs positive on_mm and off_mm, got {} / {}",
                p.on_mm, p.off_mm
            ),
        ));
    }
    Ok(())
}

/// Load a material profile by built-in name or path.
pub fn material(name_or_path: &str) -> Result<Material, ProfileError> {
    let src = text_of("profile", name_or_path, MATERIALS)?;
    let m: Material = toml::from_str(&src.text).map_err(|e| invalid(&src.name, &src.text, e))?;
    check_name(&src, &m.name)?;
    if m.format != 1 {
        return Err(src.bad(
            "format",
            format!("format = {} is not supported (1)", m.format),
        ));
    }
    if m.tabs > 64 || !(m.tab_width_mm.is_finite() && (0.1..=5.0).contains(&m.tab_width_mm)) {
        return Err(src.bad(
            "tabs",
            format!(
                "tabs = {} must be 0..64 and tab_width_mm = {} in [0.1, 5]",
                m.tabs,
                crate::shown::number(m.tab_width_mm)
            ),
        ));
    }
    if !(m.thickness_mm.is_finite() && m.thickness_mm > 0.0 && m.thickness_mm <= 10.0) {
        return Err(src.bad(
            "thickness_mm",
            format!(
                "thickness_mm = {} must be in (0, 10]",
                crate::shown::number(m.thickness_mm)
            ),
        ));
    }
    if !(m.double_score_above_deg.is_finite() && (0.0..=180.0).contains(&m.double_score_above_deg))
    {
        return Err(src.bad(
            "double_score_above_deg",
            format!(
                "double_score_above_deg = {} must be in [0, 180]",
                crate::shown::number(m.double_score_above_deg)
            ),
        ));
    }
    let positive = |v: f64, hi: f64| v.is_finite() && v > 0.0 && v <= hi;
    for (key, value, ok, range) in [
        (
            "youngs_modulus_mpa",
            m.youngs_modulus_mpa,
            positive(m.youngs_modulus_mpa, 1e6),
            "(0, 1e6]",
        ),
        (
            "poisson_ratio",
            m.poisson_ratio,
            m.poisson_ratio.is_finite() && (0.0..0.5).contains(&m.poisson_ratio),
            "[0, 0.5)",
        ),
        (
            "crease_stiffness",
            m.crease_stiffness,
            positive(m.crease_stiffness, 1e4),
            "(0, 1e4]",
        ),
    ] {
        if !ok {
            return Err(src.bad(
                key,
                format!("{key} = {} must be in {range}", crate::shown::number(value)),
            ));
        }
    }
    for (label, op) in m.operations() {
        check_operation(&src, label, op)?;
    }
    Ok(m)
}

/// A profile's settings as TOML (every value, defaults filled in), for `profiles show`: a
/// built-in material or device, or a file of either kind (a device profile is the one that
/// sets `units_per_mm`).
pub fn show(name_or_path: &str) -> Result<String, ProfileError> {
    let is_device = if DEVICES.iter().any(|(n, _)| *n == name_or_path) {
        true
    } else if MATERIALS.iter().any(|(n, _)| *n == name_or_path) {
        false
    } else {
        let all: Vec<(&str, &str)> = MATERIALS.iter().chain(DEVICES).copied().collect();
        let src = text_of("profile", name_or_path, &all)?;
        toml::from_str::<toml::Table>(&src.text)
            .map_err(|e| invalid(&src.name, &src.text, e))?
            .contains_key("units_per_mm")
    };
    let text = if is_device {
        toml::to_string_pretty(&device::DeviceFile::from(&device(name_or_path)?))
    } else {
        toml::to_string_pretty(&material(name_or_path)?)
    };
    text.map_err(|e| ProfileError::Invalid {
        source_name: name_or_path.into(),
        place: String::new(),
        message: format!("cannot be shown: {e}"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_profile_loads() {
        for (n, _) in MATERIALS {
            let m = material(n).unwrap();
            assert_eq!(&m.name, n);
        }
        for (n, _) in DEVICES {
            let d = device(n).unwrap();
            assert_eq!(&d.name, n);
        }
    }

    #[test]
    fn unknown_names_list_the_builtins() {
        let e = material("balsa").unwrap_err().to_string();
        assert!(e.contains("polypropylene-0.75mm"), "{e}");
    }
}
