//! The layer policy: which searches a layer gets for its size, where an earlier layer should
//! end, and the job ordered under both rules for that when it is small.
//!
//! The pen starts at the device origin and ends at the park position; both legs count. An
//! earlier layer has no park: the choice between its orders and the Lin-Kernighan search count
//! the leg from its last stroke to the nearest stroke end of the next layer, so it ends near
//! where the next one can start. Jobs of up to `EXIT_CHOICE_STROKES` strokes are also ordered
//! with the earlier layers ending towards the park, and the shorter of the two orders is kept.

use super::local_search::LIN_KERNIGHAN_STROKES;
use super::nearest::Grid;
use super::stroke::{Ends, OrientedStroke, ends_of, oriented, travel};
use super::{
    OrderOptions, greedy_edge, join::join, lin_kernighan, local_search, nearest::NearestEnds,
    nearest_neighbour, patching,
};
use crate::job::{Job, Path};
use glam::DVec2;

/// Layers of up to this many strokes get the matching-and-patching construction and have
/// every construction improved. Above it the extra searches cost more than they give: they
/// slow big plots down, and from the patched order the search can end longer than from nearest
/// neighbour (`docs/ordering.md`).
pub(super) const EVERY_CONSTRUCTION_STROKES: usize = 10_000;

/// Budget of the Lin-Kernighan descent: candidate evaluations per stroke (it usually ends, at
/// a local optimum, well inside it).
const LK_EVALUATIONS_PER_STROKE: usize = 1_000;

/// Layers of up to this many strokes get kicks after the Lin-Kernighan descent (one per
/// stroke, `KICK_EVALUATIONS_PER_STROKE` candidate evaluations each on average): on larger
/// layers their time grows faster than their gain (`docs/ordering.md`).
const KICK_STROKES: usize = 1_000;

/// Candidate evaluations per kick, on average.
const KICK_EVALUATIONS_PER_STROKE: usize = 300;

/// Jobs of up to this many strokes (and two device layers or more) are ordered with both
/// `LayerExit` rules, the shorter kept: ending an earlier layer near the next layer's nearest
/// stroke end can send a next layer that comes back to its start (a ring, as on the dome) on a
/// long drive to the park. The second ordering doubles the stage's work, hence the limit.
const EXIT_CHOICE_STROKES: usize = 1_000;

/// Next-layer stroke ends looked at per end for `LayerExit::TowardsPark`.
const EXIT_NEIGHBOURS: usize = 16;

/// How an earlier layer values the place where it ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum LayerExit {
    /// Near the next layer's nearest stroke end.
    NearNext,
    /// Near a stroke end of the next layer close to the park: right where the next layer
    /// comes back to its start before it parks (a closed round of strokes, such as a ring).
    TowardsPark,
}

/// Order the strokes of every device layer of a job.
pub fn order_with(job: Job, options: &OrderOptions) -> Job {
    let device_layers = job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .count();
    let strokes: usize = job.layers.iter().map(|l| l.paths.len()).sum();
    let all = 0..device_layers;
    if device_layers < 2 || strokes > EXIT_CHOICE_STROKES {
        return order_layers(job, options, LayerExit::NearNext, all, options.origin).0;
    }
    // Where an earlier layer should end depends on how the later ones go, which is not known
    // before they are ordered: the job is ordered under both rules and the shorter kept. (The
    // plot orders its jobs one per core already; this runs on the caller's thread.)
    let rule =
        |job: Job, exit: LayerExit| order_layers(job, options, exit, all.clone(), options.origin);
    let (near_next, end_a) = rule(job.clone(), LayerExit::NearNext);
    let (towards_park, end_b) = rule(job, LayerExit::TowardsPark);
    let total = |job: &Job, end: DVec2| {
        travel_of_layers(job, options.origin, device_layers) + end.distance(options.park)
    };
    if total(&towards_park, end_b) < total(&near_next, end_a) - 1e-9 {
        towards_park
    } else {
        near_next
    }
}

/// Pen-up travel from `origin` through the first `count` device layers (with strokes) of a
/// job, in their order, to the last stroke's end.
fn travel_of_layers(job: &Job, origin: DVec2, count: usize) -> f64 {
    let mut at = origin;
    let mut total = 0.0;
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
        .take(count)
    {
        for p in &layer.paths {
            let (a, b) = p.ends();
            total += at.distance(a);
            at = b;
        }
    }
    total
}

/// `order_with` under one rule for the ends of the earlier layers, on the device layers
/// (with strokes) numbered `which`, the pen starting at `at`; returns the job and where the
/// pen ends.
pub(super) fn order_layers(
    mut job: Job,
    options: &OrderOptions,
    exit: LayerExit,
    which: std::ops::Range<usize>,
    mut at: DVec2,
) -> (Job, DVec2) {
    // Device layers with strokes: the last of them parks (an empty last layer must not leave
    // the layer before it with a free end and an unplanned park leg).
    let device_layers: Vec<usize> = (0..job.layers.len())
        .filter(|&l| job.layers[l].cut_by_device && !job.layers[l].paths.is_empty())
        .collect();
    for (i, &l) in device_layers.iter().enumerate() {
        if !which.contains(&i) {
            continue;
        }
        // Where the next device layer's strokes end: an earlier layer should finish near one.
        let next_ends: Option<Vec<DVec2>> = device_layers.get(i + 1).map(|&m| {
            job.layers[m]
                .paths
                .iter()
                .flat_map(|p| {
                    let (a, b) = p.ends();
                    [a, b]
                })
                .collect()
        });
        let layer = &mut job.layers[l];
        let paths = join(
            std::mem::take(&mut layer.paths),
            options.max_join_turn_deg.to_radians(),
        );
        if paths.is_empty() {
            continue;
        }
        let ends = ends_of(&paths);
        // The last device layer parks; an earlier one ends where it likes (for the 2-opt and
        // Or-opt moves), or, for the choice between orders and the Lin-Kernighan search, where
        // the leg to the next layer's nearest stroke end is shortest. Past
        // LIN_KERNIGHAN_STROKES that costs more than it gives: a query per end into a layer
        // that may be a sparse outline far away.
        let park = next_ends.is_none().then_some(options.park);
        let next = next_ends
            .as_deref()
            .filter(|_| ends.len() <= LIN_KERNIGHAN_STROKES);
        let finish = match (exit, next) {
            (LayerExit::TowardsPark, Some(next)) if park.is_none() && !next.is_empty() => {
                towards_park_costs(&ends, next, options.park)
            }
            _ => finish_costs(&ends, park, next),
        };
        let seq = order_strokes(&ends, at, park, &finish, options);
        let mut slots: Vec<Option<Path>> = paths.into_iter().map(Some).collect();
        let mut ordered = Vec::with_capacity(slots.len());
        for s in seq {
            let mut p = slots[s.stroke].take().expect("each stroke once");
            if s.reversed {
                p.points.reverse();
            }
            ordered.push(p);
        }
        if layer.role == crate::job::Role::Cut {
            ordered = super::inside_first(ordered);
        }
        at = ordered.last().map_or(at, |p| p.ends().1);
        layer.paths = ordered;
    }
    (job, at)
}

/// The order of one layer's strokes `ends` from `at`: constructions (nearest neighbour, greedy
/// edge, and on layers of up to `EVERY_CONSTRUCTION_STROKES` strokes matching and patching),
/// improved by the local search and then the Lin-Kernighan search; the best of them all by
/// travel from `at` plus `finish` (the cost of ending at each end id, see `finish_costs`).
/// `park` is where the layer parks, if it does (the local search's last leg).
pub fn order_strokes(
    ends: &[Ends],
    at: DVec2,
    park: Option<DVec2>,
    finish: &[f64],
    options: &OrderOptions,
) -> Vec<OrientedStroke> {
    let cost = |s: &[OrientedStroke]| {
        let last = s.last().expect("strokes");
        travel(&oriented(s, ends), at, None) + finish[last.exit()]
    };
    // Local search ends in different optima from each construction, so on small layers each
    // is improved; on larger ones the cheaper of the first two.
    let every = ends.len() <= EVERY_CONSTRUCTION_STROKES;
    let near = NearestEnds::new(ends, options.neighbours.max(1));
    let mut candidates = vec![
        nearest_neighbour::order(ends, at),
        greedy_edge::order(ends, &near, at),
    ];
    if every {
        candidates.push(patching::order(&near, at, finish));
    }
    let costs: Vec<f64> = candidates.iter().map(|s| cost(s)).collect();
    let starts: Vec<usize> = if every {
        (0..candidates.len()).collect()
    } else if costs[1] < costs[0] {
        vec![1]
    } else {
        vec![0]
    };
    let kicks = if ends.len() <= KICK_STROKES {
        ends.len()
    } else {
        0
    };
    let effort = lin_kernighan::Effort {
        budget: LK_EVALUATIONS_PER_STROKE.saturating_mul(ends.len()),
        kicks,
        kick_budget: KICK_EVALUATIONS_PER_STROKE.saturating_mul(kicks),
    };
    for s in starts {
        let mut seq = candidates[s].clone();
        local_search::improve(&mut seq, ends, &near, at, park, options);
        // Then the Lin-Kernighan search (with kicks on small layers): from one improved order
        // it often finds nothing, from the other a few per cent.
        if ends.len() <= LIN_KERNIGHAN_STROKES {
            lin_kernighan::optimize(&mut seq, &near, at, finish, effort);
        }
        candidates.push(seq);
    }
    // Ties go to the earlier candidate (nearest neighbour first), so the choice is
    // reproducible.
    let best = (0..candidates.len())
        .map(|c| (cost(&candidates[c]), c))
        .min_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)))
        .map(|(_, c)| c)
        .expect("two constructions");
    candidates.swap_remove(best)
}

/// The cost of finishing a layer at each stroke end (end id `2k`: start of stroke `k`, `2k + 1`:
/// its end): the park leg for the last layer, otherwise the distance to the nearest stroke end
/// of the next layer (`next`), or nothing.
pub fn finish_costs(ends: &[Ends], park: Option<DVec2>, next: Option<&[DVec2]>) -> Vec<f64> {
    let points = ends.iter().flat_map(|e| [e.a, e.b]);
    match (park, next) {
        (Some(p), _) => points.map(|q| q.distance(p)).collect(),
        (None, Some(next)) if !next.is_empty() => {
            let grid = Grid::new(next);
            points.map(|q| grid.nearest_distance(next, q)).collect()
        }
        _ => vec![0.0; 2 * ends.len()],
    }
}

/// `LayerExit::TowardsPark` finish costs: from each stroke end, the least of the leg to a
/// next-layer stroke end `q` plus the leg from `q` to the park, over the `EXIT_NEIGHBOURS`
/// nearest `q`.
fn towards_park_costs(ends: &[Ends], next: &[DVec2], park: DVec2) -> Vec<f64> {
    let grid = Grid::new(next);
    let mut local = Vec::new();
    ends.iter()
        .flat_map(|e| [e.a, e.b])
        .map(|p| {
            grid.k_nearest(next, p, EXIT_NEIGHBOURS, |_| true, &mut local);
            local
                .iter()
                .map(|&(d2, q)| d2.sqrt() + next[q as usize].distance(park))
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::job::Role;
    use crate::test_support::{Rng, TestJob, tool};

    /// A 300 mm front job with these layers.
    fn job(layers: Vec<(Role, Vec<Path>)>) -> Job {
        layers
            .into_iter()
            .fold(
                TestJob::new("t", DVec2::splat(300.0)),
                |job, (role, paths)| job.layer(role, tool(1, 100.0), paths),
            )
            .build()
    }

    /// An empty last device layer does not take the park leg away from the layer before it
    /// (found by the travel benchmark: the layer before ended free, then drove to the park).
    #[test]
    fn an_empty_last_layer_does_not_change_the_order() {
        let mut rng = Rng::new(3);
        let scored: Vec<Path> = (0..40)
            .map(|_| {
                let a = DVec2::new(rng.mm_in_steps(300.0, 10.0), rng.mm_in_steps(300.0, 10.0));
                let dx = rng.mm_in_steps(300.0, 10.0) / 30.0;
                Path::open(vec![a, a + DVec2::new(dx, 3.0)])
            })
            .collect();
        let alone = super::super::order(job(vec![(Role::Mountain, scored.clone())]));
        let with_empty = super::super::order(job(vec![
            (Role::Mountain, scored),
            (Role::Flat, Vec::new()),
        ]));
        assert_eq!(alone.layers[0].paths, with_empty.layers[0].paths);
    }

    #[test]
    fn an_earlier_layer_ends_near_the_next_one() {
        // A row of 20 strokes with 1 mm gaps; the pen starts over the 13th. Right first and
        // back (59 mm, ending at x = 0) is 27 mm shorter than left first (86 mm, ending at
        // x = 99); with the leg to the next layer, which lies beyond x = 99, left first is
        // 72 mm shorter (91 against 163 mm).
        let row = (0..20)
            .map(|k| {
                let x = 5.0 * k as f64;
                Path::open(vec![DVec2::new(x, 0.0), DVec2::new(x + 4.0, 0.0)])
            })
            .collect();
        let next = (0..5)
            .map(|k| {
                let y = 2.0 * k as f64;
                Path::open(vec![DVec2::new(104.0, y), DVec2::new(106.0, y)])
            })
            .collect();
        let job = job(vec![(Role::Mountain, row), (Role::Valley, next)]);
        let options = OrderOptions {
            origin: DVec2::new(61.0, 0.0),
            park: DVec2::new(110.0, 0.0),
            ..OrderOptions::default()
        };
        let ordered = order_with(job, &options);
        let last = ordered.layers[0].paths.last().expect("strokes").ends().1;
        assert!(last.x > 95.0, "the first layer ends at {last}");
    }

    /// A layer past `EVERY_CONSTRUCTION_STROKES` strokes takes the paths of big layers: one
    /// construction, the two-level tour under the Lin-Kernighan search. It keeps every stroke
    /// once and is shorter than nearest neighbour.
    #[test]
    fn a_big_layer_keeps_its_strokes_and_is_shorter_than_nearest_neighbour() {
        let mut rng = Rng::new(11);
        let mut r = || rng.mm_in_steps(300.0, 10_000.0);
        let scored: Vec<Path> = (0..EVERY_CONSTRUCTION_STROKES + 500)
            .map(|_| {
                let a = DVec2::new(r(), r());
                let b = a + DVec2::new(r() / 100.0, r() / 100.0 + 0.5);
                Path::open(vec![a, b])
            })
            .collect();
        let ends = ends_of(&scored);
        let nearest_neighbour_travel = travel(
            &oriented(&nearest_neighbour::order(&ends, DVec2::ZERO), &ends),
            DVec2::ZERO,
            Some(DVec2::ZERO),
        );
        let key = |p: &Path| {
            let (a, b) = p.ends();
            let (a, b) = if (a.x, a.y) <= (b.x, b.y) {
                (a, b)
            } else {
                (b, a)
            };
            [a.x, a.y, b.x, b.y].map(f64::to_bits)
        };
        let mut before: Vec<_> = scored.iter().map(key).collect();
        let ordered = super::super::order(job(vec![(Role::Mountain, scored)]));
        let mut after: Vec<_> = ordered.layers[0].paths.iter().map(key).collect();
        before.sort_unstable();
        after.sort_unstable();
        assert_eq!(before, after, "the same strokes, each once");
        let ours = travel(
            &ends_of(&ordered.layers[0].paths),
            DVec2::ZERO,
            Some(DVec2::ZERO),
        );
        assert!(
            ours < nearest_neighbour_travel,
            "{ours} mm against nearest neighbour's {nearest_neighbour_travel}"
        );
    }

    /// A job is ordered under both `LayerExit` rules and the shorter kept. The dome's registered
    /// mountain scores followed by its outline (a ring that comes back to where it starts):
    /// ending the earlier layers towards the park is shorter there.
    #[test]
    fn the_shorter_exit_rule_is_kept() {
        let design = crate::design::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/samples/dome.toml"
        )))
        .unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let segs = crate::plot::segments(&model);
        let (mut front, _, cut) = crate::stage::scored_split(
            &segs,
            &crate::profile::material("polypropylene-0.75mm").unwrap(),
            "dome",
            DVec2::splat(500.0),
            crate::job::FlipAxis::Vertical,
        );
        front.layers.extend(cut.layers);
        let job = crate::stage::place(front, DVec2::splat(250.0));
        let tool = crate::stage::split::tool_of(
            &crate::profile::material("polypropylene-0.75mm")
                .unwrap()
                .cut,
        );
        let mut job = crate::stage::register(job, 12.0, tool.clone(), tool, &[]);
        job.layers.retain(|l| l.cut_by_device);
        let options = OrderOptions::default();
        let device = job.layers.iter().filter(|l| !l.paths.is_empty()).count();
        assert!(
            device >= 2,
            "the dome's front job has {device} device layers"
        );
        let travel = |job: &Job| {
            let (mut at, mut total) = (options.origin, 0.0);
            for p in job.layers.iter().flat_map(|l| &l.paths) {
                let (a, b) = p.ends();
                total += at.distance(a);
                at = b;
            }
            total + at.distance(options.park)
        };
        let by_rule =
            |exit| travel(&order_layers(job.clone(), &options, exit, 0..device, options.origin).0);
        let (near_next, towards_park) = (
            by_rule(LayerExit::NearNext),
            by_rule(LayerExit::TowardsPark),
        );
        let chosen = travel(&order_with(job, &options));
        assert!((chosen - near_next.min(towards_park)).abs() < 1e-9);
        assert!(
            towards_park < near_next,
            "towards the park {towards_park} mm, near the next layer {near_next}"
        );
    }
}
