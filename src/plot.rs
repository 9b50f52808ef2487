//! The fabrication pipeline of a built model: crease pattern -> jobs (split, place or tile,
//! mirror, register, perforate, order) -> files (DXF, HPGL, PDF) with a manifest.

use crate::crease::CreaseKind;
use crate::job::{FlipAxis, Job, Role};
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
    /// Cutter SVG per job (hobby cutters' software, Inkscape).
    Svg,
}

/// The material profile when neither the command line nor the design names one.
pub const DEFAULT_PROFILE: &str = "polypropylene-0.75mm";
/// The device profile when the command line names none.
pub const DEFAULT_DEVICE: &str = "generic-hpgl";
/// The stock sheet when neither the command line nor the design gives one, mm.
pub const DEFAULT_SHEET_MM: (f64, f64) = (500.0, 500.0);
/// The margin on every side of a sheet by default, mm.
pub const DEFAULT_MARGIN_MM: f64 = 12.0;
/// The glue band between tiles, mm.
pub const OVERLAP_MM: f64 = 15.0;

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
    /// Send the nearest force the device has where a profile's force is out of its range (with
    /// a warning) instead of refusing the plot.
    pub clamp_forces: bool,
    /// The most strokes the plan may order (all sheets, crease pieces, seam cuts and marks):
    /// [`MAX_STROKES`] for the commands; the benchmarks raise it.
    pub max_strokes: usize,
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
    /// The pattern would need more sheets than a plot may have (checked before any work).
    #[error(
        "too_many_sheets: the pattern needs {cols} x {rows} = {sheets} sheets of {w} x {h} mm with {margin} mm margins, over the limit of {limit}; use a larger --sheet or a smaller --margin-mm"
    )]
    TooManySheets {
        /// Columns.
        cols: usize,
        /// Rows.
        rows: usize,
        /// Their product.
        sheets: usize,
        /// Sheet width.
        w: f64,
        /// Sheet height.
        h: f64,
        /// Margin.
        margin: f64,
        /// [`MAX_SHEETS`].
        limit: usize,
    },
    /// A profile force the device cannot send.
    #[error(
        "force_out_of_range: profile {profile}: the {operation} force of {force_g} g is {what} what device {device} can send ({limit}); change the profile, or pass --clamp-forces to send the nearest it can"
    )]
    ForceOutOfRange {
        /// The material profile.
        profile: String,
        /// `mountain`, `valley`, `flat` or `cut`.
        operation: &'static str,
        /// The profile's force.
        force_g: f64,
        /// `above` or `below`.
        what: &'static str,
        /// The device.
        device: String,
        /// The limit, in words.
        limit: String,
    },
    /// More crease segments than one plot may score and cut.
    #[error(
        "too_many_segments: the crease pattern has {segments} segments, over the limit of {limit}; a pattern that dense cannot be folded by hand (fewer rings or a lower order N)"
    )]
    TooManySegments {
        /// Segments of the pattern.
        segments: usize,
        /// [`MAX_SEGMENTS`].
        limit: usize,
    },
    /// More strokes than one plot may order and send.
    #[error(
        "too_many_strokes: the plot would send {strokes} strokes to the cutter (crease lines, seam cuts and marks on {sheets} sheet(s)), over the limit of {limit}; use a larger --sheet, or a design with fewer rings or a lower order N"
    )]
    TooManyStrokes {
        /// Strokes of all jobs.
        strokes: usize,
        /// Sheets they are on.
        sheets: usize,
        /// [`PlotOptions::max_strokes`].
        limit: usize,
    },
    /// A line of the pattern shorter than one step of the device.
    #[error(
        "collapsed_geometry: a crease line at ({:.6}, {:.6}) mm is {length_mm:.3e} mm long, shorter than the resolution of {of} ({step_mm} mm); the design is too small (are the radii in mm?)",
        at[0], at[1]
    )]
    Collapsed {
        /// Its length.
        length_mm: f64,
        /// Its start, CP frame.
        at: [f64; 2],
        /// The resolution.
        step_mm: f64,
        /// What has that resolution.
        of: String,
    },
    /// A writer refused a job.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// The jobs of a plot and the crease pattern lines for the interchange DXF.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Jobs: front, back and cut per tile, in run order.
    pub jobs: Vec<Job>,
    /// The whole crease pattern (CP frame, mm).
    pub lines: Vec<CpLine>,
    /// Columns and rows of tiles (1 x 1 when the pattern fits).
    pub grid: (usize, usize),
    /// What the user should know (forces clamped).
    pub warnings: Vec<String>,
    /// Notes: sheets with no room for the 100 mm reference square.
    pub notes: Vec<String>,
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

/// Check every operation's force against the device's force levels: a force the device cannot
/// send is an error, or with `clamp_forces` a warning (returned) and the nearest level is sent.
pub fn check_forces(options: &PlotOptions) -> Result<Vec<String>, PlotError> {
    let device = &options.device;
    if !device.force_command {
        return Ok(Vec::new());
    }
    // A device that takes grams: `FS` is a whole number of grams, at least 1.
    let per_level = device.grams_per_force_level.unwrap_or(1.0);
    let max = match device.grams_per_force_level {
        Some(_) => device.max_force_level.unwrap_or(31),
        None => u32::MAX,
    };
    let m = &options.material;
    let mut warnings = Vec::new();
    for (operation, op) in [
        ("mountain", &m.mountain),
        ("valley", &m.valley),
        ("flat", &m.flat),
        ("cut", &m.cut),
    ] {
        let level = (op.force_g / per_level).round();
        let (what, limit, sent) = if level > max as f64 {
            (
                "above",
                format!(
                    "{max} levels x {per_level} g = {} g",
                    max as f64 * per_level
                ),
                max,
            )
        } else if level < 1.0 {
            let least = match device.grams_per_force_level {
                Some(g) => format!("level 1 = {g} g"),
                None => "1 g".to_string(),
            };
            ("below", least, 1)
        } else {
            continue;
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
        .filter(|s| s.kind != SegmentKind::BlankEdge)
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

/// Plan the jobs of a set of crease segments.
pub fn plan(segs: &[Segment], name: &str, options: &PlotOptions) -> Result<Plan, PlotError> {
    plan_with(segs, name, options, |_| {})
}

/// [`plan`], with `adjust` run on the sheet's (front, back, cut) jobs in the CP frame before
/// they are placed (the testcut adds its force ladder there).
pub(crate) fn plan_with(
    segs: &[Segment],
    name: &str,
    options: &PlotOptions,
    adjust: impl FnOnce(&mut [Job; 3]),
) -> Result<Plan, PlotError> {
    let warnings = check_forces(options)?;
    let sheet = options.sheet_mm;
    let m = options.margin_mm;
    if sheet.x <= 2.0 * m + options.overlap_mm || sheet.y <= 2.0 * m + options.overlap_mm {
        return Err(PlotError::SheetTooSmall {
            w: sheet.x,
            h: sheet.y,
            margin: m,
        });
    }
    let (front, back, cut) = stage::split(segs, &options.material, name, sheet, options.flip_axis);
    let mut three = [front, back, cut];
    adjust(&mut three);
    let [front, back, cut] = three;
    let (lo, hi) = segs
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
        });
    let usable = sheet - DVec2::splat(2.0 * m);
    let fits = (hi - lo).cmple(usable).all();
    // Per sheet: front, back, cut (the run order at the cutter).
    let (sheets, grid): (Vec<[Job; 3]>, (usize, usize)) = if fits {
        let offset = stage::place::centring(lo, hi, sheet);
        let place = |job| stage::place(job, offset);
        (vec![[place(front), place(back), place(cut)]], (1, 1))
    } else {
        let (cols, rows, _) = stage::tile::grid(lo, hi, usable, options.overlap_mm);
        if cols.saturating_mul(rows) > MAX_SHEETS {
            return Err(PlotError::TooManySheets {
                cols,
                rows,
                sheets: cols.saturating_mul(rows),
                w: sheet.x,
                h: sheet.y,
                margin: m,
                limit: MAX_SHEETS,
            });
        }
        use stage::tile::{Piece, tile_sheet};
        let outlines = stage::tile::outlines(&cut);
        let tiles =
            |job: &Job, piece| tile_sheet(job, (lo, hi), m, options.overlap_mm, piece, &outlines);
        let mark = stage::split::tool_of(&options.material.flat);
        let (f, b, c) = (
            tiles(&front, Piece::Front(mark)),
            tiles(&back, Piece::Back),
            tiles(&cut, Piece::Cuts),
        );
        let sheets = f
            .into_iter()
            .zip(b)
            .zip(c)
            .map(|((f, b), c)| [f, b, c])
            .collect();
        (sheets, (cols, rows))
    };
    let cut_tool = stage::split::tool_of(&options.material.cut);
    let mark = stage::split::tool_of(&options.material.flat);
    let order = stage::order::OrderOptions {
        max_join_turn_deg: options.device.max_join_turn_deg,
        park: DVec2::from_array(options.device.park_mm),
        ..stage::order::OrderOptions::default()
    };
    let mut prepared = Vec::new();
    for [f, b, c] in sheets {
        // A tile with nothing of the part on it gets no jobs.
        let has_part = |job: &Job| {
            job.layers
                .iter()
                .any(|l| l.cut_by_device && !l.paths.is_empty())
        };
        if !(has_part(&f) || has_part(&b) || has_part(&c)) {
            continue;
        }
        // Everything of the part in the front's frame, and mirrored for the back's.
        let part: Vec<crate::job::Path> = [&f, &b, &c]
            .iter()
            .flat_map(|j| j.layers.iter().filter(|l| l.cut_by_device))
            .flat_map(|l| l.paths.iter().cloned())
            .collect();
        let flip = |mut p: crate::job::Path| {
            for q in &mut p.points {
                *q = stage::place::mirror_point(*q, sheet, options.flip_axis);
            }
            p
        };
        let part_back: Vec<crate::job::Path> = part.iter().cloned().map(flip).collect();
        let register = |job, part: &[crate::job::Path]| {
            stage::register(job, m, cut_tool.clone(), mark.clone(), part)
        };
        prepared.push(stage::perforate(register(f, &part)));
        prepared.push(stage::perforate(register(stage::mirror(b), &part_back)));
        // The cut runs with the sheet still face down after the back: the back's frame.
        if has_part(&c) {
            let mut c = stage::mirror(c);
            let (tabs, width) = (options.material.tabs, options.material.tab_width_mm);
            for l in c
                .layers
                .iter_mut()
                .filter(|l| l.role == crate::job::Role::Cut)
            {
                l.paths = l
                    .paths
                    .iter()
                    .flat_map(|p| stage::outline::with_tabs(p, tabs, width))
                    .collect();
            }
            prepared.push(stage::perforate(c));
        }
    }
    let strokes: usize = prepared
        .iter()
        .flat_map(|j| j.layers.iter().filter(|l| l.cut_by_device))
        .map(|l| l.paths.len())
        .sum();
    if strokes > options.max_strokes {
        return Err(PlotError::TooManyStrokes {
            strokes,
            sheets: prepared
                .iter()
                .filter(|j| j.step == crate::job::Step::Front)
                .count(),
            limit: options.max_strokes,
        });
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
    let notes = jobs
        .iter()
        .filter(|j| j.step == crate::job::Step::Front)
        .filter(|j| {
            !j.layers
                .iter()
                .any(|l| l.role == Role::Reference && l.paths.iter().any(|p| p.closed))
        })
        .map(|j| {
            format!(
                "{}: no corner of the sheet is free of the part for the 100 mm reference square; check the scale with the fold guide's 100 mm bar (tuckplot guide)",
                j.stem()
            )
        })
        .collect();
    Ok(Plan {
        jobs,
        lines,
        grid,
        warnings,
        notes,
    })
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

impl OutputFile {
    /// The fold guide written beside a plot's jobs, with its manifest line.
    pub fn guide(name: String, bytes: Vec<u8>) -> OutputFile {
        let entry = ManifestEntry {
            file: name.clone(),
            format: Format::Pdf,
            side: "guide".into(),
            tile: None,
            bytes: bytes.len(),
            dial_force_g: None,
            forces: Vec::new(),
            summary: None,
        };
        OutputFile { name, bytes, entry }
    }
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
    /// For a device without a force command: the force to set on its panel before this file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dial_force_g: Option<f64>,
    /// HPGL: the force each device layer sends, in run order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub forces: Vec<LayerForce>,
    /// Figures of the job (absent for the interchange DXF).
    #[serde(flatten)]
    pub summary: Option<JobSummary>,
}

/// The force a device layer sends.
#[derive(Debug, Clone, Serialize)]
pub struct LayerForce {
    /// The layer's role.
    pub layer: crate::job::Role,
    /// The profile's force, g.
    pub force_g: f64,
    /// What the file sends (`FS26`), or `panel` where the device takes no force command.
    pub sent: String,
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
/// extension, bytes, and the force to dial in first (panel-force devices).
type Rendered = (Format, Job, String, &'static str, Vec<u8>, Option<f64>);

/// The HPGL files of a job: one, or for a device without a force command one per run of
/// layers with the same force (`-1-350g`, `-2-180g`, ...), so each runs at its own setting.
fn hpgl_files(job: &Job, options: &PlotOptions) -> Result<Vec<Rendered>, PlotError> {
    let device = &options.device;
    let mut groups: Vec<Job> = Vec::new();
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
    {
        match groups.last_mut() {
            Some(g) if device.force_command || g.layers[0].tool.force == layer.tool.force => {
                g.layers.push(layer.clone())
            }
            _ => groups.push(Job {
                layers: vec![layer.clone()],
                ..job.clone()
            }),
        }
    }
    if groups.len() <= 1 {
        let bytes = write::hpgl::write(job, device)?.into_bytes();
        let dial = (!device.force_command)
            .then(|| groups.first().map(|g| g.layers[0].tool.force))
            .flatten();
        return Ok(vec![(
            Format::Hpgl,
            job.clone(),
            String::new(),
            "hpgl",
            bytes,
            dial,
        )]);
    }
    groups
        .into_iter()
        .enumerate()
        .map(|(k, g)| {
            let force = g.layers[0].tool.force;
            let bytes = write::hpgl::write(&g, device)?.into_bytes();
            let suffix = format!("-{}-{}g", k + 1, force);
            Ok((Format::Hpgl, g, suffix, "hpgl", bytes, Some(force)))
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
            let one = |ext, bytes| (format, job.clone(), String::new(), ext, bytes, None);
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
            outputs.push((Format::Pdf, job.clone(), String::new(), "pdf", pdf, None));
        }
        // Manifest order follows the requested formats.
        outputs.sort_by_key(|(f, ..)| formats.iter().position(|x| x == f));
        for (format, part, suffix, ext, bytes, dial_force_g) in outputs {
            let file = format!("{}{suffix}.{ext}", job.stem());
            files.push(OutputFile {
                entry: ManifestEntry {
                    file: file.clone(),
                    format,
                    side: job.step.as_str().into(),
                    tile: job.tile.map(|t| t.name()),
                    bytes: bytes.len(),
                    dial_force_g,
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
                side: "crease_pattern".into(),
                tile: None,
                bytes: bytes.len(),
                dial_force_g: None,
                forces: Vec::new(),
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
    /// The jobs in the order a person runs them, with what to do before each.
    pub run_order: Vec<RunStep>,
    /// Every file.
    pub files: Vec<ManifestEntry>,
}

/// One job of the run order.
#[derive(Debug, Clone, Serialize)]
pub struct RunStep {
    /// The job's file stem (`name-front`, `name-back-A1`, ...).
    pub job: String,
    /// `front`, `back` or `cut`.
    pub step: crate::job::Step,
    /// What the person at the cutter does.
    pub what: String,
}

/// The run order of a plan's jobs (front, back, cut of each sheet in turn).
pub fn run_order(plan: &Plan) -> Vec<RunStep> {
    plan.jobs
        .iter()
        .map(|job| {
            let axis = match job.flip_axis {
                FlipAxis::Vertical => "its vertical centre line",
                FlipAxis::Horizontal => "its horizontal centre line",
            };
            let what = match job.step {
                crate::job::Step::Front => {
                    "load the sheet face up: pin holes, then the front's scores".to_string()
                }
                crate::job::Step::Back => format!(
                    "turn the sheet over {axis} and put the pin holes back on the pins: check marks first (they must fall on the holes), then the back's scores"
                ),
                crate::job::Step::Cut => {
                    "leave the sheet as it lies (face down): cut the part free".to_string()
                }
            };
            RunStep {
                job: job.stem(),
                step: job.step,
                what,
            }
        })
        .collect()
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
            run_order: run_order(plan),
            files: files.iter().map(|f| f.entry.clone()).collect(),
        }
    }

    /// The job files an earlier manifest (its JSON text) lists: the outputs a new plot into the
    /// same folder removes when it does not make them again. Only plain names with the
    /// extensions a plot writes are taken, so a manifest someone else put there cannot name a
    /// file that is not an output.
    pub fn listed_files(json: &str) -> Vec<String> {
        let Ok(value) = serde_json::from_str::<serde_json::Value>(json) else {
            return Vec::new();
        };
        let Some(files) = value.get("files").and_then(|f| f.as_array()) else {
            return Vec::new();
        };
        files
            .iter()
            .filter_map(|f| f.get("file")?.as_str())
            .filter(|n| crate::name::check(n).is_ok())
            .filter(|n| {
                [".dxf", ".hpgl", ".pdf", ".svg"]
                    .iter()
                    .any(|e| n.ends_with(e))
            })
            .map(str::to_string)
            .collect()
    }
}
