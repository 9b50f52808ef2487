//! Tiling: a pattern larger than the sheet (minus margins) is split into a grid of tiles that
//! covers the pattern (not the sheet: no slivers), with exact clipping. [`tile`] makes equal
//! tiles overlapping by a band, with alignment ticks across every seam (the guide's pages).
//! For plotting ([`tile_sheet`]) the pieces are those of a [`Tiling`] (`seams`): each piece's
//! scores stop at its seams, its glue laps are plain material under the neighbour, and its cut
//! is its share of the part, laps included, as closed loops. Each becomes its own job, placed on
//! its own sheet.

use super::seams::{Lap, Piece, Rect, TICK_MM, Tiling};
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

/// Clip the segment `a b` to the rectangle `[lo, hi]`; `None` if outside or only touching.
pub fn clip_segment(a: DVec2, b: DVec2, lo: DVec2, hi: DVec2) -> Option<(DVec2, DVec2)> {
    super::region::clip_closed(a, b, lo, hi).filter(|(c0, c1)| (*c1 - *c0).length() >= 1e-9)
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
pub enum TileJob {
    /// The front's scores, stopping at the piece's seams, and drawn with this tool: on each glue
    /// lap the piece's id and its neighbour's (`A1>A2`: glue A1's lap under A2), on a piece with
    /// no lap its id over a neighbour's lap, and the alignment ticks across every lap's seam.
    Front(Tool),
    /// The back's scores, stopping at the seams as the front's.
    Back,
    /// Through-cuts: each piece's share of the part, body and laps, as closed loops.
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

/// Tile one job of a sheet for plotting into the pieces of `tiling`; `outlines` are the part's
/// closed outlines (CP frame, [`outlines`] of the cut job). Each piece is moved so that its
/// extent (laps included) starts at `(margin, margin)` of its sheet.
pub fn tile_sheet(
    job: &Job,
    tiling: &Tiling,
    margin: f64,
    kind: TileJob,
    outlines: &[Path],
) -> Vec<Job> {
    tiling
        .pieces
        .iter()
        .map(|piece| {
            let body = piece.body;
            let mut out = match &kind {
                TileJob::Front(_) | TileJob::Back => clip(job, body.lo, body.hi),
                TileJob::Cuts => {
                    let mut open = job.clone();
                    for l in open.layers.iter_mut().filter(|l| l.role == Role::Cut) {
                        l.paths.retain(|p| !p.closed);
                    }
                    let mut clipped = clip(&open, body.lo, body.hi);
                    // The outline touches the bounding box: the body's outer edges go past it.
                    let b = tiling.bounds;
                    let out = |v: f64, edge: f64, by: f64| if v == edge { v + by } else { v };
                    let reach = Rect {
                        lo: DVec2::new(out(body.lo.x, b.lo.x, -1.0), out(body.lo.y, b.lo.y, -1.0)),
                        hi: DVec2::new(out(body.hi.x, b.hi.x, 1.0), out(body.hi.y, b.hi.y, 1.0)),
                    };
                    let rects: Vec<Rect> = std::iter::once(reach)
                        .chain(piece.laps.iter().map(|l| l.rect))
                        .collect();
                    let loops = super::region::cut_loops(outlines, &rects);
                    match clipped.layers.iter_mut().find(|l| l.role == Role::Cut) {
                        Some(cut) => cut.paths.splice(0..0, loops).for_each(drop),
                        None => {
                            let mut cut = Layer::new(Role::Cut, Tool::none());
                            cut.paths = loops;
                            clipped.layers.push(cut);
                        }
                    }
                    clipped
                }
            };
            if let TileJob::Front(tool) = &kind {
                let marks = piece_marks(piece, tiling);
                if !marks.is_empty() {
                    // Drawn first, with the other marks.
                    let mut l = Layer::new(Role::Registration, tool.clone());
                    l.paths = marks;
                    out.layers.insert(0, l);
                }
            }
            out.tile = Some(piece.id);
            let mut reference = Layer::new(Role::Reference, Tool::none());
            reference.label = Some("TileMarks");
            reference.paths = std::iter::once(body)
                .chain(piece.laps.iter().map(|l| l.rect))
                .map(rectangle)
                .collect();
            out.layers.push(reference);
            let offset = DVec2::splat(margin) - piece.extent().lo;
            out.map_points(|p| p + offset)
        })
        .collect()
}

/// A rectangle as a closed path.
fn rectangle(r: Rect) -> Path {
    Path::closed(vec![
        r.lo,
        DVec2::new(r.hi.x, r.lo.y),
        r.hi,
        DVec2::new(r.lo.x, r.hi.y),
    ])
}

/// What a piece's front draws at its seams: the ids on its laps (`A1>A2`, on the longest lap it
/// has under each neighbour), its id alone where no such text fits (on a lap of its own or over
/// a neighbour's one its owner has not lettered, longest first), and the ticks across every
/// seam it shares a lap on (on the lap's side for the piece over it).
fn piece_marks(piece: &Piece, tiling: &Tiling) -> Vec<Path> {
    let mut out = Vec::new();
    let by_length = |a: &&Lap, b: &&Lap| b.length().total_cmp(&a.length());
    // The longest lap of each (owner, under) pair, in piece order.
    let longest = |laps: &[&Lap]| -> Vec<Lap> {
        let mut best: Vec<Lap> = Vec::new();
        for l in laps {
            let key = (l.owner, l.under);
            match best.iter_mut().find(|b| (b.owner, b.under) == key) {
                Some(b) if b.length() < l.length() => *b = (*l).clone(),
                Some(_) => {}
                None => best.push((*l).clone()),
            }
        }
        best
    };
    let own: Vec<&Lap> = piece.laps.iter().collect();
    for lap in longest(&own) {
        let text = format!("{}>{}", lap.owner.name(), lap.under.name());
        out.extend(lap_text(&text, &lap));
    }
    let covers: Vec<&Lap> = tiling.laps().filter(|l| l.under == piece.id).collect();
    if out.is_empty() {
        let lettered: Vec<Lap> = tiling
            .pieces
            .iter()
            .flat_map(|p| longest(&p.laps.iter().collect::<Vec<_>>()))
            .collect();
        let mut places: Vec<&Lap> = own.clone();
        places.extend(covers.iter().copied().filter(|l| !lettered.contains(l)));
        places.sort_by(by_length);
        let mut rest: Vec<&Lap> = covers
            .iter()
            .copied()
            .filter(|l| lettered.contains(l))
            .collect();
        rest.sort_by(by_length);
        places.extend(rest);
        if let Some(text) = places
            .iter()
            .map(|l| lap_text(&piece.id.name(), l))
            .find(|t| !t.is_empty())
        {
            out.extend(text);
        }
    }
    for lap in &piece.laps {
        for t in &lap.ticks {
            out.push(Path::open(vec![t.at, t.at + lap.into_owner * t.owner_mm]));
        }
    }
    for lap in covers {
        // Over the lap, which holds no crease; no longer than it is wide.
        let width = (lap.rect.hi - lap.rect.lo).min_element();
        for t in &lap.ticks {
            out.push(Path::open(vec![
                t.at,
                t.at - lap.into_owner * TICK_MM.min(width),
            ]));
        }
    }
    out
}

/// The smallest letters drawn on a lap, mm.
const LETTER_MIN_MM: f64 = 2.0;

/// `text` along the middle of a lap, a third of its width high (less where it is long, down to
/// [`LETTER_MIN_MM`]) with a letter height clear at each end; nothing where it does not fit.
fn lap_text(text: &str, lap: &Lap) -> Vec<Path> {
    let size = lap.rect.hi - lap.rect.lo;
    let along = if size.x >= size.y { DVec2::X } else { DVec2::Y };
    let (long, short) = if size.x >= size.y {
        (size.x, size.y)
    } else {
        (size.y, size.x)
    };
    // The text's length is linear in its height.
    let per_height = super::lettering::text_length(text, 1.0);
    let height = (short / 3.0).min(long / (per_height + 2.0));
    if height < LETTER_MIN_MM {
        return Vec::new();
    }
    let length = per_height * height;
    let centre = 0.5 * (lap.rect.lo + lap.rect.hi);
    // Centred: the baseline half a height to the glyphs' down side.
    let start = centre - along * (length / 2.0) - along.perp() * (height / 2.0);
    super::lettering::text_paths(text, start, along, height)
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
