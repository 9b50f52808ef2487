//! Fabrication stages: the crease pattern becomes plotter jobs. `split` starts from the crease
//! segments; every other stage is `Job -> Job` (or `Vec<Job> -> Vec<Job>`) and can be tested on
//! a hand-made job.
//!
//! ```text
//! segments --split--> front, back, cut (CP frame) --place or tile--> sheet frame(s)
//!   --mirror(back, cut)--> --register(front, back)--> --perforate--> --order--> jobs
//! ```
//!
//! Run order at the cutter: front (pin holes, then scores), back after the flip (check marks,
//! then scores), then cut with the sheet still face down.
//!
//! Ordering comes after perforation, so the order may cut a perforated crease in pieces where
//! that saves travel (ordering whole creases and dashing them afterwards costs more pen-up
//! travel: `docs/ordering.md`).

pub mod lettering;
pub mod order;
pub mod outline;
pub mod perforate;
pub mod place;
pub mod region;
pub mod register;
pub mod seams;
pub mod split;
pub mod summary;
pub mod tile;

pub use order::order;
pub use perforate::perforate;
pub use place::{mirror, place};
pub use register::register;
pub use split::split;
pub use summary::{JobSummary, summarize};
pub use tile::tile;
