//! The command line: what each subcommand takes (clap), and the small conversions of its
//! values.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use tuckplot::interchange::ExportFormat;
use tuckplot::job::FlipAxis;
use tuckplot::plot::Format;

/// Fabrication pipeline for tucked axisymmetric origami on cutting plotters.
#[derive(Parser)]
#[command(name = "tuckplot", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Turn a tucked design into plotter jobs: front (mountain scores, outline cut last) and
    /// mirrored back (valley scores), as DXF, HPGL and PDF, with a manifest.
    Plot(PlotArgs),
    /// A printable fold guide (PDF): cover with views and notes, the crease pattern at 1:1
    /// tiled over the paper (front, then the back mirrored), and an overview.
    Guide(GuideArgs),
    /// Export the crease pattern (FOLD, SVG, ORIPA .cp) or the folded shape (OBJ, STL).
    Export(ExportArgs),
    /// List the built-in material and device profiles, or show one.
    Profiles(ProfilesArgs),
    /// Score a small calibration pattern (a cut square with mountain and valley scores and a
    /// perforated line) for tuning a profile.
    Testcut(TestcutArgs),
    /// Build a design and print its vertices, regions, creases and sizes.
    Inspect(InspectArgs),
    /// Edit a design in the browser: drag vertices in 3D, see the crease pattern and tucks at
    /// once, save, plot (a local web page on 127.0.0.1 only).
    Studio(StudioArgs),
    /// Find a design of a family that folds to a target size from a sheet, tucks working: the
    /// best candidates as a table and the best as a commented design file.
    Fit(FitArgs),
}

#[derive(Subcommand)]
pub enum ProfilesCommand {
    /// Print the settings of a profile (material or device; built-in name or file).
    Show {
        /// The profile.
        name: String,
    },
}

/// The arguments of `tuckplot plot`.
#[derive(clap::Args)]
pub struct PlotArgs {
    /// The design file.
    pub design: PathBuf,
    /// Material profile: a built-in name (see `tuckplot profiles`) or a TOML file.
    #[arg(long)]
    pub profile: Option<String>,
    /// Device profile: a built-in name or a TOML file.
    #[arg(long)]
    pub device: Option<String>,
    /// Stock sheet: WxH in mm (500x500), in inches (12x12in, 12x24in: cutter mats) or a4,
    /// a3, a2.
    #[arg(long, value_name = "WxH")]
    pub sheet: Option<String>,
    /// The line the sheet is turned over for the back.
    #[arg(long, value_enum, default_value_t = FlipAxis::Vertical)]
    pub flip_axis: FlipAxis,
    /// Formats to write, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "dxf,hpgl,pdf,svg")]
    pub format: Vec<Format>,
    /// Output folder (default out/<name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Margin on every side of the sheet, mm.
    #[arg(long, default_value_t = tuckplot::plot::DEFAULT_MARGIN_MM)]
    pub margin_mm: f64,
    /// Also write the fold guide PDF (A4) beside the jobs.
    #[arg(long)]
    pub guide: bool,
    /// Send the nearest force the device has where the profile's is out of its range (a
    /// warning), instead of refusing.
    #[arg(long)]
    pub clamp_forces: bool,
    /// Leave this many micro-tabs uncut in every closed outline (the profile's `tabs`
    /// otherwise; 0 for none), so the part stays in the sheet until snipped.
    #[arg(long, value_name = "N")]
    pub tabs: Option<usize>,
}

/// The arguments of `tuckplot guide`.
#[derive(clap::Args)]
pub struct GuideArgs {
    /// The design file.
    pub design: PathBuf,
    /// Paper: a4, letter, a3 or WxH in mm.
    #[arg(long, default_value = "a4")]
    pub paper: String,
    /// Output file (default out/<name>/<name>-guide.pdf; `-` for standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The arguments of `tuckplot export`.
#[derive(clap::Args)]
pub struct ExportArgs {
    /// The design file.
    pub design: PathBuf,
    /// What to write.
    #[arg(long, value_enum)]
    pub format: ExportFormat,
    /// Output file (default out/<name>/<name>.<ext>; `-` for standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The arguments of `tuckplot studio`.
#[derive(clap::Args)]
pub struct StudioArgs {
    /// The design file to edit (saved in place).
    pub design: PathBuf,
    /// Port on 127.0.0.1 (0: any free one).
    #[arg(long, default_value_t = 0)]
    pub port: u16,
    /// Print the address but do not open a browser.
    #[arg(long)]
    pub no_open: bool,
}

/// The arguments of `tuckplot fit`.
#[derive(clap::Args)]
pub struct FitArgs {
    /// The shape family.
    #[arg(long, value_enum)]
    pub family: tuckplot::fit::Family,
    /// Order of symmetry N.
    #[arg(long)]
    pub order: usize,
    /// Stock sheet: WxH in mm, in inches (12x12in) or a4, a3, a2 (default 500x500, as plot's).
    #[arg(long, value_name = "WxH")]
    pub sheet: Option<String>,
    /// The device the design will be plotted on (as `plot --device`): the usable sheet is the
    /// smaller of the sheet and the device's range.
    #[arg(long, value_name = "NAME|FILE", default_value = tuckplot::plot::DEFAULT_DEVICE)]
    pub device: String,
    /// Folded size WIDTHxHEIGHT in mm: the footprint's width (its larger extent) and the height.
    #[arg(long)]
    pub size: String,
    /// Kept clear on every side of the sheet, mm (as `plot` keeps it).
    #[arg(long, default_value_t = tuckplot::plot::DEFAULT_MARGIN_MM)]
    pub margin_mm: f64,
    /// Which class every fin must be: tucked inside, a flap outside, or any that does not pass
    /// through the surface.
    #[arg(long, value_enum, default_value = "inside")]
    pub tucks: tuckplot::fit::TuckWish,
    /// The design file written (default out/<name>/<name>.toml).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Candidates shown.
    #[arg(long, default_value_t = tuckplot::fit::DEFAULT_TOP)]
    pub top: usize,
    /// Seed of the search's sampled start (the same seed gives the same result).
    #[arg(long, default_value_t = tuckplot::fit::DEFAULT_SEED)]
    pub seed: u64,
}

/// The arguments of `tuckplot profiles`.
#[derive(clap::Args)]
pub struct ProfilesArgs {
    #[command(subcommand)]
    pub what: Option<ProfilesCommand>,
}

/// The arguments of `tuckplot testcut`.
#[derive(clap::Args)]
pub struct TestcutArgs {
    /// Material profile to tune.
    #[arg(long, default_value = tuckplot::plot::DEFAULT_PROFILE)]
    pub profile: String,
    /// Device profile.
    #[arg(long, default_value = tuckplot::plot::DEFAULT_DEVICE)]
    pub device: String,
    /// Formats to write.
    #[arg(long, value_delimiter = ',', default_value = "dxf,hpgl,pdf,svg")]
    pub format: Vec<Format>,
    /// Output folder (default out/testcut-<profile>-<device>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Send the nearest force the device has where the profile's is out of its range.
    #[arg(long)]
    pub clamp_forces: bool,
}

/// The arguments of `tuckplot inspect`.
#[derive(clap::Args)]
pub struct InspectArgs {
    /// The design file (TOML, format = 1).
    pub design: PathBuf,
    /// Print the JSON report instead of the table.
    #[arg(long)]
    pub json: bool,
    /// With --json: add every edge of the full crease pattern as
    /// [x1, y1, x2, y2, kind, fold_deg] under "segments".
    #[arg(long, requires = "json")]
    pub segments: bool,
    /// Run the automatic search (S12) on this region and print its table (with --json: the
    /// search as JSON) instead of the report.
    #[arg(long, value_name = "REGION")]
    pub search: Option<String>,
    /// With --search: rank this class first ("tuck" or "flap").
    #[arg(long, value_name = "CLASS", requires = "search", value_parser = ["tuck", "flap"])]
    pub prefer: Option<String>,
    /// With --search: place the t-points by `extend` (only the roots vary).
    #[arg(long, requires = "search")]
    pub extend: bool,
    /// Write the folded mesh (surface and fins; creases grouped by kind) as Wavefront OBJ.
    #[arg(long, value_name = "FILE")]
    pub obj: Option<PathBuf>,
    /// Creases with |fold angle| below this many degrees count as almost flat (F).
    #[arg(long, default_value_t = 1.0, value_name = "DEG")]
    pub flat_deg: f64,
}
