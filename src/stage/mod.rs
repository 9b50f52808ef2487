//! Fabrication stages: the crease pattern becomes plotter jobs. `split` starts from the crease
//! segments; every other stage is `Job -> Job` (or `Vec<Job> -> Vec<Job>`) and can be tested on
//! a hand-made job.
//!
//! ```text
//! segments --split--> front, back, cut (CP frame, whole scores that know their crease)
//!   --stop_short, double_score, thickness (front, back; relief holes in the cut)-->
//!   --place or tile--> sheet frame(s)
//!   --mirror(back, cut)--> --register(front, back)--> --perforate--> --order--> jobs
//! ```
//!
//! Run order at the cutter: front (pin holes, then scores), back after the flip (check marks,
//! then scores), then cut with the sheet still face down.
//!
//! Ordering comes after perforation, so the order may cut a perforated crease in pieces where
//! that saves travel (ordering whole creases and dashing them afterwards costs more pen-up
//! travel: `docs/ordering.md`).

pub mod double_score;
pub mod lettering;
pub mod order;
pub mod outline;
pub mod perforate;
pub mod place;
pub mod region;
pub mod register;
pub mod seams;
pub mod split;
pub mod stop_short;
pub mod summary;
pub mod thickness;
pub mod tile;

pub use double_score::double_score;
pub use order::order;
pub use perforate::perforate;
pub use place::{mirror, place};
pub use register::register;
pub use split::split;
pub use stop_short::StopShort;
pub use summary::{JobSummary, summarize};
pub use tile::tile;

/// The split of a crease pattern with its scores finished: [`split()`], then [`StopShort`],
/// [`double_score()`] and the [`thickness`] shifts on the front and the back; the cut is the
/// outline as split makes it, with the profile's relief holes.
pub fn scored_split(
    segments: &[crate::job::Segment],
    material: &crate::profile::Material,
    name: &str,
    sheet_mm: glam::DVec2,
    flip_axis: crate::job::FlipAxis,
) -> (crate::job::Job, crate::job::Job, crate::job::Job) {
    let (jobs, _) = scored_split_with(segments, material, name, sheet_mm, flip_axis);
    jobs
}

/// [`scored_split`] and the thickness solve it placed the scores by (whether it reached its
/// optimum within its work budget is the plot's to say).
pub fn scored_split_with(
    segments: &[crate::job::Segment],
    material: &crate::profile::Material,
    name: &str,
    sheet_mm: glam::DVec2,
    flip_axis: crate::job::FlipAxis,
) -> (
    (crate::job::Job, crate::job::Job, crate::job::Job),
    thickness::Thickness,
) {
    let (front, back, cut) = split(segments, material, name, sheet_mm, flip_axis);
    let stop = StopShort::new(segments, material);
    let thick = thickness::Thickness::new(segments, material);
    let finish = |job| double_score(stop.apply(job, material), material);
    let mut sides = thick.apply(vec![finish(front), finish(back)]).into_iter();
    let (front, back) = (sides.next().expect("front"), sides.next().expect("back"));
    let cut = thick.relieve(cut, material);
    ((front, back, cut), thick)
}
