//! DXF, in two flavours (conventions.md):
//! * **cutting** (one job): R2000, `$INSUNITS = 4` (mm), one layer per operation
//!   (the names and colours of [`crate::job::Role::style`]: `SCORE_MOUNTAIN`, `SCORE_VALLEY`,
//!   `SCORE_FLAT`, `PIN_HOLES`, `CHECK_MARKS`, `ORIENTATION`, `CUT`, `REFERENCE`),
//!   LWPOLYLINE strokes (perforations already real dashes), the 100 mm reference square;
//! * **interchange** (the whole crease pattern, for ORIPA / Oriedita / CAD): R12, LINE entities
//!   only, layers `MountainLine` (ACI 1), `ValleyLine` (ACI 5), `CutLine` (ACI 3), `AuxLine`
//!   (ACI 4), the colour written on every entity.
//!
//! The dxf crate stamps the clock and random GUIDs into the header; both are fixed here so
//! the same job gives the same bytes.

use super::{WriteError, check_finite};
use crate::crease::CreaseKind;
use crate::job::{Job, Segment};
use chrono::TimeZone;
use dxf::entities::{Entity, EntityType, Line, LwPolyline, Text};
use dxf::enums::{AcadVersion, Units};
use dxf::tables::Layer as DxfLayer;
use dxf::{Color, Drawing, LwPolylineVertex, Point};
use glam::DVec2;

fn fixed_header(drawing: &mut Drawing, version: AcadVersion) {
    drawing.header.version = version;
    drawing.header.default_drawing_units = Units::Millimeters;
    // `$MEASUREMENT`: a metric drawing (readers pick metric hatch patterns and page sizes).
    drawing.header.drawing_units = dxf::enums::DrawingUnits::Metric;
    let epoch = chrono::Utc.timestamp_opt(0, 0).unwrap();
    drawing.header.creation_date = epoch.with_timezone(&chrono::Local);
    drawing.header.update_date = epoch.with_timezone(&chrono::Local);
    drawing.header.creation_date_universal = epoch;
    drawing.header.update_date_universal = epoch;
    drawing.header.fingerprint_guid = uuid::Uuid::nil();
    drawing.header.version_guid = uuid::Uuid::nil();
}

fn add_layer(drawing: &mut Drawing, name: &str, aci: u8, plotted: bool) {
    if drawing.layers().any(|l| l.name == name) {
        return;
    }
    drawing.add_layer(DxfLayer {
        name: name.into(),
        color: Color::from_index(aci),
        is_layer_plotted: plotted,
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

/// Give every TABLE head of an R2000 file the handle (group 5) and owner (330 = 0) that the
/// dxf crate leaves out, from `$HANDSEED` on, and move the seed past them: readers such as
/// ezdxf otherwise repair every table ("invalid table head handle").
fn with_table_handles(bytes: Vec<u8>, job: &str) -> Result<Vec<u8>, WriteError> {
    let broken = |what: &str| WriteError::Dxf {
        job: job.into(),
        message: format!("unexpected DXF layout from the dxf crate: {what}"),
    };
    let text = String::from_utf8(bytes).map_err(|_| broken("not UTF-8"))?;
    const SEED: &str = "  9\r\n$HANDSEED\r\n  5\r\n";
    let seed_at = text.find(SEED).ok_or_else(|| broken("no $HANDSEED"))? + SEED.len();
    let seed_end = seed_at
        + text[seed_at..]
            .find("\r\n")
            .ok_or_else(|| broken("$HANDSEED"))?;
    let mut handle =
        u64::from_str_radix(&text[seed_at..seed_end], 16).map_err(|_| broken("$HANDSEED"))?;
    const HEAD: &str = "  0\r\nTABLE\r\n  2\r\n";
    let mut out = String::with_capacity(text.len() + 512);
    let mut rest = text.as_str();
    while let Some(at) = rest.find(HEAD) {
        let name_end = at
            + HEAD.len()
            + rest[at + HEAD.len()..]
                .find("\r\n")
                .ok_or_else(|| broken("TABLE"))?
            + 2;
        out.push_str(&rest[..name_end]);
        out.push_str(&format!("  5\r\n{handle:X}\r\n330\r\n0\r\n"));
        handle += 1;
        rest = &rest[name_end..];
    }
    out.push_str(rest);
    let new_seed = format!("{handle:X}");
    out.replace_range(seed_at..seed_end, &new_seed);
    Ok(out.into_bytes())
}

/// The cutting flavour of one job. The reference layer (the 100 mm square, labels) is not
/// plotted; `$EXTMIN` / `$EXTMAX` are the drawing's extents.
pub fn write_cutting(job: &Job) -> Result<Vec<u8>, WriteError> {
    check_finite(job)?;
    let mut d = Drawing::new();
    fixed_header(&mut d, AcadVersion::R2000);
    let (lo, hi) = job
        .points()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
    if lo.is_finite() && hi.is_finite() {
        d.header.minimum_drawing_extents = Point::new(lo.x, lo.y, 0.0);
        d.header.maximum_drawing_extents = Point::new(hi.x, hi.y, 0.0);
    }
    // The limits are the sheet (model and paper space): a reader that prints to the limits
    // (LibreCAD's `dxf2pdf -a`) prints the sheet at 1:1, not the writer's 12 x 9 default.
    let sheet = Point::new(job.sheet_mm.x, job.sheet_mm.y, 0.0);
    d.header.minimum_drawing_limits = Point::origin();
    d.header.maximum_drawing_limits = sheet.clone();
    d.header.paperspace_minimum_drawing_limits = Point::origin();
    d.header.paperspace_maximum_drawing_limits = sheet;
    for layer in &job.layers {
        let crate::job::LayerStyle { name, aci, .. } = layer.style();
        let name = name.as_str();
        add_layer(&mut d, name, aci, layer.cut_by_device);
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
    with_table_handles(save(&d, &job.stem())?, &job.stem())
}

/// The interchange flavour of the whole crease pattern (R12, LINE only): mountains, valleys,
/// the outline (`CutLine`) and the almost flat creases (`AuxLine`) on layers of their own.
///
/// The dxf crate keeps every entity of a drawing in memory (about 2 kB each: some 200 MB for
/// the 100 000 lines of a large pattern), so the lines go through it in batches: the header
/// and tables come from a drawing without entities, each batch of lines from a drawing of its
/// own, and the entity handles are renumbered in one sequence (with `$HANDSEED` after the
/// last), which gives the bytes one drawing of all the lines would give.
pub fn write_interchange(lines: &[Segment], name: &str) -> Result<Vec<u8>, WriteError> {
    if lines.iter().any(|l| !(l.a.is_finite() && l.b.is_finite())) {
        return Err(WriteError::NotFinite { job: name.into() });
    }
    let drawing = |batch: &[Segment]| interchange_drawing(batch, name);
    let broken = |what: &str| WriteError::Dxf {
        job: name.into(),
        message: format!("unexpected DXF layout from the dxf crate: {what}"),
    };
    const START: &str = "  2\r\nENTITIES\r\n";
    const END: &str = "  0\r\nENDSEC\r\n";
    let head = drawing(&[])?;
    let body_at = head
        .find(START)
        .ok_or_else(|| broken("no ENTITIES section"))?
        + START.len();
    let (prefix, suffix) = head.split_at(body_at);
    // The first entity handle of every drawing with these tables is the empty one's seed.
    const SEED: &str = "  9\r\n$HANDSEED\r\n  5\r\n";
    let seed_at = prefix.find(SEED).ok_or_else(|| broken("no $HANDSEED"))? + SEED.len();
    let seed_end = seed_at
        + prefix[seed_at..]
            .find("\r\n")
            .ok_or_else(|| broken("$HANDSEED"))?;
    let first =
        u64::from_str_radix(&prefix[seed_at..seed_end], 16).map_err(|_| broken("$HANDSEED"))?;
    let mut out = String::with_capacity(head.len() + lines.len() * 200);
    out.push_str(&prefix[..seed_at]);
    out.push_str(&format!("{:X}", first + lines.len() as u64));
    out.push_str(&prefix[seed_end..]);
    let mut handle = first;
    for batch in lines.chunks(INTERCHANGE_BATCH) {
        let text = drawing(batch)?;
        let from = text
            .find(START)
            .ok_or_else(|| broken("no ENTITIES section"))?
            + START.len();
        let to = from + text[from..].find(END).ok_or_else(|| broken("no ENDSEC"))?;
        let mut pairs = text[from..to].split("\r\n");
        while let (Some(code), Some(value)) = (pairs.next(), pairs.next()) {
            out.push_str(code);
            out.push_str("\r\n");
            if code == "  5" {
                out.push_str(&format!("{handle:X}"));
                handle += 1;
            } else {
                out.push_str(value);
            }
            out.push_str("\r\n");
        }
    }
    if handle != first + lines.len() as u64 {
        return Err(broken("one handle per LINE"));
    }
    out.push_str(suffix);
    Ok(out.into_bytes())
}

/// One drawing of interchange lines, as text (all of them: the reference for the batches).
fn interchange_drawing(batch: &[Segment], name: &str) -> Result<String, WriteError> {
    let mut d = Drawing::new();
    fixed_header(&mut d, AcadVersion::R12);
    for (layer, aci) in [
        ("MountainLine", 1),
        ("ValleyLine", 5),
        ("CutLine", 3),
        ("AuxLine", 4),
    ] {
        add_layer(&mut d, layer, aci, true);
    }
    for l in batch {
        let (layer, aci) = match l.kind {
            CreaseKind::Mountain => ("MountainLine", 1),
            CreaseKind::Valley => ("ValleyLine", 5),
            CreaseKind::Boundary => ("CutLine", 3),
            CreaseKind::Flat | CreaseKind::BlankEdge => ("AuxLine", 4),
        };
        let line = Line {
            p1: Point::new(l.a.x, l.a.y, 0.0),
            p2: Point::new(l.b.x, l.b.y, 0.0),
            ..Default::default()
        };
        d.add_entity(entity(EntityType::Line(line), layer, aci));
    }
    String::from_utf8(strip_r12(&save(&d, name)?)).map_err(|e| WriteError::Dxf {
        job: name.into(),
        message: e.to_string(),
    })
}

/// Lines per drawing in [`write_interchange`].
const INTERCHANGE_BATCH: usize = 4096;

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

/// The DXF writer: the cutting flavour per job, the interchange flavour of the whole pattern.
pub struct Dxf;

impl super::Writer for Dxf {
    fn extension(&self) -> &'static str {
        "dxf"
    }
    fn about(&self) -> &'static str {
        "DXF R2000 per job, a layer per operation (cutter software, CAD); the whole crease pattern as R12 lines by kind (ORIPA, CAD)"
    }
    fn reader(&self) -> &'static str {
        "ezdxf (strict read, audit) and LibreCAD (`dxf2pdf`)"
    }
    fn job_files(
        &self,
        job: &Job,
        _device: &crate::profile::Device,
    ) -> Result<Vec<super::JobFile>, WriteError> {
        Ok(vec![super::JobFile::whole(job, write_cutting(job)?)])
    }
    fn pattern_file(&self, lines: &[Segment], name: &str) -> Option<Result<Vec<u8>, WriteError>> {
        Some(write_interchange(lines, name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Batches give the bytes of one drawing of all the lines (several batches, a short last
    /// one, every kind, non-round coordinates).
    #[test]
    fn batched_interchange_equals_one_drawing() {
        let lines: Vec<Segment> = (0..2 * INTERCHANGE_BATCH + 17)
            .map(|k| {
                let t = k as f64 * 0.7310585786;
                Segment {
                    a: DVec2::new(t.cos() * 100.0, t.sin() * 37.25),
                    b: DVec2::new(t * 0.001, -t),
                    kind: [
                        CreaseKind::Mountain,
                        CreaseKind::Valley,
                        CreaseKind::Boundary,
                        CreaseKind::Flat,
                    ][k % 4],
                    fold: 0.0,
                }
            })
            .collect();
        let batched = write_interchange(&lines, "t").unwrap();
        let one = interchange_drawing(&lines, "t").unwrap();
        assert!(batched == one.as_bytes(), "the batched file differs");
        let empty = write_interchange(&[], "t").unwrap();
        assert!(empty == interchange_drawing(&[], "t").unwrap().as_bytes());
    }
}
