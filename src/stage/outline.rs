//! Through-cuts as closed outlines: the outline's segments are chained end to end into closed
//! paths (open ones where a chain does not come back), each starting in the middle of its
//! longest edge. A drag knife re-plunged at every corner leaves a hook there and corners stay
//! attached; cutter drivers add their overcut and swivel arcs only to one closed path, and the
//! start is kept off the corners, where a re-plunge would show.

use crate::job::Path;
use glam::DVec2;
use std::collections::BTreeMap;

fn key(p: DVec2) -> (i64, i64) {
    ((p.x * 1e4).round() as i64, (p.y * 1e4).round() as i64)
}

/// Chain segments that share end points (to 1e-4 mm) into paths. At a point where two segments
/// meet the chain goes on; a point where one or more than two meet ends it. Chains that come
/// back to their first point are closed and start at the middle of their longest edge. The
/// result does not depend on hash order: chains start from the lowest unused segment.
pub fn chain(segments: &[(DVec2, DVec2)]) -> Vec<Path> {
    let mut at: BTreeMap<(i64, i64), Vec<usize>> = BTreeMap::new();
    for (k, (a, b)) in segments.iter().enumerate() {
        at.entry(key(*a)).or_default().push(k);
        at.entry(key(*b)).or_default().push(k);
    }
    let mut used = vec![false; segments.len()];
    let mut out = Vec::new();
    // Start open chains at their ends first, so a chain is not cut in two.
    let ends: Vec<usize> = (0..segments.len())
        .filter(|&k| {
            let (a, b) = segments[k];
            at[&key(a)].len() != 2 || at[&key(b)].len() != 2
        })
        .collect();
    for start in ends.into_iter().chain(0..segments.len()) {
        if used[start] {
            continue;
        }
        used[start] = true;
        let (a, b) = segments[start];
        // Walk from the end whose point is not a plain continuation, if there is one.
        let (first, mut last) = if at[&key(a)].len() == 2 && at[&key(b)].len() != 2 {
            (b, a)
        } else {
            (a, b)
        };
        let mut points = vec![first, last];
        loop {
            let here = &at[&key(last)];
            if here.len() != 2 {
                break;
            }
            let Some(&next) = here.iter().find(|&&k| !used[k]) else {
                break;
            };
            used[next] = true;
            let (p, q) = segments[next];
            last = if key(p) == key(last) { q } else { p };
            points.push(last);
        }
        if points.len() > 3 && key(points[0]) == key(*points.last().unwrap()) {
            points.pop();
            out.push(start_mid_longest(points));
        } else {
            out.push(Path::open(points));
        }
    }
    out
}

/// A closed path through `points` that starts at the middle of its longest edge.
fn start_mid_longest(points: Vec<DVec2>) -> Path {
    let n = points.len();
    let longest = (0..n)
        .max_by(|&i, &j| {
            let li = points[i].distance(points[(i + 1) % n]);
            let lj = points[j].distance(points[(j + 1) % n]);
            li.total_cmp(&lj).then(j.cmp(&i))
        })
        .expect("a closed path has points");
    let mid = 0.5 * (points[longest] + points[(longest + 1) % n]);
    let mut rotated = vec![mid];
    rotated.extend((1..=n).map(|k| points[(longest + k) % n]));
    Path::closed(rotated)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(o: DVec2, s: f64) -> Vec<(DVec2, DVec2)> {
        let c = [o, o + DVec2::X * s, o + DVec2::splat(s), o + DVec2::Y * s];
        (0..4).map(|k| (c[k], c[(k + 1) % 4])).collect()
    }

    #[test]
    fn a_shuffled_square_is_one_closed_path_starting_mid_edge() {
        let mut segs = square(DVec2::ZERO, 10.0);
        segs.swap(0, 2);
        let (a, b) = segs[1];
        segs[1] = (b, a);
        let paths = chain(&segs);
        assert_eq!(paths.len(), 1);
        let p = &paths[0];
        assert!(p.closed);
        assert_eq!(p.points.len(), 5, "four corners and the start");
        assert!((p.length() - 40.0).abs() < 1e-12);
        // The start is the middle of an edge, not a corner.
        let s = p.points[0];
        assert!(s.x == 5.0 || s.y == 5.0, "{s}");
    }

    #[test]
    fn two_loops_and_an_open_chain_stay_apart() {
        let mut segs = square(DVec2::ZERO, 10.0);
        segs.extend(square(DVec2::new(20.0, 0.0), 5.0));
        segs.push((DVec2::new(40.0, 0.0), DVec2::new(45.0, 0.0)));
        segs.push((DVec2::new(45.0, 0.0), DVec2::new(45.0, 5.0)));
        let paths = chain(&segs);
        assert_eq!(paths.len(), 3);
        assert_eq!(paths.iter().filter(|p| p.closed).count(), 2);
        let open = paths.iter().find(|p| !p.closed).unwrap();
        assert_eq!(open.points.len(), 3, "the open chain is one path");
        let total: f64 = paths.iter().map(Path::length).sum();
        assert!((total - 70.0).abs() < 1e-12);
    }
}
