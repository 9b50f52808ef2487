//! Typed errors of the geometry stage, with the kinds of geometry S13.

use thiserror::Error;

/// Why a circle/sphere step has no solution (S3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoRootReason {
    /// The sphere about `P_{i-1}` does not reach the plane of `P_i` (`r_b^2 < 0`).
    SphereMissesPlane,
    /// The two circles in the plane do not meet (`y^2 < 0`).
    CirclesDisjoint,
    /// The circles are concentric with different radii.
    ConcentricCircles,
}

impl NoRootReason {
    /// The reason's name as S13 spells it.
    pub fn as_str(self) -> &'static str {
        match self {
            NoRootReason::SphereMissesPlane => "sphere_misses_plane",
            NoRootReason::CirclesDisjoint => "circles_disjoint",
            NoRootReason::ConcentricCircles => "concentric_circles",
        }
    }

    /// What the number reported with the reason is.
    pub fn value_name(self) -> &'static str {
        match self {
            NoRootReason::SphereMissesPlane => "r_b^2",
            NoRootReason::CirclesDisjoint => "disc",
            NoRootReason::ConcentricCircles => "offset",
        }
    }
}

impl std::fmt::Display for NoRootReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Errors of forward design, editing, unfolding and mesh assembly (S13). Vertex numbers are
/// strip indices `i` of `P_i` / `p_i` in wedge 0.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeometryError {
    /// Bad N, phi, radii or branch length.
    #[error("invalid_input: {reason}")]
    InvalidInput {
        /// What is wrong, naming the field.
        reason: String,
        /// The offending index (radius `rho_i`, branch step `i`), where there is one.
        index: Option<usize>,
    },
    /// A forward step (S3.3) has no solution.
    #[error("forward_no_solution at vertex P{vertex}: {reason} ({value_name} = {value:.6e} mm^2)", value_name = reason.value_name())]
    ForwardNoSolution {
        /// The vertex `i` whose step failed.
        vertex: usize,
        /// Which condition failed.
        reason: NoRootReason,
        /// `r_b^2`, the discriminant `y^2` or the radius offset.
        value: f64,
    },
    /// Coincident circles and no `free_angles_deg` entry for this step.
    #[error(
        "underdetermined_step at vertex P{vertex}: the two circles coincide (a one-parameter family); give shape.free_angles_deg.{vertex}"
    )]
    UnderdeterminedStep {
        /// The vertex `i` of the degenerate step.
        vertex: usize,
    },
    /// An edit names a vertex outside `2..=n` or is otherwise malformed.
    #[error("invalid_edit: vertex {k}: {reason}")]
    InvalidEdit {
        /// The edited vertex.
        k: usize,
        /// What is wrong.
        reason: String,
    },
    /// Re-deriving `P_j` after a propagate edit (S4.2) has no solution.
    #[error("propagation_no_solution at vertex P{vertex}: {reason} ({value_name} = {value:.6e} mm^2)", value_name = reason.value_name())]
    PropagationNoSolution {
        /// The vertex `j` that could not be re-derived.
        vertex: usize,
        /// Which condition failed.
        reason: NoRootReason,
        /// `r_b^2`, the discriminant `y^2` or the radius offset.
        value: f64,
    },
    /// A strip triangle has (numerically) zero area.
    #[error("degenerate_triangle T{triangle}: area {area:.3e} mm^2 is below the tolerance")]
    DegenerateTriangle {
        /// `i` of `T_i`.
        triangle: usize,
        /// Its 3D area.
        area: f64,
    },
    /// Unfolding found no CP position (should not happen: triangle inequality).
    #[error("unfold_no_solution at vertex p{vertex}")]
    UnfoldNoSolution {
        /// The vertex that could not be laid out.
        vertex: usize,
    },
    /// A chosen or re-derived point lies beyond the z axis (S3.5).
    #[error(
        "behind_axis: vertex P{vertex} lies on the far side of the z axis (u = {u:.6} mm); choose the other branch or a smaller edit"
    )]
    BehindAxis {
        /// The vertex.
        vertex: usize,
        /// Its radial coordinate `u = P.h` in its plane.
        u: f64,
    },
    /// Two CP vertices merge but their 3D points differ (S9).
    #[error(
        "inconsistent_vertex_merge at CP point ({x:.6}, {y:.6}): 3D points differ by {distance:.3e} mm"
    )]
    InconsistentVertexMerge {
        /// CP x of the merged vertex.
        x: f64,
        /// CP y of the merged vertex.
        y: f64,
        /// Distance between the two 3D points.
        distance: f64,
    },
    /// An edge of the mesh has more than two faces (S9).
    #[error("non_manifold_edge from ({x1:.6}, {y1:.6}) to ({x2:.6}, {y2:.6}): {faces} faces")]
    NonManifoldEdge {
        /// CP start x.
        x1: f64,
        /// CP start y.
        y1: f64,
        /// CP end x.
        x2: f64,
        /// CP end y.
        y2: f64,
        /// Number of faces on the edge.
        faces: usize,
    },
}

impl GeometryError {
    /// The S13 kind of this error.
    pub fn kind(&self) -> &'static str {
        match self {
            GeometryError::InvalidInput { .. } => "invalid_input",
            GeometryError::ForwardNoSolution { .. } => "forward_no_solution",
            GeometryError::UnderdeterminedStep { .. } => "underdetermined_step",
            GeometryError::InvalidEdit { .. } => "invalid_edit",
            GeometryError::PropagationNoSolution { .. } => "propagation_no_solution",
            GeometryError::DegenerateTriangle { .. } => "degenerate_triangle",
            GeometryError::UnfoldNoSolution { .. } => "unfold_no_solution",
            GeometryError::BehindAxis { .. } => "behind_axis",
            GeometryError::InconsistentVertexMerge { .. } => "inconsistent_vertex_merge",
            GeometryError::NonManifoldEdge { .. } => "non_manifold_edge",
        }
    }
}
