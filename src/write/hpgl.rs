//! HPGL for cutting plotters (conventions.md): `IN;`, per layer `PU;` then `SP`, `VS`, `FS`
//! where the device takes them, one `PU x,y;` and one `PD ...;` run per stroke (passes expanded),
//! `PU;SP0;` and the park position at the end. Integer plotter units, lower-left origin.

use super::{Before, JobFile, LayerForce, WriteError, check_finite, knife};
use crate::job::{Job, Layer, Role};
use crate::profile::{Device, Origin};
use glam::DVec2;
use std::fmt::Write as _;

/// Map a sheet point (mm, lower-left origin, Y up) to device units.
pub fn to_device(p: DVec2, sheet: DVec2, device: &Device) -> (i64, i64) {
    let y = match device.motion.origin {
        Origin::LowerLeft => p.y,
        Origin::UpperLeft => sheet.y - p.y,
    };
    (
        (p.x * device.motion.units_per_mm).round() as i64,
        (y * device.motion.units_per_mm).round() as i64,
    )
}

/// The `FS` argument: grams, or force levels for devices that count in levels; a force out of
/// the device's range is sent as the nearest end (the plot has refused or warned).
pub fn force_arg(force_g: f64, device: &Device) -> String {
    let step = device
        .dialect
        .force_step(force_g)
        .unwrap_or_else(|clamped| clamped.sent);
    format!("{step}")
}

fn layer_header(out: &mut String, layer: &Layer, device: &Device) {
    out.push_str("PU;");
    if device.dialect.pen_command {
        let _ = write!(out, "SP{};", layer.tool.pen);
    }
    if device.dialect.speed_command {
        let _ = write!(out, "VS{};", vs_cm_s(layer.tool.speed_mm_s));
    }
    if device.dialect.force_command {
        let _ = write!(out, "FS{};", force_arg(layer.tool.force, device));
    }
    out.push('\n');
}

/// The `VS` argument for a speed: whole cm/s, at least 1 (plot refuses speeds below 10 mm/s
/// and warns where it rounds).
pub fn vs_cm_s(speed_mm_s: f64) -> i64 {
    (speed_mm_s / 10.0).round().max(1.0) as i64
}

/// Write a job as HPGL. Points outside the device range are an error.
pub fn write(job: &Job, device: &Device) -> Result<String, WriteError> {
    check_finite(job)?;
    let [rw, rh] = device.motion.range_mm;
    for p in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device)
        .flat_map(|l| l.paths.iter().flat_map(|p| p.points.iter()))
    {
        if p.x < -1e-9 || p.y < -1e-9 || p.x > rw + 1e-9 || p.y > rh + 1e-9 {
            return Err(WriteError::OutOfRange {
                job: job.stem(),
                x: p.x,
                y: p.y,
                w: rw,
                h: rh,
            });
        }
    }
    let knife = knife::Knife {
        offset_mm: device.motion.blade_offset_mm,
        overcut_mm: device.motion.overcut_mm,
        swivel_above: device.motion.swivel_above_deg.to_radians(),
    };
    let mut out = String::from("IN;");
    out.push_str(if device.dialect.absolute {
        "PA;\n"
    } else {
        "\n"
    });
    let mut at = (0i64, 0i64);
    let coord = |out: &mut String, (x, y): (i64, i64), at: &mut (i64, i64)| {
        if device.dialect.absolute {
            let _ = write!(out, "{x},{y}");
        } else {
            let _ = write!(out, "{},{}", x - at.0, y - at.1);
        }
        *at = (x, y);
    };
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
    {
        layer_header(&mut out, layer, device);
        for path in &layer.paths {
            // Closed cuts get the device's overcut and blade handling; scores run as drawn.
            let drawn = if path.closed {
                knife::closed_path(&path.points, &knife)
            } else {
                path.drawn_points()
            };
            let pts: Vec<(i64, i64)> = drawn
                .iter()
                .map(|&p| to_device(p, job.sheet_mm, device))
                .collect();
            for _ in 0..layer.tool.passes {
                out.push_str(if device.dialect.absolute {
                    "PU"
                } else {
                    "PR;PU"
                });
                coord(&mut out, pts[0], &mut at);
                out.push_str(";PD");
                for (k, &p) in pts[1..].iter().enumerate() {
                    if k > 0 {
                        out.push(',');
                    }
                    coord(&mut out, p, &mut at);
                }
                out.push_str(";\n");
            }
        }
    }
    // Park where the device profile says (the ordering and the time estimate assume it).
    let (px, py) = to_device(
        DVec2::from_array(device.motion.park_mm),
        job.sheet_mm,
        device,
    );
    // A device without a pen command takes no `SP` (its one holder is changed by hand).
    out.push_str(if device.dialect.pen_command {
        "PU;SP0;"
    } else {
        "PU;"
    });
    out.push_str(if device.dialect.absolute {
        "PU"
    } else {
        "PA;PU"
    });
    let _ = writeln!(out, "{px},{py};");
    Ok(out)
}

/// The HPGL writer: a file per job, or per run of layers the device cannot switch between.
pub struct Hpgl;

impl super::Writer for Hpgl {
    fn extension(&self) -> &'static str {
        "hpgl"
    }
    fn about(&self) -> &'static str {
        "HPGL for the device of the plot (its dialect: force, tool and coordinate commands)"
    }
    fn reader(&self) -> &'static str {
        "hp2xx (parses), and every coordinate checked inside the sheet"
    }
    fn sent_to_device(&self) -> bool {
        true
    }

    /// A device without a force command needs one file per force (`-1-350g`, `-2-180g`, ...),
    /// set on its panel; a device with one holder (no pen command) one file per tool
    /// (`-1-tool2`, ...), changed by hand, so the blade's pin holes are never scored with the
    /// creasing tool nor the scores cut with the blade.
    fn job_files(&self, job: &Job, device: &Device) -> Result<Vec<JobFile>, WriteError> {
        let dialect = &device.dialect;
        let mut groups: Vec<Job> = Vec::new();
        for layer in job
            .layers
            .iter()
            .filter(|l| l.cut_by_device && !l.paths.is_empty())
        {
            let same = |g: &Job| {
                let first = &g.layers[0].tool;
                (dialect.force_command || first.force == layer.tool.force)
                    && (dialect.pen_command || first.pen == layer.tool.pen)
            };
            match groups.last_mut() {
                Some(g) if same(g) => g.layers.push(layer.clone()),
                _ => groups.push(Job {
                    layers: vec![layer.clone()],
                    ..job.clone()
                }),
            }
        }
        let before = |g: &Job| Before {
            dial_force_g: (!dialect.force_command).then(|| g.layers[0].tool.force),
            holder_tool: (!dialect.pen_command).then(|| tool_name(&g.layers[0])),
        };
        if groups.len() <= 1 {
            let bytes = write(job, device)?.into_bytes();
            return Ok(vec![JobFile {
                before: groups.first().map(before).unwrap_or_default(),
                forces: layer_forces(job, device),
                ..JobFile::whole(job, bytes)
            }]);
        }
        groups
            .into_iter()
            .enumerate()
            .map(|(k, g)| {
                let tool = &g.layers[0].tool;
                let suffix = if dialect.force_command {
                    format!("-{}-tool{}", k + 1, tool.pen)
                } else {
                    format!("-{}-{}g", k + 1, tool.force)
                };
                Ok(JobFile {
                    suffix,
                    bytes: write(&g, device)?.into_bytes(),
                    before: before(&g),
                    forces: layer_forces(&g, device),
                    part: g,
                })
            })
            .collect()
    }
}

/// The tool a layer runs with, as the person at the cutter names it: the blade cuts the pin
/// holes and the outline, the creasing tool scores and draws the marks.
fn tool_name(layer: &Layer) -> String {
    match layer.role {
        Role::Pins | Role::Cut => format!("the blade (tool {})", layer.tool.pen),
        _ => format!("the creasing tool (tool {})", layer.tool.pen),
    }
}

/// The forces of a job's device layers as the device gets them.
fn layer_forces(job: &Job, device: &Device) -> Vec<LayerForce> {
    job.layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .map(|l| LayerForce {
            layer: l.role,
            force_g: l.tool.force,
            sent: if device.dialect.force_command {
                format!("FS{}", force_arg(l.tool.force, device))
            } else {
                "panel".into()
            },
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::job::{Path, Role, Tool};
    use crate::test_support::{TestJob, tool};

    fn unit_device() -> Device {
        // One plotter unit per mm, so every number below can be checked by hand.
        Device {
            name: "unit".into(),
            description: String::new(),
            motion: crate::profile::Motion {
                units_per_mm: 1.0,
                origin: Origin::LowerLeft,
                range_mm: [100.0, 100.0],
                travel_speed_mm_s: 100.0,
                max_join_turn_deg: 0.0,
                park_mm: [0.0, 0.0],
                lift_s: 0.0,
                blade_offset_mm: 0.0,
                overcut_mm: 0.0,
                swivel_above_deg: 20.0,
            },
            dialect: crate::profile::HpglDialect {
                force_command: true,
                grams_per_force_level: None,
                max_force_level: None,
                speed_command: true,
                pen_command: true,
                absolute: true,
            },
        }
    }

    fn job(passes: u32) -> Job {
        let path = Path::open(vec![
            DVec2::new(10.0, 20.0),
            DVec2::new(30.0, 20.0),
            DVec2::new(30.0, 50.0),
        ]);
        let tool = Tool {
            passes,
            ..tool(2, 150.0)
        };
        TestJob::new("t", DVec2::new(100.0, 100.0))
            .layer(Role::Mountain, tool, vec![path])
            .build()
    }

    /// (device change, passes, expected output): a table in the style of vpype's HPGL tests.
    #[test]
    fn hand_checked_outputs() {
        type Case = (fn(&mut Device), u32, &'static str);
        let cases: Vec<Case> = vec![
            (
                |_| {},
                1,
                "IN;PA;\nPU;SP2;VS10;FS150;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU0,0;\n",
            ),
            (
                |_| {},
                2,
                "IN;PA;\nPU;SP2;VS10;FS150;\nPU10,20;PD30,20,30,50;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU0,0;\n",
            ),
            (
                |d| d.dialect.force_command = false,
                1,
                "IN;PA;\nPU;SP2;VS10;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU0,0;\n",
            ),
            (
                |d| {
                    d.dialect.grams_per_force_level = Some(7.0);
                    d.dialect.max_force_level = Some(31);
                },
                1,
                "IN;PA;\nPU;SP2;VS10;FS21;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU0,0;\n",
            ),
            (
                |d| d.dialect.absolute = false,
                1,
                "IN;\nPU;SP2;VS10;FS150;\nPR;PU10,20;PD20,0,0,30;\nPU;SP0;PA;PU0,0;\n",
            ),
            (
                |d| d.motion.units_per_mm = 40.0,
                1,
                "IN;PA;\nPU;SP2;VS10;FS150;\nPU400,800;PD1200,800,1200,2000;\nPU;SP0;PU0,0;\n",
            ),
            (
                // The head parks where the profile says.
                |d| d.motion.park_mm = [5.0, 60.0],
                1,
                "IN;PA;\nPU;SP2;VS10;FS150;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU5,60;\n",
            ),
            (
                // One holder: no pen selected, none put away.
                |d| d.dialect.pen_command = false,
                1,
                "IN;PA;\nPU;VS10;FS150;\nPU10,20;PD30,20,30,50;\nPU;PU0,0;\n",
            ),
            (
                // Scores (open paths) get no overcut: only closed cuts do.
                |d| d.motion.overcut_mm = 2.0,
                1,
                "IN;PA;\nPU;SP2;VS10;FS150;\nPU10,20;PD30,20,30,50;\nPU;SP0;PU0,0;\n",
            ),
        ];
        for (k, (change, passes, expected)) in cases.into_iter().enumerate() {
            let mut d = unit_device();
            change(&mut d);
            assert_eq!(write(&job(passes), &d).unwrap(), expected, "case {k}");
        }
    }

    #[test]
    fn an_upper_left_origin_turns_y_over() {
        let mut d = unit_device();
        d.motion.origin = Origin::UpperLeft;
        assert_eq!(
            to_device(DVec2::new(10.0, 20.0), DVec2::new(100.0, 100.0), &d),
            (10, 80)
        );
        assert_eq!(
            to_device(
                DVec2::new(10.0, 20.0),
                DVec2::new(100.0, 100.0),
                &unit_device()
            ),
            (10, 20)
        );
    }

    #[test]
    fn the_comparator_can_fail_and_range_is_an_error() {
        assert_ne!(
            write(&job(1), &unit_device()).unwrap(),
            "IN;PA;\nPU;SP0;PU0,0;\n"
        );
        let mut d = unit_device();
        d.motion.range_mm = [40.0, 40.0];
        assert!(matches!(
            write(&job(1), &d),
            Err(WriteError::OutOfRange { .. })
        ));
    }
}
