//! Tolerances of geometry S1.
//!
//! Lengths are relative to the model scale `L` (see [`crate::geometry::Strip::scale`]); angles are in
//! degrees here because the specification states them that way, and are converted where used.

/// Creases folded less than this many degrees are almost flat (kind F) by default.
pub const DEFAULT_FLAT_DEG: f64 = 1.0;

/// The numeric tolerances of geometry S1. All relative values are multiplied by the model
/// scale `L` (or `L^2` for areas) by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Circle/sphere intersection: `disc <= -root_rel * r^2` is no root, `|disc| <= root_rel * r^2`
    /// is a tangent (one snapped root), with `r` the smallest radius.
    pub root_rel: f64,
    /// Coincident / concentric centres and CP vertex merging: distance `<= merge_rel * L`.
    pub merge_rel: f64,
    /// A chain vertex is on its symmetry line if `|signed offset| <= on_line_rel * L`.
    pub on_line_rel: f64,
    /// A vertex is developable if `|360 - angle sum| <= dev_deg`.
    pub dev_deg: f64,
    /// A crease is "almost flat" (kind F) if `|fold angle| < flat_deg`.
    pub flat_deg: f64,
    /// Coincident layers: `|fold| > 180 - fold180_deg`.
    pub fold180_deg: f64,
    /// Plane-distance tolerance of triangle/triangle tests (times `L`).
    pub tri_rel: f64,
    /// A triangle is degenerate if its area `<= area_rel * L^2`.
    pub area_rel: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            root_rel: 1e-10,
            merge_rel: 1e-9,
            on_line_rel: 1e-9,
            dev_deg: 1e-7,
            flat_deg: DEFAULT_FLAT_DEG,
            fold180_deg: 1e-6,
            tri_rel: 1e-9,
            area_rel: 1e-12,
        }
    }
}
