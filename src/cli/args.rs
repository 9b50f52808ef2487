//! The command line: its subcommands (clap); each one's arguments are beside its `run`.

use super::export::ExportArgs;
use super::fit::FitArgs;
use super::guide::GuideArgs;
use super::inspect::InspectArgs;
use super::load::LoadArgs;
use super::plot::PlotArgs;
use super::profiles::ProfilesArgs;
use super::studio::StudioArgs;
use super::testcut::TestcutArgs;
use clap::{Parser, Subcommand};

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
    /// Will it hold? The folded part under a load on its top faces, standing on the floor: the
    /// deflection, the collapse load, the load-deflection curve and the most strained creases.
    Load(LoadArgs),
}
