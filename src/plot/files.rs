//! The files of a plan: every job in every asked format (each format's [`Writer`]), and the
//! whole crease pattern where a format has a file for it.

use super::manifest::{FileSide, ManifestEntry};
use super::{Format, Plan, PlotError, PlotOptions};
use crate::job::Job;
use crate::stage;
use crate::write::{JobFile, Writer};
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
        OutputFile::whole(name, bytes, Format::Pdf, FileSide::Guide)
    }

    /// A file that is no job's (the guide, the whole crease pattern).
    fn whole(name: String, bytes: Vec<u8>, format: Format, side: FileSide) -> OutputFile {
        let entry = ManifestEntry {
            file: name.clone(),
            format,
            side,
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

/// Every job's files in the formats of `writers`, in job order.
fn job_files(
    plan: &Plan,
    writers: &[(Format, &dyn Writer)],
    options: &PlotOptions,
) -> Result<Vec<Vec<(Format, JobFile)>>, PlotError> {
    plan.jobs
        .iter()
        .map(|job| {
            let mut out = Vec::new();
            for &(format, writer) in writers {
                for file in writer.job_files(job, &options.device)? {
                    out.push((format, file));
                }
            }
            Ok(out)
        })
        .collect()
}

/// The whole-pattern files of the formats of `writers` that have one.
fn patterns(
    plan: &Plan,
    writers: &[(Format, &dyn Writer)],
    name: &str,
) -> Result<Vec<(Format, Vec<u8>)>, PlotError> {
    let mut out = Vec::new();
    for &(format, writer) in writers {
        if let Some(bytes) = writer.pattern_file(&plan.lines, name) {
            out.push((format, bytes?));
        }
    }
    Ok(out)
}

/// Render every job in every asked format.
///
/// Two threads: the writers that may run anywhere and then the whole-pattern files on a helper
/// thread, those that keep to one thread (PDF: printpdf's process-wide id counter) on this one,
/// in job order. Neither waits for the other between jobs (meeting after every job cost time:
/// `docs/measurements.md`). The files come out in job order whatever the timing.
pub fn render(
    plan: &Plan,
    name: &str,
    formats: &[Format],
    options: &PlotOptions,
) -> Result<Vec<OutputFile>, PlotError> {
    let (here, helper): (Vec<_>, Vec<_>) = formats
        .iter()
        .map(|&f| (f, f.writer()))
        .partition(|(_, w)| w.one_thread());
    let (helped, own) = std::thread::scope(|scope| {
        let handle = scope.spawn(|| -> Result<_, PlotError> {
            Ok((
                job_files(plan, &helper, options)?,
                patterns(plan, &helper, name)?,
            ))
        });
        let own = job_files(plan, &here, options)
            .and_then(|files| Ok((files, patterns(plan, &here, name)?)));
        (handle.join().expect("writer thread"), own)
    });
    let (helped, mut patterns) = helped?;
    let (own, own_patterns) = own?;
    patterns.extend(own_patterns);
    patterns.sort_by_key(|(f, _)| formats.iter().position(|x| x == f));
    let mut files = Vec::new();
    let motion = stage::summary::Motion {
        travel_speed: options.device.motion.travel_speed_mm_s,
        origin: DVec2::ZERO,
        park: DVec2::from_array(options.device.motion.park_mm),
        lift_s: options.device.motion.lift_s,
    };
    for ((job, mut outputs), mine) in plan.jobs.iter().zip(helped).zip(own) {
        outputs.extend(mine);
        // Manifest order follows the requested formats.
        outputs.sort_by_key(|(f, _)| formats.iter().position(|x| x == f));
        for (format, file) in outputs {
            files.push(job_file(job, format, file, &motion));
        }
    }
    for (format, bytes) in patterns {
        let file = format!("{name}-crease-pattern.{}", format.writer().extension());
        files.push(OutputFile::whole(
            file,
            bytes,
            format,
            FileSide::CreasePattern,
        ));
    }
    Ok(files)
}

/// A job's file with its manifest line.
fn job_file(
    job: &Job,
    format: Format,
    file: JobFile,
    motion: &stage::summary::Motion,
) -> OutputFile {
    let name = format!(
        "{}{}.{}",
        job.stem(),
        file.suffix,
        format.writer().extension()
    );
    OutputFile {
        entry: ManifestEntry {
            file: name.clone(),
            format,
            side: job.step.into(),
            tile: job.tile.map(|t| t.name()),
            bytes: file.bytes.len(),
            sha256: crate::output::seal::sha256_hex(&file.bytes),
            dial_force_g: file.before.dial_force_g,
            holder_tool: file.before.holder_tool,
            forces: file.forces,
            summary: Some(stage::summary::summarize_with(&file.part, motion)),
        },
        name,
        bytes: file.bytes,
    }
}
