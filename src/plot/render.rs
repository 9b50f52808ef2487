//! The files of a plan: every job in every asked format, and the interchange DXF of the whole
//! crease pattern.

use super::manifest::{FileSide, LayerForce, ManifestEntry};
use super::{Format, Plan, PlotError, PlotOptions};
use crate::job::Job;
use crate::stage;
use crate::write;
use glam::DVec2;

/// One output file, in memory.
#[derive(Debug, Clone)]
pub struct OutputFile {
    /// File name (no folder).
    pub name: String,
    /// Contents.
    pub bytes: Vec<u8>,
    /// Its entry in the manifest.
    pub entry: ManifestEntry,
}

impl OutputFile {
    /// The fold guide written beside a plot's jobs, with its manifest line.
    pub fn guide(name: String, bytes: Vec<u8>) -> OutputFile {
        let entry = ManifestEntry {
            file: name.clone(),
            format: Format::Pdf,
            side: FileSide::Guide,
            tile: None,
            bytes: bytes.len(),
            sha256: crate::output::seal::sha256_hex(&bytes),
            dial_force_g: None,
            holder_tool: None,
            forces: Vec::new(),
            summary: None,
        };
        OutputFile { name, bytes, entry }
    }
}

/// The forces of a job's device layers as the device gets them.
fn layer_forces(job: &Job, device: &crate::profile::Device) -> Vec<LayerForce> {
    job.layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .map(|l| LayerForce {
            layer: l.role,
            force_g: l.tool.force,
            sent: if device.force_command {
                format!("FS{}", write::hpgl::force_arg(l.tool.force, device))
            } else {
                "panel".into()
            },
        })
        .collect()
}

/// A rendered file before it gets its name: format, the job it is of, a file-name suffix,
/// extension, bytes, and what the person at the cutter does before sending it.
type Rendered = (Format, Job, String, &'static str, Vec<u8>, Before);

/// What is done at the cutter before a file is sent: the force to dial in (a device without a
/// force command), the tool to put in the one holder (a device without a pen command).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Before {
    /// Force to set on the panel, g.
    pub dial_force_g: Option<f64>,
    /// The tool to put in the holder (`the blade (tool 2)`).
    pub holder_tool: Option<String>,
}

/// The tool a layer runs with, as the person at the cutter names it: the blade cuts the pin
/// holes and the outline, the creasing tool scores and draws the marks.
fn tool_name(layer: &crate::job::Layer) -> String {
    use crate::job::Role;
    match layer.role {
        Role::Pins | Role::Cut => format!("the blade (tool {})", layer.tool.pen),
        _ => format!("the creasing tool (tool {})", layer.tool.pen),
    }
}

/// The HPGL files of a job: one, or one per run of layers the device cannot switch between by
/// itself, each with what to do first: a device without a force command needs one file per
/// force (`-1-350g`, `-2-180g`, ...), set on its panel; a device with one holder (no pen
/// command) one file per tool (`-1-tool2`, ...), changed by hand, so the blade's pin holes are
/// never scored with the creasing tool nor the scores cut with the blade.
fn hpgl_files(job: &Job, options: &PlotOptions) -> Result<Vec<Rendered>, PlotError> {
    let device = &options.device;
    let mut groups: Vec<Job> = Vec::new();
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
    {
        let same = |g: &Job| {
            let first = &g.layers[0].tool;
            (device.force_command || first.force == layer.tool.force)
                && (device.pen_command || first.pen == layer.tool.pen)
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
        dial_force_g: (!device.force_command).then(|| g.layers[0].tool.force),
        holder_tool: (!device.pen_command).then(|| tool_name(&g.layers[0])),
    };
    if groups.len() <= 1 {
        let bytes = write::hpgl::write(job, device)?.into_bytes();
        let first = groups.first().map(before).unwrap_or_default();
        return Ok(vec![(
            Format::Hpgl,
            job.clone(),
            String::new(),
            "hpgl",
            bytes,
            first,
        )]);
    }
    groups
        .into_iter()
        .enumerate()
        .map(|(k, g)| {
            let tool = &g.layers[0].tool;
            let bytes = write::hpgl::write(&g, device)?.into_bytes();
            let suffix = if device.force_command {
                format!("-{}-tool{}", k + 1, tool.pen)
            } else {
                format!("-{}-{}g", k + 1, tool.force)
            };
            let first = before(&g);
            Ok((Format::Hpgl, g, suffix, "hpgl", bytes, first))
        })
        .collect()
}

/// Render every job in every asked format.
///
/// Two threads: the DXF and HPGL of every job and then the interchange DXF on a helper
/// thread, every PDF on this one (printpdf keeps a process-wide id counter, so the PDFs stay on
/// one thread, in job order). Neither waits for the other between jobs (meeting after every job
/// cost time: `docs/measurements.md`). The files come out in job order whatever the timing.
pub fn render(
    plan: &Plan,
    name: &str,
    formats: &[Format],
    options: &PlotOptions,
) -> Result<Vec<OutputFile>, PlotError> {
    let text_of = |job: &Job| -> Result<Vec<Rendered>, PlotError> {
        let mut out = Vec::new();
        for &format in formats {
            let one = |ext, bytes| {
                let nothing = Before::default();
                (format, job.clone(), String::new(), ext, bytes, nothing)
            };
            match format {
                Format::Dxf => out.push(one("dxf", write::dxf::write_cutting(job)?)),
                Format::Svg => out.push(one("svg", write::svg::cutter(job)?.into_bytes())),
                Format::Hpgl => out.extend(hpgl_files(job, options)?),
                Format::Pdf => {}
            }
        }
        Ok(out)
    };
    let (text, pdfs) = std::thread::scope(|scope| {
        let handle = scope.spawn(|| -> Result<_, PlotError> {
            let per_job = plan
                .jobs
                .iter()
                .map(text_of)
                .collect::<Result<Vec<_>, _>>()?;
            let interchange = if formats.contains(&Format::Dxf) {
                Some(write::dxf::write_interchange(&plan.lines, name)?)
            } else {
                None
            };
            Ok((per_job, interchange))
        });
        let pdfs = plan
            .jobs
            .iter()
            .map(|job| {
                formats
                    .contains(&Format::Pdf)
                    .then(|| write::pdf::write(&[job], &job.stem()))
                    .transpose()
            })
            .collect::<Result<Vec<_>, _>>();
        (handle.join().expect("writer thread"), pdfs)
    });
    let (text, interchange) = text?;
    let pdfs = pdfs?;
    let mut files = Vec::new();
    let motion = stage::summary::Motion {
        travel_speed: options.device.travel_speed_mm_s,
        origin: DVec2::ZERO,
        park: DVec2::from_array(options.device.park_mm),
        lift_s: options.device.lift_s,
    };
    for ((job, mut outputs), pdf) in plan.jobs.iter().zip(text).zip(pdfs) {
        if let Some(pdf) = pdf {
            outputs.push((
                Format::Pdf,
                job.clone(),
                String::new(),
                "pdf",
                pdf,
                Before::default(),
            ));
        }
        // Manifest order follows the requested formats.
        outputs.sort_by_key(|(f, ..)| formats.iter().position(|x| x == f));
        for (format, part, suffix, ext, bytes, before) in outputs {
            let file = format!("{}{suffix}.{ext}", job.stem());
            files.push(OutputFile {
                entry: ManifestEntry {
                    file: file.clone(),
                    format,
                    side: job.step.into(),
                    tile: job.tile.map(|t| t.name()),
                    bytes: bytes.len(),
                    sha256: crate::output::seal::sha256_hex(&bytes),
                    dial_force_g: before.dial_force_g,
                    holder_tool: before.holder_tool,
                    forces: if format == Format::Hpgl {
                        layer_forces(&part, &options.device)
                    } else {
                        Vec::new()
                    },
                    summary: Some(stage::summary::summarize_with(&part, &motion)),
                },
                name: file,
                bytes,
            });
        }
    }
    if let Some(bytes) = interchange {
        let file = format!("{name}-crease-pattern.dxf");
        files.push(OutputFile {
            entry: ManifestEntry {
                file: file.clone(),
                format: Format::Dxf,
                side: FileSide::CreasePattern,
                tile: None,
                bytes: bytes.len(),
                sha256: crate::output::seal::sha256_hex(&bytes),
                dial_force_g: None,
                holder_tool: None,
                forces: Vec::new(),
                summary: None,
            },
            name: file,
            bytes,
        });
    }
    Ok(files)
}
