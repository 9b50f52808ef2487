//! Fabrication stages: the crease pattern becomes plotter jobs. `split` starts from the crease
//! segments; every other stage is `Job -> Job` (or `Vec<Job> -> Vec<Job>`) and can be tested on
//! a hand-made job.
//!
//! ```text
//! segments --split--> front, back (CP frame) --place--> sheet frame --mirror(back)-->
//!   --register--> --perforate--> --tile--> --order--> jobs for the writers
//! ```

pub mod order;
pub mod perforate;
pub mod place;
pub mod register;
pub mod split;
pub mod summary;
pub mod tile;

pub use order::order;
pub use perforate::perforate;
pub use place::{PlaceError, mirror, place};
pub use register::register;
pub use split::{Segment, SegmentKind, split};
pub use summary::{JobSummary, summarize};
pub use tile::tile;
