//! The design report: the JSON object of `inspect --json` (design-file.md) and the readable
//! table of `inspect`. Angles in degrees, lengths in mm: this is an edge of the program.

use crate::crease::{CreaseKind, FaceOrigin};
use crate::design::Design;
use crate::geometry::{RegionKind, VertexClass};
use crate::model::Model;
use crate::tuck::{Contact, FinClass, Seam, Tip};
use serde::Serialize;

mod table;

use std::collections::BTreeMap;
pub use table::search_table;

/// One strip vertex of the report.
#[derive(Debug, Clone, Serialize)]
pub struct VertexReport {
    /// Strip index `i`.
    pub index: usize,
    /// `P_i` (mm).
    #[serde(rename = "P")]
    pub folded: [f64; 3],
    /// `p_i` (mm).
    #[serde(rename = "p")]
    pub cp: [f64; 2],
    /// Angle sum in degrees (`null` for boundary vertices).
    pub angle_sum_deg: Option<f64>,
    /// `developable`, `gap`, `excess` or `boundary`.
    pub class: VertexClass,
}

/// One region of the report.
#[derive(Debug, Clone, Serialize)]
pub struct RegionReport {
    /// `B:a-b`, `R:a-b` or `R:a-end`.
    pub id: String,
    /// `B` or `R`.
    pub line: &'static str,
    /// `odd` (chain on B) or `even` (chain on R).
    pub parity: &'static str,
    /// `blank`, `open_blank`, `overlap` or `crossing`.
    pub kind: RegionKind,
    /// The on-line vertex before the run.
    pub a: usize,
    /// The on-line vertex after it, if any.
    pub b: Option<usize>,
    /// The off-line vertices.
    pub q: Vec<usize>,
    /// Closed polygon (wedge 0), mm.
    pub polygon: Vec<[f64; 2]>,
    /// Area, mm^2.
    pub area_mm2: f64,
}

/// A warning of the report.
#[derive(Debug, Clone, Serialize)]
pub struct WarningReport {
    /// The S13 kind (`cp_triangle_flipped`, ...).
    pub kind: String,
    /// A readable message.
    pub message: String,
}

/// The report of `inspect --json` (the keys of design-file.md plus a few more).
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Design name.
    pub name: String,
    /// N.
    pub order: usize,
    /// phi in degrees.
    pub phi_deg: f64,
    /// Strip vertices after all edits.
    pub vertices: Vec<VertexReport>,
    /// Regions of wedge 0.
    pub regions: Vec<RegionReport>,
    /// Tucked fins, one per `[[tuck]]` table (S8).
    pub fins: Vec<FinReport>,
    /// Edge counts over the full crease pattern, by kind.
    pub creases: BTreeMap<&'static str, usize>,
    /// No fin crosses the surface or another fin and no fin is mixed (S11; true without fins).
    pub penetration_free: bool,
    /// No two surface faces cross (S11 `surface_self`).
    pub surface_ok: bool,
    /// Crossings of fin faces (penetrations) and coplanar contacts (allowed), S11.
    pub contacts: ContactCounts,
    /// Every crossing pair located: the two faces and where they meet.
    pub penetrations: Vec<PenetrationReport>,
    /// Largest `|360 - angle sum|` in degrees over the interior vertices of the final mesh
    /// (t-points included; CP and 3D).
    pub max_interior_defect_deg: f64,
    /// `front` or `back`.
    pub outside: &'static str,
    /// Whether `outside` was auto-detected.
    pub outside_detected: bool,
    /// No overlap / crossing region, no overlapping CP faces, no flipped triangle.
    pub cp_valid: bool,
    /// Overlapping CP face pairs found by the separating-axis test (wedge-0 probes).
    pub cp_face_overlaps: usize,
    /// Extent of the flat sheet.
    pub bbox_cp_mm: [[f64; 2]; 2],
    /// Extent of the folded shape.
    pub bbox_3d_mm: [[f64; 3]; 2],
    /// Width, depth and height of the folded shape (x, y, z extents), mm.
    pub size_3d_mm: [f64; 3],
    /// Width and height of the flat sheet (x, y extents of the CP), mm.
    pub size_cp_mm: [f64; 2],
    /// Warnings.
    pub warnings: Vec<WarningReport>,
    /// The almost-flat threshold used, degrees.
    pub flat_deg: f64,
    /// Faces and vertices of the full mesh.
    pub mesh: MeshSize,
    /// With `inspect --segments`: every edge of the full crease pattern as
    /// `[x1, y1, x2, y2, kind, fold_deg]` (S9), mm and degrees.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments: Option<Vec<SegmentRow>>,
    /// How the thick sheet of the profile's material closes round every interior vertex, and
    /// the thick part's shape.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub thickness: Option<ThicknessReport>,
    /// With `inspect --json`: the simulated fold path in the design's material.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fold_path: Option<FoldPathReport>,
}

/// The closure of a sheet of the profile's thickness (the thickness stage, S14 of
/// `docs/thickness.md`), mm.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ThicknessReport {
    /// The material profile.
    pub profile: String,
    /// Its thickness, mm.
    pub thickness_mm: f64,
    /// With the scores on the crease lines (double scores as two hinges).
    pub before: ClosureSummary,
    /// With the scores where the stage plots them.
    pub after: ClosureSummary,
    /// The farthest a score moves, mm.
    pub max_shift_mm: f64,
    /// Whether the solve of the shifts reached its optimum (false: it stopped at its work
    /// budget, and the shifts are as far as it got).
    pub optimal: bool,
    /// The smallest share of its area a face keeps between its scores: on the crease lines,
    /// and as plotted.
    pub face_share: [f64; 2],
    /// Where the misfit stays above this, the sheet bends (the guide circles it).
    pub bend_above_mm: f64,
    /// Every interior vertex: CP point and misfit before and after.
    pub vertices: Vec<VertexClosureReport>,
    /// The thick part folded from the centre face, hinges as plotted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<ShapeReport>,
}

/// Worst, median and the vertices over the bending threshold.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ClosureSummary {
    /// Largest misfit, mm.
    pub worst_mm: f64,
    /// Median misfit, mm.
    pub median_mm: f64,
    /// Vertices whose misfit is above `bend_above_mm`.
    pub bending: usize,
}

/// One interior vertex's closure.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct VertexClosureReport {
    /// Its CP point, mm.
    pub at_mm: [f64; 2],
    /// Misfit with the scores on the crease lines, mm.
    pub before_mm: f64,
    /// Misfit with the scores as plotted, mm.
    pub after_mm: f64,
}

/// The thick part's outer surface.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ShapeReport {
    /// Width, depth and height, mm.
    pub size_mm: [f64; 3],
    /// The farthest a corner of it lies from the design's folded form, mm.
    pub off_mm: f64,
}

/// What the fold path came to (`inspect --json`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FoldPathReport {
    /// The order its creases fold in (`fins last`, `together`).
    pub order: &'static str,
    /// States, flat and folded included.
    pub states: usize,
    /// The largest edge strain over the path, percent.
    pub max_strain_percent: f64,
    /// The largest facet bending, degrees.
    pub max_bending_deg: f64,
    /// The largest step back of a mountain or valley crease, degrees.
    pub max_reversal_deg: f64,
    /// How far the last state is from the designed folded form, mm.
    pub final_distance_mm: f64,
    /// Face pairs that cross, over all states.
    pub crossings: usize,
    /// Whether it ends in the folded form with no faces crossing.
    pub reaches_folded_form: bool,
    /// Each state's measures, flat to folded.
    pub by_state: Vec<FoldStateReport>,
}

/// One state of the fold path, measured.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FoldStateReport {
    /// How far folded, percent.
    pub percent: f64,
    /// The largest edge strain, percent.
    pub max_strain_percent: f64,
    /// The largest facet bending, degrees.
    pub max_bending_deg: f64,
    /// Vertex-face pairs nearer than the sheet's thickness (faces touch when above 0).
    pub touching: usize,
    /// Face pairs that cross.
    pub crossings: usize,
}

impl FoldPathReport {
    /// The report of a path.
    pub fn of(path: &crate::mechanics::FoldPath) -> FoldPathReport {
        FoldPathReport {
            order: path.order.as_str(),
            states: path.states.len(),
            max_strain_percent: round(100.0 * path.max_strain),
            max_bending_deg: round(path.max_bending.to_degrees()),
            max_reversal_deg: round(path.max_reversal.to_degrees()),
            final_distance_mm: round(path.final_distance_mm),
            crossings: path.states.iter().map(|s| s.crossings).sum(),
            reaches_folded_form: path.reaches_folded_form(),
            by_state: path
                .states
                .iter()
                .map(|s| FoldStateReport {
                    percent: round(s.percent),
                    max_strain_percent: round(100.0 * s.max_strain),
                    max_bending_deg: round(s.max_bending.to_degrees()),
                    touching: s.touching,
                    crossings: s.crossings,
                })
                .collect(),
        }
    }
}

/// One crossing pair of the penetration test (S11), located.
#[derive(Debug, Clone, Serialize)]
pub struct PenetrationReport {
    /// The probe (a wedge-0 face), then the face it passes through.
    pub faces: [PenetrationFace; 2],
    /// A point of the crossing: the middle of `segment_mm`.
    pub point_mm: [f64; 3],
    /// The ends of the segment where the two faces meet.
    pub segment_mm: [[f64; 3]; 2],
    /// Its length.
    pub length_mm: f64,
    /// The pair in words, as the table and `plot`'s refusal print it.
    pub message: String,
}

/// One face of a crossing pair.
#[derive(Debug, Clone, Serialize)]
pub struct PenetrationFace {
    /// `fin` or `surface`.
    pub kind: &'static str,
    /// The fin's region (`R:2-6`), or `surface`.
    pub region: String,
    /// The face: `i` of the strip triangle `T_i`, or the face's index within its fin.
    pub face: usize,
    /// The rotation copy `k`.
    pub copy: usize,
    /// The mirrored copy (a fin's probed layer is `false`).
    pub mirrored: bool,
    /// Its index in the mesh (the OBJ's face order, 0-based).
    pub mesh_face: usize,
}

impl PenetrationReport {
    fn of(c: &crate::crease::Crossing) -> PenetrationReport {
        let face = |f: &crate::crease::CrossingFace| {
            let (kind, face, copy, mirrored) = match f.origin {
                FaceOrigin::Fin {
                    face,
                    copy,
                    mirrored,
                    ..
                } => ("fin", face, copy, mirrored),
                FaceOrigin::Surface {
                    triangle,
                    copy,
                    mirrored,
                } => ("surface", triangle, copy, mirrored),
            };
            PenetrationFace {
                kind,
                region: f.region.clone().unwrap_or_else(|| "surface".into()),
                face,
                copy,
                mirrored,
                mesh_face: f.mesh_face,
            }
        };
        let at = |p: glam::DVec3| p.to_array().map(round);
        PenetrationReport {
            faces: [face(&c.faces[0]), face(&c.faces[1])],
            point_mm: at(c.point()),
            segment_mm: c.segment.map(at),
            length_mm: round((c.segment[1] - c.segment[0]).length()),
            message: c.to_string(),
        }
    }
}

/// One edge of the full crease pattern: `[x1, y1, x2, y2, kind, fold_deg]`.
pub type SegmentRow = (f64, f64, f64, f64, &'static str, f64);

/// Contact counts of S11.
#[derive(Debug, Clone, Serialize)]
pub struct ContactCounts {
    /// Fin faces crossing the surface or another fin (penetrations).
    pub fin_cross: usize,
    /// Fin faces lying on the surface or another fin (allowed).
    pub fin_coplanar: usize,
    /// Surface faces crossing surface faces.
    pub surface_cross: usize,
}

/// One root combination other than the chosen one.
#[derive(Debug, Clone, Serialize)]
pub struct AlternativeReport {
    /// The roots.
    pub roots: Vec<crate::tuck::Root>,
    /// `T_j`, if the fin could be built.
    #[serde(rename = "T")]
    pub big_t: Option<Vec<[f64; 3]>>,
    /// Its class, if built.
    pub class: Option<FinClass>,
    /// The S13 kind of the failure, if not.
    pub error: Option<&'static str>,
}

/// Summary of an automatic search (S12).
#[derive(Debug, Clone, Serialize)]
pub struct SearchSummary {
    /// Entries tried.
    pub tried: usize,
    /// Penetration-free entries.
    pub penetration_free: usize,
    /// Entries per class.
    pub flap: usize,
    /// Tucks.
    pub tuck: usize,
    /// On the surface.
    pub on_surface: usize,
    /// Mixed.
    pub mixed: usize,
}

/// One fin of the report (S8, S15 names).
#[derive(Debug, Clone, Serialize)]
pub struct FinReport {
    /// Region id.
    pub region: String,
    /// Parameters of the t-points on `p_a p_b`.
    pub s: Vec<f64>,
    /// The chosen roots.
    pub roots: Vec<crate::tuck::Root>,
    /// `t_j` (CP, wedge 0).
    pub t: Vec<[f64; 2]>,
    /// `T_j` (3D, wedge 0).
    #[serde(rename = "T")]
    pub big_t: Vec<[f64; 3]>,
    /// `flap`, `tuck`, `on_surface` or `mixed`.
    pub class: FinClass,
    /// Mountain or valley of the tip crease on the symmetry line.
    pub tip: Tip,
    /// Whether every seam gave the same tip.
    pub tip_consistent: bool,
    /// The wedge test of every seam, in chain order.
    pub seams: Vec<Seam>,
    /// Some seam lies in the surface.
    pub touches_surface: bool,
    /// The other root combinations for the same t-points.
    pub alternatives: Vec<AlternativeReport>,
    /// With `search = true`: how the choice was made.
    pub search: Option<SearchSummary>,
    /// With `prefer = "strong"`: the choice and the search's first under the default load.
    pub strength: Option<StrengthReport>,
}

/// A choice weighed under the default load.
#[derive(Debug, Clone, Serialize)]
pub struct WeighedChoice {
    /// Parameters of the t-points.
    pub s: Vec<f64>,
    /// The roots.
    pub roots: Vec<crate::tuck::Root>,
    /// Its class.
    pub class: FinClass,
    /// Its analysis under the default load (null when it could not be made).
    pub strength: Option<crate::mechanics::strength::Strength>,
}

/// How `prefer = "strong"` chose (the default load: `tuckplot load` with no options).
#[derive(Debug, Clone, Serialize)]
pub struct StrengthReport {
    /// Distinct penetration-free fins the search found.
    pub choices: usize,
    /// Weighed (followed to the load or their highest point).
    pub weighed: usize,
    /// The strongest, the fin.
    pub chosen: WeighedChoice,
    /// The search's first choice.
    pub default: WeighedChoice,
    /// How they compare, in words.
    pub summary: String,
}

/// Size of the full mesh.
#[derive(Debug, Clone, Serialize)]
pub struct MeshSize {
    /// Merged vertices.
    pub vertices: usize,
    /// Triangles.
    pub faces: usize,
    /// Edges (creases, boundary and blank edges).
    pub edges: usize,
}

fn fin_report(tf: &crate::tuck::TuckedFin) -> FinReport {
    let f = &tf.fin;
    let r3 = |v: &glam::DVec3| v.to_array().map(round);
    FinReport {
        region: f.region.clone(),
        s: f.s.iter().map(|&x| round(x)).collect(),
        roots: f.roots.clone(),
        t: f.t.iter().map(|p| p.to_array().map(round)).collect(),
        big_t: f.big_t.iter().map(r3).collect(),
        class: f.class,
        tip: f.tip,
        tip_consistent: f.tip_consistent,
        seams: f.seams.clone(),
        touches_surface: f.touches_surface(),
        alternatives: tf
            .alternatives
            .iter()
            .map(|a| match &a.outcome {
                Ok((t, class)) => AlternativeReport {
                    roots: a.roots.clone(),
                    big_t: Some(t.iter().map(r3).collect()),
                    class: Some(*class),
                    error: None,
                },
                Err(kind) => AlternativeReport {
                    roots: a.roots.clone(),
                    big_t: None,
                    class: None,
                    error: Some(kind),
                },
            })
            .collect(),
        search: tf.search.as_ref().map(|r| SearchSummary {
            tried: r.tried,
            penetration_free: r.free,
            flap: r.flap,
            tuck: r.tuck,
            on_surface: r.on_surface,
            mixed: r.mixed,
        }),
        strength: None,
    }
}

fn weighed(c: &crate::mechanics::strength::TuckStrength) -> WeighedChoice {
    WeighedChoice {
        s: c.s.iter().map(|&x| round(x)).collect(),
        roots: c.roots.clone(),
        class: c.class,
        strength: c.strength,
    }
}

fn round(x: f64) -> f64 {
    // Twelve significant decimals keep the report stable across platforms' last-bit noise
    // without hiding any real difference (every tolerance is 1e-9 L or coarser).
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

fn closure_summary(misfits: impl Iterator<Item = f64>) -> ClosureSummary {
    let mut v: Vec<f64> = misfits.collect();
    v.sort_by(f64::total_cmp);
    let bend = crate::stage::thickness::BEND_ABOVE_MM;
    ClosureSummary {
        worst_mm: round(v.last().copied().unwrap_or(0.0)),
        median_mm: round(v.get(v.len() / 2).copied().unwrap_or(0.0)),
        bending: v.iter().filter(|&&m| m > bend).count(),
    }
}

impl Report {
    /// The report with the thickness stage's closure for `material`.
    pub fn with_thickness(mut self, model: &Model, material: &crate::profile::Material) -> Report {
        use crate::stage::thickness::{BEND_ABOVE_MM, Thickness, shape::shape};
        let segments = crate::job::Segment::all(&model.pattern);
        let th = Thickness::new(&segments, material);
        let max_shift = (0..segments.len())
            .flat_map(|i| th.shifts(i))
            .fold(0.0, |m: f64, d| m.max(d.abs()));
        let (plotted, placed) = th.face_share();
        self.thickness = Some(ThicknessReport {
            profile: material.name.clone(),
            thickness_mm: material.thickness_mm,
            before: closure_summary(th.vertices().iter().map(|v| v.before.mm())),
            after: closure_summary(th.vertices().iter().map(|v| v.after.mm())),
            max_shift_mm: round(max_shift),
            optimal: th.optimal(),
            face_share: [round(plotted), round(placed)],
            bend_above_mm: BEND_ABOVE_MM,
            vertices: th
                .vertices()
                .iter()
                .map(|v| VertexClosureReport {
                    at_mm: v.at.to_array().map(round),
                    before_mm: round(v.before.mm()),
                    after_mm: round(v.after.mm()),
                })
                .collect(),
            shape: shape(&th, &model.pattern, model.outside).map(|s| ShapeReport {
                size_mm: s.size_mm.to_array().map(round),
                off_mm: round(s.off_mm),
            }),
        });
        self
    }

    /// The report with how its `prefer = "strong"` tucks were chosen.
    pub fn with_strength(mut self, strong: &[crate::mechanics::strength::StrongTuck]) -> Report {
        for fin in &mut self.fins {
            fin.strength = strong
                .iter()
                .find(|t| t.region == fin.region)
                .map(|t| StrengthReport {
                    choices: t.choices,
                    weighed: t.weighed,
                    chosen: weighed(&t.chosen),
                    default: weighed(&t.default),
                    summary: t.summary(),
                });
        }
        self
    }

    /// Build the report of a model.
    pub fn new(design: &Design, model: &Model) -> Report {
        let n = model.strip.last();
        let vertices = (0..=n)
            .map(|i| VertexReport {
                index: i,
                folded: model.strip.folded[i].to_array().map(round),
                cp: model.strip.cp[i].to_array().map(round),
                angle_sum_deg: model.sums.get(i).map(|s| round(s.to_degrees())),
                class: model.classes[i],
            })
            .collect();
        let regions = model
            .regions
            .iter()
            .map(|r| RegionReport {
                id: r.id(),
                line: r.line.line_name(),
                parity: match r.line {
                    crate::geometry::Parity::Odd => "odd",
                    crate::geometry::Parity::Even => "even",
                },
                kind: r.kind,
                a: r.a,
                b: r.b,
                q: r.q.clone(),
                polygon: r.polygon.iter().map(|p| p.to_array().map(round)).collect(),
                area_mm2: round(r.area),
            })
            .collect();
        let creases = CreaseKind::ALL
            .iter()
            .map(|&k| (k.as_str(), model.pattern.count(k)))
            .collect();
        let (lo2, hi2) = model.pattern.bbox_cp();
        let (lo3, hi3) = model.pattern.bbox_3d();
        let warnings: Vec<WarningReport> = model
            .warnings
            .iter()
            .map(|w| WarningReport {
                kind: w.kind().into(),
                message: w.to_string(),
            })
            .collect();
        Report {
            name: design.name.clone(),
            order: model.strip.frame().order(),
            phi_deg: round(design.shape.phi.to_degrees()),
            vertices,
            regions,
            fins: model.fins.iter().map(fin_report).collect(),
            creases,
            penetration_free: model.penetration_free(),
            surface_ok: model.surface_ok(),
            contacts: ContactCounts {
                fin_cross: model
                    .fin_hits
                    .iter()
                    .filter(|h| h.contact == Contact::Cross)
                    .count(),
                fin_coplanar: model
                    .fin_hits
                    .iter()
                    .filter(|h| h.contact == Contact::Coplanar)
                    .count(),
                surface_cross: model
                    .surface_hits
                    .iter()
                    .filter(|h| h.contact == Contact::Cross)
                    .count(),
            },
            penetrations: model
                .penetrations
                .iter()
                .map(PenetrationReport::of)
                .collect(),
            max_interior_defect_deg: model.max_defect_deg,
            outside: model.outside.as_str(),
            outside_detected: model.outside_detected,
            cp_valid: model.cp_valid(),
            cp_face_overlaps: model.overlaps.len(),
            bbox_cp_mm: [lo2.to_array().map(round), hi2.to_array().map(round)],
            bbox_3d_mm: [lo3.to_array().map(round), hi3.to_array().map(round)],
            size_3d_mm: (hi3 - lo3).to_array().map(round),
            size_cp_mm: (hi2 - lo2).to_array().map(round),
            warnings,
            flat_deg: model.tol.flat_deg,
            thickness: None,
            fold_path: None,
            mesh: MeshSize {
                vertices: model.pattern.cp.len(),
                faces: model.pattern.faces.len(),
                edges: model.pattern.creases.len(),
            },
            segments: None,
        }
    }

    /// Add the segment list of the full crease pattern (`inspect --segments`).
    pub fn with_segments(mut self, model: &Model) -> Report {
        let p = &model.pattern;
        let segments = p
            .creases
            .iter()
            .map(|c| {
                let a = p.cp[c.v[0]];
                let b = p.cp[c.v[1]];
                (
                    round(a.x),
                    round(a.y),
                    round(b.x),
                    round(b.y),
                    c.kind.as_str(),
                    round(c.fold.to_degrees()),
                )
            })
            .collect();
        self.segments = Some(segments);
        self
    }
}
