//! Interchange formats for origami tools and 3D viewers (conventions.md): FOLD 1.2, SVG for
//! Origami Simulator / Rabbit Ear, ORIPA `.cp`, OBJ and STL of the folded shape.
//!
//! The exporters see only [`Sheet`], a plain copy of the full crease pattern.

use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use serde_json::json;
use std::fmt::Write as _;
use thiserror::Error;

/// What `export` writes (and the studio's Export button): the formats of this module, the
/// OBJ preview, and the shaded picture of the folded form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ExportFormat {
    /// FOLD 1.2 JSON: the crease pattern and the folded form.
    Fold,
    /// The crease pattern as SVG lines coloured by kind.
    Svg,
    /// ORIPA `.cp` text.
    Cp,
    /// The folded form as Wavefront OBJ.
    Obj,
    /// The folded form as ASCII STL.
    Stl,
    /// The folded form shaded, seen obliquely (what the guide's cover and the README show).
    #[value(name = "svg-3d")]
    Svg3d,
}

impl ExportFormat {
    /// Every format, in the order the help lists them.
    pub const ALL: [ExportFormat; 6] = [
        ExportFormat::Fold,
        ExportFormat::Svg,
        ExportFormat::Cp,
        ExportFormat::Obj,
        ExportFormat::Stl,
        ExportFormat::Svg3d,
    ];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ExportFormat::Fold => "fold",
            ExportFormat::Svg => "svg",
            ExportFormat::Cp => "cp",
            ExportFormat::Obj => "obj",
            ExportFormat::Stl => "stl",
            ExportFormat::Svg3d => "svg-3d",
        }
    }

    /// The file's extension (`NAME.EXT`).
    pub fn extension(self) -> &'static str {
        match self {
            ExportFormat::Svg3d => "3d.svg",
            other => other.name(),
        }
    }

    /// The format of a name.
    pub fn of(name: &str) -> Option<ExportFormat> {
        ExportFormat::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A coordinate or angle that is not a finite number: never written (a bug upstream; the
/// geometry is supposed to fail with its own error first).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{name}: {what} is not a finite number; nothing was written")]
pub struct NotFinite {
    /// Design name.
    pub name: String,
    /// Which number (vertex or edge).
    pub what: String,
}

/// Every number an exporter writes is finite.
fn check_finite(sheet: &Sheet) -> Result<(), NotFinite> {
    let bad = |what: String| {
        Err(NotFinite {
            name: sheet.name.clone(),
            what,
        })
    };
    if let Some(k) = sheet
        .cp
        .iter()
        .position(|p| !p.iter().all(|x| x.is_finite()))
    {
        return bad(format!("the crease-pattern position of vertex {k}"));
    }
    if let Some(k) = sheet
        .folded
        .iter()
        .position(|p| !p.iter().all(|x| x.is_finite()))
    {
        return bad(format!("the folded position of vertex {k}"));
    }
    for (percent, coords) in &sheet.path {
        if let Some(k) = coords.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
            return bad(format!("vertex {k} of the fold path at {percent} %"));
        }
    }
    if let Some(k) = sheet.fold_deg.iter().position(|x| !x.is_finite()) {
        return bad(format!("the fold angle of edge {k}"));
    }
    Ok(())
}

/// The full crease pattern as plain data (mm, degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    /// Design name.
    pub name: String,
    /// CP coordinates of every vertex.
    pub cp: Vec<[f64; 2]>,
    /// Folded 3D coordinates of every vertex.
    pub folded: Vec<[f64; 3]>,
    /// Edges: vertex pairs.
    pub edges: Vec<[usize; 2]>,
    /// The kind of every edge.
    pub kind: Vec<CreaseKind>,
    /// Signed fold angle per edge, degrees (valley > 0); 0 for boundaries.
    pub fold_deg: Vec<f64>,
    /// Faces, counter-clockwise in the CP.
    pub faces: Vec<[usize; 3]>,
    /// 0 for surface faces, `k + 1` for fin `k`.
    pub face_group: Vec<usize>,
    /// The simulated fold path, flat to folded: (percent folded, every vertex); empty when
    /// none was asked for.
    pub path: Vec<(f64, Vec<[f64; 3]>)>,
}

impl Sheet {
    /// Copy a crease pattern.
    pub fn new(name: &str, p: &CreasePattern) -> Sheet {
        Sheet {
            name: name.into(),
            cp: p.cp.iter().map(|v| v.to_array()).collect(),
            folded: p.folded.iter().map(|v| v.to_array()).collect(),
            edges: p.creases.iter().map(|c| c.v).collect(),
            kind: p.creases.iter().map(|c| c.kind).collect(),
            fold_deg: p.creases.iter().map(|c| c.fold.to_degrees()).collect(),
            faces: p.faces.iter().map(|f| f.v).collect(),
            face_group: p
                .faces
                .iter()
                .map(|f| match f.origin {
                    FaceOrigin::Surface { .. } => 0,
                    FaceOrigin::Fin { fin, .. } => fin + 1,
                })
                .collect(),
            path: Vec::new(),
        }
    }

    /// With the states of a fold path.
    pub fn with_path(mut self, path: &crate::mechanics::FoldPath) -> Sheet {
        self.path = path
            .states
            .iter()
            .map(|s| {
                (
                    s.percent,
                    s.positions.iter().map(|p| p.to_array()).collect(),
                )
            })
            .collect();
        self
    }

    /// `[min, max]` of the CP.
    pub fn bbox(&self) -> ([f64; 2], [f64; 2]) {
        self.cp.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1])],
                    [hi[0].max(p[0]), hi[1].max(p[1])],
                )
            },
        )
    }
}

/// Six decimals, no `-0`.
fn num(x: f64) -> f64 {
    let r = (x * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

/// The FOLD assignment of a crease kind (also SVG's `data-assignment`): `M`, `V`, `F`, or `B`
/// for the paper's border, which an untucked blank space's edge is too (the paper has a hole
/// there).
fn assignment(kind: CreaseKind) -> &'static str {
    match kind {
        CreaseKind::Mountain => "M",
        CreaseKind::Valley => "V",
        CreaseKind::Flat => "F",
        CreaseKind::Boundary | CreaseKind::BlankEdge => "B",
    }
}

/// FOLD 1.2: the crease pattern frame (mm, M/V/F/B, fold angles, faces), a frame with the folded
/// 3D coordinates, then a frame per state of the fold path (with `tuckplot:fold_percent`).
pub fn fold(sheet: &Sheet) -> Result<String, NotFinite> {
    check_finite(sheet)?;
    let cp: Vec<[f64; 2]> = sheet.cp.iter().map(|p| [num(p[0]), num(p[1])]).collect();
    let folded: Vec<[f64; 3]> = sheet
        .folded
        .iter()
        .map(|p| [num(p[0]), num(p[1]), num(p[2])])
        .collect();
    let assignment: Vec<&str> = sheet.kind.iter().map(|&k| assignment(k)).collect();
    let angles: Vec<f64> = sheet.fold_deg.iter().map(|&a| num(a)).collect();
    let rounded = |v: &[[f64; 3]]| -> Vec<[f64; 3]> {
        v.iter()
            .map(|p| [num(p[0]), num(p[1]), num(p[2])])
            .collect()
    };
    let mut frames = vec![json!({
        "frame_title": "folded form",
        "frame_classes": ["foldedForm"],
        "frame_attributes": ["3D"],
        "frame_unit": "mm",
        "frame_parent": 0,
        "frame_inherit": true,
        "vertices_coords": folded,
    })];
    for (percent, coords) in &sheet.path {
        frames.push(json!({
            "frame_title": format!("fold path {} %", num(*percent)),
            "frame_classes": ["foldedForm"],
            "frame_attributes": ["3D"],
            "frame_unit": "mm",
            "frame_parent": 0,
            "frame_inherit": true,
            "vertices_coords": rounded(coords),
            "tuckplot:fold_percent": num(*percent),
        }));
    }
    let v = json!({
        "file_spec": 1.2,
        "file_creator": "tuckplot",
        "file_title": sheet.name,
        "file_classes": ["singleModel"],
        "frame_title": "crease pattern",
        "frame_classes": ["creasePattern"],
        "frame_attributes": ["2D"],
        "frame_unit": "mm",
        "vertices_coords": cp,
        "edges_vertices": sheet.edges,
        "edges_assignment": assignment,
        "edges_foldAngle": angles,
        "faces_vertices": sheet.faces,
        "tuckplot:faces_group": sheet.face_group,
        "file_frames": frames,
    });
    let mut s = serde_json::to_string_pretty(&v).expect("JSON of plain data");
    s.push('\n');
    Ok(s)
}

/// SVG for Origami Simulator and Rabbit Ear: mm units with a matching viewBox, flat `<line>`
/// elements, stroke `#ff0000` (M), `#0000ff` (V), `#000000` (B), `#00ff00` (F), with
/// `data-assignment` and `data-foldAngle`. Y is turned over so the drawing reads as the CP
/// seen from the front.
pub fn svg(sheet: &Sheet) -> Result<String, NotFinite> {
    check_finite(sheet)?;
    let (lo, hi) = sheet.bbox();
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let mut o = String::new();
    let _ = writeln!(o, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.3}mm\" height=\"{:.3}mm\" viewBox=\"0 0 {:.3} {:.3}\">",
        w, h, w, h
    );
    let _ = writeln!(
        o,
        "<title>{} crease pattern</title>",
        crate::write::svg::xml_escape(&sheet.name)
    );
    for (k, e) in sheet.edges.iter().enumerate() {
        let (a, b) = (sheet.cp[e[0]], sheet.cp[e[1]]);
        let stroke = match sheet.kind[k] {
            CreaseKind::Mountain => "#ff0000",
            CreaseKind::Valley => "#0000ff",
            CreaseKind::Flat => "#00ff00",
            CreaseKind::Boundary | CreaseKind::BlankEdge => "#000000",
        };
        let _ = writeln!(
            o,
            "<line x1=\"{:.6}\" y1=\"{:.6}\" x2=\"{:.6}\" y2=\"{:.6}\" stroke=\"{stroke}\" stroke-width=\"0.3\" data-assignment=\"{}\" data-foldAngle=\"{}\"/>",
            num(a[0] - lo[0]),
            num(hi[1] - a[1]),
            num(b[0] - lo[0]),
            num(hi[1] - b[1]),
            assignment(sheet.kind[k]),
            num(sheet.fold_deg[k])
        );
    }
    o.push_str("</svg>\n");
    Ok(o)
}

/// ORIPA `.cp`: one line per segment, `type x0 y0 x1 y1` (1 cut/boundary, 2 mountain,
/// 3 valley). ORIPA has no almost-flat type: an F crease is written by the sign of its fold.
pub fn cp(sheet: &Sheet) -> Result<String, NotFinite> {
    check_finite(sheet)?;
    let mut o = String::new();
    for (k, e) in sheet.edges.iter().enumerate() {
        let (a, b) = (sheet.cp[e[0]], sheet.cp[e[1]]);
        let t = match sheet.kind[k] {
            CreaseKind::Mountain => 2,
            CreaseKind::Valley => 3,
            CreaseKind::Flat if sheet.fold_deg[k] < 0.0 => 2,
            CreaseKind::Flat => 3,
            CreaseKind::Boundary | CreaseKind::BlankEdge => 1,
        };
        let _ = writeln!(
            o,
            "{t} {} {} {} {}",
            num(a[0]),
            num(a[1]),
            num(b[0]),
            num(b[1])
        );
    }
    Ok(o)
}

/// ASCII STL of the folded shape (surface and fins), one facet per face with its normal.
pub fn stl(sheet: &Sheet) -> Result<String, NotFinite> {
    check_finite(sheet)?;
    let mut o = format!("solid {}\n", sheet.name.replace(char::is_whitespace, "_"));
    for f in &sheet.faces {
        let p = f.map(|i| glam::DVec3::from_array(sheet.folded[i]));
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        let _ = writeln!(
            o,
            "  facet normal {:.6} {:.6} {:.6}",
            num(n.x),
            num(n.y),
            num(n.z)
        );
        o.push_str("    outer loop\n");
        for q in p {
            let _ = writeln!(
                o,
                "      vertex {:.6} {:.6} {:.6}",
                num(q.x),
                num(q.y),
                num(q.z)
            );
        }
        o.push_str("    endloop\n  endfacet\n");
    }
    let _ = writeln!(
        o,
        "endsolid {}",
        sheet.name.replace(char::is_whitespace, "_")
    );
    Ok(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> Sheet {
        Sheet {
            name: "t".into(),
            cp: vec![[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]],
            folded: vec![[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [0.0, 10.0, 0.0]],
            edges: vec![[0, 1], [1, 2], [2, 0]],
            kind: vec![CreaseKind::Boundary; 3],
            fold_deg: vec![0.0, 0.0, 0.0],
            faces: vec![[0, 1, 2]],
            face_group: vec![0],
            path: Vec::new(),
        }
    }

    /// Every exporter refuses a non-finite number and names it; the finite sheet is written.
    #[test]
    fn every_exporter_rejects_non_finite_numbers() {
        type Exporter = fn(&Sheet) -> Result<String, NotFinite>;
        let exporters: [Exporter; 4] = [fold, svg, cp, stl];
        for e in exporters {
            assert!(e(&triangle()).is_ok());
            let mut s = triangle();
            s.cp[1][0] = f64::NAN;
            assert!(
                e(&s)
                    .unwrap_err()
                    .what
                    .contains("crease-pattern position of vertex 1")
            );
            let mut s = triangle();
            s.folded[2][2] = f64::INFINITY;
            assert!(
                e(&s)
                    .unwrap_err()
                    .what
                    .contains("folded position of vertex 2")
            );
            let mut s = triangle();
            s.fold_deg[0] = f64::NAN;
            assert!(e(&s).unwrap_err().what.contains("fold angle of edge 0"));
        }
    }
}
