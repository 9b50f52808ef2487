//! The manifest of a plot (`manifest.json`): the files, their figures and the run order.

use super::{Format, OutputFile, Plan, PlotOptions};
use crate::job::FlipAxis;
use crate::stage::JobSummary;
use serde::Serialize;

/// A manifest line.
#[derive(Debug, Clone, Serialize)]
pub struct ManifestEntry {
    /// File name.
    pub file: String,
    /// Format.
    pub format: Format,
    /// What the file is.
    pub side: FileSide,
    /// Tile name, if tiled.
    pub tile: Option<String>,
    /// Size in bytes.
    pub bytes: usize,
    /// SHA-256 of the file, hex (`sha256sum` checks it).
    pub sha256: String,
    /// For a device without a force command: the force to set on its panel before this file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dial_force_g: Option<f64>,
    /// For a device with one tool holder: the tool to put in before this file.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub holder_tool: Option<String>,
    /// HPGL: the force each device layer sends, in run order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub forces: Vec<crate::write::LayerForce>,
    /// Figures of the job (absent for the interchange DXF).
    #[serde(flatten)]
    pub summary: Option<JobSummary>,
}

/// What a file of a plot is: a job of one side of a sheet, the interchange crease pattern or
/// the fold guide.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FileSide {
    /// The front job.
    Front,
    /// The back job.
    Back,
    /// The cut job.
    Cut,
    /// The whole crease pattern for CAD (DXF).
    CreasePattern,
    /// The fold guide (PDF).
    Guide,
}

impl From<crate::job::Step> for FileSide {
    fn from(step: crate::job::Step) -> FileSide {
        match step {
            crate::job::Step::Front => FileSide::Front,
            crate::job::Step::Back => FileSide::Back,
            crate::job::Step::Cut => FileSide::Cut,
        }
    }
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
    /// The pieces of a tiled part (empty when it fits one sheet).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pieces: Vec<PieceEntry>,
    /// The jobs in the order a person runs them, with what to do before each.
    pub run_order: Vec<RunStep>,
    /// Every file.
    pub files: Vec<ManifestEntry>,
}

/// A piece of a tiled part, in the crease pattern's frame with its origin at the pattern's
/// bounding-box minimum (`inspect --json`'s `bbox_cp_mm[0]`), mm.
#[derive(Debug, Clone, Serialize)]
pub struct PieceEntry {
    /// Its name, on the material and in its files' names.
    pub id: String,
    /// The part of the pattern it carries: `[x0, y0, x1, y1]`.
    pub rect_mm: [f64; 4],
    /// Its glue laps (plain material under the neighbour named in `under`).
    pub laps_mm: Vec<LapEntry>,
}

/// A glue lap of a piece.
#[derive(Debug, Clone, Serialize)]
pub struct LapEntry {
    /// `[x0, y0, x1, y1]`, the frame of [`PieceEntry::rect_mm`].
    pub rect_mm: [f64; 4],
    /// The piece glued over it.
    pub under: String,
}

/// The manifest's pieces of a plan.
fn pieces(plan: &Plan) -> Vec<PieceEntry> {
    let Some((tiling, origin)) = &plan.tiling else {
        return Vec::new();
    };
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    let rect = |r: &crate::stage::seams::Rect| {
        let (a, b) = (r.lo - *origin, r.hi - *origin);
        [a.x, a.y, b.x, b.y].map(round)
    };
    tiling
        .pieces
        .iter()
        .map(|p| PieceEntry {
            id: p.id.name(),
            rect_mm: rect(&p.body),
            laps_mm: p
                .laps
                .iter()
                .map(|l| LapEntry {
                    rect_mm: rect(&l.rect),
                    under: l.under.name(),
                })
                .collect(),
        })
        .collect()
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
            pieces: pieces(plan),
            run_order: run_order(plan),
            files: files.iter().map(|f| f.entry.clone()).collect(),
        }
    }
}
