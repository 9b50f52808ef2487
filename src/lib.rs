//! # tuckplot
//!
//! A fabrication pipeline for cutting plotters: tucked axisymmetric origami made of triangular
//! facets (the method of "A Computational Design Method for Tucking Axisymmetric Origami
//! Consisting of Triangular Facets"), specified in `shared/design/geometry.md` (cited as S1..S18).
//!
//! Data flows one way:
//!
//! ```text
//!  samples/*.toml
//!       |  design      file -> validated Design (mm, radians; every field checked)
//!       v
//!    Design
//!       |  geometry    forward design (S3), edits (S4), unfold (S5),
//!       v              angle sums (S6), blank / overlap regions (S7)
//!     Strip (P_i, p_i) + regions
//!       |  tuck        fins for closed blank regions: trilateration, flap / tuck,
//!       v              tips, penetration test, search (S8, S10, S11, S12)
//!     Fins
//!       |  crease      2N copies as one mesh, creases with fold angle and M / V / F (S9, S10)
//!       v
//!  CreasePattern ----> report (inspect table, --json), preview (OBJ)
//!       |  stage       split / place or tile / mirror / register / perforate / order:
//!       v              Job -> Job (driven by `plot`, tool settings from `profile`)
//!      Job  -------->  write (dxf, hpgl, pdf, svg); guide (fold-guide PDF);
//!                      interchange (FOLD, SVG, ORIPA .cp, OBJ, STL from the crease pattern)
//! ```
//!
//! `geometry`, `tuck` and `crease` know nothing of files, sheets or plotters; `model` runs the
//! geometry pipeline of one design; `report` turns a model into the table and the JSON report,
//! `preview` into an OBJ file; `output` writes files atomically (and, with the user's seal and
//! record, trusts nothing a stranger left in a folder); `input` reads only regular files, and
//! `shown` bounds what a message echoes of them.
//! Inside, lengths are millimetres and angles radians; degrees appear only in `design` and
//! `report`.
//!
//! ```
//! // Build a design from its text and look at the result.
//! let text = "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [40.0, 36.0, 80.0, 90.0]\n";
//! let design = tuckplot::design::parse(std::path::Path::new("dome.toml"), text).unwrap();
//! let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
//! assert!(model.cp_valid() && model.regions.is_empty());
//! let report = tuckplot::Report::new(&design, &model);
//! assert_eq!(report.creases["boundary"], 16); // the outline edge p3 p4 in each of 2N halves
//! ```

#![warn(missing_docs)]

pub mod chart;
pub mod command;
pub mod crease;
pub mod design;
pub mod fit;
pub mod geometry;
pub mod guide;
pub mod input;
pub mod interchange;
pub mod job;
pub mod mechanics;
pub mod model;
pub mod name;
pub mod output;
mod parallel;
pub mod plot;
pub mod png;
pub mod preview;
pub mod profile;
pub mod render;
pub mod report;
pub mod seeded;
pub mod shown;
pub mod spatial;
pub mod stage;
pub mod strong;
pub mod studio;
pub mod testcut;
pub mod tolerance;
pub mod tuck;
pub mod write;

#[cfg(test)]
mod test_support;

pub use design::{Design, DesignError};
pub use model::{BuildError, BuildPlace, Model, ModelOptions, Warning, build};
pub use report::Report;
pub use tolerance::Tolerances;
