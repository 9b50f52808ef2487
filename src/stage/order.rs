//! Stroke order: collinear segments that meet end to end are joined into one stroke, then
//! strokes are ordered nearest-neighbour from the device origin, each reversed when its far end
//! is closer. Layers keep their order (scores first, cut last).

use crate::job::{Job, Path};
use glam::DVec2;

const JOIN_MM: f64 = 1e-6;

fn collinear(a: DVec2, b: DVec2, c: DVec2) -> bool {
    let (u, v) = (b - a, c - b);
    let cross = u.perp_dot(v).abs();
    cross <= 1e-9 * u.length() * v.length() && u.dot(v) > 0.0
}

/// Join open two-point paths that continue each other in a straight line.
pub fn join_collinear(paths: Vec<Path>) -> Vec<Path> {
    let mut out: Vec<Path> = Vec::with_capacity(paths.len());
    let mut pool: Vec<Option<Path>> = paths.into_iter().map(Some).collect();
    for i in 0..pool.len() {
        let Some(mut p) = pool[i].take() else {
            continue;
        };
        if p.closed {
            out.push(p);
            continue;
        }
        loop {
            let n = p.points.len();
            let (a, b) = (p.points[n - 2], p.points[n - 1]);
            let next = pool.iter().position(|q| {
                q.as_ref().is_some_and(|q| {
                    !q.closed
                        && q.points.len() == 2
                        && ((q.points[0] - b).length() <= JOIN_MM && collinear(a, b, q.points[1])
                            || (q.points[1] - b).length() <= JOIN_MM
                                && collinear(a, b, q.points[0]))
                })
            });
            let Some(k) = next else { break };
            let q = pool[k].take().unwrap();
            let far = if (q.points[0] - b).length() <= JOIN_MM {
                q.points[1]
            } else {
                q.points[0]
            };
            *p.points.last_mut().unwrap() = far;
        }
        out.push(p);
    }
    out
}

/// Order the strokes of every device layer to cut pen-up travel.
pub fn order(mut job: Job) -> Job {
    let mut at = DVec2::ZERO;
    for layer in &mut job.layers {
        if !layer.cut_by_device {
            continue;
        }
        let mut left: Vec<Path> = join_collinear(std::mem::take(&mut layer.paths));
        let mut ordered = Vec::with_capacity(left.len());
        while !left.is_empty() {
            let (mut best, mut best_d, mut reverse) = (0, f64::INFINITY, false);
            for (k, p) in left.iter().enumerate() {
                let (s, e) = p.ends();
                let (ds, de) = ((s - at).length(), (e - at).length());
                if ds < best_d {
                    (best, best_d, reverse) = (k, ds, false);
                }
                if !p.closed && de < best_d {
                    (best, best_d, reverse) = (k, de, true);
                }
            }
            let mut p = left.swap_remove(best);
            if reverse {
                p.points.reverse();
            }
            at = p.ends().1;
            ordered.push(p);
        }
        layer.paths = ordered;
    }
    job
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collinear_pieces_join_and_others_do_not() {
        let v = |x: f64, y: f64| DVec2::new(x, y);
        let paths = vec![
            Path::open(vec![v(0.0, 0.0), v(1.0, 0.0)]),
            Path::open(vec![v(2.0, 0.0), v(1.0, 0.0)]),
            Path::open(vec![v(2.0, 0.0), v(2.0, 1.0)]),
        ];
        let joined = join_collinear(paths);
        assert_eq!(joined.len(), 2);
        assert_eq!(joined[0].points, vec![v(0.0, 0.0), v(2.0, 0.0)]);
    }
}
