//! DXF, in two flavours (conventions.md):
//! * **cutting** (one job): R2000, `$INSUNITS = 4` (mm), one layer per operation
//!   (`SCORE_MOUNTAIN`, `SCORE_VALLEY`, `SCORE_FLAT`, `REGISTRATION`, `CUT`, `REFERENCE`),
//!   LWPOLYLINE strokes (perforations already real dashes), the 100 mm reference square;
//! * **interchange** (the whole crease pattern, for ORIPA / Oriedita / CAD): R12, LINE entities
//!   only, layers `MountainLine` (ACI 1), `ValleyLine` (ACI 5), `CutLine` (ACI 3), `AuxLine`
//!   (ACI 4), the colour written on every entity.
//!
//! The dxf crate stamps the clock and random GUIDs into the header; both are fixed here so
//! the same job gives the same bytes.

use super::{WriteError, check_finite};
use crate::job::{Job, Role};
use chrono::TimeZone;
use dxf::entities::{Entity, EntityType, Line, LwPolyline, Text};
use dxf::enums::{AcadVersion, Units};
use dxf::tables::Layer as DxfLayer;
use dxf::{Color, Drawing, LwPolylineVertex, Point};
use glam::DVec2;

/// The DXF layer name and ACI colour of a job layer's role (cutting flavour).
pub fn cutting_layer(role: Role) -> (&'static str, u8) {
    match role {
        Role::Mountain => ("SCORE_MOUNTAIN", 1),
        Role::Valley => ("SCORE_VALLEY", 5),
        Role::Flat => ("SCORE_FLAT", 3),
        Role::Registration => ("REGISTRATION", 6),
        Role::Cut => ("CUT", 7),
        Role::Reference => ("REFERENCE", 8),
    }
}

fn fixed_header(drawing: &mut Drawing, version: AcadVersion) {
    drawing.header.version = version;
    drawing.header.default_drawing_units = Units::Millimeters;
    let epoch = chrono::Utc.timestamp_opt(0, 0).unwrap();
    drawing.header.creation_date = epoch.with_timezone(&chrono::Local);
    drawing.header.update_date = epoch.with_timezone(&chrono::Local);
    drawing.header.creation_date_universal = epoch;
    drawing.header.update_date_universal = epoch;
    drawing.header.fingerprint_guid = uuid::Uuid::nil();
    drawing.header.version_guid = uuid::Uuid::nil();
}

fn add_layer(drawing: &mut Drawing, name: &str, aci: u8) {
    if drawing.layers().any(|l| l.name == name) {
        return;
    }
    drawing.add_layer(DxfLayer {
        name: name.into(),
        color: Color::from_index(aci),
        ..Default::default()
    });
}

fn entity(specific: EntityType, layer: &str, aci: u8) -> Entity {
    let mut e = Entity::new(specific);
    e.common.layer = layer.into();
    e.common.color = Color::from_index(aci);
    e
}

fn save(drawing: &Drawing, job: &str) -> Result<Vec<u8>, WriteError> {
    let mut bytes = Vec::new();
    drawing.save(&mut bytes).map_err(|e| WriteError::Dxf {
        job: job.into(),
        message: e.to_string(),
    })?;
    Ok(bytes)
}

/// The cutting flavour of one job.
pub fn write_cutting(job: &Job) -> Result<Vec<u8>, WriteError> {
    check_finite(job)?;
    let mut d = Drawing::new();
    fixed_header(&mut d, AcadVersion::R2000);
    for layer in &job.layers {
        let (name, aci) = cutting_layer(layer.role);
        let name = if layer.name == "Orientation" {
            "ORIENTATION"
        } else {
            name
        };
        add_layer(&mut d, name, aci);
        for path in &layer.paths {
            let mut poly = LwPolyline::default();
            poly.set_is_closed(path.closed);
            poly.vertices = path
                .points
                .iter()
                .map(|p| LwPolylineVertex {
                    x: p.x,
                    y: p.y,
                    ..Default::default()
                })
                .collect();
            d.add_entity(entity(EntityType::LwPolyline(poly), name, aci));
        }
        for label in &layer.labels {
            let text = Text {
                location: Point::new(label.at.x, label.at.y, 0.0),
                text_height: label.height,
                value: label.text.clone(),
                ..Default::default()
            };
            d.add_entity(entity(EntityType::Text(text), name, aci));
        }
    }
    save(&d, &job.stem())
}

/// One segment of the interchange flavour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CpLine {
    /// Start, mm.
    pub a: DVec2,
    /// End, mm.
    pub b: DVec2,
    /// `M`, `V`, `B` (boundary, cut) or `F` (auxiliary).
    pub assignment: char,
}

/// The interchange flavour of the whole crease pattern (R12, LINE only).
pub fn write_interchange(lines: &[CpLine], name: &str) -> Result<Vec<u8>, WriteError> {
    if lines.iter().any(|l| !(l.a.is_finite() && l.b.is_finite())) {
        return Err(WriteError::NotFinite { job: name.into() });
    }
    let mut d = Drawing::new();
    fixed_header(&mut d, AcadVersion::R12);
    for (layer, aci) in [
        ("MountainLine", 1),
        ("ValleyLine", 5),
        ("CutLine", 3),
        ("AuxLine", 4),
    ] {
        add_layer(&mut d, layer, aci);
    }
    for l in lines {
        let (layer, aci) = match l.assignment {
            'M' => ("MountainLine", 1),
            'V' => ("ValleyLine", 5),
            'B' => ("CutLine", 3),
            _ => ("AuxLine", 4),
        };
        let line = Line {
            p1: Point::new(l.a.x, l.a.y, 0.0),
            p2: Point::new(l.b.x, l.b.y, 0.0),
            ..Default::default()
        };
        d.add_entity(entity(EntityType::Line(line), layer, aci));
    }
    Ok(strip_r12(&save(&d, name)?))
}

/// The dxf crate writes R2000-only groups into R12 files (subclass markers 100, owner handles
/// 330 and 360, reactor groups 102), which strict readers such as ezdxf reject; drop them.
pub fn strip_r12(bytes: &[u8]) -> Vec<u8> {
    let text = String::from_utf8_lossy(bytes).replace('\r', "");
    let lines: Vec<&str> = text.split('\n').collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i + 1 < lines.len() {
        let code = lines[i].trim();
        if !matches!(code, "100" | "330" | "360" | "102") {
            out.push_str(lines[i]);
            out.push_str("\r\n");
            out.push_str(lines[i + 1]);
            out.push_str("\r\n");
        }
        i += 2;
    }
    out.into_bytes()
}
