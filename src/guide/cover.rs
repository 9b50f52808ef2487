//! The guide's cover: views, legend, notes, page map, scale bar.

use super::views::view_box;
use super::{GuideInfo, PAGE_MARGIN_MM, kind_layers, margin_text, page, reference, text};
use crate::crease::CreasePattern;
use crate::job::{Path, Role, Side};
use crate::render::View;
use crate::write::page::{Page, PageLayer};
use glam::DVec2;

fn legend(at: DVec2) -> Vec<PageLayer> {
    let mut layers: Vec<PageLayer> = kind_layers().iter().map(PageLayer::of).collect();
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
fn page_map(lo: DVec2, size: DVec2, (cols, rows): (usize, usize)) -> PageLayer {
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
            let name = super::page_name(crate::job::TileId { row: r, col: c }, cols);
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
    // Over the map's left edge, or further left where the map is narrower than its title.
    let title = text(
        origin + DVec2::new(0.0, rows as f64 * cell + 2.0),
        3.0,
        "page map",
    );
    let width = super::text_box(&title).1.x - title.at.x;
    let x = origin.x.min(lo.x + size.x - width);
    map.labels
        .push(text(DVec2::new(x, title.at.y), 3.0, "page map"));
    map
}

/// The cover's layout: the top of the three views (their size is a third of the page width).
fn cover_views_top(paper: DVec2) -> (f64, f64) {
    let w = (paper.x - 2.0 * PAGE_MARGIN_MM - 10.0) / 3.0;
    (w, paper.y - 25.0 - w)
}

/// Distance between the lines of the cover's notes, and their text height, mm.
const NOTE_PITCH_MM: f64 = 5.0;
const NOTE_HEIGHT_MM: f64 = 3.0;
/// The scale bar's and test square's block: the notes and the map stay above this, mm.
const BOTTOM_BLOCK_TOP_MM: f64 = 60.0;
/// The narrowest page the cover's bottom block takes: the 100 mm bar, a gap, the 40 mm square.
pub const MIN_COVER_WIDTH_MM: f64 = 2.0 * PAGE_MARGIN_MM + 155.0;

/// The top of the cover's notes (below the views and the legend).
fn notes_top(paper: DVec2) -> f64 {
    cover_views_top(paper).1 - 40.0
}

/// The box of the page map on the cover: between the notes (from `notes_top` down, wrapped
/// to the page) and the scale bar.
fn cover_map_box(info: &GuideInfo, grid: (usize, usize)) -> (DVec2, DVec2) {
    // The longer wording ("on the next page") bounds the lines either way.
    let lines = notes_lines(info, grid, false).len();
    let lo = DVec2::new(PAGE_MARGIN_MM, BOTTOM_BLOCK_TOP_MM + 4.0);
    let size = DVec2::new(
        info.paper_mm.x - 2.0 * PAGE_MARGIN_MM,
        (notes_top(info.paper_mm) - NOTE_PITCH_MM * lines as f64 - 4.0) - lo.y,
    );
    (lo, size)
}

/// Whether the page map goes on the cover: if its cells can be [`MIN_COVER_CELL_MM`] there.
pub(super) fn map_on_cover(info: &GuideInfo, (cols, rows): (usize, usize)) -> bool {
    let (_, size) = cover_map_box(info, (cols, rows));
    size.x / cols as f64 >= MIN_COVER_CELL_MM && (size.y - 5.0) / rows as f64 >= MIN_COVER_CELL_MM
}

/// The page height the cover needs on this paper's width (its notes above the bottom block),
/// mm; the guide is refused on a shorter page.
pub(super) fn needed_height(info: &GuideInfo, grid: (usize, usize)) -> f64 {
    let lines = notes_lines(info, grid, false).len() as f64;
    // notes_top(paper) is paper.y less a fixed part for the title, views and legend.
    let fixed = info.paper_mm.y - notes_top(info.paper_mm);
    fixed + NOTE_PITCH_MM * (lines - 1.0) + NOTE_HEIGHT_MM + BOTTOM_BLOCK_TOP_MM
}

/// The cover: three views of the folded shape, the legend, the notes (material, pages, print
/// size, folding steps), the page map when it fits, the scale bar and test square; and the page
/// map on a page of its own when it does not.
pub(super) fn cover(
    pattern: &CreasePattern,
    info: &GuideInfo,
    (cols, rows): (usize, usize),
) -> Vec<Page> {
    let paper = info.paper_mm;
    let (_, top) = cover_views_top(paper);
    let mut layers = cover_views(pattern, info);
    let y = top - 10.0;
    layers.extend(legend(DVec2::new(PAGE_MARGIN_MM, y)));
    let (map_lo, map_size) = cover_map_box(info, (cols, rows));
    let on_cover = map_on_cover(info, (cols, rows));
    layers.push(cover_notes(info, (cols, rows), on_cover));
    if on_cover {
        layers.push(page_map(map_lo, map_size, (cols, rows)));
    }
    layers.push(scale_bar());
    let mut cover = page(info, Side::Front, layers);
    cover.caption = format!("{} fold guide - print at 100 % / actual size", info.name);
    let mut out = vec![cover];
    if !on_cover {
        out.push(page_map_page(info, (cols, rows)));
    }
    out
}

/// The top, side and oblique views of the folded shape in a row.
fn cover_views(pattern: &CreasePattern, info: &GuideInfo) -> Vec<PageLayer> {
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

/// The cover's title and notes, the notes from [`notes_top`] down.
fn cover_notes(info: &GuideInfo, grid: (usize, usize), on_cover: bool) -> PageLayer {
    let paper = info.paper_mm;
    let mut notes = reference("Cover");
    // As large as 7 mm, as small as the page's width needs.
    let title = format!("{} - fold guide", info.name);
    let usable = paper.x - 2.0 * PAGE_MARGIN_MM;
    let height = 7f64.min(usable / (0.56 * 1.4 * title.chars().count() as f64));
    notes
        .labels
        .push(margin_text(paper.y - 17.0, height, title));
    let mut y = notes_top(paper);
    for line in notes_lines(info, grid, on_cover) {
        notes.labels.push(margin_text(y, NOTE_HEIGHT_MM, line));
        y -= NOTE_PITCH_MM;
    }
    notes
}

/// The notes' lines, each wrapped at the page's width (by the labels' width estimate).
fn notes_lines(info: &GuideInfo, (cols, rows): (usize, usize), on_cover: bool) -> Vec<String> {
    let mut lines = vec![
        format!(
            "material: {}; cutter sheet {} x {} mm; outside of the shape: {} side",
            info.material, info.sheet_mm.x, info.sheet_mm.y, info.outside
        ),
        format!(
            "crease pattern pages: {rows} row(s) x {cols} column(s) (map {}), then the back mirrored, then an overview",
            if on_cover {
                "below"
            } else {
                "on the next page"
            }
        ),
        "PRINT AT 100 % / ACTUAL SIZE - check the 100 mm bar and the 40 mm test square below"
            .into(),
    ];
    if let Some(t) = &info.thickness {
        let bends = t.bends().len();
        lines.push(format!(
            "the scores are drawn where the plot scores them, moved for a {} mm sheet; {}",
            t.thickness(),
            if bends == 0 {
                "the faces close round every vertex".to_string()
            } else {
                format!(
                    "circled on the pattern pages: {bends} vertices where the sheet must bend (it misses by {:.1} mm at most)",
                    t.bends()[0].after.mm()
                )
            }
        ));
    }
    lines.extend([
        String::new(),
        "folding: 1. score mountains on the front and valleys on the back (tuckplot plot);".into(),
        "2. pre-fold every crease, mountains first; 3. collapse the shape from the centre out;"
            .into(),
    ]);
    if info.fins.is_empty() {
        lines.push("4. no fins to tuck.".into());
    } else {
        lines.push("4. fold the fins last:".into());
        // One line per class, so many fins take a few lines.
        for (class, what) in [
            ("tuck", "tuck inside the shape"),
            ("flap", "flap outside the shape"),
            ("on_surface", "flap lying on the surface"),
            ("mixed", "mixed (passes through the surface!)"),
        ] {
            let regions: Vec<&str> = info
                .fins
                .iter()
                .filter(|(_, c)| c == class || (class == "mixed" && !KNOWN.contains(&c.as_str())))
                .map(|(r, _)| r.as_str())
                .collect();
            if !regions.is_empty() {
                let noun = if regions.len() == 1 {
                    "region"
                } else {
                    "regions"
                };
                lines.push(format!("   {noun} {}: {what}", regions.join(", ")));
            }
        }
    }
    let width = info.paper_mm.x - 2.0 * PAGE_MARGIN_MM;
    lines
        .iter()
        .flat_map(|l| super::wrap(l, NOTE_HEIGHT_MM, width))
        .collect()
}

/// The fin classes the notes name; any other is listed as mixed.
const KNOWN: [&str; 3] = ["tuck", "flap", "on_surface"];

/// A 100 mm scale bar with 10 mm ticks, and a 40 mm test square.
fn scale_bar() -> PageLayer {
    let mut scale = PageLayer::new(Role::Cut, "ScaleBar");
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
        .push(text(sq + DVec2::new(2.0, 2.0), 2.5, "40 mm test square"));
    scale
}

/// The page map on a page of its own, under a title that fits the page's width.
fn page_map_page(info: &GuideInfo, (cols, rows): (usize, usize)) -> Page {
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
