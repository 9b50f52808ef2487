//! Where a tiled pattern is split into pieces, and where the pieces are glued. A glue lap is
//! plain material of one piece that goes under its neighbour; a scored crease inside a lap is
//! glued flat and cannot fold, so a lap is a stretch of a seam's band with no scored crease and
//! no outline edge in it (clear of them by [`CLEARANCE_MM`]) and clear of the other axis's
//! seams. Each seam's position and the side its laps are on are searched for the best score
//! (enough lap on the worst-joined pair, then the fewest creases along the seam, then more lap);
//! a layout where some pair gets less than [`MIN_LAP_MM`] is refused.

pub use super::region::Rect;
use super::region::{clip_closed, inside_runs};
use crate::crease::CreaseKind;
use crate::job::{Path, Segment, TileId};
use glam::DVec2;

/// The shortest stretch of lap worth gluing, and the least lap every joined pair must get, mm.
pub const MIN_LAP_MM: f64 = 10.0;
/// Lap per joined pair beyond which a seam clear of creases counts for more than more lap, mm.
pub const ENOUGH_LAP_MM: f64 = 30.0;
/// How far a lap keeps from scored creases and the outline, mm.
pub const CLEARANCE_MM: f64 = 1.0;
/// The length of the alignment ticks either side of a seam, mm.
pub const TICK_MM: f64 = 3.0;
/// The shortest tick worth drawing on the owner's side, mm.
pub const TICK_MIN_MM: f64 = 1.0;
/// How far a tick keeps from scored creases and the outline, mm.
const TICK_CLEARANCE_MM: f64 = 0.5;
/// The least share of an even split a piece gets along each axis (no slivers to glue on).
const MIN_SHARE: f64 = 0.5;
/// The resolution of the seam positions searched, mm.
const STEP_MM: f64 = 0.5;
/// Slack of the size checks, mm.
const EPS: f64 = 1e-9;

/// A glue lap: material of `owner` that goes under `under`.
#[derive(Debug, Clone, PartialEq)]
pub struct Lap {
    /// Where it is (CP frame).
    pub rect: Rect,
    /// The piece it belongs to.
    pub owner: TileId,
    /// The piece glued over it.
    pub under: TileId,
    /// Where alignment ticks cross the seam.
    pub ticks: Vec<Tick>,
    /// Unit vector across the seam into the owner's body.
    pub into_owner: DVec2,
}

/// An alignment tick across a seam: on the piece over the lap, [`TICK_MM`] over the lap; on the
/// owner, `owner_mm` into its body, clear of its creases.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    /// Where it crosses the seam (CP frame).
    pub at: DVec2,
    /// Its length on the owner's side, mm.
    pub owner_mm: f64,
}

impl Lap {
    /// Its length along the seam, mm.
    pub fn length(&self) -> f64 {
        let size = self.rect.hi - self.rect.lo;
        size.x.max(size.y)
    }
}

/// One piece of a tiled part: its share of the pattern and the laps it carries.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// Its name on the material and in the files.
    pub id: TileId,
    /// The part of the pattern it carries (scores and outline), CP frame.
    pub body: Rect,
    /// The glue laps it carries, outside `body`.
    pub laps: Vec<Lap>,
}

impl Piece {
    /// Body and laps: what goes on its sheet.
    pub fn extent(&self) -> Rect {
        self.laps.iter().fold(self.body, |r, l| r.union(l.rect))
    }
}

/// The pieces of a tiled pattern, row by row from the bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Tiling {
    /// Columns and rows.
    pub grid: (usize, usize),
    /// The pieces.
    pub pieces: Vec<Piece>,
    /// The pattern's bounding box, which the outer pieces' bodies reach.
    pub bounds: Rect,
}

impl Tiling {
    /// Every lap, in piece order.
    pub fn laps(&self) -> impl Iterator<Item = &Lap> {
        self.pieces.iter().flat_map(|p| p.laps.iter())
    }
}

/// No placement of the seams gives a joined pair of pieces enough lap.
#[derive(Debug, Clone, PartialEq)]
pub struct Shortfall {
    /// The worst-joined pair.
    pub pair: (TileId, TileId),
    /// The lap it gets, mm.
    pub lap_mm: f64,
}

/// Split the pattern spanning `(lo, hi)` (its scored creases in `segs`, its closed outlines in
/// `outlines`) into `grid` pieces of at most `usable` with laps `overlap` wide.
pub fn layout(
    segs: &[Segment],
    outlines: &[Path],
    (lo, hi): (DVec2, DVec2),
    grid: (usize, usize),
    usable: DVec2,
    overlap: f64,
) -> Result<Tiling, Shortfall> {
    let creases: Vec<(DVec2, DVec2)> = segs
        .iter()
        .filter(|s| matches!(s.kind, CreaseKind::Mountain | CreaseKind::Valley))
        .map(|s| (s.a, s.b))
        .collect();
    let blockers: Vec<(DVec2, DVec2)> = creases
        .iter()
        .copied()
        .chain(outlines.iter().flat_map(|p| {
            (0..p.points.len()).map(|i| (p.points[i], p.points[(i + 1) % p.points.len()]))
        }))
        .collect();
    let x = Frame {
        swap: false,
        blockers: &blockers,
        creases: &creases,
        outlines,
        overlap,
    };
    let y = Frame { swap: true, ..x };
    let even = |n: usize, a: f64, b: f64| -> Vec<f64> {
        (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect()
    };
    // Each axis's seams depend on the other's (laps keep clear of them): three passes.
    let mut ys = (even(grid.1, lo.y, hi.y), vec![true; grid.1 - 1]);
    let mut xs = x.search(grid.0, (lo.x, hi.x), usable.x, &ys.0);
    ys = y.search(grid.1, (lo.y, hi.y), usable.y, &xs.0);
    xs = x.search(grid.0, (lo.x, hi.x), usable.x, &ys.0);
    let mut pieces: Vec<Piece> = (0..grid.1)
        .flat_map(|row| (0..grid.0).map(move |col| TileId { row, col }))
        .map(|id| Piece {
            id,
            body: Rect {
                lo: DVec2::new(xs.0[id.col], ys.0[id.row]),
                hi: DVec2::new(xs.0[id.col + 1], ys.0[id.row + 1]),
            },
            laps: Vec::new(),
        })
        .collect();
    let mut worst: Option<Shortfall> = None;
    for (frame, seams, across) in [(&x, &xs, &ys.0), (&y, &ys, &xs.0)] {
        for (i, (&s, &lower)) in seams.0[1..seams.0.len() - 1]
            .iter()
            .zip(&seams.1)
            .enumerate()
        {
            for (j, w) in across.windows(2).enumerate() {
                let range = frame.pair_range(j, across);
                let stretches = frame.stretches(s, lower, range);
                let len: f64 = stretches.iter().map(|(a, b)| b - a).sum();
                let (low, high) = if frame.swap {
                    (TileId { row: i, col: j }, TileId { row: i + 1, col: j })
                } else {
                    (TileId { row: j, col: i }, TileId { row: j, col: i + 1 })
                };
                let (owner, under) = if lower { (low, high) } else { (high, low) };
                if frame.joined(s, (w[0], w[1]))
                    && len < MIN_LAP_MM
                    && worst.as_ref().is_none_or(|w| len < w.lap_mm)
                {
                    worst = Some(Shortfall {
                        pair: (low, high),
                        lap_mm: len,
                    });
                }
                let band = frame.band(s, lower);
                let into_owner = frame.cp(DVec2::new(if lower { -1.0 } else { 1.0 }, 0.0));
                let piece = &mut pieces[owner.row * grid.0 + owner.col];
                piece.laps.extend(stretches.iter().map(|&(a, b)| Lap {
                    rect: frame.rect(band, (a, b)),
                    owner,
                    under,
                    ticks: frame.ticks(s, lower, (a, b)),
                    into_owner,
                }));
            }
        }
    }
    match worst {
        Some(w) => Err(w),
        None => Ok(Tiling {
            grid,
            pieces,
            bounds: Rect { lo, hi },
        }),
    }
}

/// Seams of one axis, searched in a frame where they are vertical lines (`swap`: the axes
/// exchanged, for the horizontal seams).
#[derive(Clone, Copy)]
struct Frame<'a> {
    swap: bool,
    /// Scored creases and outline edges, CP frame.
    blockers: &'a [(DVec2, DVec2)],
    /// Scored creases alone, CP frame.
    creases: &'a [(DVec2, DVec2)],
    outlines: &'a [Path],
    overlap: f64,
}

impl Frame<'_> {
    /// A point of this frame in the CP frame (the exchange is its own inverse).
    fn cp(&self, q: DVec2) -> DVec2 {
        if self.swap { DVec2::new(q.y, q.x) } else { q }
    }

    /// The band of a seam at `s`: on the upper side when the lower piece carries the lap.
    fn band(&self, s: f64, lower: bool) -> (f64, f64) {
        if lower {
            (s, s + self.overlap)
        } else {
            (s - self.overlap, s)
        }
    }

    /// The rectangle of band `(x0, x1)` over `(y0, y1)`, CP frame.
    fn rect(&self, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> Rect {
        let (a, b) = (self.cp(DVec2::new(x0, y0)), self.cp(DVec2::new(x1, y1)));
        Rect {
            lo: a.min(b),
            hi: a.max(b),
        }
    }

    /// The stretch of a seam shared by the pair in the `j`th slot across: kept clear of the
    /// seams across (their bands may lie on either side).
    fn pair_range(&self, j: usize, across: &[f64]) -> (f64, f64) {
        let keep = self.overlap + CLEARANCE_MM;
        let y0 = across[j] + if j > 0 { keep } else { 0.0 };
        let y1 = across[j + 1] - if j + 2 < across.len() { keep } else { 0.0 };
        (y0, y1)
    }

    /// Whether the pieces either side of the seam at `s` meet inside the part over `(y0, y1)`.
    fn joined(&self, s: f64, (y0, y1): (f64, f64)) -> bool {
        let a = self.cp(DVec2::new(s, y0));
        let b = self.cp(DVec2::new(s, y1));
        inside_runs(a, b, self.outlines)
            .iter()
            .map(Path::length)
            .sum::<f64>()
            > EPS
    }

    /// The lap stretches `(y0, y1)` of the seam at `s` with its lap on the `lower` piece, over
    /// `range`: the band there holds no blocker and is inside the part, each at least
    /// [`MIN_LAP_MM`].
    fn stretches(&self, s: f64, lower: bool, (y0, y1): (f64, f64)) -> Vec<(f64, f64)> {
        if y1 - y0 < MIN_LAP_MM {
            return Vec::new();
        }
        let (x0, x1) = self.band(s, lower);
        let c = CLEARANCE_MM;
        let (lo, hi) = (DVec2::new(x0 - c, y0), DVec2::new(x1 + c, y1));
        let mut blocked: Vec<(f64, f64)> = self
            .blockers
            .iter()
            .filter_map(|&(a, b)| {
                let (a, b) = (self.cp(a), self.cp(b));
                let (p, q) = clip_closed(a, b, lo, hi)?;
                Some((p.y.min(q.y) - c, p.y.max(q.y) + c))
            })
            .collect();
        blocked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut free = Vec::new();
        let mut at = y0;
        for (a, b) in blocked {
            if a > at {
                free.push((at, a.min(y1)));
            }
            at = at.max(b);
        }
        if at < y1 {
            free.push((at, y1));
        }
        let mid_x = 0.5 * (x0 + x1);
        free.into_iter()
            .filter(|(a, b)| b - a >= MIN_LAP_MM)
            .filter(|(a, b)| {
                let q = self.cp(DVec2::new(mid_x, 0.5 * (a + b)));
                super::region::in_outlines(q, self.outlines)
            })
            .collect()
    }

    /// Where ticks cross the seam at `s` for the lap stretch `(a, b)`: one near each end, moved
    /// inward to where the tick on the owner's side is longest (up to [`TICK_MM`]) clear of
    /// every blocker; none where no place gives [`TICK_MIN_MM`].
    fn ticks(&self, s: f64, lower: bool, (a, b): (f64, f64)) -> Vec<Tick> {
        let dir = if lower { -1.0 } else { 1.0 };
        let c = TICK_CLEARANCE_MM;
        // How long the owner's tick at `t` can be: to the nearest blocker across it, less the
        // clearance.
        let reach = |t: f64| {
            let (x0, x1) = (s.min(s + dir * TICK_MM), s.max(s + dir * TICK_MM));
            let (lo, hi) = (DVec2::new(x0 - c, t - c), DVec2::new(x1 + c, t + c));
            self.blockers
                .iter()
                .filter_map(|&(p, q)| clip_closed(self.cp(p), self.cp(q), lo, hi))
                .map(|(p, q)| (p.x - s).abs().min((q.x - s).abs()) - c)
                .fold(TICK_MM, f64::min)
        };
        let inset = 2.0;
        let half = 0.5 * (b - a);
        let mut out: Vec<Tick> = Vec::new();
        for (from, step) in [(a + inset, STEP_MM), (b - inset, -STEP_MM)] {
            let best = (0..)
                .map(|k| from + step * k as f64)
                .take_while(|t| (t - from).abs() <= half - inset)
                .map(|t| (t, reach(t)))
                .fold(None, |best: Option<(f64, f64)>, (t, r)| match best {
                    Some(b) if b.1 >= r => Some(b),
                    _ => Some((t, r)),
                });
            if let Some((t, r)) = best.filter(|b| b.1 >= TICK_MIN_MM) {
                let at = self.cp(DVec2::new(s, t));
                if out.iter().all(|o| o.at.distance(at) > 1.0) {
                    out.push(Tick { at, owner_mm: r });
                }
            }
        }
        out
    }

    /// The seams of this axis for `n` pieces over `(lo, hi)`, each piece with its laps at most
    /// `usable`: all cut positions (`lo`, the seams, `hi`) and, per seam, whether the lower piece
    /// carries its laps. Greedy from the low end, each seam at its best [`Score`], the rest still
    /// able to fit and no piece narrower than [`MIN_SHARE`] of an even split where that fits.
    fn search(
        &self,
        n: usize,
        (lo, hi): (f64, f64),
        usable: f64,
        across: &[f64],
    ) -> (Vec<f64>, Vec<bool>) {
        let ov = self.overlap;
        let mut cuts = vec![lo];
        let mut sides = Vec::new();
        let mut carried_low = 0.0;
        for i in 1..n {
            let prev = cuts[i - 1];
            let rest = (n - i) as f64;
            let mut best: Option<(Score, f64, bool)> = None;
            for lower in [true, false] {
                let (own, next) = if lower { (ov, 0.0) } else { (0.0, ov) };
                // No sliver: every piece at least MIN_SHARE of an even split, where that fits.
                let share = MIN_SHARE * (hi - lo) / n as f64;
                let max = (prev + usable - carried_low - own).min(hi - ov);
                let min = (hi + next + (rest - 1.0) * ov - rest * usable).max(prev + ov);
                let (min, max) = if min.max(prev + share) <= max.min(hi - rest * share) {
                    (min.max(prev + share), max.min(hi - rest * share))
                } else {
                    (min, max)
                };
                if min > max + EPS {
                    continue;
                }
                let steps = ((max - min) / STEP_MM).floor() as usize;
                let candidates = (0..=steps)
                    .map(|k| min + k as f64 * STEP_MM)
                    .chain(std::iter::once(max));
                for s in candidates {
                    let score = self.score(s, lower, across);
                    if best.is_none_or(|(b, _, _)| score > b) {
                        best = Some((score, s, lower));
                    }
                }
            }
            // The grid's count guarantees a window; should rounding close it, split evenly.
            let (s, lower) = best.map_or((prev + (hi - prev) / (n - i + 1) as f64, true), |b| {
                (b.1, b.2)
            });
            cuts.push(s);
            sides.push(lower);
            carried_low = if lower { 0.0 } else { ov };
        }
        cuts.push(hi);
        (cuts, sides)
    }

    /// A seam's merit, best first: the lap of its worst-joined pair up to [`ENOUGH_LAP_MM`],
    /// then the least length of scored crease within [`CLEARANCE_MM`] of the seam (a crease
    /// along a seam, or a seam through a crowded vertex, leaves pieces hinged on a cut), then
    /// that worst lap and the total lap (mm).
    fn score(&self, s: f64, lower: bool, across: &[f64]) -> Score {
        let mut worst = f64::INFINITY;
        let mut total = 0.0;
        for j in 0..across.len() - 1 {
            let len: f64 = self
                .stretches(s, lower, self.pair_range(j, across))
                .iter()
                .map(|(a, b)| b - a)
                .sum();
            total += len;
            if self.joined(s, (across[j], across[j + 1])) {
                worst = worst.min(len);
            }
        }
        let c = CLEARANCE_MM;
        let (y0, y1) = (across[0], across[across.len() - 1]);
        let (lo, hi) = (DVec2::new(s - c, y0), DVec2::new(s + c, y1));
        let near: f64 = self
            .creases
            .iter()
            .filter_map(|&(a, b)| clip_closed(self.cp(a), self.cp(b), lo, hi))
            .map(|(p, q)| p.distance(q))
            .sum();
        Score {
            enough: worst.min(ENOUGH_LAP_MM),
            near: -near,
            worst,
            total,
        }
    }
}

/// [`Frame::score`]'s terms, compared in order (greater is better).
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
struct Score {
    enough: f64,
    near: f64,
    worst: f64,
    total: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn crease(x: f64) -> Segment {
        Segment {
            a: DVec2::new(x, 0.0),
            b: DVec2::new(x, 100.0),
            kind: CreaseKind::Mountain,
            fold: -1.0,
        }
    }

    fn part() -> Vec<Path> {
        vec![Path::closed(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(200.0, 0.0),
            DVec2::new(200.0, 100.0),
            DVec2::new(0.0, 100.0),
        ])]
    }

    const BOX: (DVec2, DVec2) = (DVec2::ZERO, DVec2::new(200.0, 100.0));

    #[test]
    fn the_seam_moves_off_the_creases_and_its_lap_holds_none() {
        // Creases every 8 mm from 60 to 140 mm, the middle of the pattern, but for a 24 mm gap at
        // 108..132: an even split (100) would glue creases; the only band clear by the clearance
        // is in the gap.
        let segs: Vec<Segment> = (0..=10)
            .map(|k| 60.0 + 8.0 * k as f64)
            .filter(|x| !(*x > 108.0 && *x < 128.0))
            .map(crease)
            .collect();
        let tiling = layout(&segs, &part(), BOX, (2, 1), DVec2::new(150.0, 120.0), 15.0).unwrap();
        let laps: Vec<&Lap> = tiling.laps().collect();
        assert_eq!(laps.len(), 1);
        let lap = laps[0];
        assert!(
            lap.rect.lo.x >= 108.0 + CLEARANCE_MM - 1e-9
                && lap.rect.hi.x <= 132.0 - CLEARANCE_MM + 1e-9,
            "{:?}",
            lap.rect
        );
        // The whole seam is glued, but for the clearance at the outline.
        assert!((lap.length() - (100.0 - 2.0 * CLEARANCE_MM)).abs() < 1e-9);
        // Bodies meet at the seam, each piece fits its sheet.
        let (a, b) = (&tiling.pieces[0], &tiling.pieces[1]);
        assert_eq!(a.body.hi.x, b.body.lo.x);
        for p in &tiling.pieces {
            assert!(p.extent().hi.x - p.extent().lo.x <= 150.0 + 1e-9);
        }
        assert!(!lap.ticks.is_empty());
    }

    #[test]
    fn creases_everywhere_a_seam_can_go_are_refused_with_the_pair() {
        // Creases every 10 mm: no 15 mm band keeps 1 mm off them.
        let segs: Vec<Segment> = (1..20).map(|k| crease(10.0 * k as f64)).collect();
        let short =
            layout(&segs, &part(), BOX, (2, 1), DVec2::new(150.0, 120.0), 15.0).unwrap_err();
        assert_eq!(
            short.pair,
            (TileId { row: 0, col: 0 }, TileId { row: 0, col: 1 })
        );
        assert_eq!(short.lap_mm, 0.0);
    }

    #[test]
    fn a_crease_across_the_band_splits_the_lap_around_it() {
        // One horizontal crease at y = 50 across the whole pattern: the seam's lap is two
        // stretches, each stopping the clearance short of it and of the outline.
        let segs = vec![Segment {
            a: DVec2::new(0.0, 50.0),
            b: DVec2::new(200.0, 50.0),
            kind: CreaseKind::Valley,
            fold: 1.0,
        }];
        let tiling = layout(&segs, &part(), BOX, (2, 1), DVec2::new(150.0, 120.0), 15.0).unwrap();
        let mut ys: Vec<(f64, f64)> = tiling.laps().map(|l| (l.rect.lo.y, l.rect.hi.y)).collect();
        ys.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(ys, vec![(1.0, 49.0), (51.0, 99.0)]);
    }
}
