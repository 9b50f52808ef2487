//! The parts of a fin (geometry S8, S10): the vertices and faces of its triangulation, its
//! seams with the surface, its class and its tip.

use glam::{DVec2, DVec3};
use serde::Serialize;

/// A vertex of a fin face: a strip vertex of the chain or a t-point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FinVertex {
    /// Strip vertex `p_i` / `P_i` (on the chain of the region).
    Strip(usize),
    /// `t_j` / `T_j` (0-based `j`).
    T(usize),
}

/// One fin face of the half on H's side, counter-clockwise in the CP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinFace {
    /// Where each vertex comes from.
    pub vertices: [FinVertex; 3],
    /// CP points (wedge 0).
    pub cp: [DVec2; 3],
    /// 3D points (wedge 0).
    pub folded: [DVec3; 3],
}

/// The wedge test of one seam edge (S8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeamSide {
    /// The fin face leaves the surface on its outside.
    Outside,
    /// The fin face leaves the surface on its inside.
    Inside,
    /// The fin face lies in the surface (within 1e-9 rad).
    On,
}

/// A seam: the chain edge `(from, to)` where the fin meets the surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seam {
    /// Strip index of the start `c_j`.
    pub from: usize,
    /// Strip index of the end `c_{j+1}`.
    pub to: usize,
    /// The wedge test.
    pub side: SeamSide,
}

/// Flap (outside), tuck (inside), on the surface, or both (S8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FinClass {
    /// Outside the shape.
    Flap,
    /// Inside the shape.
    Tuck,
    /// Every seam `on`: the fin lies on the surface.
    OnSurface,
    /// Part outside, part inside: it must pass through the surface (counts as penetrating).
    Mixed,
}

impl FinClass {
    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            FinClass::Flap => "flap",
            FinClass::Tuck => "tuck",
            FinClass::OnSurface => "on_surface",
            FinClass::Mixed => "mixed",
        }
    }
}

/// The fold of the tip crease on the symmetry line: mountain (-180) or valley (+180).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Tip {
    /// -180 deg.
    #[serde(rename = "M")]
    Mountain,
    /// +180 deg.
    #[serde(rename = "V")]
    Valley,
}

impl Tip {
    /// The signed fold angle (radians).
    pub fn fold(self) -> f64 {
        match self {
            Tip::Mountain => -std::f64::consts::PI,
            Tip::Valley => std::f64::consts::PI,
        }
    }
}
