//! Typed errors of the tucking stage (kinds of geometry S13).

use thiserror::Error;

/// Why a blank region could not be tucked.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TuckError {
    /// The region is not a closed blank polygon (overlap, crossing or open blank).
    #[error(
        "not_a_closed_blank_polygon: region {region} is `{region_kind}`; only closed `blank` regions can be tucked"
    )]
    NotAClosedBlankPolygon {
        /// Region id.
        region: String,
        /// Its kind.
        region_kind: &'static str,
    },
    /// Bad parameters or a fin that cannot be laid out in the CP.
    #[error("invalid_tuck for region {region}: {reason}")]
    InvalidTuck {
        /// Region id.
        region: String,
        /// What is wrong.
        reason: String,
    },
    /// The three spheres of a t-point have no common point.
    #[error(
        "trilateration_no_solution for t{t_index} of region {region}: z^2 = {z2:.4e} mm^2 (centres {centers}, radii {radii}); try other s values or search = true"
    )]
    TrilaterationNoSolution {
        /// Region id.
        region: String,
        /// `j` of `t_j` (1-based).
        t_index: usize,
        /// The centres, formatted.
        centers: String,
        /// The radii, formatted.
        radii: String,
        /// `z^2` (negative).
        z2: f64,
    },
    /// Coincident or collinear trilateration centres.
    #[error("trilateration_degenerate for t{t_index} of region {region}: {reason}")]
    TrilaterationDegenerate {
        /// Region id.
        region: String,
        /// `j` of `t_j` (1-based).
        t_index: usize,
        /// `coincident centres` or `collinear centres`.
        reason: &'static str,
    },
    /// `search = true` found no penetration-free entry of an allowed class.
    #[error(
        "search_no_solution for region {region}: {tried} entries tried, none penetration-free ({counts})"
    )]
    SearchNoSolution {
        /// Region id.
        region: String,
        /// Entries tried.
        tried: usize,
        /// Counts per status and class, formatted.
        counts: String,
    },
    /// The search would try more entries than its budget, before any is tried.
    #[error(
        "search_too_large for region {region}: m = {m} t-points give {entries} entries (s-tuples x 2^m root combinations), over the limit of {limit}; give the roots (and s) instead of search = true"
    )]
    SearchTooLarge {
        /// Region id.
        region: String,
        /// t-points.
        m: usize,
        /// Entries the search would try (saturating).
        entries: u128,
        /// [`crate::tuck::search::MAX_ENTRIES`].
        limit: usize,
    },
}

impl TuckError {
    /// The S13 kind.
    pub fn kind(&self) -> &'static str {
        match self {
            TuckError::NotAClosedBlankPolygon { .. } => "not_a_closed_blank_polygon",
            TuckError::InvalidTuck { .. } => "invalid_tuck",
            TuckError::TrilaterationNoSolution { .. } => "trilateration_no_solution",
            TuckError::TrilaterationDegenerate { .. } => "trilateration_degenerate",
            TuckError::SearchNoSolution { .. } => "search_no_solution",
            TuckError::SearchTooLarge { .. } => "search_too_large",
        }
    }
}
