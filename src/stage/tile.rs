//! Tiling: a pattern larger than the sheet (minus margins) is split into a grid of tiles of equal
//! size that covers the pattern (not the sheet: no slivers), with exact clipping, an overlap
//! band and alignment ticks across every seam. Each tile becomes its own job, placed on its own
//! sheet. For plotting ([`tile_sheet`]) the band is a glue tab: the lower-left piece of a seam
//! keeps it as plain material under the neighbour (its scores stop at the seam), the neighbour
//! carries the pattern over it, and both are cut along their tile edges where the part
//! crosses them, so every piece comes free.

use crate::job::{Job, Layer, Path, Role, TileId, Tool};
use glam::DVec2;

/// The grid of a pattern with CP bounding box `(lo, hi)` on sheets with `usable` area
/// (sheet minus margins) and an overlap band of `overlap` mm: (columns, rows, step).
/// The step is that of equal tiles that span the pattern exactly: a tile is `step + overlap`
/// wide, at most `usable`.
pub fn grid(lo: DVec2, hi: DVec2, usable: DVec2, overlap: f64) -> (usize, usize, DVec2) {
    let size = hi - lo;
    let count = |extent: f64, usable: f64| {
        if extent <= usable {
            1
        } else {
            ((extent - overlap) / (usable - overlap)).ceil().max(1.0) as usize
        }
    };
    let (cols, rows) = (count(size.x, usable.x), count(size.y, usable.y));
    // n tiles of width w overlapping by `overlap` span n w - (n - 1) overlap = extent.
    let step = |n: usize, extent: f64| (extent - overlap) / n as f64;
    (
        cols,
        rows,
        DVec2::new(step(cols, size.x), step(rows, size.y)),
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
    tiles_with(job, lo, hi, margin, overlap, |(t_lo, t_hi), _| {
        clip(job, t_lo, t_hi)
    })
}

/// Which job of a sheet [`tile_sheet`] tiles.
#[derive(Debug, Clone, PartialEq)]
pub enum Piece {
    /// The front's scores, which stop at the seam where the tile keeps the glue tab, and on
    /// each tab the piece's id and its neighbour's (`A1>A2`: glue A1's tab under A2), drawn
    /// with this tool.
    Front(Tool),
    /// The back's scores, stopping at the seams as the front's.
    Back,
    /// Through-cuts: the outline in the whole tile, and the tile's edges where they cross the
    /// part (closed outlines of `job`, CP frame).
    Cuts,
}

/// The closed outlines of a job's cut layers: where the part is, for [`tile_sheet`].
pub fn outlines(job: &Job) -> Vec<Path> {
    job.layers
        .iter()
        .filter(|l| l.role == Role::Cut)
        .flat_map(|l| l.paths.iter().filter(|p| p.closed).cloned())
        .collect()
}

/// Tile one job of a sheet for plotting: [`tile`], with the glue tabs, tab ids and seam cuts of
/// [`Piece`]; `outlines` are the part's closed outlines (CP frame, [`outlines`] of the cut job).
pub fn tile_sheet(
    job: &Job,
    (lo, hi): (DVec2, DVec2),
    margin: f64,
    overlap: f64,
    piece: Piece,
    outlines: &[Path],
) -> Vec<Job> {
    let usable = job.sheet_mm - DVec2::splat(2.0 * margin);
    let (cols, rows, _) = grid(lo, hi, usable, overlap);
    tiles_with(job, lo, hi, margin, overlap, |(t_lo, t_hi), id| {
        // Tabs on the right and top edges of a tile that has a neighbour there.
        let right = id.col + 1 < cols;
        let top = id.row + 1 < rows;
        match &piece {
            Piece::Front(_) | Piece::Back => {
                let content_hi = t_hi
                    - DVec2::new(
                        if right { overlap } else { 0.0 },
                        if top { overlap } else { 0.0 },
                    );
                let mut scores = clip(job, t_lo, content_hi);
                if let Piece::Front(tool) = &piece {
                    let marks = tab_marks(id, (t_lo, t_hi), (right, top), overlap, outlines);
                    if !marks.is_empty() {
                        // Drawn first, with the other marks.
                        let mut l = Layer::new(Role::Registration, tool.clone());
                        l.paths = marks;
                        scores.layers.insert(0, l);
                    }
                }
                scores
            }
            Piece::Cuts => {
                let edges = [
                    (id.col > 0).then_some((t_lo, DVec2::new(t_lo.x, t_hi.y))),
                    right.then_some((DVec2::new(t_hi.x, t_lo.y), t_hi)),
                    (id.row > 0).then_some((t_lo, DVec2::new(t_hi.x, t_lo.y))),
                    top.then_some((DVec2::new(t_lo.x, t_hi.y), t_hi)),
                ];
                let mut clipped = clip(job, t_lo, t_hi);
                if let Some(cut) = clipped.layers.iter_mut().find(|l| l.role == Role::Cut) {
                    for (a, b) in edges.into_iter().flatten() {
                        cut.paths.extend(inside_runs(a, b, outlines));
                    }
                }
                clipped
            }
        }
    })
}

/// The ids on a tile's glue tabs (right and top, where it has a neighbour): `A1>A2` on the tab
/// that goes under A2, along the tab's centre line.
fn tab_marks(
    id: TileId,
    (t_lo, t_hi): (DVec2, DVec2),
    (right, top): (bool, bool),
    band: f64,
    outlines: &[Path],
) -> Vec<Path> {
    let mut out = Vec::new();
    let name = |row, col| TileId { row, col }.name();
    if right {
        let x = t_hi.x - band / 2.0;
        let text = format!("{}>{}", id.name(), name(id.row, id.col + 1));
        let line = (DVec2::new(x, t_lo.y), DVec2::new(x, t_hi.y));
        out.extend(tab_text(&text, line, band, outlines));
    }
    if top {
        let y = t_hi.y - band / 2.0;
        let text = format!("{}>{}", id.name(), name(id.row + 1, id.col));
        let line = (DVec2::new(t_lo.x, y), DVec2::new(t_hi.x, y));
        out.extend(tab_text(&text, line, band, outlines));
    }
    out
}

/// `text` along the centre line `line` of a glue tab `band` mm wide, centred on the longest
/// stretch of it inside the part, a third of the band high; nothing where it does not fit.
fn tab_text(text: &str, line: (DVec2, DVec2), band: f64, outlines: &[Path]) -> Vec<Path> {
    let height = band / 3.0;
    let length = super::lettering::text_length(text, height);
    let Some(run) = inside_runs(line.0, line.1, outlines)
        .into_iter()
        .max_by(|a, b| a.length().total_cmp(&b.length()))
    else {
        return Vec::new();
    };
    if run.length() < length + 2.0 * height {
        return Vec::new();
    }
    let (a, b) = run.ends();
    let dir = (b - a).normalize();
    // Centred on the line: the baseline half a height to the glyphs' down side.
    let start = 0.5 * (a + b) - dir * (length / 2.0) - dir.perp() * (height / 2.0);
    super::lettering::text_paths(text, start, dir, height)
}

/// The parts of the segment `a b` inside the closed `outlines` (even-odd), as open paths.
fn inside_runs(a: DVec2, b: DVec2, outlines: &[Path]) -> Vec<Path> {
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
    let inside = |q: DVec2| {
        outlines
            .iter()
            .filter(|p| super::outline::inside(q, &p.points))
            .count()
            % 2
            == 1
    };
    ts.windows(2)
        .filter(|w| (w[1] - w[0]) * d.length() > 1e-6 && inside(a + d * (0.5 * (w[0] + w[1]))))
        .map(|w| Path::open(vec![a + d * w[0], a + d * w[1]]))
        .collect()
}

/// The tiles of `job`: each made by `finish` from the tile's rectangle and id (the job clipped
/// to it, as it needs), with alignment ticks, moved onto its sheet.
fn tiles_with(
    job: &Job,
    lo: DVec2,
    hi: DVec2,
    margin: f64,
    overlap: f64,
    finish: impl Fn((DVec2, DVec2), TileId) -> Job,
) -> Vec<Job> {
    let usable = job.sheet_mm - DVec2::splat(2.0 * margin);
    let (cols, rows, step) = grid(lo, hi, usable, overlap);
    let size = step + DVec2::splat(overlap);
    let mut out = Vec::new();
    for row in 0..rows {
        for col in 0..cols {
            let t_lo = lo + DVec2::new(col as f64 * step.x, row as f64 * step.y);
            let t_hi = t_lo + size;
            let id = TileId { row, col };
            let mut piece = finish((t_lo, t_hi), id);
            piece.tile = Some(id);
            let mut marks = Layer::new(Role::Reference, Tool::none());
            marks.label = Some("TileMarks");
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
