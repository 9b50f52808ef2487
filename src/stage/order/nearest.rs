//! The spatial index of the ordering stage: a uniform grid over points, searched in rings of
//! cells from the query point outwards, and the table of each stroke end's nearest ends of
//! other strokes built on it (the candidate lists of every construction and search).

use super::stroke::Ends;
use glam::DVec2;

/// A uniform grid over points for nearest-neighbour queries.
pub struct Grid {
    lo: DVec2,
    cell: f64,
    cols: i64,
    rows: i64,
    cells: Vec<Vec<u32>>,
}

impl Grid {
    /// A grid over `points`, about one point per cell.
    pub fn new(points: &[DVec2]) -> Grid {
        let (lo, hi) = points
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            });
        let size = (hi - lo).max(DVec2::splat(1e-9));
        let n = points.len().max(1) as f64;
        let cell = (size.x * size.y / n)
            .sqrt()
            .max(size.x.max(size.y) / 4096.0)
            .max(1e-6);
        let cols = ((size.x / cell).floor() as i64 + 1).max(1);
        let rows = ((size.y / cell).floor() as i64 + 1).max(1);
        let mut cells = vec![Vec::new(); (cols * rows) as usize];
        let mut g = Grid {
            lo,
            cell,
            cols,
            rows,
            cells: Vec::new(),
        };
        for (k, p) in points.iter().enumerate() {
            let (c, r) = g.cell_of(*p);
            cells[(r * cols + c) as usize].push(k as u32);
        }
        g.cells = cells;
        g
    }

    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        let c = ((p.x - self.lo.x) / self.cell).floor() as i64;
        let r = ((p.y - self.lo.y) / self.cell).floor() as i64;
        (c.clamp(0, self.cols - 1), r.clamp(0, self.rows - 1))
    }

    /// The `k` (at least 1) points nearest `at` among those `keep` accepts, nearest first (ties
    /// by id), as (squared distance, id) in `out`; `points` are the points the grid was built
    /// on.
    pub fn k_nearest(
        &self,
        points: &[DVec2],
        at: DVec2,
        k: usize,
        keep: impl Fn(u32) -> bool,
        out: &mut Vec<(f64, u32)>,
    ) {
        debug_assert!(k >= 1, "k_nearest needs k >= 1");
        let by_distance = |a: &(f64, u32), b: &(f64, u32)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
        out.clear();
        self.rings(at, |event, ring_d| match event {
            Some(q) => {
                if keep(q) {
                    out.push((points[q as usize].distance_squared(at), q));
                }
                false
            }
            None => {
                out.len() >= k && {
                    // Keep the k nearest so far (unordered); done when the next ring is
                    // farther than all of them.
                    if out.len() > k {
                        out.select_nth_unstable_by(k - 1, by_distance);
                        out.truncate(k);
                    }
                    let farthest = out.iter().fold(0.0f64, |m, e| m.max(e.0));
                    ring_d * ring_d > farthest
                }
            }
        });
        out.sort_unstable_by(by_distance);
        out.truncate(k);
    }

    /// The distance from `at` to the nearest of the (non-empty) `points` the grid was built on.
    pub fn nearest_distance(&self, points: &[DVec2], at: DVec2) -> f64 {
        let mut best = f64::INFINITY;
        self.rings(at, |event, ring_d| match event {
            Some(q) => {
                best = best.min(points[q as usize].distance_squared(at));
                false
            }
            None => ring_d * ring_d > best,
        });
        best.sqrt()
    }

    /// Visit the point ids in rings of cells around `p`: `f(Some(id), _)` for each point,
    /// `f(None, d)` before each further ring, where `d` bounds how near its points can be;
    /// returning `true` there stops.
    pub fn rings(&self, p: DVec2, mut f: impl FnMut(Option<u32>, f64) -> bool) {
        let (c0, r0) = self.cell_of(p);
        let max_ring = self.cols.max(self.rows);
        let visit = |id: u32, f: &mut dyn FnMut(Option<u32>, f64) -> bool| {
            f(Some(id), 0.0);
        };
        for ring in 0..=max_ring {
            // The nearest a point in this ring can be.
            if ring > 0 && f(None, (ring - 1) as f64 * self.cell) {
                return;
            }
            // Rows of the ring inside the grid only: a query from far outside a long, thin
            // grid would otherwise step through thousands of empty rows per ring. Where the
            // ring's side columns are both off the grid (a tall, narrow grid), only its top and
            // bottom rows hold cells: the rows between are skipped, not stepped through.
            // (The first and last rows in range are then the only ones visited; one that is
            // not an edge row of the ring holds none of its cells.)
            let sides = ring == 0 || c0 - ring >= 0 || c0 + ring < self.cols;
            let (lo, hi) = ((r0 - ring).max(0), (r0 + ring).min(self.rows - 1));
            let step = if sides || hi <= lo {
                1
            } else {
                (hi - lo) as usize
            };
            for r in (lo..=hi).step_by(step) {
                let mut cell = |c: i64| {
                    for &id in &self.cells[(r * self.cols + c) as usize] {
                        visit(id, &mut f);
                    }
                };
                if ring == 0 || r == r0 - ring || r == r0 + ring {
                    for c in (c0 - ring).max(0)..=(c0 + ring).min(self.cols - 1) {
                        cell(c);
                    }
                } else {
                    for c in [c0 - ring, c0 + ring] {
                        if (0..self.cols).contains(&c) {
                            cell(c);
                        }
                    }
                }
            }
        }
    }
}

/// The `k` nearest ends of other strokes of every stroke end (end id 2s = start of stroke s,
/// 2s + 1 = its end), nearest first, in one flat table (`u32::MAX` pads short rows). Built once
/// per layer and shared by the greedy-edge construction and the local search.
pub struct NearestEnds {
    /// Ends kept per end.
    pub k: usize,
    /// The end points by end id.
    pub points: Vec<DVec2>,
    ids: Vec<u32>,
}

impl NearestEnds {
    /// The `k` nearest other ends of every stroke end.
    pub fn new(ends: &[Ends], k: usize) -> NearestEnds {
        let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
        let grid = Grid::new(&points);
        let mut ids = vec![u32::MAX; points.len() * k];
        let mut local: Vec<(f64, u32)> = Vec::new();
        for (p, &at) in points.iter().enumerate() {
            grid.k_nearest(&points, at, k, |q| q as usize / 2 != p / 2, &mut local);
            for (slot, &(_, q)) in ids[p * k..].iter_mut().zip(&local) {
                *slot = q;
            }
        }
        NearestEnds { k, points, ids }
    }

    /// The nearest ends of other strokes of end `e`, nearest first.
    pub fn of(&self, e: usize) -> &[u32] {
        let row = &self.ids[e * self.k..(e + 1) * self.k];
        let n = row.iter().position(|&q| q == u32::MAX).unwrap_or(self.k);
        &row[..n]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_points_on_tall_and_wide_grids_match_the_brute_force() {
        // A column of points (a tall grid of one column, 4097 rows) and a row of them: the
        // rings skip the rows between a ring's top and bottom when its sides are off the grid.
        for transpose in [false, true] {
            let points: Vec<DVec2> = (0..34)
                .map(|k| {
                    let v = DVec2::new(0.0, (k as f64 * 7.3).powf(1.3));
                    if transpose { DVec2::new(v.y, v.x) } else { v }
                })
                .collect();
            let grid = Grid::new(&points);
            let mut got = Vec::new();
            for (p, &at) in points.iter().enumerate() {
                grid.k_nearest(&points, at, 10, |q| q as usize != p, &mut got);
                let mut want: Vec<(f64, u32)> = (0..points.len() as u32)
                    .filter(|&q| q as usize != p)
                    .map(|q| (points[q as usize].distance_squared(at), q))
                    .collect();
                want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                want.truncate(10);
                assert_eq!(got, want, "point {p}, transposed {transpose}");
                let nearest = grid.nearest_distance(&points, at + DVec2::splat(0.5));
                let brute = points
                    .iter()
                    .map(|q| q.distance(at + DVec2::splat(0.5)))
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(nearest, brute);
            }
        }
    }
}
