//! The fabrication pipeline of a built model: crease pattern -> jobs (split, place or tile,
//! mirror, register, perforate, order) -> files (DXF, HPGL, PDF) with a manifest.

use crate::crease::CreaseKind;
use crate::job::{FlipAxis, Job};
use crate::model::Model;
use crate::profile::{Device, Material};
use crate::stage::{self, JobSummary, Segment, SegmentKind};
use crate::write::{self, WriteError, dxf::CpLine};
use glam::DVec2;
use serde::Serialize;
use thiserror::Error;

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// DXF (cutting flavour per job, interchange flavour of the whole pattern).
    Dxf,
    /// HPGL per job.
    Hpgl,
    /// PDF per job.
    Pdf,
}

/// Settings of a plot.
#[derive(Debug, Clone)]
pub struct PlotOptions {
    /// Material profile.
    pub material: Material,
    /// Device profile.
    pub device: Device,
    /// Stock sheet, mm.
    pub sheet_mm: DVec2,
    /// Flip axis for the back.
    pub flip_axis: FlipAxis,
    /// Margin on every side, mm (registration lives in it).
    pub margin_mm: f64,
    /// Overlap / glue band between tiles, mm.
    pub overlap_mm: f64,
}

/// Why a model cannot be plotted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlotError {
    /// The crease pattern is invalid (overlaps, crossings, flipped triangles).
    #[error(
        "invalid_crease_pattern: the crease pattern is INVALID (see `tuckplot inspect`); nothing to plot"
    )]
    InvalidPattern,
    /// Blank regions are not tucked.
    #[error(
        "untucked_blank: region {0} is a blank space without a [[tuck]]; tuck it before plotting"
    )]
    Untucked(String),
    /// A fin penetrates (which, and how).
    #[error(
        "penetrating_fin: {0}; choose other s / roots or search = true (`inspect --search REGION` lists the choices)"
    )]
    Penetrates(String),
    /// The sheet is too small for its margins.
    #[error("sheet {w} x {h} mm is too small for the {margin} mm margins")]
    SheetTooSmall {
        /// Width.
        w: f64,
        /// Height.
        h: f64,
        /// Margin.
        margin: f64,
    },
    /// A writer refused a job.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// The jobs of a plot and the crease pattern lines for the interchange DXF.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Jobs: front and back per tile, in order.
    pub jobs: Vec<Job>,
    /// The whole crease pattern (CP frame, mm).
    pub lines: Vec<CpLine>,
    /// Columns and rows of tiles (1 x 1 when the pattern fits).
    pub grid: (usize, usize),
}

/// The segments of the full crease pattern.
pub fn segments(model: &Model) -> Vec<Segment> {
    let p = &model.pattern;
    p.creases
        .iter()
        .map(|c| Segment {
            a: p.cp[c.v[0]],
            b: p.cp[c.v[1]],
            kind: match c.kind {
                CreaseKind::Mountain => SegmentKind::Mountain,
                CreaseKind::Valley => SegmentKind::Valley,
                CreaseKind::Flat => SegmentKind::Flat,
                CreaseKind::Boundary => SegmentKind::Boundary,
                CreaseKind::BlankEdge => SegmentKind::BlankEdge,
            },
            fold: c.fold,
        })
        .collect()
}

/// Check a model can be fabricated.
pub fn check_plottable(model: &Model) -> Result<(), PlotError> {
    if !model.cp_valid() {
        return Err(PlotError::InvalidPattern);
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
            why.push(format!(
                "fin faces cross the surface or another fin ({crossings} crossing{plural})"
            ));
        }
        return Err(PlotError::Penetrates(why.join("; ")));
    }
    Ok(())
}

/// Plan the jobs of a set of crease segments.
pub fn plan(segs: &[Segment], name: &str, options: &PlotOptions) -> Result<Plan, PlotError> {
    let sheet = options.sheet_mm;
    let m = options.margin_mm;
    if sheet.x <= 2.0 * m + options.overlap_mm || sheet.y <= 2.0 * m + options.overlap_mm {
        return Err(PlotError::SheetTooSmall {
            w: sheet.x,
            h: sheet.y,
            margin: m,
        });
    }
    let (front, back) = stage::split(segs, &options.material, name, sheet, options.flip_axis);
    let (lo, hi) = segs
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
        });
    let usable = sheet - DVec2::splat(2.0 * m);
    let fits = (hi - lo).cmple(usable).all();
    let (placed, grid): (Vec<(Job, Job)>, (usize, usize)) = if fits {
        let offset = stage::place::centring(lo, hi, sheet);
        (
            vec![(stage::place(front, offset), stage::place(back, offset))],
            (1, 1),
        )
    } else {
        let (cols, rows, _) = stage::tile::grid(lo, hi, usable, options.overlap_mm);
        let f = stage::tile(&front, lo, hi, m, options.overlap_mm);
        let b = stage::tile(&back, lo, hi, m, options.overlap_mm);
        (f.into_iter().zip(b).collect(), (cols, rows))
    };
    let cut = stage::split::tool_of(&options.material.cut);
    let mark = stage::split::tool_of(&options.material.flat);
    let order = stage::order::OrderOptions {
        max_join_turn_deg: options.device.max_join_turn_deg,
        park: DVec2::from_array(options.device.park_mm),
        ..stage::order::OrderOptions::default()
    };
    let mut prepared = Vec::new();
    for (f, b) in placed {
        let b = stage::mirror(b);
        for job in [f, b] {
            prepared.push(stage::perforate(stage::register(
                job,
                m,
                cut.clone(),
                mark.clone(),
            )));
        }
    }
    // Ordering dominates on big jobs: the jobs are independent, so two threads (this machine
    // has two cores) order them; the result does not depend on the threads.
    let jobs = parallel_map(prepared, |job| stage::order::order_with(job, &order));
    let lines = segs
        .iter()
        .filter(|s| s.kind != SegmentKind::BlankEdge)
        .map(|s| CpLine {
            a: s.a,
            b: s.b,
            assignment: match s.kind {
                SegmentKind::Mountain => 'M',
                SegmentKind::Valley => 'V',
                SegmentKind::Boundary => 'B',
                _ => 'F',
            },
        })
        .collect();
    Ok(Plan { jobs, lines, grid })
}

/// Map `f` over `items` on up to two threads, keeping the order of the items. The threads take
/// the next item as they finish one (jobs differ in size by an order of magnitude: a static
/// split left one thread idle); each result goes to its item's slot, so the output does not
/// depend on which thread ran what.
fn parallel_map<T: Send, U: Send>(items: Vec<T>, f: impl Fn(T) -> U + Sync) -> Vec<U> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(2);
    if threads < 2 || items.len() < 2 {
        return items.into_iter().map(f).collect();
    }
    let n = items.len();
    let queue = std::sync::Mutex::new(items.into_iter().enumerate());
    let work = || {
        let mut done: Vec<(usize, U)> = Vec::new();
        loop {
            let next = queue.lock().expect("work queue").next();
            match next {
                Some((k, item)) => done.push((k, f(item))),
                None => return done,
            }
        }
    };
    let (mine, theirs) = std::thread::scope(|scope| {
        let handle = scope.spawn(work);
        let mine = work();
        (mine, handle.join().expect("ordering thread"))
    });
    let mut slots: Vec<Option<U>> = (0..n).map(|_| None).collect();
    for (k, u) in mine.into_iter().chain(theirs) {
        slots[k] = Some(u);
    }
    slots
        .into_iter()
        .map(|u| u.expect("every item mapped"))
        .collect()
}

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

/// A manifest line.
#[derive(Debug, Clone, Serialize)]
pub struct ManifestEntry {
    /// File name.
    pub file: String,
    /// Format.
    pub format: Format,
    /// `front`, `back`, or `crease_pattern` for the interchange DXF.
    pub side: String,
    /// Tile name, if tiled.
    pub tile: Option<String>,
    /// Size in bytes.
    pub bytes: usize,
    /// Figures of the job (absent for the interchange DXF).
    #[serde(flatten)]
    pub summary: Option<JobSummary>,
}

/// A rendered file before it gets its name: format, extension, bytes.
type Rendered = (Format, &'static str, Vec<u8>);

/// Render every job in every asked format.
///
/// Two threads: the DXF and HPGL of every job and then the interchange DXF on a helper
/// thread, every PDF on this one (printpdf keeps a process-wide id counter, so the PDFs stay on
/// one thread, in job order). Neither waits for the other between jobs: on the 98 800-segment
/// design (DXF files 555 ms alone, PDFs 500 ms) rendering took 703 ms when the threads met
/// after every job and takes 570 ms so. The files come out in job order whatever the timing.
pub fn render(
    plan: &Plan,
    name: &str,
    formats: &[Format],
    options: &PlotOptions,
) -> Result<Vec<OutputFile>, PlotError> {
    let text_of = |job: &Job| -> Result<Vec<Rendered>, PlotError> {
        formats
            .iter()
            .filter(|f| **f != Format::Pdf)
            .map(|&format| {
                Ok(match format {
                    Format::Dxf => (format, "dxf", write::dxf::write_cutting(job)?),
                    _ => (
                        format,
                        "hpgl",
                        write::hpgl::write(job, &options.device)?.into_bytes(),
                    ),
                })
            })
            .collect()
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
    for ((job, mut outputs), pdf) in plan.jobs.iter().zip(text).zip(pdfs) {
        let summary = stage::summary::summarize_with(
            job,
            options.device.travel_speed_mm_s,
            DVec2::ZERO,
            DVec2::from_array(options.device.park_mm),
        );
        if let Some(pdf) = pdf {
            outputs.push((Format::Pdf, "pdf", pdf));
        }
        // Manifest order follows the requested formats.
        outputs.sort_by_key(|(f, _, _)| formats.iter().position(|x| x == f));
        for (format, ext, bytes) in outputs {
            let file = format!("{}.{ext}", job.stem());
            files.push(OutputFile {
                entry: ManifestEntry {
                    file: file.clone(),
                    format,
                    side: job.side.as_str().into(),
                    tile: job.tile.map(|t| t.name()),
                    bytes: bytes.len(),
                    summary: Some(summary.clone()),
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
                side: "crease_pattern".into(),
                tile: None,
                bytes: bytes.len(),
                summary: None,
            },
            name: file,
            bytes,
        });
    }
    Ok(files)
}

/// The manifest of a plot.
#[derive(Debug, Clone, Serialize)]
pub struct Manifest {
    /// Design name.
    pub name: String,
    /// Material profile.
    pub profile: String,
    /// Device profile.
    pub device: String,
    /// Sheet, mm.
    pub sheet_mm: [f64; 2],
    /// Flip axis.
    pub flip_axis: FlipAxis,
    /// Tiles (columns, rows).
    pub tiles: [usize; 2],
    /// Every file.
    pub files: Vec<ManifestEntry>,
}

impl Manifest {
    /// The manifest of rendered files.
    pub fn new(name: &str, options: &PlotOptions, plan: &Plan, files: &[OutputFile]) -> Manifest {
        Manifest {
            name: name.to_string(),
            profile: options.material.name.clone(),
            device: options.device.name.clone(),
            sheet_mm: options.sheet_mm.to_array(),
            flip_axis: options.flip_axis,
            tiles: [plan.grid.0, plan.grid.1],
            files: files.iter().map(|f| f.entry.clone()).collect(),
        }
    }
}

/// The calibration pattern of `tuckplot testcut`: a 60 mm square cut out, two mountain scores
/// and one valley score across it, and an almost flat line (scored lightly, perforated with
/// the flat operation's settings), plus one crease folded to 180 deg (a double score).
pub fn testcut_segments() -> Vec<Segment> {
    let v = |x: f64, y: f64| DVec2::new(x, y);
    let s = |a: DVec2, b: DVec2, kind: SegmentKind, fold_deg: f64| Segment {
        a,
        b,
        kind,
        fold: fold_deg.to_radians(),
    };
    let c = [
        v(-30.0, -30.0),
        v(30.0, -30.0),
        v(30.0, 30.0),
        v(-30.0, 30.0),
    ];
    let mut out: Vec<Segment> = (0..4)
        .map(|k| s(c[k], c[(k + 1) % 4], SegmentKind::Boundary, 0.0))
        .collect();
    out.push(s(
        v(-30.0, -15.0),
        v(30.0, -15.0),
        SegmentKind::Mountain,
        -90.0,
    ));
    out.push(s(v(-30.0, 0.0), v(30.0, 0.0), SegmentKind::Valley, 90.0));
    out.push(s(v(-30.0, 15.0), v(30.0, 15.0), SegmentKind::Flat, 0.5));
    out.push(s(
        v(0.0, -30.0),
        v(0.0, -15.0),
        SegmentKind::Mountain,
        -180.0,
    ));
    out
}
