//! What must hold before a plot is planned: a model that can be fabricated, forces the device
//! can send, and the budgets that bound the work before it starts.

use super::{PlotError, PlotOptions};
use crate::crease::CreaseKind;
use crate::job::Segment;
use crate::model::Model;

/// Check a model can be fabricated.
pub fn check_plottable(model: &Model) -> Result<(), PlotError> {
    if !model.cp_valid() {
        return Err(PlotError::InvalidPattern(why_invalid(model)));
    }
    let tucked: Vec<&str> = model.fins.iter().map(|f| f.fin.region.as_str()).collect();
    if let Some(r) = model.regions.iter().find(|r| {
        r.kind == crate::geometry::RegionKind::Blank && !tucked.contains(&r.id().as_str())
    }) {
        return Err(PlotError::Untucked(r.id()));
    }
    if !model.penetration_free() {
        let mut why: Vec<String> = model
            .fins
            .iter()
            .filter(|f| f.fin.class == crate::tuck::FinClass::Mixed || !f.fin.tip_consistent)
            .map(|f| {
                format!(
                    "the fin of region {} is mixed (its layers cross)",
                    f.fin.region
                )
            })
            .collect();
        let crossings = model
            .fin_hits
            .iter()
            .filter(|h| h.contact == crate::tuck::Contact::Cross)
            .count();
        if crossings > 0 {
            let plural = if crossings == 1 { "" } else { "s" };
            let first = match model.penetrations.first() {
                Some(c) => format!("; the first: {c}"),
                None => String::new(),
            };
            why.push(format!(
                "fin faces cross the surface or another fin ({crossings} crossing{plural}{first})"
            ));
        }
        return Err(PlotError::Penetrates(why.join("; ")));
    }
    Ok(())
}

/// What makes the pattern invalid, first found first: a region that overlaps or crosses its
/// line, a CP triangle turned over, or faces that overlap in the sheet.
fn why_invalid(model: &Model) -> String {
    if let Some(r) = model.regions.iter().find(|r| r.kind.is_invalid()) {
        let sums: Vec<String> = [Some(r.a), r.b]
            .into_iter()
            .flatten()
            .filter(|&j| j < model.sums.len())
            .map(|j| format!("S{j} = {:.2} deg", model.sums[j].to_degrees()))
            .collect();
        let kind = r.kind.as_str();
        let article = if kind.starts_with('o') { "an" } else { "a" };
        return format!(
            "region {} is {article} {kind} (crease lines intersect; {})",
            r.id(),
            sums.join(", ")
        );
    }
    if let Some(w) = model.warnings.iter().find(|w| w.invalidates_cp()) {
        return w.to_string();
    }
    match model.overlaps.first() {
        Some(o) => format!(
            "faces {} and {} of the mesh overlap in the sheet ({} overlapping pairs)",
            o.probe,
            o.other,
            model.overlaps.len()
        ),
        None => "the crease pattern does not lie flat".into(),
    }
}

/// Check every operation's force against the device's force levels: a force the device cannot
/// send is an error, or with `clamp_forces` a warning (returned) and the nearest level is sent.
pub fn check_forces(options: &PlotOptions) -> Result<Vec<String>, PlotError> {
    let device = &options.device;
    if !device.dialect.force_command {
        return Ok(Vec::new());
    }
    // A device that takes grams: `FS` is a whole number of grams, at least 1.
    let dialect = &device.dialect;
    let per_level = dialect.grams_per_step();
    let m = &options.material;
    let mut warnings = Vec::new();
    for (operation, op) in m.operations() {
        let Err(clamped) = dialect.force_step(op.force_g) else {
            continue;
        };
        let sent = clamped.sent;
        let (what, limit) = if clamped.above {
            let max = dialect.max_step();
            (
                "above",
                format!(
                    "{max} levels x {per_level} g = {} g",
                    max as f64 * per_level
                ),
            )
        } else {
            let least = match dialect.grams_per_force_level {
                Some(g) => format!("level 1 = {g} g"),
                None => "1 g".to_string(),
            };
            ("below", least)
        };
        let error = PlotError::ForceOutOfRange {
            profile: m.name.clone(),
            operation,
            force_g: op.force_g,
            what,
            device: device.name.clone(),
            limit,
        };
        if !options.clamp_forces {
            return Err(error);
        }
        warnings.push(format!(
            "the {operation} force of {} g is {what} the range of {}: sending FS{sent} ({} g)",
            op.force_g,
            device.name,
            sent as f64 * per_level
        ));
    }
    Ok(warnings)
}

/// Refuse a sheet larger than the device's range: every job is drawn on the sheet, pin holes at
/// its corners, so a sheet the device cannot reach would fail at the first point off it.
pub fn check_sheet_fits(
    sheet: glam::DVec2,
    device: &crate::profile::Device,
) -> Result<(), PlotError> {
    let [rw, rh] = device.motion.range_mm;
    if sheet.x > rw + 1e-9 || sheet.y > rh + 1e-9 {
        return Err(PlotError::SheetOutsideDevice {
            w: sheet.x,
            h: sheet.y,
            device: device.name.clone(),
            rw,
            rh,
        });
    }
    Ok(())
}

/// The smallest speed a device with a speed command sends, mm/s: `VS` takes whole cm/s.
pub const VS_STEP_MM_S: f64 = 10.0;

/// Check every operation's speed against what the device sends: below its smallest step (`VS1`,
/// 10 mm/s) is an error, a speed it rounds is a warning (returned) naming what is sent.
pub fn check_speeds(options: &PlotOptions) -> Result<Vec<String>, PlotError> {
    let device = &options.device;
    if !device.dialect.speed_command {
        return Ok(Vec::new());
    }
    let m = &options.material;
    let mut warnings = Vec::new();
    for (operation, op) in m.operations() {
        if op.speed_mm_s < VS_STEP_MM_S {
            return Err(PlotError::SpeedOutOfRange {
                profile: m.name.clone(),
                operation,
                speed_mm_s: op.speed_mm_s,
                device: device.name.clone(),
            });
        }
        let sent = crate::write::hpgl::vs_cm_s(op.speed_mm_s);
        if (sent as f64 * VS_STEP_MM_S - op.speed_mm_s).abs() > 1e-9 {
            warnings.push(format!(
                "the {operation} speed of {} mm/s is sent as VS{sent} ({} mm/s): {} takes whole cm/s",
                op.speed_mm_s,
                sent as f64 * VS_STEP_MM_S,
                device.name
            ));
        }
    }
    Ok(warnings)
}

/// The most sheets (tiles) one plot may use: a budget checked before tiling, since a margin
/// that leaves a few millimetres of a sheet would otherwise ask for thousands of jobs.
pub const MAX_SHEETS: usize = 100;

/// The most crease segments a plot or guide starts from: a first, cheap budget (it bounds the
/// tiling and the guide's pages' content).
pub const MAX_SEGMENTS: usize = 20_000;

/// The most strokes one plot may order (after tiling, before ordering): ordering is the
/// expensive stage, and the strokes of many sheets (seam cuts, marks) count as much as the
/// creases (README, "Hardening").
pub const MAX_STROKES: usize = 20_000;

/// Refuse, before any planning, a pattern over the segment budget. The commands call it; the
/// benchmarks plan bigger patterns on purpose.
pub fn check_size(segs: &[Segment]) -> Result<(), PlotError> {
    if segs.len() > MAX_SEGMENTS {
        return Err(PlotError::TooManySegments {
            segments: segs.len(),
            limit: MAX_SEGMENTS,
        });
    }
    Ok(())
}

/// Refuse a pattern with a line shorter than `step_mm`, the resolution of what it is written
/// for (`of`: a device, the guide's print, an export's number format): a collapsed design
/// whose points would land on one or two positions.
pub fn check_resolution(segs: &[Segment], step_mm: f64, of: &str) -> Result<(), PlotError> {
    let length = |s: &Segment| (s.b - s.a).length();
    let shortest = segs
        .iter()
        .filter(|s| s.kind != CreaseKind::BlankEdge)
        .min_by(|p, q| length(p).total_cmp(&length(q)));
    match shortest {
        Some(s) if length(s) < step_mm || length(s).is_nan() => Err(PlotError::Collapsed {
            length_mm: length(s),
            at: s.a.to_array(),
            step_mm,
            of: of.to_string(),
        }),
        _ => Ok(()),
    }
}
