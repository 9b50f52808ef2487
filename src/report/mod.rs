//! The design report: the JSON object of `inspect --json` (design-file.md) and the readable
//! table of `inspect`. Angles in degrees, lengths in mm: this is an edge of the program.

use crate::crease::CreaseKind;
use crate::design::Design;
use crate::geometry::{RegionKind, VertexClass};
use crate::model::Model;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;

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
    /// Tucked fins (the tucking stage fills this; empty until then).
    pub fins: Vec<serde_json::Value>,
    /// Edge counts over the full crease pattern, by kind.
    pub creases: BTreeMap<&'static str, usize>,
    /// No fin penetrates the surface or another fin (trivially true without fins).
    pub penetration_free: bool,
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
    pub segments: Option<Vec<Segment>>,
}

/// One edge of the full crease pattern: `[x1, y1, x2, y2, kind, fold_deg]`.
pub type Segment = (f64, f64, f64, f64, &'static str, f64);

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

fn round(x: f64) -> f64 {
    // Twelve significant decimals keep the report stable across platforms' last-bit noise
    // without hiding any real difference (every tolerance is 1e-9 L or coarser).
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

impl Report {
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
        let mut warnings: Vec<WarningReport> = model
            .warnings
            .iter()
            .map(|w| WarningReport {
                kind: w.kind().into(),
                message: w.to_string(),
            })
            .collect();
        if !design.tucks.is_empty() {
            warnings.push(WarningReport {
                kind: "tucks_not_applied".into(),
                message: format!(
                    "{} [[tuck]] table(s) read but not applied: this build has no tucking stage yet, so fins are missing",
                    design.tucks.len()
                ),
            });
        }
        Report {
            name: design.name.clone(),
            order: model.strip.frame().order(),
            phi_deg: round(design.shape.phi.to_degrees()),
            vertices,
            regions,
            fins: vec![],
            creases,
            penetration_free: true,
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

    /// The readable table of `inspect`.
    pub fn to_table(&self, model: &Model) -> String {
        let mut o = String::new();
        let n = self.vertices.len() - 1;
        let _ = writeln!(
            o,
            "design {}: N = {}, phi = {} deg, n = {n}",
            self.name, self.order, self.phi_deg
        );
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "{:>4}  {:>30}  {:>20}  {:>16}  {:>12}  class",
            "i", "P_i (x, y, z) mm", "p_i (x, y) mm", "angle sum deg", "360 - sum"
        );
        for v in &self.vertices {
            let sum = v
                .angle_sum_deg
                .map_or("-".to_string(), |s| format!("{s:.7}"));
            let delta = v
                .angle_sum_deg
                .map_or("-".to_string(), |s| format!("{:+.3e}", 360.0 - s));
            let _ = writeln!(
                o,
                "{:>4}  {:>30}  {:>20}  {:>16}  {:>12}  {}",
                v.index,
                format!(
                    "({:.3}, {:.3}, {:.3})",
                    v.folded[0], v.folded[1], v.folded[2]
                ),
                format!("({:.3}, {:.3})", v.cp[0], v.cp[1]),
                sum,
                delta,
                v.class.as_str()
            );
        }
        let _ = writeln!(o);
        if self.regions.is_empty() {
            let _ = writeln!(o, "regions: none (every chain vertex is on its line)");
        } else {
            let _ = writeln!(o, "regions (wedge 0; {} copies of each):", self.order);
            for (r, region) in self.regions.iter().zip(&model.regions) {
                let q: Vec<String> = r.q.iter().map(|i| format!("p{i}")).collect();
                let verdict = match r.kind {
                    RegionKind::Blank => "blank space: can be tucked".to_string(),
                    RegionKind::OpenBlank => {
                        "open blank space: reaches the paper edge, cut away".to_string()
                    }
                    RegionKind::Overlap | RegionKind::Crossing => {
                        let ends: Vec<String> = [Some(region.a), region.b]
                            .into_iter()
                            .flatten()
                            .filter_map(|i| {
                                self.vertices[i]
                                    .angle_sum_deg
                                    .map(|s| format!("S{i} = {s:.4}"))
                            })
                            .collect();
                        format!(
                            "INVALID: crease lines intersect ({} {})",
                            if r.kind == RegionKind::Overlap {
                                "faces overlap;"
                            } else {
                                "the chain crosses its line;"
                            },
                            ends.join(", ")
                        )
                    }
                };
                let _ = writeln!(
                    o,
                    "  {:<10} {:<10} q = [{}]  area {:.3} mm^2  {}",
                    r.id,
                    r.kind_name(),
                    q.join(", "),
                    r.area_mm2,
                    verdict
                );
            }
        }
        let _ = writeln!(o);
        let c = &self.creases;
        let _ = writeln!(
            o,
            "creases (all {} copies): M {}  V {}  F {} (|fold| < {} deg)  boundary {}  blank_edge {}",
            2 * self.order,
            c["M"],
            c["V"],
            c["F"],
            self.flat_deg,
            c["boundary"],
            c["blank_edge"]
        );
        let _ = writeln!(
            o,
            "mesh: {} vertices, {} faces, {} edges",
            self.mesh.vertices, self.mesh.faces, self.mesh.edges
        );
        let sheet = self.size_cp_mm;
        let _ = writeln!(
            o,
            "sheet (CP bounding box): {:.1} x {:.1} mm",
            sheet[0], sheet[1]
        );
        let size = self.size_3d_mm;
        let _ = writeln!(
            o,
            "folded shape: {:.1} x {:.1} mm, {:.1} mm high",
            size[0], size[1], size[2]
        );
        let _ = writeln!(
            o,
            "outside: {} ({})",
            self.outside,
            if self.outside_detected {
                "detected"
            } else {
                "from the design"
            }
        );
        for w in &self.warnings {
            let _ = writeln!(o, "warning: {}", w.message);
        }
        if self.cp_face_overlaps > 0 {
            let _ = writeln!(
                o,
                "INVALID: {} pairs of crease-pattern faces overlap (separating-axis test)",
                self.cp_face_overlaps
            );
        }
        let _ = writeln!(
            o,
            "crease pattern: {}",
            if self.cp_valid { "valid" } else { "INVALID" }
        );
        o
    }
}

impl RegionReport {
    fn kind_name(&self) -> &'static str {
        self.kind.as_str()
    }
}
