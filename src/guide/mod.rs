//! The printable fold guide (one PDF): a cover page (three views of the folded shape, legend,
//! material and sheet, page map, "print at 100 %", a 100 mm scale bar and a test square, folding
//! notes), the crease pattern at 1:1 tiled over the paper (front, then the back mirrored about
//! the flip axis), and a reduced overview marked "NOT TO SCALE".
//!
//! Pages are [`Page`]s (the PDF writer's page model: layers of lines, pictures and text, and a
//! footer); the crease pattern's pages are tiled as a [`Job`] by the tiling stage first.

mod cover;
mod fins;
mod sequence;
mod views;

use cover::map_on_cover;
use views::overview;

use crate::crease::{CreaseKind, CreasePattern};
use crate::job::{FlipAxis, Job, Label, Layer, Path, Role, Side, Step, Tool};
use crate::stage;
use crate::write::page::{Page, PageLayer};
use glam::DVec2;

/// What the guide needs to know besides the crease pattern.
#[derive(Debug, Clone)]
pub struct GuideInfo {
    /// Design name.
    pub name: String,
    /// Paper size, mm.
    pub paper_mm: DVec2,
    /// Material profile name and thickness.
    pub material: String,
    /// Stock sheet for the cutter, mm.
    pub sheet_mm: DVec2,
    /// Flip axis for the back.
    pub flip_axis: FlipAxis,
    /// "flap" / "tuck" / ... per fin, with its region.
    pub fins: Vec<(String, String)>,
    /// Which side is the outside.
    pub outside: String,
    /// The pieces a tiled plot cuts (CP frame), drawn on a page of their own; empty otherwise.
    pub pieces: Vec<crate::stage::seams::Piece>,
    /// The simulated fold path the sequence shows; without one it shows the folded form.
    pub path: Option<crate::mechanics::FoldPath>,
    /// Where the material's scores lie (the thickness stage's shifts; the pattern pages draw
    /// them there and circle the vertices where the sheet bends); `None`: on the crease lines.
    pub thickness: Option<crate::stage::thickness::Thickness>,
}

/// A4 portrait, mm: the guide's default paper.
pub const A4_MM: (f64, f64) = (210.0, 297.0);

impl GuideInfo {
    /// What the guide of a built model says besides its crease pattern, with the scores where
    /// the thickness stage of `material` puts them: `solved` when that solve is already made (a
    /// plot's, of the same pattern and material, so it is not made twice), else solved here.
    pub fn of(
        name: &str,
        model: &crate::model::Model,
        paper_mm: (f64, f64),
        material: &crate::profile::Material,
        sheet_mm: (f64, f64),
        flip_axis: FlipAxis,
        solved: Option<crate::stage::thickness::Thickness>,
    ) -> GuideInfo {
        let thickness = solved.unwrap_or_else(|| {
            let segments = crate::job::Segment::all(&model.pattern);
            crate::stage::thickness::Thickness::new(&segments, material)
        });
        GuideInfo {
            name: name.to_string(),
            paper_mm: DVec2::new(paper_mm.0, paper_mm.1),
            material: material.name.clone(),
            sheet_mm: DVec2::new(sheet_mm.0, sheet_mm.1),
            flip_axis,
            fins: model
                .fins
                .iter()
                .map(|f| (f.fin.region.clone(), f.fin.class.as_str().to_string()))
                .collect(),
            outside: model.outside.as_str().to_string(),
            pieces: Vec::new(),
            path: None,
            thickness: Some(thickness),
        }
    }
}

/// The most pages one guide may have: a budget checked before any page is drawn (a pattern of
/// a few metres on A4 would otherwise ask for thousands).
pub const MAX_PAGES: usize = 200;

/// Why a guide cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GuideError {
    /// More pages than [`MAX_PAGES`].
    #[error(
        "too_many_pages: the crease pattern ({w:.0} x {h:.0} mm) needs {pages} pages of {pw} x {ph} mm, over the limit of {limit}; use a larger --paper (a3, or WxH in mm)"
    )]
    TooManyPages {
        /// Pages it would need.
        pages: usize,
        /// [`MAX_PAGES`].
        limit: usize,
        /// Pattern size, mm.
        w: f64,
        /// Pattern size, mm.
        h: f64,
        /// Paper, mm.
        pw: f64,
        /// Paper, mm.
        ph: f64,
    },
    /// A page too small for the cover (its bar and test square side by side, its notes above).
    #[error(
        "paper_too_small: the cover needs a page of at least {need_w:.0} x {need_h:.0} mm (the 100 mm bar and the 40 mm test square side by side, the notes above them); --paper is {pw} x {ph} mm"
    )]
    PaperTooSmall {
        /// Width it needs, mm.
        need_w: f64,
        /// Height it needs at that width (or at the paper's, if wider), mm.
        need_h: f64,
        /// Paper, mm.
        pw: f64,
        /// Paper, mm.
        ph: f64,
    },
    /// More creases than a plot may take.
    #[error(
        "too_many_segments: the crease pattern has {strokes} segments, over the limit of {limit}; a pattern that dense cannot be folded by hand (fewer rings or a lower order N)"
    )]
    TooManyStrokes {
        /// Creases of the pattern.
        strokes: usize,
        /// The plot's limit.
        limit: usize,
    },
}

/// Radius of the circle that marks a vertex where the sheet bends, mm.
pub const BEND_MARK_MM: f64 = 2.5;

/// Margin of guide pages, mm.
pub const PAGE_MARGIN_MM: f64 = 10.0;
/// Overlap band between tiled pages, mm.
pub const PAGE_OVERLAP_MM: f64 = 12.0;

fn role_of(kind: CreaseKind) -> Role {
    match kind {
        CreaseKind::Mountain => Role::Mountain,
        CreaseKind::Valley => Role::Valley,
        CreaseKind::Flat => Role::Flat,
        CreaseKind::Boundary | CreaseKind::BlankEdge => Role::Cut,
    }
}

fn kind_layers() -> Vec<Layer> {
    let mut v: Vec<Layer> = [Role::Flat, Role::Valley, Role::Mountain, Role::Cut]
        .into_iter()
        .map(|r| Layer::new(r, Tool::none()))
        .collect();
    v[0].dash_mm = Some([2.0, 1.5]);
    v
}

/// An empty reference layer of a page, called `label`.
fn reference(label: &'static str) -> PageLayer {
    PageLayer::new(Role::Reference, label)
}

fn text(at: DVec2, height: f64, s: impl Into<String>) -> Label {
    Label {
        at,
        height,
        text: s.into(),
    }
}

/// The box a label covers, estimated wide: the PDF writer's Helvetica runs at most about 0.56
/// of the font size per character, and the font is 1.4 times the label's height.
pub(crate) fn text_box(l: &Label) -> (DVec2, DVec2) {
    let width = l.text.chars().count() as f64 * 0.56 * 1.4 * l.height;
    (l.at, l.at + DVec2::new(width, l.height))
}

/// `text` cut into lines no wider than `width` mm at `height` (by [`text_box`]'s estimate), at
/// spaces where it can, continued lines indented; an empty text is one empty line.
pub(crate) fn wrap(text: &str, height: f64, width: f64) -> Vec<String> {
    let per_char = 0.56 * 1.4 * height;
    let fits = ((width / per_char).floor() as usize).max(8);
    let mut lines = Vec::new();
    let mut rest: Vec<char> = text.chars().collect();
    let mut indent = "";
    while indent.len() + rest.len() > fits {
        let room = fits - indent.len();
        let cut = rest[..=room]
            .iter()
            .rposition(|&c| c == ' ')
            .filter(|&k| k > room / 3)
            .unwrap_or(room);
        let line: String = rest[..cut].iter().collect();
        lines.push(format!("{indent}{}", line.trim_end()));
        rest.drain(..cut);
        while rest.first() == Some(&' ') {
            rest.remove(0);
        }
        indent = "   ";
    }
    lines.push(format!("{indent}{}", rest.iter().collect::<String>()));
    lines
}

/// A text at the page's left margin, `y` mm up.
fn margin_text(y: f64, height: f64, s: impl Into<String>) -> Label {
    text(DVec2::new(PAGE_MARGIN_MM, y), height, s)
}

/// [`margin_text`] on one line between the margins of a page `width` mm wide: `height` high,
/// or less where it is long (a design's name may be).
fn margin_line(y: f64, height: f64, width: f64, s: impl Into<String>) -> Label {
    let s = s.into();
    let room = width - 2.0 * PAGE_MARGIN_MM;
    let per_height = text_box(&text(DVec2::ZERO, 1.0, s.as_str())).1.x;
    text(
        DVec2::new(PAGE_MARGIN_MM, y),
        height.min(room / per_height.max(1e-9)),
        s,
    )
}

/// The guide's pages of a side take the step of that side's job.
fn step_of(side: Side) -> Step {
    match side {
        Side::Front => Step::Front,
        Side::Back => Step::Back,
    }
}

/// A page of the guide with these layers, its footer what it is and how to print it.
fn page(info: &GuideInfo, side: Side, layers: Vec<PageLayer>) -> Page {
    Page {
        layers,
        ..Page::of_job(&sheet(info, side, Vec::new()))
    }
}

/// The paper of the guide as a job of these layers (for the stages that tile and move them).
fn sheet(info: &GuideInfo, side: Side, layers: Vec<Layer>) -> Job {
    Job {
        name: info.name.clone(),
        sheet_mm: info.paper_mm,
        step: step_of(side),
        flip_axis: info.flip_axis,
        tile: None,
        thickness_mm: 0.0,
        layers,
    }
}

/// The crease pattern as a CP-frame job with one layer per kind and the fins marked; their
/// labels only at 1:1 (`labelled`), where they cannot crowd each other.
fn cp_job(pattern: &CreasePattern, info: &GuideInfo, mirror_x: Option<f64>, labelled: bool) -> Job {
    let mut layers = kind_layers();
    let place = |mut p: DVec2| {
        if let Some(cx) = mirror_x {
            p.x = 2.0 * cx - p.x;
        }
        p
    };
    for (i, c) in pattern.creases.iter().enumerate() {
        let (a, b) = (pattern.cp[c.v[0]], pattern.cp[c.v[1]]);
        // A score is drawn where the plot scores it: each line at its offset from the crease.
        let offsets: Vec<f64> = match &info.thickness {
            Some(t) if t.placed().get(i).is_some_and(|h| !h.lines.is_empty()) => {
                t.placed()[i].lines.iter().map(|l| l.0).collect()
            }
            _ => vec![0.0],
        };
        let n = (b - a).perp().normalize_or_zero();
        let role = role_of(c.kind);
        let layer = layers.iter_mut().find(|l| l.role == role).unwrap();
        for o in offsets {
            layer
                .paths
                .push(Path::open(vec![place(a + n * o), place(b + n * o)]));
        }
    }
    if labelled && let Some(t) = &info.thickness {
        let mut bends = Layer {
            label: Some("Bends"),
            ..Layer::new(Role::Reference, Tool::none())
        };
        for v in t.bends() {
            let at = place(v.at);
            bends.paths.push(Path::closed(
                (0..16)
                    .map(|k| {
                        at + DVec2::from_angle(std::f64::consts::TAU * k as f64 / 16.0)
                            * BEND_MARK_MM
                    })
                    .collect(),
            ));
        }
        layers.push(bends);
    }
    let mut fin_layers = fins::fin_layers(pattern, &info.fins, mirror_x);
    if !labelled {
        fin_layers.iter_mut().for_each(|l| l.labels.clear());
    }
    layers.extend(fin_layers);
    sheet(
        info,
        if mirror_x.is_some() {
            Side::Back
        } else {
            Side::Front
        },
        layers,
    )
}

/// The pages that join a tiled page on each side, as the pages are printed (a back page's tiles
/// are of the mirrored pattern, so they lay out the same way).
fn neighbours(t: crate::job::TileId, (cols, rows): (usize, usize)) -> String {
    let name = |row: usize, col: usize| page_name(crate::job::TileId { row, col }, cols);
    let (left, right) = (
        t.col.checked_sub(1),
        (t.col + 1 < cols).then_some(t.col + 1),
    );
    let mut parts = Vec::new();
    if let Some(c) = left {
        parts.push(format!("left: {}", name(t.row, c)));
    }
    if let Some(c) = right {
        parts.push(format!("right: {}", name(t.row, c)));
    }
    if t.row + 1 < rows {
        parts.push(format!("above: {}", name(t.row + 1, t.col)));
    }
    if let Some(r) = t.row.checked_sub(1) {
        parts.push(format!("below: {}", name(r, t.col)));
    }
    if parts.is_empty() {
        "the whole pattern is on this page".into()
    } else {
        format!("joins {}", parts.join(", "))
    }
}

/// A page's name: `P` and its number, row by row from the bottom left (not `A1`, which names
/// the plot's pieces).
pub fn page_name(t: crate::job::TileId, cols: usize) -> String {
    format!("P{}", t.row * cols + t.col + 1)
}

/// How near the paper's edge a text may come, mm: inside what printers leave unprinted.
pub const PRINTABLE_INSET_MM: f64 = 3.0;

/// Move every label of a page inward so all of it is printed (a fin's label by a tile's edge
/// would run off the page).
fn keep_labels_on(page: &mut Page, paper: DVec2) {
    let (lo, hi) = (DVec2::splat(PRINTABLE_INSET_MM), paper - PRINTABLE_INSET_MM);
    for label in page.layers.iter_mut().flat_map(|l| l.labels.iter_mut()) {
        let (a, b) = text_box(label);
        let shift = (hi - b).min(DVec2::ZERO) + (lo - a).max(DVec2::ZERO);
        label.at += shift;
    }
}

/// How many pages the guide has (counted without drawing them): the cover, the map's page if
/// the map does not fit the cover, the tiles of both sides, the overview.
pub fn page_count(pattern: &CreasePattern, info: &GuideInfo) -> usize {
    let (lo, hi) = pattern.bbox_cp();
    let usable = info.paper_mm - DVec2::splat(2.0 * PAGE_MARGIN_MM);
    let (cols, rows, _) = stage::tile::grid(lo, hi, usable, PAGE_OVERLAP_MM);
    let sequence = sequence::step_count(info.fins.len()).div_ceil(sequence::STEPS_PER_PAGE);
    cols.saturating_mul(rows)
        .saturating_mul(2)
        .saturating_add(2 + sequence + usize::from(!map_on_cover(info, (cols, rows))))
        .saturating_add(usize::from(!info.pieces.is_empty()))
}

/// The pages of the guide: the cover (and the page map on a page of its own when it does not
/// fit the cover), the front's tiles, the back's, the overview, and a tiled plot's pieces.
pub fn pages(pattern: &CreasePattern, info: &GuideInfo) -> Result<Vec<Page>, GuideError> {
    let paper = info.paper_mm;
    let too_small = |need_h: f64| GuideError::PaperTooSmall {
        need_w: cover::MIN_COVER_WIDTH_MM,
        need_h: need_h.ceil(),
        pw: paper.x,
        ph: paper.y,
    };
    if paper.x.is_nan() || paper.x < cover::MIN_COVER_WIDTH_MM {
        let mut at_width = info.clone();
        at_width.paper_mm.x = cover::MIN_COVER_WIDTH_MM;
        return Err(too_small(cover::needed_height(&at_width, (1, 1))));
    }
    let (lo, hi) = pattern.bbox_cp();
    let cx = (lo.x + hi.x) / 2.0;
    let usable = paper - DVec2::splat(2.0 * PAGE_MARGIN_MM);
    let (cols, rows, _) = stage::tile::grid(lo, hi, usable, PAGE_OVERLAP_MM);
    if pattern.creases.len() > crate::plot::MAX_SEGMENTS {
        return Err(GuideError::TooManyStrokes {
            strokes: pattern.creases.len(),
            limit: crate::plot::MAX_SEGMENTS,
        });
    }
    let need_h = cover::needed_height(info, (cols, rows));
    if paper.y < need_h {
        return Err(too_small(need_h));
    }
    let count = page_count(pattern, info);
    if count > MAX_PAGES {
        return Err(GuideError::TooManyPages {
            pages: count,
            limit: MAX_PAGES,
            w: hi.x - lo.x,
            h: hi.y - lo.y,
            pw: paper.x,
            ph: paper.y,
        });
    }
    let mut out = cover::cover(pattern, info, (cols, rows));
    out.extend(sequence::pages(pattern, info));
    for (side, mirror) in [(Side::Front, None), (Side::Back, Some(cx))] {
        let cp = cp_job(pattern, info, mirror, true);
        let (blo, bhi) = match mirror {
            None => (lo, hi),
            Some(cx) => (
                DVec2::new(2.0 * cx - hi.x, lo.y),
                DVec2::new(2.0 * cx - lo.x, hi.y),
            ),
        };
        for mut tiled in stage::tile(&cp, blo, bhi, PAGE_MARGIN_MM, PAGE_OVERLAP_MM) {
            tiled.step = step_of(side);
            let mut tile = Page::of_job(&tiled);
            let t = tile.tile.unwrap();
            let mut notes = reference("PageNotes");
            let what = match side {
                Side::Front => "FRONT (crease pattern as drawn)",
                Side::Back => "BACK, mirrored: lay it on the reverse",
            };
            notes.labels.push(margin_line(
                paper.y - 6.5,
                3.5,
                paper.x,
                format!(
                    "{} - page {} of {} x {} - {what}",
                    info.name,
                    page_name(t, cols),
                    rows,
                    cols
                ),
            ));
            notes.labels.push(margin_line(
                paper.y - 9.8,
                2.5,
                paper.x,
                neighbours(t, (cols, rows)),
            ));
            // One footer: the PDF writer's caption, placed clear of what is drawn.
            tile.caption = format!(
                "{} - page {} ({}) - 1:1, print at 100 % / actual size; glue the overlap bands, matching the ticks",
                info.name,
                page_name(t, cols),
                side.as_str()
            );
            keep_labels_on(&mut tile, paper);
            // The orientation glyph next to the pattern's lower-left corner; on the back it is
            // at the mirrored corner and reads right only when the sheet was turned correctly.
            if t.row == 0
                && ((side == Side::Front && t.col == 0)
                    || (side == Side::Back && t.col + 1 == cols))
            {
                // In the corner, inside the tile's alignment ticks (they run along the
                // overlap band's edge, PAGE_OVERLAP_MM in).
                let at = DVec2::new(
                    if side == Side::Front {
                        PAGE_MARGIN_MM + 3.0
                    } else {
                        paper.x - PAGE_MARGIN_MM - 8.0
                    },
                    PAGE_MARGIN_MM + 2.0,
                );
                notes.paths.push(Path::open(vec![
                    at,
                    at + DVec2::Y * 8.0,
                    at + DVec2::new(5.0, 8.0),
                ]));
                notes.paths.push(Path::open(vec![
                    at + DVec2::Y * 4.0,
                    at + DVec2::new(3.5, 4.0),
                ]));
            }
            tile.layers.push(notes);
            out.push(tile);
        }
    }
    out.push(overview(pattern, info));
    out.extend(views::pieces_page(pattern, info));
    Ok(out)
}

#[cfg(test)]
mod tests;
