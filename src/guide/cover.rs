//! The guide's cover: views, legend, notes, page map, scale bar.

use super::views::view_box;
use super::{GuideInfo, PAGE_MARGIN_MM, kind_layers, margin_text, page, reference, text};
use crate::crease::CreasePattern;
use crate::job::{Job, Layer, Path, Role, Side, Tool};
use crate::render::View;
use glam::DVec2;

fn legend(at: DVec2) -> Vec<Layer> {
    let mut layers = kind_layers();
    let names = [
        "almost flat (F): little or no fold",
        "valley (V): scored on the back",
        "mountain (M): scored on the front",
        "cut (outline)",
    ];
    for (k, l) in layers.iter_mut().enumerate() {
        let y = at.y - k as f64 * 6.0;
        l.paths.push(Path::open(vec![
            DVec2::new(at.x, y),
            DVec2::new(at.x + 18.0, y),
        ]));
        l.labels
            .push(text(DVec2::new(at.x + 21.0, y - 1.2), 3.0, names[k]));
    }
    layers
}

/// Smallest page-map cell on the cover, mm: a map that would need smaller cells gets a page of
/// its own.
const MIN_COVER_CELL_MM: f64 = 8.0;

/// The page map (a cell per tile page, labelled as the pages are) in the box `lo..lo + size`,
/// with cells of at most 12 mm, right-aligned at the bottom of the box.
fn page_map(lo: DVec2, size: DVec2, (cols, rows): (usize, usize)) -> Layer {
    let mut map = reference("PageMap");
    let cell = 12f64
        .min(size.x / cols as f64)
        .min((size.y - 5.0) / rows as f64);
    let origin = DVec2::new(lo.x + size.x - cols as f64 * cell, lo.y);
    for r in 0..rows {
        for c in 0..cols {
            let at = origin + DVec2::new(c as f64 * cell, r as f64 * cell);
            map.paths.push(Path::closed(vec![
                at,
                at + DVec2::X * cell,
                at + DVec2::splat(cell),
                at + DVec2::Y * cell,
            ]));
            let name = crate::job::TileId { row: r, col: c }.name();
            // A label fits its cell: about 0.6 of the height per character.
            let height = (cell * 0.3)
                .min(0.8 * cell / (0.6 * name.len() as f64))
                .min(3.5);
            map.labels.push(text(
                at + DVec2::new(0.15 * cell, 0.33 * cell),
                height,
                name,
            ));
        }
    }
    map.labels.push(text(
        origin + DVec2::new(0.0, rows as f64 * cell + 2.0),
        3.0,
        "page map",
    ));
    map
}

/// The cover's layout: the top of the three views (their size is a third of the page width).
fn cover_views_top(paper: DVec2) -> (f64, f64) {
    let w = (paper.x - 2.0 * PAGE_MARGIN_MM - 10.0) / 3.0;
    (w, paper.y - 25.0 - w)
}

/// The box of the page map on the cover: between the notes (from `notes_top` down, 5 mm a
/// line) and the scale bar.
fn cover_map_box(info: &GuideInfo, notes_top: f64) -> (DVec2, DVec2) {
    let notes_lines = 7 + info.fins.len();
    let lo = DVec2::new(PAGE_MARGIN_MM, 64.0);
    let size = DVec2::new(
        info.paper_mm.x - 2.0 * PAGE_MARGIN_MM,
        (notes_top - 5.0 * notes_lines as f64 - 4.0) - lo.y,
    );
    (lo, size)
}

/// Whether the page map goes on the cover: if its cells can be [`MIN_COVER_CELL_MM`] there.
pub(super) fn map_on_cover(info: &GuideInfo, (cols, rows): (usize, usize)) -> bool {
    let (_, top) = cover_views_top(info.paper_mm);
    let (_, size) = cover_map_box(info, top - 40.0);
    size.x / cols as f64 >= MIN_COVER_CELL_MM && (size.y - 5.0) / rows as f64 >= MIN_COVER_CELL_MM
}

/// The cover: three views of the folded shape, the legend, the notes (material, pages, print
/// size, folding steps), the page map when it fits, the scale bar and test square; and the page
/// map on a page of its own when it does not.
pub(super) fn cover(
    pattern: &CreasePattern,
    info: &GuideInfo,
    (cols, rows): (usize, usize),
) -> Vec<Job> {
    let paper = info.paper_mm;
    let (_, top) = cover_views_top(paper);
    let mut layers = cover_views(pattern, info);
    let y = top - 10.0;
    layers.extend(legend(DVec2::new(PAGE_MARGIN_MM, y)));
    let (map_lo, map_size) = cover_map_box(info, y - 30.0);
    let on_cover = map_on_cover(info, (cols, rows));
    layers.push(cover_notes(info, (cols, rows), on_cover, y - 30.0));
    if on_cover {
        layers.push(page_map(map_lo, map_size, (cols, rows)));
    }
    layers.push(scale_bar());
    let mut cover = page(info, Side::Front, layers);
    cover.caption = Some(format!(
        "{} fold guide - print at 100 % / actual size",
        info.name
    ));
    let mut out = vec![cover];
    if !on_cover {
        out.push(page_map_page(info, (cols, rows)));
    }
    out
}

/// The top, side and oblique views of the folded shape in a row.
fn cover_views(pattern: &CreasePattern, info: &GuideInfo) -> Vec<Layer> {
    let (w, top) = cover_views_top(info.paper_mm);
    let views = [
        ("top", View::TOP),
        ("side", View::SIDE),
        (
            "oblique",
            View::oblique(35f64.to_radians(), 30f64.to_radians()),
        ),
    ];
    let mut layers = Vec::new();
    for (k, (title, view)) in views.into_iter().enumerate() {
        let lo = DVec2::new(PAGE_MARGIN_MM + k as f64 * (w + 5.0), top);
        layers.extend(view_box(pattern, info, view, lo, DVec2::splat(w), title));
    }
    layers
}

/// The cover's title and notes, the notes from `y` down.
fn cover_notes(info: &GuideInfo, (cols, rows): (usize, usize), on_cover: bool, y: f64) -> Layer {
    let paper = info.paper_mm;
    let mut notes = reference("Cover");
    notes.labels.push(margin_text(
        paper.y - 17.0,
        7.0,
        format!("{} - fold guide", info.name),
    ));
    let mut y = y;
    let mut line = |s: String| {
        notes.labels.push(margin_text(y, 3.0, s));
        y -= 5.0;
    };
    line(format!(
        "material: {}; cutter sheet {} x {} mm; outside of the shape: {} side",
        info.material, info.sheet_mm.x, info.sheet_mm.y, info.outside
    ));
    line(format!(
        "crease pattern pages: {rows} row(s) x {cols} column(s) (map {}), then the back mirrored, then an overview",
        if on_cover {
            "below"
        } else {
            "on the next page"
        }
    ));
    line(
        "PRINT AT 100 % / ACTUAL SIZE - check the 100 mm bar and the 40 mm test square below"
            .into(),
    );
    line(String::new());
    line(
        "folding: 1. score mountains on the front and valleys on the back (tuckplot plot);".into(),
    );
    line(
        "2. pre-fold every crease, mountains first; 3. collapse the shape from the centre out;"
            .into(),
    );
    if info.fins.is_empty() {
        line("4. no fins to tuck.".into());
    } else {
        line("4. fold the fins last:".into());
        for (region, class) in &info.fins {
            let what = match class.as_str() {
                "tuck" => "tuck inside the shape",
                "flap" => "flap outside the shape",
                "on_surface" => "flap lying on the surface",
                _ => "mixed (passes through the surface!)",
            };
            line(format!("   region {region}: {what}"));
        }
    }
    notes
}

/// A 100 mm scale bar with 10 mm ticks, and a 40 mm test square.
fn scale_bar() -> Layer {
    let mut scale = Layer::new(Role::Cut, Tool::none());
    scale.label = Some("ScaleBar");
    let bar = DVec2::new(PAGE_MARGIN_MM, 25.0);
    scale
        .paths
        .push(Path::open(vec![bar, bar + DVec2::X * 100.0]));
    for k in 0..=10 {
        let x = bar + DVec2::X * (10.0 * k as f64);
        scale.paths.push(Path::open(vec![
            x,
            x + DVec2::Y * if k % 5 == 0 { 4.0 } else { 2.0 },
        ]));
    }
    scale
        .labels
        .push(text(bar + DVec2::new(0.0, -6.0), 3.0, "100 mm"));
    let sq = DVec2::new(PAGE_MARGIN_MM + 115.0, 15.0);
    scale.paths.push(Path::closed(vec![
        sq,
        sq + DVec2::X * 40.0,
        sq + DVec2::splat(40.0),
        sq + DVec2::Y * 40.0,
    ]));
    scale
        .labels
        .push(text(sq + DVec2::new(2.0, 2.0), 3.0, "40 mm test square"));
    scale
}

/// The page map on a page of its own, under a title that fits the page's width.
fn page_map_page(info: &GuideInfo, (cols, rows): (usize, usize)) -> Job {
    let paper = info.paper_mm;
    let mut title = reference("PageMapTitle");
    let words = format!("{} - page map ({rows} x {cols} pages per side)", info.name);
    // As large as 7 mm, as small as the page's width needs (Helvetica: ~0.55 em a char).
    let height = 7f64.min((paper.x - 2.0 * PAGE_MARGIN_MM) / (0.55 * words.chars().count() as f64));
    title
        .labels
        .push(margin_text(paper.y - 17.0, height, words));
    let lo = DVec2::splat(PAGE_MARGIN_MM);
    let size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 15.0);
    page(
        info,
        Side::Front,
        vec![title, page_map(lo, size, (cols, rows))],
    )
}
