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
//!       |  stage       split / mirror / register / style / tile / order: Job -> Job (later)
//!       v
//!      Job  -------->  write (dxf, hpgl, pdf, ...; later)
//! ```
//!
//! `geometry`, `tuck` and `crease` know nothing of files, sheets or plotters; `model` runs the
//! geometry pipeline of one design; `report` turns a model into the table and the JSON report,
//! `preview` into an OBJ file; `output` writes files atomically.
//! Inside, lengths are millimetres and angles radians; degrees appear only in `design` and
//! `report`.

pub mod crease;
pub mod design;
pub mod geometry;
pub mod model;
pub mod output;
pub mod preview;
pub mod report;
pub mod tolerance;
pub mod tuck;

pub use design::{Design, DesignError};
pub use model::{BuildError, Model, ModelOptions, Warning, build};
pub use report::Report;
pub use tolerance::Tolerances;
