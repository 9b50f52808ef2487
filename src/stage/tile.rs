//! Tiling: a pattern larger than the sheet (minus margins) is split into a grid of tiles with
//! exact clipping, an overlap band for gluing, a row/column label and alignment ticks across
//! every seam. Each tile becomes its own job, placed on its own sheet.

use super::split::layer;
use crate::job::{Job, Path, Role, TileId, Tool};
use glam::DVec2;

/// The grid of a pattern with CP bounding box `(lo, hi)` on sheets with `usable` area
/// (sheet minus margins) and an overlap band of `overlap` mm: (columns, rows, step).
pub fn grid(lo: DVec2, hi: DVec2, usable: DVec2, overlap: f64) -> (usize, usize, DVec2) {
    let size = hi - lo;
    let step = usable - DVec2::splat(overlap);
    let count = |extent: f64, usable: f64, step: f64| {
        if extent <= usable {
            1
        } else {
            ((extent - overlap) / step).ceil().max(1.0) as usize
        }
    };
    (
        count(size.x, usable.x, step.x),
        count(size.y, usable.y, step.y),
        step,
    )
}

/// Clip the segment `a b` to the rectangle `[lo, hi]` (Liang-Barsky); `None` if outside.
pub fn clip_segment(a: DVec2, b: DVec2, lo: DVec2, hi: DVec2) -> Option<(DVec2, DVec2)> {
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
            if t0 > t1 {
                return None;
            }
        }
    }
    let (c0, c1) = (a + d * t0, a + d * t1);
    if (c1 - c0).length() < 1e-9 {
        None
    } else {
        Some((c0, c1))
    }
}

/// Clip every path of a job to `[lo, hi]`, splitting polylines where they leave it.
pub fn clip(job: &Job, lo: DVec2, hi: DVec2) -> Job {
    let mut out = job.clone();
    for layer in &mut out.layers {
        let mut paths = Vec::new();
        for p in &layer.paths {
            // A path wholly inside the tile stays as it is (a closed outline stays closed).
            if p.points
                .iter()
                .all(|q| q.cmpge(lo).all() && q.cmple(hi).all())
            {
                paths.push(p.clone());
                continue;
            }
            let pts = p.drawn_points();
            let mut current: Vec<DVec2> = Vec::new();
            for w in pts.windows(2) {
                match clip_segment(w[0], w[1], lo, hi) {
                    Some((c0, c1)) => {
                        if current.last().is_none_or(|l| (*l - c0).length() > 1e-9) {
                            if current.len() >= 2 {
                                paths.push(Path::open(std::mem::take(&mut current)));
                            }
                            current = vec![c0];
                        }
                        current.push(c1);
                    }
                    None => {
                        if current.len() >= 2 {
                            paths.push(Path::open(std::mem::take(&mut current)));
                        }
                        current.clear();
                    }
                }
            }
            if current.len() >= 2 {
                paths.push(Path::open(current));
            }
        }
        layer.paths = paths;
        layer
            .labels
            .retain(|l| l.at.cmpge(lo).all() && l.at.cmple(hi).all());
    }
    out
}

/// Split CP-frame jobs into tiles. Returns, per tile, the clipped job moved so that the tile's
/// lower-left corner (band included) sits at `(margin, margin)` of its sheet, with alignment
/// ticks on a reference layer (the tile's name is in the job, its file names and captions).
pub fn tile(job: &Job, lo: DVec2, hi: DVec2, margin: f64, overlap: f64) -> Vec<Job> {
    let usable = job.sheet_mm - DVec2::splat(2.0 * margin);
    let (cols, rows, step) = grid(lo, hi, usable, overlap);
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let t_lo = lo + DVec2::new(col as f64 * step.x, row as f64 * step.y);
            let t_hi = t_lo + usable;
            let mut piece = clip(job, t_lo, t_hi);
            piece.tile = Some(TileId { row, col });
            let mut marks = layer(Role::Reference, Tool::none());
            marks.name = "TileMarks".into();
            // Alignment ticks across every seam (the band edges of the neighbours).
            let tick = 4.0;
            for x in [t_lo.x + overlap, t_hi.x - overlap] {
                for y in [t_lo.y + tick, t_hi.y - tick] {
                    marks.paths.push(Path::open(vec![
                        DVec2::new(x, y - tick),
                        DVec2::new(x, y + tick),
                    ]));
                }
            }
            for y in [t_lo.y + overlap, t_hi.y - overlap] {
                for x in [t_lo.x + tick, t_hi.x - tick] {
                    marks.paths.push(Path::open(vec![
                        DVec2::new(x - tick, y),
                        DVec2::new(x + tick, y),
                    ]));
                }
            }
            piece.layers.push(marks);
            let offset = DVec2::splat(margin) - t_lo;
            out.push(piece.map_points(|p| p + offset));
        }
    }
    out
}
