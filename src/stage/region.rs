//! The part (closed outlines, even-odd) against rectangles: the stretches of a segment inside
//! it, and the cut of a piece: the boundary of the part inside a region made of rectangles that
//! meet along their edges (a piece's body and its laps), as closed loops, so the knife runs each
//! loop once with its overcut and leaves no bridge where outline and seam meet.

use crate::job::Path;
use glam::DVec2;
use std::collections::BTreeMap;

/// Slack of [`Rect::contains`], mm.
const RECT_SLACK: f64 = 1e-9;

/// An axis-aligned rectangle, `lo <= hi`, CP frame (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Lower-left corner.
    pub lo: DVec2,
    /// Upper-right corner.
    pub hi: DVec2,
}

impl Rect {
    /// The smallest rectangle holding both.
    pub fn union(self, other: Rect) -> Rect {
        Rect {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// Whether `q` is inside or on the edge.
    pub fn contains(&self, q: DVec2) -> bool {
        q.cmpge(self.lo - RECT_SLACK).all() && q.cmple(self.hi + RECT_SLACK).all()
    }
}

/// How far off an edge a side is probed, mm (well above the rectangles' slack).
const PROBE: f64 = 1e-6;
/// A crossing this close to an end point is at it, mm.
const SNAP: f64 = 1e-9;

/// Whether `q` is inside the part the closed `outlines` bound (even-odd: a hole's outline
/// inside another takes its area out).
pub fn in_outlines(q: DVec2, outlines: &[Path]) -> bool {
    outlines
        .iter()
        .filter(|p| super::outline::inside(q, &p.points))
        .count()
        % 2
        == 1
}

/// The closed loops bounding `outlines ∩ (r1 ∪ r2 ∪ ..)`, each starting at the middle of its
/// longest edge, counter-clockwise.
pub fn cut_loops(outlines: &[Path], rects: &[Rect]) -> Vec<Path> {
    let in_region = |q: DVec2| rects.iter().any(|r| r.contains(q));
    let in_part = |q: DVec2| in_outlines(q, outlines);
    let boundary = region_boundary(rects);
    let edges: Vec<(DVec2, DVec2)> = outlines
        .iter()
        .flat_map(|p| {
            (0..p.points.len()).map(|i| (p.points[i], p.points[(i + 1) % p.points.len()]))
        })
        .collect();
    // Every crossing computed once, so both edges it splits share the same point.
    let mut outline_cuts: Vec<Vec<(f64, DVec2)>> = vec![Vec::new(); edges.len()];
    let mut boundary_cuts: Vec<Vec<(f64, DVec2)>> = vec![Vec::new(); boundary.len()];
    for (i, &(a, b)) in edges.iter().enumerate() {
        for (j, &(c, e)) in boundary.iter().enumerate() {
            let (d, f) = (b - a, e - c);
            let denom = d.perp_dot(f);
            if denom.abs() < 1e-15 {
                continue;
            }
            let t = (c - a).perp_dot(f) / denom;
            let u = (c - a).perp_dot(d) / denom;
            if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                // A crossing at an end point is that point, so the pieces either side share it.
                let q = [a, b, c, e]
                    .into_iter()
                    .find(|v| v.distance(a + d * t) < SNAP)
                    .unwrap_or(a + d * t);
                outline_cuts[i].push((t, q));
                boundary_cuts[j].push((u, q));
            }
        }
    }
    let mut pieces = Vec::new();
    let mut keep =
        |(a, b): (DVec2, DVec2), cuts: &mut Vec<(f64, DVec2)>, inside: &dyn Fn(DVec2) -> bool| {
            cuts.push((0.0, a));
            cuts.push((1.0, b));
            cuts.sort_by(|x, y| x.0.total_cmp(&y.0));
            for w in cuts.windows(2) {
                let (p, q) = (w[0].1, w[1].1);
                if p.distance(q) > SNAP && inside(0.5 * (p + q)) {
                    pieces.push((p, q));
                }
            }
        };
    for (e, cuts) in edges.iter().zip(&mut outline_cuts) {
        keep(*e, cuts, &in_region);
    }
    for (e, cuts) in boundary.iter().zip(&mut boundary_cuts) {
        keep(*e, cuts, &in_part);
    }
    stitch(pieces)
}

/// The edges of a union of rectangles: each rectangle's edges, split where the others' edges
/// meet them, kept where the outside is in no other rectangle. Edges are axis-aligned, so every
/// split point is made of the rectangles' own coordinates: edges that meet share exact points.
fn region_boundary(rects: &[Rect]) -> Vec<(DVec2, DVec2)> {
    let mut out = Vec::new();
    for r in rects {
        let corners = [
            r.lo,
            DVec2::new(r.hi.x, r.lo.y),
            r.hi,
            DVec2::new(r.lo.x, r.hi.y),
        ];
        for k in 0..4 {
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            let horizontal = a.y == b.y;
            let (from, to) = if horizontal { (a.x, b.x) } else { (a.y, b.y) };
            let (min, max) = (from.min(to), from.max(to));
            let mut at: Vec<f64> = rects
                .iter()
                .flat_map(|o| {
                    if horizontal {
                        [o.lo.x, o.hi.x]
                    } else {
                        [o.lo.y, o.hi.y]
                    }
                })
                .filter(|&v| v > min && v < max)
                .chain([from, to])
                .collect();
            at.sort_by(f64::total_cmp);
            at.dedup();
            if from > to {
                at.reverse();
            }
            let point = |v: f64| {
                if horizontal {
                    DVec2::new(v, a.y)
                } else {
                    DVec2::new(a.x, v)
                }
            };
            let d = b - a;
            // Counter-clockwise corners: the outside is to the right.
            let outward = DVec2::new(d.y, -d.x).normalize();
            for w in at.windows(2) {
                let (p, q) = (point(w[0]), point(w[1]));
                if !rects
                    .iter()
                    .any(|o| o.contains(0.5 * (p + q) + outward * PROBE))
                {
                    out.push((p, q));
                }
            }
        }
    }
    out
}

/// Join segments that share end points into closed loops.
fn stitch(pieces: Vec<(DVec2, DVec2)>) -> Vec<Path> {
    let key = |q: DVec2| (q.x.to_bits(), q.y.to_bits());
    let mut at: BTreeMap<(u64, u64), Vec<usize>> = BTreeMap::new();
    for (i, (a, b)) in pieces.iter().enumerate() {
        at.entry(key(*a)).or_default().push(i);
        at.entry(key(*b)).or_default().push(i);
    }
    let mut used = vec![false; pieces.len()];
    let mut loops = Vec::new();
    for start in 0..pieces.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let (first, mut here) = pieces[start];
        let mut points = vec![first];
        while key(here) != key(first) {
            points.push(here);
            let Some(&next) = at[&key(here)].iter().find(|&&i| !used[i]) else {
                break;
            };
            used[next] = true;
            let (a, b) = pieces[next];
            here = if key(a) == key(here) { b } else { a };
        }
        let points = without_collinear(points);
        if points.len() >= 3 {
            loops.push(counter_clockwise(points));
        }
    }
    loops
}

/// The loop without points in the middle of a straight run.
fn without_collinear(points: Vec<DVec2>) -> Vec<DVec2> {
    let n = points.len();
    (0..n)
        .filter(|&i| {
            let (p, q, r) = (points[(i + n - 1) % n], points[i], points[(i + 1) % n]);
            let (u, v) = (q - p, r - q);
            u.perp_dot(v).abs() > 1e-9 * u.length() * v.length() || u.dot(v) < 0.0
        })
        .map(|i| points[i])
        .collect()
}

/// A closed path of the loop, counter-clockwise, from the middle of its longest edge.
fn counter_clockwise(mut points: Vec<DVec2>) -> Path {
    let n = points.len();
    let area: f64 = (0..n)
        .map(|i| points[i].perp_dot(points[(i + 1) % n]))
        .sum();
    if area < 0.0 {
        points.reverse();
    }
    super::outline::start_mid_longest(points)
}

/// The parts of the segment `a b` inside the closed `outlines` (even-odd), as open paths.
pub fn inside_runs(a: DVec2, b: DVec2, outlines: &[Path]) -> Vec<Path> {
    let d = b - a;
    let mut ts = vec![0.0, 1.0];
    for p in outlines {
        let n = p.points.len();
        for i in 0..n {
            let (c, e) = (p.points[i], p.points[(i + 1) % n]);
            let f = e - c;
            let denom = d.perp_dot(f);
            if denom.abs() < 1e-12 {
                continue;
            }
            let t = (c - a).perp_dot(f) / denom;
            let u = (c - a).perp_dot(d) / denom;
            if (0.0..=1.0).contains(&t) && (0.0..1.0).contains(&u) {
                ts.push(t);
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    ts.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    let inside = |q: DVec2| in_outlines(q, outlines);
    ts.windows(2)
        .filter(|w| (w[1] - w[0]) * d.length() > 1e-6 && inside(a + d * (0.5 * (w[0] + w[1]))))
        .map(|w| Path::open(vec![a + d * w[0], a + d * w[1]]))
        .collect()
}

/// The part of segment `a b` in the closed rectangle `[lo, hi]` (Liang-Barsky), a point where it
/// only touches; `None` outside.
pub fn clip_closed(a: DVec2, b: DVec2, lo: DVec2, hi: DVec2) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d.x, a.x - lo.x),
        (d.x, hi.x - a.x),
        (-d.y, a.y - lo.y),
        (d.y, hi.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Rect {
        Rect {
            lo: DVec2::new(x0, y0),
            hi: DVec2::new(x1, y1),
        }
    }

    fn area(p: &Path) -> f64 {
        let n = p.points.len();
        0.5 * (0..n)
            .map(|i| p.points[i].perp_dot(p.points[(i + 1) % n]))
            .sum::<f64>()
    }

    #[test]
    fn a_disc_cut_by_a_body_and_a_lap_is_one_closed_loop_of_the_right_area() {
        // A square "part" 0..100 cut to the body 0..50 plus a lap 50..65 over y 20..40.
        let part = Path::closed(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(100.0, 0.0),
            DVec2::new(100.0, 100.0),
            DVec2::new(0.0, 100.0),
        ]);
        let loops = cut_loops(
            &[part],
            &[
                rect(-10.0, -10.0, 50.0, 110.0),
                rect(50.0, 20.0, 65.0, 40.0),
            ],
        );
        assert_eq!(loops.len(), 1);
        assert!(loops[0].closed);
        assert!((area(&loops[0]) - (50.0 * 100.0 + 15.0 * 20.0)).abs() < 1e-9);
        // Body corners, the lap's four corners and where it meets the body.
        assert_eq!(loops[0].points.len(), 1 + 8);
    }

    #[test]
    fn a_region_over_two_arms_of_the_part_gives_two_loops() {
        // A U-shaped part; the region takes the top of both arms.
        let part = Path::closed(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(30.0, 0.0),
            DVec2::new(30.0, 50.0),
            DVec2::new(20.0, 50.0),
            DVec2::new(20.0, 10.0),
            DVec2::new(10.0, 10.0),
            DVec2::new(10.0, 50.0),
            DVec2::new(0.0, 50.0),
        ]);
        let loops = cut_loops(&[part], &[rect(-5.0, 30.0, 35.0, 60.0)]);
        assert_eq!(loops.len(), 2);
        let total: f64 = loops.iter().map(area).sum();
        assert!((total - 2.0 * 10.0 * 20.0).abs() < 1e-9, "{total}");
        assert!(loops.iter().all(|l| area(l) > 0.0), "counter-clockwise");
    }
}

#[cfg(test)]
mod properties {
    use super::*;
    use proptest::prelude::*;

    /// The area of a convex polygon clipped to a rectangle (Sutherland-Hodgman), for comparison.
    fn clipped_area(poly: &[DVec2], r: &Rect) -> f64 {
        let mut pts = poly.to_vec();
        let planes: [(DVec2, f64); 4] = [
            (DVec2::X, r.lo.x),
            (-DVec2::X, -r.hi.x),
            (DVec2::Y, r.lo.y),
            (-DVec2::Y, -r.hi.y),
        ];
        for (n, c) in planes {
            let inside = |p: DVec2| p.dot(n) >= c;
            let mut out = Vec::new();
            for i in 0..pts.len() {
                let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
                if inside(p) {
                    out.push(p);
                }
                if inside(p) != inside(q) {
                    let t = (c - p.dot(n)) / (q - p).dot(n);
                    out.push(p + (q - p) * t);
                }
            }
            pts = out;
            if pts.is_empty() {
                return 0.0;
            }
        }
        let n = pts.len();
        0.5 * (0..n)
            .map(|i| pts[i].perp_dot(pts[(i + 1) % n]))
            .sum::<f64>()
    }

    proptest! {
        #[test]
        fn a_convex_part_cut_to_a_rectangle_is_one_closed_loop_of_its_area(
            sides in 3usize..24,
            radius in 20.0f64..200.0,
            // Edges on round numbers, as seams are, so some pass through the polygon's vertices.
            x0 in -40i32..40, y0 in -40i32..40, w in 1i32..80, h in 1i32..80,
        ) {
            let poly: Vec<DVec2> = (0..sides)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / sides as f64;
                    DVec2::new(radius * a.cos(), radius * a.sin()).round()
                })
                .collect();
            let r = Rect {
                lo: DVec2::new(x0 as f64 * 5.0, y0 as f64 * 5.0),
                hi: DVec2::new((x0 + w) as f64 * 5.0, (y0 + h) as f64 * 5.0),
            };
            let expect = clipped_area(&poly, &r);
            let loops = cut_loops(&[Path::closed(poly.clone())], &[r]);
            let n = |p: &Path| p.points.len();
            let area: f64 = loops
                .iter()
                .map(|l| 0.5 * (0..n(l)).map(|i| l.points[i].perp_dot(l.points[(i + 1) % n(l)])).sum::<f64>())
                .sum();
            prop_assert!((area - expect).abs() < 1e-6, "{} vs {}", area, expect);
            prop_assert!(loops.len() <= 1, "{} loops", loops.len());
            prop_assert!(loops.iter().all(|l| l.closed));
        }
    }
}
