//! Pictures of the pattern: the views of the folded shape and the reduced overview page.

use super::{GuideInfo, PAGE_MARGIN_MM, cp_job, margin_line, margin_text, reference, text};
use crate::crease::{CreasePattern, FaceOrigin};
use crate::job::Path;
use crate::render::View;
use crate::write::page::{Page, PageLayer};
use glam::DVec2;

/// The folded shape seen from `view`, shaded (opaque faces far to near, fins in their class
/// colour, creases on the faces they lie on), scaled into the box `(lo, size)` under its
/// title, each fin labelled with its region where its first copy is.
pub(super) fn view_box(
    pattern: &CreasePattern,
    info: &GuideInfo,
    view: View,
    lo: DVec2,
    size: DVec2,
    title: &str,
) -> Vec<PageLayer> {
    let classes: Vec<&str> = info.fins.iter().map(|(_, c)| c.as_str()).collect();
    let picture = crate::render::picture(pattern, &classes, view);
    let (a, b) = (picture.lo, picture.hi);
    let scale =
        ((size.x - 4.0) / (b.x - a.x).max(1e-9)).min((size.y - 10.0) / (b.y - a.y).max(1e-9));
    let centre = (a + b) / 2.0;
    let place =
        |p: DVec2| lo + DVec2::new(size.x / 2.0, (size.y - 6.0) / 2.0) + (p - centre) * scale;
    let mut shaded = reference("View");
    shaded.shapes = picture
        .shapes
        .into_iter()
        .map(|mut s| {
            s.path.points.iter_mut().for_each(|p| *p = place(*p));
            s
        })
        .collect();
    for (fin, (region, _)) in info.fins.iter().enumerate() {
        let points: Vec<DVec2> = pattern
            .faces
            .iter()
            .enumerate()
            .filter(
                |(_, f)| matches!(f.origin, FaceOrigin::Fin { fin: k, copy: 0, .. } if k == fin),
            )
            .flat_map(|(f, _)| pattern.face3(f))
            .map(|p| place(view.project(p)))
            .collect();
        if !points.is_empty() {
            let at = points.iter().copied().sum::<DVec2>() / points.len() as f64;
            shaded
                .labels
                .push(text(at + DVec2::new(1.5, 1.5), 2.2, region.clone()));
        }
    }
    let mut frame = reference("Frame");
    frame.paths.push(Path::closed(vec![
        lo,
        lo + DVec2::X * size.x,
        lo + size,
        lo + DVec2::Y * size.y,
    ]));
    frame
        .labels
        .push(text(lo + DVec2::new(2.0, size.y - 5.0), 3.0, title));
    vec![shaded, frame]
}

pub(super) fn overview(pattern: &CreasePattern, info: &GuideInfo) -> Page {
    let paper = info.paper_mm;
    let (lo, hi) = pattern.bbox_cp();
    let box_size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 20.0);
    let scale = (box_size.x / (hi.x - lo.x)).min(box_size.y / (hi.y - lo.y));
    let centre = (lo + hi) / 2.0;
    let mut job = Page::of_job(
        &cp_job(pattern, info, None, false).map_points(|p| paper / 2.0 + (p - centre) * scale),
    );
    let mut notes = reference("Overview");
    notes.labels.push(margin_line(
        paper.y - 12.0,
        5.0,
        paper.x,
        format!(
            "{} - overview - NOT TO SCALE ({:.0} %)",
            info.name,
            scale * 100.0
        ),
    ));
    job.layers.push(notes);
    job.caption = format!("{} overview - NOT TO SCALE", info.name);
    job
}

/// A tiled plot's pieces over a reduced crease pattern: each piece's share outlined with its id,
/// its glue laps hatched and named with the piece they go under; `None` when not tiled.
pub(super) fn pieces_page(pattern: &CreasePattern, info: &GuideInfo) -> Option<Page> {
    if info.pieces.is_empty() {
        return None;
    }
    let paper = info.paper_mm;
    let (lo, hi) = pattern.bbox_cp();
    let box_size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 40.0);
    let scale = (box_size.x / (hi.x - lo.x)).min(box_size.y / (hi.y - lo.y));
    let centre = (lo + hi) / 2.0;
    let place = |p: DVec2| paper / 2.0 - DVec2::Y * 10.0 + (p - centre) * scale;
    let mut job = Page::of_job(&cp_job(pattern, info, None, false).map_points(place));
    let rectangle = |a: DVec2, b: DVec2| {
        let (a, b) = (place(a), place(b));
        Path::closed(vec![a, DVec2::new(b.x, a.y), b, DVec2::new(a.x, b.y)])
    };
    let mut pieces = reference("Pieces");
    for piece in &info.pieces {
        pieces.paths.push(rectangle(piece.body.lo, piece.body.hi));
        let mid = place((piece.body.lo + piece.body.hi) / 2.0);
        pieces
            .labels
            .push(text(mid - DVec2::new(4.0, 3.0), 6.0, piece.id.name()));
        for lap in &piece.laps {
            let (a, b) = (place(lap.rect.lo), place(lap.rect.hi));
            pieces.paths.push(rectangle(lap.rect.lo, lap.rect.hi));
            // Hatched at 45 degrees, 1.5 mm apart on the page.
            let size = b - a;
            let mut k = 0.0;
            while k < size.x + size.y {
                let p = a + DVec2::new(k.min(size.x), (k - size.x).max(0.0));
                let q = a + DVec2::new((k - size.y).max(0.0), k.min(size.y));
                pieces.paths.push(Path::open(vec![p, q]));
                k += 1.5;
            }
        }
    }
    let mut notes = reference("PiecesNotes");
    let lines = [
        format!(
            "{} - the pieces the plot cuts ({} x {} on {:.0} x {:.0} mm sheets) - NOT TO SCALE ({:.0} %)",
            info.name,
            info.pieces.iter().map(|p| p.id.col).max().unwrap_or(0) + 1,
            info.pieces.iter().map(|p| p.id.row).max().unwrap_or(0) + 1,
            info.sheet_mm.x,
            info.sheet_mm.y,
            scale * 100.0
        ),
        "Each piece's id is drawn on it. Hatched: glue laps, plain material of the piece that goes under its neighbour; the id on a lap (A1>A2: A1's lap under A2) says which. Lay the neighbour over the lap edge to edge, line up the ticks across the seam, glue. No lap holds a crease.".into(),
    ];
    let mut y = paper.y - 12.0;
    for (k, line) in lines.into_iter().enumerate() {
        let height = if k == 0 { 4.0 } else { 3.0 };
        for part in super::wrap(&line, height, paper.x - 2.0 * PAGE_MARGIN_MM) {
            notes.labels.push(margin_text(y, height, part));
            y -= 1.5 * height;
        }
    }
    job.layers.push(pieces);
    job.layers.push(notes);
    job.caption = format!("{} pieces - NOT TO SCALE", info.name);
    Some(job)
}
