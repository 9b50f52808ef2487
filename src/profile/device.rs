//! A device profile: how the cutter moves (its range, units, origin, speeds, lifts and knife),
//! and the dialect it is spoken to in (the HPGL flavour: force and tool commands, coordinates).
//! The file is one flat table; [`Device`] splits it so that a writer for another dialect
//! (G-code, GPGL) takes the motion as it is and adds a dialect of its own.

use super::{
    DEVICES, MAX_SPEED_MM_S, MIN_SPEED_MM_S, Origin, ProfileError, check_name, invalid, text_of,
};
use serde::{Deserialize, Serialize};

/// A device profile: a cutter's motion and its dialect.
#[derive(Debug, Clone, PartialEq)]
pub struct Device {
    /// Profile name.
    pub name: String,
    /// A line for people.
    pub description: String,
    /// How it moves: what ordering, time estimates and every writer's coordinates need.
    pub motion: Motion,
    /// How it is spoken to.
    pub dialect: HpglDialect,
}

/// How a device moves.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// Device units per millimetre (40 for HPGL).
    pub units_per_mm: f64,
    /// Where the origin is.
    pub origin: Origin,
    /// Largest area the device reaches, mm.
    pub range_mm: [f64; 2],
    /// Pen-up travel speed used for time estimates, mm/s.
    pub travel_speed_mm_s: f64,
    /// Largest turn (degrees) at which strokes meeting end to end are joined into one: 0 for drag
    /// blades (they must not turn mid-stroke), larger for pens.
    pub max_join_turn_deg: f64,
    /// Where the head parks after a job, mm.
    pub park_mm: [f64; 2],
    /// Seconds a tool lift and plunge takes, for the time estimate.
    pub lift_s: f64,
    /// Drag-knife blade offset we compensate on closed cuts, mm: 0 when the device does it
    /// itself or the knife is tangential.
    pub blade_offset_mm: f64,
    /// Closed cuts run this far past their start so the loop is cut through, mm.
    pub overcut_mm: f64,
    /// With a blade offset: corners turning more than this many degrees get a swivel arc.
    pub swivel_above_deg: f64,
}

/// The HPGL flavour a device takes: which commands it has and how forces are written.
#[derive(Debug, Clone, PartialEq)]
pub struct HpglDialect {
    /// Accepts `FS` (force).
    pub force_command: bool,
    /// Force in levels instead of grams: grams per level (`FS` takes `round(g / this)`).
    pub grams_per_force_level: Option<f64>,
    /// Largest force level.
    pub max_force_level: Option<u32>,
    /// Accepts `VS` (speed, in cm/s).
    pub speed_command: bool,
    /// Accepts `SP` (tool select).
    pub pen_command: bool,
    /// Absolute (`PA`) or relative (`PR`) coordinates.
    pub absolute: bool,
}

/// The force levels an HPGL device takes when it counts in levels and names no largest.
pub const DEFAULT_MAX_FORCE_LEVEL: u32 = 31;

/// A force outside what a device's `FS` can send: which side, and the level sent instead.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForceClamped {
    /// Above the largest level (else below level 1).
    pub above: bool,
    /// The level sent instead.
    pub sent: u32,
}

impl HpglDialect {
    /// Grams per `FS` step: the device's level, or 1 g for a device that takes grams.
    pub fn grams_per_step(&self) -> f64 {
        self.grams_per_force_level.unwrap_or(1.0)
    }

    /// The largest `FS` argument.
    pub fn max_step(&self) -> u32 {
        match self.grams_per_force_level {
            Some(_) => self.max_force_level.unwrap_or(DEFAULT_MAX_FORCE_LEVEL),
            None => u32::MAX,
        }
    }

    /// The `FS` argument for a force: the nearest step, or where it lies outside 1 ..= the
    /// largest step, the nearest end (`Err`, for the plot to refuse or warn).
    pub fn force_step(&self, force_g: f64) -> Result<u32, ForceClamped> {
        let step = (force_g / self.grams_per_step()).round();
        let max = self.max_step();
        if step > max as f64 {
            Err(ForceClamped {
                above: true,
                sent: max,
            })
        } else if step < 1.0 {
            Err(ForceClamped {
                above: false,
                sent: 1,
            })
        } else {
            Ok(step as u32)
        }
    }
}

/// A device profile as its file writes it: one flat table (the profile files predate the split
/// into motion and dialect, and stay as they are).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct DeviceFile {
    /// Must be 1.
    format: u32,
    /// Profile name.
    name: String,
    /// A line for people.
    #[serde(default)]
    description: String,
    /// Plotter units per millimetre (40 for HPGL).
    units_per_mm: f64,
    /// Where the origin is.
    origin: Origin,
    /// Largest area the device reaches, mm.
    range_mm: [f64; 2],
    /// Accepts `FS` (force).
    force_command: bool,
    /// Force in levels instead of grams: grams per level (`FS` takes `round(g / this)`).
    grams_per_force_level: Option<f64>,
    /// Largest force level.
    max_force_level: Option<u32>,
    /// Accepts `VS` (speed, in cm/s).
    speed_command: bool,
    /// Accepts `SP` (tool select).
    pen_command: bool,
    /// Absolute (`PA`) or relative (`PR`) coordinates.
    absolute: bool,
    /// Pen-up travel speed used for time estimates, mm/s.
    travel_speed_mm_s: f64,
    /// Largest turn (degrees) at which strokes meeting end to end are joined into one: 0 for drag
    /// blades (they must not turn mid-stroke), larger for pens.
    #[serde(default)]
    max_join_turn_deg: f64,
    /// Where the head parks after a job, mm (default the origin).
    #[serde(default)]
    park_mm: [f64; 2],
    /// Drag-knife blade offset we compensate on closed cuts, mm: 0 (default) when the device
    /// does it itself or the knife is tangential.
    #[serde(default)]
    blade_offset_mm: f64,
    /// Closed cuts run this far past their start so the loop is cut through, mm.
    #[serde(default)]
    overcut_mm: f64,
    /// With a blade offset: corners turning more than this many degrees get a swivel arc.
    #[serde(default = "swivel_default")]
    swivel_above_deg: f64,
    /// Seconds a tool lift and plunge takes, for the time estimate.
    #[serde(default)]
    lift_s: f64,
}

fn swivel_default() -> f64 {
    20.0
}

impl From<DeviceFile> for Device {
    fn from(d: DeviceFile) -> Device {
        Device {
            name: d.name,
            description: d.description,
            motion: Motion {
                units_per_mm: d.units_per_mm,
                origin: d.origin,
                range_mm: d.range_mm,
                travel_speed_mm_s: d.travel_speed_mm_s,
                max_join_turn_deg: d.max_join_turn_deg,
                park_mm: d.park_mm,
                lift_s: d.lift_s,
                blade_offset_mm: d.blade_offset_mm,
                overcut_mm: d.overcut_mm,
                swivel_above_deg: d.swivel_above_deg,
            },
            dialect: HpglDialect {
                force_command: d.force_command,
                grams_per_force_level: d.grams_per_force_level,
                max_force_level: d.max_force_level,
                speed_command: d.speed_command,
                pen_command: d.pen_command,
                absolute: d.absolute,
            },
        }
    }
}

impl From<&Device> for DeviceFile {
    fn from(d: &Device) -> DeviceFile {
        let (m, h) = (&d.motion, &d.dialect);
        DeviceFile {
            format: 1,
            name: d.name.clone(),
            description: d.description.clone(),
            units_per_mm: m.units_per_mm,
            origin: m.origin,
            range_mm: m.range_mm,
            force_command: h.force_command,
            grams_per_force_level: h.grams_per_force_level,
            max_force_level: h.max_force_level,
            speed_command: h.speed_command,
            pen_command: h.pen_command,
            absolute: h.absolute,
            travel_speed_mm_s: m.travel_speed_mm_s,
            max_join_turn_deg: m.max_join_turn_deg,
            park_mm: m.park_mm,
            blade_offset_mm: m.blade_offset_mm,
            overcut_mm: m.overcut_mm,
            swivel_above_deg: m.swivel_above_deg,
            lift_s: m.lift_s,
        }
    }
}

/// Load a device profile by built-in name or path.
pub fn device(name_or_path: &str) -> Result<Device, ProfileError> {
    let src = text_of("device", name_or_path, DEVICES)?;
    let d: DeviceFile = toml::from_str(&src.text).map_err(|e| invalid(&src.name, &src.text, e))?;
    check_name(&src, &d.name)?;
    if d.format != 1 {
        return Err(src.bad(
            "format",
            format!("format = {} is not supported (1)", d.format),
        ));
    }
    // Below one unit per mm points a plotter grid apart collapse onto each other.
    if !(d.units_per_mm.is_finite() && (1.0..=1000.0).contains(&d.units_per_mm)) {
        return Err(src.bad(
            "units_per_mm",
            format!(
                "units_per_mm = {} must be in [1, 1000]",
                crate::shown::number(d.units_per_mm)
            ),
        ));
    }
    if d.max_force_level == Some(0) {
        return Err(src.bad(
            "max_force_level",
            "max_force_level must be at least 1".into(),
        ));
    }
    if d.range_mm.iter().any(|r| !(r.is_finite() && *r > 0.0)) {
        return Err(src.bad("range_mm", "range_mm must be two positive lengths".into()));
    }
    if let Some(g) = d.grams_per_force_level
        && !(g.is_finite() && g > 0.0)
    {
        return Err(src.bad(
            "grams_per_force_level",
            "grams_per_force_level must be positive".into(),
        ));
    }
    if !(d.max_join_turn_deg.is_finite() && (0.0..=180.0).contains(&d.max_join_turn_deg)) {
        return Err(src.bad(
            "max_join_turn_deg",
            "max_join_turn_deg must be in [0, 180]".into(),
        ));
    }
    if d.park_mm.iter().any(|p| !p.is_finite() || *p < 0.0) {
        return Err(src.bad("park_mm", "park_mm must be two non-negative lengths".into()));
    }
    if d.park_mm[0] > d.range_mm[0] || d.park_mm[1] > d.range_mm[1] {
        return Err(src.bad(
            "park_mm",
            format!(
                "park_mm = [{}, {}] lies outside the device range {} x {} mm",
                d.park_mm[0], d.park_mm[1], d.range_mm[0], d.range_mm[1]
            ),
        ));
    }
    if !(d.travel_speed_mm_s.is_finite()
        && (MIN_SPEED_MM_S..=MAX_SPEED_MM_S).contains(&d.travel_speed_mm_s))
    {
        return Err(src.bad(
            "travel_speed_mm_s",
            format!(
                "travel_speed_mm_s = {} must be in [{MIN_SPEED_MM_S}, {MAX_SPEED_MM_S}] mm/s",
                crate::shown::number(d.travel_speed_mm_s)
            ),
        ));
    }
    for (key, value, max) in [
        ("blade_offset_mm", d.blade_offset_mm, 2.0),
        ("overcut_mm", d.overcut_mm, 10.0),
        ("swivel_above_deg", d.swivel_above_deg, 180.0),
        ("lift_s", d.lift_s, 10.0),
    ] {
        if !(value.is_finite() && (0.0..=max).contains(&value)) {
            return Err(src.bad(
                key,
                format!(
                    "{key} = {} must be in [0, {max}]",
                    crate::shown::number(value)
                ),
            ));
        }
    }
    Ok(Device::from(d))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_force_is_sent_as_the_nearest_step_and_clamped_at_the_ends() {
        let levels = device("graphtec-style").unwrap().dialect;
        assert_eq!(levels.grams_per_force_level, Some(7.0));
        assert_eq!(levels.max_step(), 31);
        assert_eq!(levels.force_step(100.0), Ok(14)); // 100 / 7 = 14.3
        assert_eq!(levels.force_step(217.0), Ok(31));
        let above = ForceClamped {
            above: true,
            sent: 31,
        };
        assert_eq!(levels.force_step(350.0), Err(above));
        let below = ForceClamped {
            above: false,
            sent: 1,
        };
        assert_eq!(levels.force_step(3.0), Err(below));
        let grams = device("generic-hpgl").unwrap().dialect;
        assert_eq!(grams.grams_per_force_level, None);
        assert_eq!(grams.force_step(180.4), Ok(180));
        assert_eq!(grams.force_step(0.4), Err(below));
    }

    #[test]
    fn the_file_form_round_trips() {
        for (name, _) in DEVICES {
            let d = device(name).unwrap();
            let text = toml::to_string_pretty(&DeviceFile::from(&d)).unwrap();
            let back: DeviceFile = toml::from_str(&text).unwrap();
            assert_eq!(Device::from(back), d, "{name}");
        }
    }
}
