//! The design file as TOML gives it, before validation: every value with its place in the text.

use super::OutsideChoice;
use crate::tuck::Prefer;
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

#[derive(Deserialize)]
pub(super) struct FormatProbe {
    pub(super) format: Option<Spanned<toml::Value>>,
    pub(super) shape: Option<Spanned<toml::Value>>,
    pub(super) fabrication: Option<Spanned<toml::Value>>,
    pub(super) edit: Option<Spanned<toml::Value>>,
    pub(super) tuck: Option<Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDesign {
    #[allow(dead_code)]
    pub(super) format: toml::Value,
    pub(super) name: Option<Spanned<String>>,
    pub(super) shape: RawShape,
    #[serde(default)]
    pub(super) edit: Vec<RawEdit>,
    #[serde(default)]
    pub(super) tuck: Vec<RawTuck>,
    pub(super) fabrication: Option<RawFabrication>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawShape {
    pub(super) order: Spanned<i64>,
    pub(super) phi_deg: Spanned<f64>,
    pub(super) radii_mm: Spanned<Vec<Spanned<f64>>>,
    pub(super) branch: Option<Spanned<Vec<Spanned<i64>>>>,
    pub(super) free_angles_deg: Option<Spanned<BTreeMap<String, Spanned<f64>>>>,
    #[serde(default)]
    pub(super) outside: OutsideChoice,
    #[serde(default)]
    pub(super) flat_centre: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEdit {
    pub(super) vertex: Spanned<i64>,
    pub(super) du_mm: Option<Spanned<f64>>,
    pub(super) dv_mm: Option<Spanned<f64>>,
    pub(super) mode: Option<Spanned<String>>,
    pub(super) to: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTuck {
    pub(super) region: Spanned<String>,
    pub(super) s: Option<Spanned<Vec<Spanned<f64>>>>,
    pub(super) roots: Option<Spanned<Vec<Spanned<i64>>>>,
    #[serde(default)]
    pub(super) t_mode: TMode,
    #[serde(default)]
    pub(super) search: bool,
    pub(super) prefer: Option<Prefer>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFabrication {
    pub(super) profile: Option<Spanned<String>>,
    pub(super) sheet_mm: Option<Spanned<Vec<Spanned<f64>>>>,
}

/// `t_mode` as the file spells it; the table's checks turn it and `s` into the tucking stage's
/// [`crate::tuck::Placement`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(super) enum TMode {
    /// `t_j = p_a + s_j (p_b - p_a)`.
    #[default]
    S,
    /// `t_j` on the extension of `p_{idx(q_j)-1} q_j` (the paper's Sec. 3.2).
    Extend,
}
