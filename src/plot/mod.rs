//! The fabrication pipeline of a built model: crease pattern -> jobs (split, place or tile,
//! mirror, register, perforate, order) -> files (DXF, HPGL, PDF, SVG) with a manifest.
//!
//! * here: the options, the errors, the plan (which jobs, on which sheets, in which order);
//! * `checks.rs`: what must hold before planning (a plottable model, forces, budgets);
//! * `files.rs`: the files of a plan; `manifest.rs`: the manifest and the run order.

use crate::crease::CreaseKind;
use crate::job::{FlipAxis, Job, Path, Role, Segment, Step};
use crate::model::Model;
use crate::parallel::parallel_map;
use crate::profile::{Device, Material};
use crate::stage;
use crate::write::WriteError;
use glam::DVec2;
use thiserror::Error;

mod checks;
mod files;
mod manifest;

pub use crate::write::Format;
pub use crate::write::LayerForce;
pub use checks::{
    MAX_SEGMENTS, MAX_SHEETS, MAX_STROKES, VS_STEP_MM_S, check_forces, check_plottable,
    check_resolution, check_sheet_fits, check_size, check_speeds,
};
pub use files::{OutputFile, render};
pub use manifest::{Manifest, ManifestEntry, RunStep, run_order};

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

impl PlotOptions {
    /// A plot with this material and device on the default sheet, margin and glue band, the
    /// back flipped about the vertical axis, forces refused out of range.
    pub fn new(material: Material, device: Device) -> PlotOptions {
        PlotOptions {
            material,
            device,
            sheet_mm: DVec2::from(DEFAULT_SHEET_MM),
            flip_axis: FlipAxis::Vertical,
            margin_mm: DEFAULT_MARGIN_MM,
            overlap_mm: OVERLAP_MM,
            clamp_forces: false,
            max_strokes: MAX_STROKES,
        }
    }
}

/// Why a model cannot be plotted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlotError {
    /// The crease pattern is invalid (overlaps, crossings, flipped triangles).
    #[error(
        "invalid_crease_pattern: the crease pattern is INVALID: {0} (see `tuckplot inspect`); nothing to plot"
    )]
    InvalidPattern(String),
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
    /// The sheet does not fit the device (checked before any work where HPGL is written).
    #[error(
        "sheet_outside_device: a sheet of {w} x {h} mm does not fit device {device} ({rw} x {rh} mm); use a smaller --sheet (a larger pattern is tiled onto it)"
    )]
    SheetOutsideDevice {
        /// Sheet width.
        w: f64,
        /// Sheet height.
        h: f64,
        /// The device.
        device: String,
        /// Its range.
        rw: f64,
        /// Its range.
        rh: f64,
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
    /// No placement of the tile seams glues a pair of pieces off the scored creases.
    #[error(
        "no_seam_placement: on sheets of {w} x {h} mm no placement of the seams gives pieces {a} and {b} {min} mm of glue lap clear of the scored creases (the most: {lap_mm:.1} mm); use another --sheet (a glued crease cannot fold)"
    )]
    NoSeamPlacement {
        /// One piece of the pair.
        a: String,
        /// The other.
        b: String,
        /// The most lap the search found for them, mm.
        lap_mm: f64,
        /// The least it needs ([`stage::seams::MIN_LAP_MM`]).
        min: f64,
        /// Sheet width.
        w: f64,
        /// Sheet height.
        h: f64,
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
    /// A profile speed below the device's smallest speed step.
    #[error(
        "speed_out_of_range: profile {profile}: the {operation} speed of {speed_mm_s} mm/s is below what device {device} can send (VS1 = 10 mm/s; VS takes whole cm/s); change the profile's {operation}.speed_mm_s"
    )]
    SpeedOutOfRange {
        /// The material profile.
        profile: String,
        /// `mountain`, `valley`, `flat` or `cut`.
        operation: &'static str,
        /// The profile's speed.
        speed_mm_s: f64,
        /// The device.
        device: String,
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
        "too_many_strokes: the plot would send {strokes} strokes to the cutter (crease lines, seam cuts and marks on {sheets} sheet(s)), over the limit of {limit}; use a larger --sheet, a profile with longer perforation dashes, or a design with fewer rings or a lower order N"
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
    pub lines: Vec<Segment>,
    /// Columns and rows of tiles (1 x 1 when the pattern fits).
    pub grid: (usize, usize),
    /// The pieces when tiled, with the pattern's bounding-box minimum (CP frame).
    pub tiling: Option<(stage::seams::Tiling, DVec2)>,
    /// What the user should know (forces clamped).
    pub warnings: Vec<String>,
    /// Notes: sheets with no room for the 100 mm reference square.
    pub notes: Vec<String>,
    /// The thickness solve the scores were placed by (the fold guide draws them there).
    pub thickness: stage::thickness::Thickness,
}

/// The segments of the full crease pattern.
pub fn segments(model: &Model) -> Vec<Segment> {
    Segment::all(&model.pattern)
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
    let mut warnings = check_forces(options)?;
    warnings.extend(check_speeds(options)?);
    let sheet = options.sheet_mm;
    let m = options.margin_mm;
    if sheet.x <= 2.0 * m + options.overlap_mm || sheet.y <= 2.0 * m + options.overlap_mm {
        return Err(PlotError::SheetTooSmall {
            w: sheet.x,
            h: sheet.y,
            margin: m,
        });
    }
    let ((front, back, cut), closure) =
        stage::scored_split_with(segs, &options.material, name, sheet, options.flip_axis);
    if !closure.optimal() {
        warnings.push(closure_stopped(&closure));
    }
    let mut three = [front, back, cut];
    adjust(&mut three);
    let (sheets, tiling) = lay_out(segs, three, options)?;
    let grid = tiling.as_ref().map_or((1, 1), |t| t.0.grid);
    let mut untabbed = Vec::new();
    let prepared: Vec<Job> = sheets
        .into_iter()
        .flat_map(|jobs| prepare(jobs, options, &mut untabbed))
        .collect();
    if !untabbed.is_empty() {
        let m = &options.material;
        warnings.push(format!(
            "{} closed cut(s) (the shortest {:.1} mm) are too short for {} tabs of {} mm and are cut whole: the part comes free on the mat",
            untabbed.len(),
            untabbed.iter().copied().fold(f64::INFINITY, f64::min),
            m.tabs,
            m.tab_width_mm
        ));
    }
    let strokes: usize = prepared
        .iter()
        .flat_map(|j| j.layers.iter().filter(|l| l.cut_by_device))
        .map(|l| l.paths.len())
        .sum();
    if strokes > options.max_strokes {
        return Err(PlotError::TooManyStrokes {
            strokes,
            sheets: prepared.iter().filter(|j| j.step == Step::Front).count(),
            limit: options.max_strokes,
        });
    }
    let order = stage::order::OrderOptions {
        max_join_turn_deg: options.device.motion.max_join_turn_deg,
        park: DVec2::from_array(options.device.motion.park_mm),
        ..stage::order::OrderOptions::default()
    };
    // Ordering dominates on big jobs, and the jobs are independent: one per core.
    let jobs = parallel_map(prepared, |job| stage::order::order_with(job, &order));
    let lines = segs
        .iter()
        .filter(|s| s.kind != CreaseKind::BlankEdge)
        .copied()
        .collect();
    let notes = no_reference_square(&jobs);
    Ok(Plan {
        jobs,
        lines,
        grid,
        tiling,
        warnings,
        notes,
        thickness: closure,
    })
}

/// What the user is told when the thickness solve stopped at its work budget: the scores are
/// where its last feasible point put them, and the worst misfits say how far that got.
fn closure_stopped(closure: &stage::thickness::Thickness) -> String {
    let worst = |after: bool| {
        closure
            .vertices()
            .iter()
            .map(|v| if after { v.after.mm() } else { v.before.mm() })
            .fold(0.0, f64::max)
    };
    format!(
        "the thickness solve of this pattern stopped at its work budget ({:e} multiply-adds) before its optimum: the scores are shifted as far as it got (the worst vertex misses closing by {:.3} mm, {:.3} mm with the scores on the crease lines)",
        stage::thickness::solve::WORK_BUDGET,
        worst(true),
        worst(false)
    )
}

/// The tiles (columns, rows) a pattern spanning `(lo, hi)` needs on `sheet` inside `margin`,
/// tiles overlapping by `overlap`; `None` when it fits one sheet.
pub fn tile_grid(
    (lo, hi): (DVec2, DVec2),
    sheet: DVec2,
    margin: f64,
    overlap: f64,
) -> Option<(usize, usize)> {
    let usable = sheet - DVec2::splat(2.0 * margin);
    if (hi - lo).cmple(usable).all() {
        return None;
    }
    let (cols, rows, _) = stage::tile::grid(lo, hi, usable, overlap);
    Some((cols, rows))
}

/// The (front, back, cut) jobs of every sheet, in the sheet frame: placed in the middle of one
/// sheet when the pattern fits, else tiled (with the pieces and the bounding-box minimum).
#[allow(clippy::type_complexity)]
fn lay_out(
    segs: &[Segment],
    [front, back, cut]: [Job; 3],
    options: &PlotOptions,
) -> Result<(Vec<[Job; 3]>, Option<(stage::seams::Tiling, DVec2)>), PlotError> {
    let (sheet, m) = (options.sheet_mm, options.margin_mm);
    let (lo, hi) = segs
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.a).min(s.b), hi.max(s.a).max(s.b))
        });
    let Some((cols, rows)) = tile_grid((lo, hi), sheet, m, options.overlap_mm) else {
        let offset = stage::place::centring(lo, hi, sheet);
        let place = |job| stage::place(job, offset);
        return Ok((vec![[place(front), place(back), place(cut)]], None));
    };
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
    use stage::tile::{TileJob, tile_sheet};
    let outlines = stage::tile::outlines(&cut);
    let usable = sheet - DVec2::splat(2.0 * m);
    let tiling = stage::seams::layout(
        segs,
        &outlines,
        (lo, hi),
        (cols, rows),
        usable,
        options.overlap_mm,
    )
    .map_err(|short| PlotError::NoSeamPlacement {
        a: short.pair.0.name(),
        b: short.pair.1.name(),
        lap_mm: short.lap_mm.max(0.0),
        min: stage::seams::MIN_LAP_MM,
        w: sheet.x,
        h: sheet.y,
    })?;
    let tiles = |job: &Job, kind| tile_sheet(job, &tiling, m, kind, &outlines);
    let mark = stage::split::tool_of(&options.material.flat);
    let (f, b, c) = (
        tiles(&front, TileJob::Front(mark)),
        tiles(&back, TileJob::Back),
        tiles(&cut, TileJob::Cuts),
    );
    let sheets = f
        .into_iter()
        .zip(b)
        .zip(c)
        .map(|((f, b), c)| [f, b, c])
        .collect();
    Ok((sheets, Some((tiling, lo))))
}

/// One sheet's jobs as the cutter runs them: the front and the mirrored back registered and
/// perforated, then the cut (with its tabs) in the back's frame, since it runs with the sheet
/// still face down. A tile with nothing of the part on it gets no jobs; one with no cut gets no
/// cut job.
fn prepare([f, b, c]: [Job; 3], options: &PlotOptions, untabbed: &mut Vec<f64>) -> Vec<Job> {
    let has_part = |job: &Job| {
        job.layers
            .iter()
            .any(|l| l.cut_by_device && !l.paths.is_empty())
    };
    if !(has_part(&f) || has_part(&b) || has_part(&c)) {
        return Vec::new();
    }
    let cut_tool = stage::split::tool_of(&options.material.cut);
    let mark = stage::split::tool_of(&options.material.flat);
    // Everything of the part in the front's frame, and mirrored for the back's.
    let part: Vec<Path> = [&f, &b, &c]
        .iter()
        .flat_map(|j| j.layers.iter().filter(|l| l.cut_by_device))
        .flat_map(|l| l.paths.iter().cloned())
        .collect();
    let flip = |mut p: Path| {
        for q in &mut p.points {
            *q = stage::place::mirror_point(*q, options.sheet_mm, options.flip_axis);
        }
        p
    };
    let part_back: Vec<Path> = part.iter().cloned().map(flip).collect();
    let register = |job, part: &[Path]| {
        stage::register(job, options.margin_mm, cut_tool.clone(), mark.clone(), part)
    };
    let mut jobs = vec![
        stage::perforate(register(f, &part)),
        stage::perforate(register(stage::mirror(b), &part_back)),
    ];
    if has_part(&c) {
        let mut c = stage::mirror(c);
        let (tabs, width) = (options.material.tabs, options.material.tab_width_mm);
        for l in c.layers.iter_mut().filter(|l| l.role == Role::Cut) {
            untabbed.extend(
                l.paths
                    .iter()
                    .filter(|p| p.closed && tabs > 0 && !stage::outline::takes_tabs(p, tabs, width))
                    .map(|p| p.length()),
            );
            l.paths = l
                .paths
                .iter()
                .flat_map(|p| stage::outline::with_tabs(p, tabs, width))
                .collect();
        }
        jobs.push(stage::perforate(c));
    }
    jobs
}

/// Notes for the front jobs with no corner free for the 100 mm reference square.
fn no_reference_square(jobs: &[Job]) -> Vec<String> {
    jobs.iter()
        .filter(|j| j.step == Step::Front)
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
        .collect()
}
