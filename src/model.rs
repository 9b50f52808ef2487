//! The geometry pipeline of one design: forward design, edits, angle sums, regions and the
//! full crease pattern (S16 up to the tucking stage).

use crate::crease::{self, CreasePattern, FaceOverlap, Side};
use crate::design::{Design, OutsideChoice};
use crate::geometry::{
    EditWarning, GeometryError, Region, Strip, VertexClass, angle_sums, apply_edit, classify,
    find_regions, forward_traced,
};
use crate::tolerance::Tolerances;
use glam::DVec3;
use thiserror::Error;

/// A design that cannot be built: where (shape or which edit) and the S13 error.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}:{line}: {place}: {source}")]
pub struct BuildError {
    /// The design file.
    pub file: String,
    /// The line of the table that failed (`[shape]` or the edit).
    pub line: usize,
    /// `shape`, `edit[2] (vertex 5)` or `crease pattern`.
    pub place: String,
    /// The geometry error, with its S13 kind.
    #[source]
    pub source: GeometryError,
}

/// A finding that does not stop the build.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// From an edit (S4.3).
    Edit(EditWarning),
    /// `free_angles_deg` names a step that was not degenerate, so the angle was not used.
    FreeAngleUnused {
        /// The step's vertex.
        vertex: usize,
    },
}

impl Warning {
    /// The kind as reports print it.
    pub fn kind(&self) -> &'static str {
        match self {
            Warning::Edit(EditWarning::CpTriangleFlipped { .. }) => "cp_triangle_flipped",
            Warning::FreeAngleUnused { .. } => "free_angle_unused",
        }
    }

    /// Whether the warning makes the crease pattern invalid.
    pub fn invalidates_cp(&self) -> bool {
        matches!(self, Warning::Edit(EditWarning::CpTriangleFlipped { .. }))
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::Edit(w) => w.fmt(f),
            Warning::FreeAngleUnused { vertex } => write!(
                f,
                "free_angle_unused: shape.free_angles_deg.{vertex} is ignored, because step {vertex} is not degenerate (its circles meet in isolated points)"
            ),
        }
    }
}

/// Options of the geometry pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModelOptions {
    /// Tolerances (S1); `flat_deg` is the almost-flat threshold.
    pub tol: Tolerances,
}

/// Everything the geometry core knows about a design.
#[derive(Debug, Clone)]
pub struct Model {
    /// The strip after all edits.
    pub strip: Strip,
    /// Angle sums (radians) of the interior vertices `0..=n-2`, from 3D.
    pub sums: Vec<f64>,
    /// The same sums measured in the crease pattern.
    pub sums_cp: Vec<f64>,
    /// Class of every vertex `0..=n`.
    pub classes: Vec<VertexClass>,
    /// Blank spaces and overlaps of wedge 0.
    pub regions: Vec<Region>,
    /// The full crease pattern and folded mesh.
    pub pattern: CreasePattern,
    /// Overlapping CP face pairs (wedge-0 probe, other).
    pub overlaps: Vec<FaceOverlap>,
    /// Warnings of the forward design and the edits.
    pub warnings: Vec<Warning>,
    /// Which side of the sheet is the outside.
    pub outside: Side,
    /// Whether `outside` was detected (true) or given by the design.
    pub outside_detected: bool,
    /// Tolerances used.
    pub tol: Tolerances,
}

impl Model {
    /// The crease pattern is valid: no overlap / crossing region, no overlapping faces, no
    /// flipped triangle.
    pub fn cp_valid(&self) -> bool {
        self.regions.iter().all(|r| !r.kind.is_invalid())
            && self.overlaps.is_empty()
            && !self.warnings.iter().any(Warning::invalidates_cp)
    }

    /// The model scale L.
    pub fn scale(&self) -> f64 {
        self.strip.scale()
    }
}

/// Build the model of a design (S3-S7, S9, S10).
pub fn build(design: &Design, options: &ModelOptions) -> Result<Model, BuildError> {
    let tol = options.tol;
    let file = design.file.display().to_string();
    let fail = |line: usize, place: String| {
        let file = file.clone();
        move |source: GeometryError| BuildError {
            file,
            line,
            place,
            source,
        }
    };
    let (mut strip, degenerate) =
        forward_traced(&design.shape, &tol).map_err(fail(design.shape_line, "shape".into()))?;
    let mut warnings: Vec<Warning> = design
        .shape
        .free_angles
        .keys()
        .filter(|i| !degenerate.contains(i))
        .map(|&vertex| Warning::FreeAngleUnused { vertex })
        .collect();
    for (e, spec) in design.edits.iter().enumerate() {
        let place = format!("edit[{}] (vertex {})", e + 1, spec.edit.vertex);
        let (next, w) = apply_edit(&strip, &spec.edit, &tol).map_err(fail(spec.line, place))?;
        strip = next;
        warnings.extend(w.into_iter().map(Warning::Edit));
    }
    let n = strip.last();
    let sums = angle_sums(&strip.folded, strip.frame().order());
    let lifted: Vec<DVec3> = strip.cp.iter().map(|p| p.extend(0.0)).collect();
    let sums_cp = angle_sums(&lifted, strip.frame().order());
    let mut classes: Vec<VertexClass> = sums.iter().map(|&s| classify(s, &tol)).collect();
    classes.resize(n + 1, VertexClass::Boundary);
    let regions = find_regions(&strip, &tol);
    let pattern = crease::build_surface(&strip, &regions, &tol, tol.flat_deg.to_radians())
        .map_err(fail(design.shape_line, "crease pattern".into()))?;
    let probes = crease::wedge0_faces(&pattern);
    let overlaps = crease::face_overlaps(&pattern, &probes, tol.tri_rel * strip.scale());
    let (outside, outside_detected) = match design.outside {
        OutsideChoice::Auto => (crease::outside_side(&pattern, strip.scale()), true),
        OutsideChoice::Front => (Side::Front, false),
        OutsideChoice::Back => (Side::Back, false),
    };
    Ok(Model {
        strip,
        sums,
        sums_cp,
        classes,
        regions,
        pattern,
        overlaps,
        warnings,
        outside,
        outside_detected,
        tol,
    })
}
