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

/// Whether [`with_tabs`] leaves `count` tabs on `path`: a closed path longer than twice the
/// tabs' widths (a shorter one, or an open one, is cut whole).
pub fn takes_tabs(path: &Path, count: usize, width: f64) -> bool {
    path.closed && count > 0 && path.length() > count as f64 * width * 2.0
}

/// A closed path cut as `count` open runs with gaps of `width` mm left standing (micro-tabs),
/// centred at `(k + 1/2) / count` of its length from the start, so none is at the start;
/// `count = 0` keeps it whole. An open path is kept as it is.
pub fn with_tabs(path: &Path, count: usize, width: f64) -> Vec<Path> {
    let total = path.length();
    if !takes_tabs(path, count, width) {
        return vec![path.clone()];
    }
    let pts = path.drawn_points();
    let mut at = vec![0.0];
    for w in pts.windows(2) {
        at.push(at.last().unwrap() + w[0].distance(w[1]));
    }
    let point_at = |s: f64| {
        let i = at.partition_point(|&a| a <= s).clamp(1, pts.len() - 1);
        let (a, b) = (pts[i - 1], pts[i]);
        let len = at[i] - at[i - 1];
        if len <= 0.0 {
            a
        } else {
            a + (b - a) * ((s - at[i - 1]) / len)
        }
    };
    // The runs: from the end of one tab to the start of the next, the last wrapping to the
    // first tab.
    let tab = |k: usize| total * (k as f64 + 0.5) / count as f64;
    (0..count)
        .map(|k| {
            let from = tab(k) + width / 2.0;
            let to = tab(k + 1) - width / 2.0;
            let mut run = vec![point_at(from % total)];
            let mut s_points: Vec<(f64, DVec2)> = Vec::new();
            for (j, &s) in at.iter().enumerate() {
                for lap in [0.0, total] {
                    let s = s + lap;
                    if s > from && s < to {
                        s_points.push((s, pts[j]));
                    }
                }
            }
            s_points.sort_by(|a, b| a.0.total_cmp(&b.0));
            s_points.dedup_by(|a, b| a.1.distance(b.1) < 1e-9);
            run.extend(s_points.into_iter().map(|(_, p)| p));
            run.push(point_at(to % total));
            run.dedup_by(|a, b| a.distance(*b) < 1e-9);
            Path::open(run)
        })
        .collect()
}

/// Whether `q` is inside the polygon `poly` (even-odd rule).
pub fn inside(q: DVec2, poly: &[DVec2]) -> bool {
    let mut odd = false;
    for (i, a) in poly.iter().enumerate() {
        let b = poly[(i + 1) % poly.len()];
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            odd = !odd;
        }
    }
    odd
}

/// A closed path through `points` that starts at the middle of its longest edge.
pub(super) fn start_mid_longest(points: Vec<DVec2>) -> Path {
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
    fn micro_tabs_leave_gaps_of_their_width_off_the_start() {
        // A 20 x 10 mm rectangle: the tabs fall at 7.5, 22.5, 37.5 and 52.5 mm from the start
        // (the middle of the bottom edge), each in the middle of an edge.
        let c = [
            DVec2::ZERO,
            DVec2::new(20.0, 0.0),
            DVec2::new(20.0, 10.0),
            DVec2::new(0.0, 10.0),
        ];
        let segs: Vec<(DVec2, DVec2)> = (0..4).map(|k| (c[k], c[(k + 1) % 4])).collect();
        let outline = chain(&segs).remove(0);
        let runs = with_tabs(&outline, 4, 0.8);
        assert_eq!(runs.len(), 4);
        let cut: f64 = runs.iter().map(Path::length).sum();
        assert!((cut - (60.0 - 4.0 * 0.8)).abs() < 1e-9, "{cut}");
        assert!((runs[0].points[0] - DVec2::new(17.9, 0.0)).length() < 1e-9);
        // No run starts or ends near the outline's start.
        let start = outline.points[0];
        assert!(
            runs.iter()
                .all(|r| !r.closed && r.points[0].distance(start) > 1.0)
        );
        // Every run ends 0.8 mm (one tab) before the next begins, round the loop.
        for k in 0..4 {
            let gap = runs[k]
                .points
                .last()
                .unwrap()
                .distance(runs[(k + 1) % 4].points[0]);
            assert!((gap - 0.8).abs() < 1e-9, "{gap}");
        }
        assert_eq!(with_tabs(&outline, 0, 0.8), vec![outline.clone()]);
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
