//! The geometry pipeline of one design (S16): forward design, edits, angle sums, regions,
//! tucks (fins, penetration, search) and the full crease pattern.

use crate::crease::{self, CreasePattern, FaceOverlap, Side};
use crate::design::{Design, OutsideChoice};
use crate::geometry::orientation;
use crate::geometry::{
    EditWarning, GeometryError, Region, Strip, VertexClass, angle_sums, apply_edit, classify,
    find_regions, forward_traced,
};
use crate::tolerance::Tolerances;
use crate::tuck::{
    self, Contact, Fin, Hit, Prefer, SearchResult, SurfaceSet, TuckError, TuckedFin,
};
use glam::DVec3;
use thiserror::Error;

/// The S13 error behind a failed build.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Failure {
    /// Forward design, edits, unfolding, mesh assembly.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// Tucking.
    #[error(transparent)]
    Tuck(#[from] TuckError),
}

impl Failure {
    /// The S13 kind.
    pub fn kind(&self) -> &'static str {
        match self {
            Failure::Geometry(e) => e.kind(),
            Failure::Tuck(e) => e.kind(),
        }
    }
}

/// A design that cannot be built: where (shape, which edit or tuck) and the S13 error.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}:{line}: {place}: {source}")]
pub struct BuildError {
    /// The design file.
    pub file: String,
    /// The line of the table that failed (`[shape]`, the edit or the tuck).
    pub line: usize,
    /// The table that failed.
    pub place: BuildPlace,
    /// The error, with its S13 kind.
    #[source]
    pub source: Box<Failure>,
}

/// Where in a design a build failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BuildPlace {
    /// The `[shape]` table (forward design).
    Shape,
    /// An `[[edit]]` (0-based, in file order) and the vertex it moves.
    Edit {
        /// Its index among the edits.
        index: usize,
        /// The vertex it moves.
        vertex: usize,
    },
    /// A `[[tuck]]` (0-based, in file order) and its region.
    Tuck {
        /// Its index among the tucks.
        index: usize,
        /// The region it tucks (`R:2-6`).
        region: String,
    },
    /// Assembling the crease pattern of the whole.
    CreasePattern,
}

impl std::fmt::Display for BuildPlace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BuildPlace::Shape => f.write_str("shape"),
            BuildPlace::Edit { index, vertex } => {
                write!(f, "edit[{}] (vertex {vertex})", index + 1)
            }
            BuildPlace::Tuck { index, region } => {
                write!(f, "tuck[{}] (region {region})", index + 1)
            }
            BuildPlace::CreasePattern => f.write_str("crease pattern"),
        }
    }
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
    /// `search = true` replaced the design's own s / roots.
    TuckReplaced {
        /// Region id.
        region: String,
        /// Why, and what was chosen.
        why: String,
    },
    /// A fin face is a sliver (the blank space is barely open).
    ThinFinFace {
        /// Region id.
        region: String,
        /// Its smallest CP angle, degrees.
        angle_deg: f64,
    },
    /// The stacking rule disagrees between the seams of a fin (a mixed fin).
    InconsistentTip {
        /// Region id.
        region: String,
    },
    /// The folded shape is almost flat: its height is under [`FLAT_SHAPE_SHARE`] of its width.
    FlatShape {
        /// Folded height, mm.
        height_mm: f64,
        /// Folded width (the larger horizontal extent), mm.
        width_mm: f64,
    },
    /// `prefer = "strong"`: the choices were not weighed, so the search's first is kept.
    StrengthUnknown {
        /// Region id.
        region: String,
        /// Why.
        why: String,
    },
}

impl Warning {
    /// The kind as reports print it.
    pub fn kind(&self) -> &'static str {
        match self {
            Warning::Edit(EditWarning::CpTriangleFlipped { .. }) => "cp_triangle_flipped",
            Warning::FreeAngleUnused { .. } => "free_angle_unused",
            Warning::InconsistentTip { .. } => "inconsistent_tip",
            Warning::TuckReplaced { .. } => "tuck_replaced_by_search",
            Warning::ThinFinFace { .. } => "thin_fin_face",
            Warning::StrengthUnknown { .. } => "strength_unknown",
            Warning::FlatShape { .. } => "flat_shape",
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
            Warning::ThinFinFace { region, angle_deg } => write!(
                f,
                "thin_fin_face: a fin face of {region} has a {angle_deg:.2e} deg angle (the blank space is barely open); its 3D fold angles are ill-conditioned"
            ),
            Warning::TuckReplaced { region, why } => {
                write!(f, "tuck_replaced_by_search for {region}: {why}")
            }
            Warning::InconsistentTip { region } => write!(
                f,
                "inconsistent_tip: the stacking rule disagrees between the seams of the fin of {region}: its two layers would cross, so it counts as penetrating"
            ),
            Warning::FlatShape {
                height_mm,
                width_mm,
            } => write!(
                f,
                "flat_shape: the design folds to {height_mm:.1} mm high over {width_mm:.1} mm, under {:.0} % of its width: it is (almost) flat",
                FLAT_SHAPE_SHARE * 100.0
            ),
            Warning::StrengthUnknown { region, why } => write!(
                f,
                "strength_unknown for {region}: prefer = \"strong\" kept the search's first choice, because {why}"
            ),
        }
    }
}

/// A folded height under this share of the width is warned about (`flat_shape`): a design
/// never collapses to flat silently.
pub const FLAT_SHAPE_SHARE: f64 = 0.01;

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
    /// Angle sums (radians) of the interior vertices `0..=n-2`, from 3D (before tucking).
    pub sums: Vec<f64>,
    /// The same sums measured in the crease pattern.
    pub sums_cp: Vec<f64>,
    /// Class of every vertex `0..=n`.
    pub classes: Vec<VertexClass>,
    /// Blank spaces and overlaps of wedge 0.
    pub regions: Vec<Region>,
    /// Fins, one per `[[tuck]]` table.
    pub fins: Vec<TuckedFin>,
    /// The full crease pattern and folded mesh (fins included).
    pub pattern: CreasePattern,
    /// Overlapping CP face pairs (wedge-0 probe, other).
    pub overlaps: Vec<FaceOverlap>,
    /// Contacts of fin faces (S11).
    pub fin_hits: Vec<Hit>,
    /// Contacts among surface faces (S11 `surface_self`).
    pub surface_hits: Vec<Hit>,
    /// The crossing pairs of `fin_hits`, located in the mesh.
    pub penetrations: Vec<crease::Crossing>,
    /// Largest `|360 - sum|` (degrees, CP and 3D) over the interior vertices of the final mesh.
    pub max_defect_deg: f64,
    /// Warnings.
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

    /// No fin crosses the surface or another fin, and no fin is mixed (S11).
    pub fn penetration_free(&self) -> bool {
        let fins: Vec<&Fin> = self.fins.iter().map(|f| &f.fin).collect();
        tuck::penetration_free(&fins, &self.fin_hits)
    }

    /// No two surface faces cross (S11 `surface_ok`).
    pub fn surface_ok(&self) -> bool {
        self.surface_hits
            .iter()
            .all(|h| h.contact != Contact::Cross)
    }

    /// The model scale L.
    pub fn scale(&self) -> f64 {
        self.strip.scale()
    }
}

/// The strip after the forward design and all edits, with warnings.
fn shaped_strip(
    design: &Design,
    tol: &Tolerances,
    fail: &dyn Fn(usize, BuildPlace, Failure) -> BuildError,
) -> Result<(Strip, Vec<Warning>), BuildError> {
    let (mut strip, degenerate) = forward_traced(&design.shape, tol)
        .map_err(|e| fail(design.shape_line, BuildPlace::Shape, e.into()))?;
    let mut warnings: Vec<Warning> = design
        .shape
        .free_angles
        .keys()
        .filter(|i| !degenerate.contains(i))
        .map(|&vertex| Warning::FreeAngleUnused { vertex })
        .collect();
    for (e, spec) in design.edits.iter().enumerate() {
        let place = BuildPlace::Edit {
            index: e,
            vertex: spec.edit.vertex,
        };
        let mut edit = spec.edit;
        if spec.to_midpoint {
            // The midpoint of P_{k-1} and its mirror in P_k's plane is its projection onto it.
            let k = edit.vertex;
            let parity = crate::geometry::Parity::of(k);
            let h = strip.frame().h(parity);
            edit.du = strip.folded[k - 1].dot(h) - strip.folded[k].dot(h);
            edit.dv = strip.folded[k - 1].z - strip.folded[k].z;
        }
        let (next, w) =
            apply_edit(&strip, &edit, tol).map_err(|err| fail(spec.line, place, err.into()))?;
        strip = next;
        warnings.extend(w.into_iter().map(Warning::Edit));
    }
    Ok((strip, warnings))
}

/// The crease pattern and folded mesh of the strip with `fins` (the last step of [`build`];
/// the strength stage folds other choices of a fin with it).
pub fn assemble(
    strip: &Strip,
    regions: &[Region],
    fins: &[&Fin],
    outside: Side,
    tol: &Tolerances,
) -> Result<CreasePattern, GeometryError> {
    let mut builder = crease::surface_builder(strip, tol)?;
    for (k, fin) in fins.iter().enumerate() {
        crease::add_fin(&mut builder, strip, k, fin)?;
    }
    let mut pattern = builder.finish(
        &crease::edge_context(strip, regions),
        tol.flat_deg.to_radians(),
    )?;
    crease::apply_fin_folds(&mut pattern, fins, outside, tol.flat_deg.to_radians());
    Ok(pattern)
}

/// Build the model of a design (S3-S12).
pub fn build(design: &Design, options: &ModelOptions) -> Result<Model, BuildError> {
    let tol = options.tol;
    let file = design.file.display().to_string();
    let fail = |line: usize, place: BuildPlace, source: Failure| BuildError {
        file: file.clone(),
        line,
        place,
        source: Box::new(source),
    };
    let (strip, mut warnings) = shaped_strip(design, &tol, &fail)?;
    let n = strip.last();
    let sums = angle_sums(&strip.folded, strip.frame().order());
    let lifted: Vec<DVec3> = strip.cp.iter().map(|p| p.extend(0.0)).collect();
    let sums_cp = angle_sums(&lifted, strip.frame().order());
    let mut classes: Vec<VertexClass> = sums.iter().map(|&s| classify(s, &tol)).collect();
    classes.resize(n + 1, VertexClass::Boundary);
    let regions = find_regions(&strip, &tol);
    let (outside, outside_detected) = match design.outside {
        OutsideChoice::Auto => (orientation::outside(&strip), true),
        OutsideChoice::Front => (Side::Front, false),
        OutsideChoice::Back => (Side::Back, false),
    };
    // Tucks.
    let surface = SurfaceSet::new(&strip, &tol);
    let mut fins: Vec<TuckedFin> = Vec::with_capacity(design.tucks.len());
    for (k, table) in design.tucks.iter().enumerate() {
        let spec = &table.spec;
        let place = BuildPlace::Tuck {
            index: k,
            region: spec.region.clone(),
        };
        if let Some(first) = design.tucks[..k]
            .iter()
            .position(|t| t.spec.region == spec.region)
        {
            let e = TuckError::InvalidTuck {
                region: spec.region.clone(),
                reason: format!("region already tucked by tuck[{}]", first + 1),
            };
            return Err(fail(table.line, place, e.into()));
        }
        let tf = tuck::choice::choose(&strip, &regions, spec, k, &surface, outside, &tol)
            .map_err(|e| fail(table.line, place, e.into()))?;
        if let Some(why) = &tf.replaced {
            warnings.push(Warning::TuckReplaced {
                region: tf.fin.region.clone(),
                why: why.clone(),
            });
        }
        let thinnest = tf.fin.min_face_angle_deg();
        if thinnest < tuck::fin::THIN_FACE_DEG {
            warnings.push(Warning::ThinFinFace {
                region: tf.fin.region.clone(),
                angle_deg: thinnest,
            });
        }
        if !tf.fin.tip_consistent {
            warnings.push(Warning::InconsistentTip {
                region: tf.fin.region.clone(),
            });
        }
        fins.push(tf);
    }
    let fin_refs: Vec<&Fin> = fins.iter().map(|f| &f.fin).collect();
    // The full crease pattern.
    let pattern = assemble(&strip, &regions, &fin_refs, outside, &tol)
        .map_err(|e| fail(design.shape_line, BuildPlace::CreasePattern, e.into()))?;
    let (lo, hi) = pattern.bbox_3d();
    let (height_mm, width_mm) = (hi.z - lo.z, (hi.x - lo.x).max(hi.y - lo.y));
    if height_mm < FLAT_SHAPE_SHARE * width_mm {
        warnings.push(Warning::FlatShape {
            height_mm,
            width_mm,
        });
    }
    let probes = crease::wedge0_faces(&pattern);
    let overlaps = crease::face_overlaps(&pattern, &probes, tol.tri_rel * strip.scale());
    let fin_hits = tuck::fin_hits(&strip, &surface, &fin_refs);
    let surface_hits = surface.self_hits();
    let penetrations = crease::crossings::located(&pattern, &fin_refs, &fin_hits);
    let max_defect_deg = crease::interior_vertex_sums(&pattern)
        .iter()
        .map(|&(_, a, b)| {
            (360.0 - a.to_degrees())
                .abs()
                .max((360.0 - b.to_degrees()).abs())
        })
        .fold(0.0, f64::max);
    Ok(Model {
        strip,
        sums,
        sums_cp,
        classes,
        regions,
        fins,
        pattern,
        overlaps,
        fin_hits,
        surface_hits,
        penetrations,
        max_defect_deg,
        warnings,
        outside,
        outside_detected,
        tol,
    })
}

/// Run the S12 search on one region of a built model (`inspect --search REGION`); other fins
/// are ignored, as in the search itself.
pub fn search_region(
    model: &Model,
    region_id: &str,
    extend: bool,
    prefer: Option<Prefer>,
) -> Result<SearchResult, TuckError> {
    let region = tuck::choice::blank_region(&model.regions, region_id)?;
    let surface = SurfaceSet::new(&model.strip, &model.tol);
    let outside = model.outside;
    tuck::search(
        &model.strip,
        region,
        extend,
        &surface,
        outside,
        prefer,
        &model.tol,
    )
}
