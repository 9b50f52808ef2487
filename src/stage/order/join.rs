//! Joining: strokes that continue each other end to end become one stroke, so the blade or pen
//! does not lift between them. Drag blades join only exactly straight continuations (a blade
//! must not turn mid-stroke); pens up to a turn-angle limit. Ends meet when they round to the
//! same `JOIN_MM` grid point, found through a sorted table of end keys.

use crate::job::Path;
use glam::DVec2;

/// Ends closer than this (mm, per coordinate) are one point.
const JOIN_MM: f64 = 1e-6;

/// The grid point an end rounds to.
fn key(p: DVec2) -> (i64, i64) {
    (
        (p.x / JOIN_MM).round() as i64,
        (p.y / JOIN_MM).round() as i64,
    )
}

/// Turn angle (radians) from direction `u` to direction `v`.
fn turn(u: DVec2, v: DVec2) -> f64 {
    u.perp_dot(v).atan2(u.dot(v)).abs()
}

/// Join open strokes that continue each other end to end with a turn of at most `max_turn`
/// (radians; 0 = straight within 1e-9 rad). Closed paths are kept as they are.
pub fn join(paths: Vec<Path>, max_turn: f64) -> Vec<Path> {
    let limit = max_turn.max(1e-9);
    let mut pool: Vec<Option<Path>> = paths.into_iter().map(Some).collect();
    // Every open path under the keys of its two ends, sorted by key and then path: the paths
    // at a point are one run, found by binary search, in path order (a sorted table is faster
    // than a hash map of vectors: `docs/ordering.md`).
    let mut table: Vec<((i64, i64), usize)> = Vec::with_capacity(2 * pool.len());
    for (k, p) in pool.iter().enumerate() {
        let p = p.as_ref().unwrap();
        if !p.closed {
            table.push((key(p.points[0]), k));
            table.push((key(*p.points.last().unwrap()), k));
        }
    }
    table.sort_unstable();
    let at = |point: DVec2| {
        let key = key(point);
        let from = table.partition_point(|e| e.0 < key);
        let to = from + table[from..].partition_point(|e| e.0 == key);
        &table[from..to]
    };
    let mut out = Vec::with_capacity(pool.len());
    for i in 0..pool.len() {
        let Some(mut p) = pool[i].take() else {
            continue;
        };
        if !p.closed {
            for _direction in 0..2 {
                loop {
                    let n = p.points.len();
                    let (a, b) = (p.points[n - 2], p.points[n - 1]);
                    let dir = b - a;
                    let mut best: Option<(usize, bool, f64)> = None;
                    for &(_, k) in at(b) {
                        let Some(q) = pool[k].as_ref() else { continue };
                        let starts_here = key(q.points[0]) == key(b);
                        let next = if starts_here {
                            q.points[1]
                        } else {
                            q.points[q.points.len() - 2]
                        };
                        let t = turn(dir, next - b);
                        if t <= limit && best.is_none_or(|(_, _, bt)| t < bt) {
                            best = Some((k, starts_here, t));
                        }
                    }
                    let Some((k, starts_here, _)) = best else {
                        break;
                    };
                    let mut q = pool[k].take().unwrap();
                    if !starts_here {
                        q.points.reverse();
                    }
                    p.points.extend_from_slice(&q.points[1..]);
                }
                p.points.reverse();
            }
            // Two reversals: the path is back in its original direction.
        }
        out.push(p);
    }
    out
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
        let joined = join(paths.clone(), 0.0);
        assert_eq!(joined.len(), 2);
        assert_eq!(
            joined[0].points,
            vec![v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0)]
        );
        // A pen may turn the corner.
        let pen = join(paths, 90f64.to_radians());
        assert_eq!(pen.len(), 1);
        assert_eq!(pen[0].points.len(), 4);
    }
}
