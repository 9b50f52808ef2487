//! The printable fold guide (one PDF): a cover page (three views of the folded shape, legend,
//! material and sheet, page map, "print at 100 %", a 100 mm scale bar and a test square, folding
//! notes), the crease pattern at 1:1 tiled over the paper (front, then the back mirrored about
//! the flip axis), and a reduced overview marked "NOT TO SCALE".
//!
//! Pages are plain [`Job`]s (paper-sized sheets with layers), written by the PDF writer.

use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use crate::job::{FlipAxis, Job, Label, Layer, Path, Role, SheetSide, Step, Tool};
use crate::stage::{self, split::layer};
use glam::{DVec2, DVec3};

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
}

/// A4 portrait, mm: the guide's default paper.
pub const A4_MM: (f64, f64) = (210.0, 297.0);

impl GuideInfo {
    /// What the guide of a built model says besides its crease pattern.
    pub fn of(
        name: &str,
        model: &crate::model::Model,
        paper_mm: (f64, f64),
        material: &str,
        sheet_mm: (f64, f64),
        flip_axis: FlipAxis,
    ) -> GuideInfo {
        GuideInfo {
            name: name.to_string(),
            paper_mm: DVec2::new(paper_mm.0, paper_mm.1),
            material: material.to_string(),
            sheet_mm: DVec2::new(sheet_mm.0, sheet_mm.1),
            flip_axis,
            fins: model
                .fins
                .iter()
                .map(|f| (f.fin.region.clone(), f.fin.class.as_str().to_string()))
                .collect(),
            outside: model.outside.as_str().to_string(),
        }
    }
}

/// A map from the folded 3D shape to a drawing plane.
type Projection = Box<dyn Fn(DVec3) -> DVec2>;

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
        .map(|r| layer(r, Tool::none()))
        .collect();
    v[0].dash_mm = Some([2.0, 1.5]);
    v
}

fn text(at: DVec2, height: f64, s: impl Into<String>) -> Label {
    Label {
        at,
        height,
        text: s.into(),
    }
}

/// The guide's pages of a side take the step of that side's job.
fn step_of(side: SheetSide) -> Step {
    match side {
        SheetSide::Front => Step::Front,
        SheetSide::Back => Step::Back,
    }
}

fn page(info: &GuideInfo, side: SheetSide, layers: Vec<Layer>) -> Job {
    Job {
        name: info.name.clone(),
        sheet_mm: info.paper_mm,
        step: step_of(side),
        flip_axis: info.flip_axis,
        tile: None,
        thickness_mm: 0.0,
        caption: None,
        layers,
    }
}

/// The crease pattern as a CP-frame job with one layer per kind.
fn cp_job(pattern: &CreasePattern, info: &GuideInfo, mirror_x: Option<f64>) -> Job {
    let mut layers = kind_layers();
    for c in &pattern.creases {
        let (mut a, mut b) = (pattern.cp[c.v[0]], pattern.cp[c.v[1]]);
        if let Some(cx) = mirror_x {
            a.x = 2.0 * cx - a.x;
            b.x = 2.0 * cx - b.x;
        }
        let role = role_of(c.kind);
        layers
            .iter_mut()
            .find(|l| l.role == role)
            .unwrap()
            .paths
            .push(Path::open(vec![a, b]));
    }
    page(
        info,
        if mirror_x.is_some() {
            SheetSide::Back
        } else {
            SheetSide::Front
        },
        layers,
    )
}

/// A projection of the folded shape into a box: `project` maps 3D to 2D, the result is scaled
/// to fit `(lo, size)` with the fins' faces shaded.
fn view(
    pattern: &CreasePattern,
    project: impl Fn(DVec3) -> DVec2,
    lo: DVec2,
    size: DVec2,
    title: &str,
) -> Vec<Layer> {
    let pts: Vec<DVec2> = pattern.folded.iter().map(|&p| project(p)).collect();
    let (a, b) = pts
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(a, b), p| {
            (a.min(*p), b.max(*p))
        });
    let scale =
        ((size.x - 4.0) / (b.x - a.x).max(1e-9)).min((size.y - 10.0) / (b.y - a.y).max(1e-9));
    let centre = (a + b) / 2.0;
    let place =
        |p: DVec2| lo + DVec2::new(size.x / 2.0, (size.y - 6.0) / 2.0) + (p - centre) * scale;
    let mut fins = layer(Role::Reference, Tool::none());
    fins.name = "Fins".into();
    fins.fill_rgb = Some([200, 200, 200]);
    for (f, face) in pattern.faces.iter().enumerate() {
        if matches!(
            face.origin,
            FaceOrigin::Fin {
                mirrored: false,
                ..
            }
        ) {
            fins.paths.push(Path::closed(
                pattern.face3(f).map(|p| place(project(p))).to_vec(),
            ));
        }
    }
    let mut layers = vec![fins];
    layers.extend(kind_layers());
    for c in &pattern.creases {
        let role = role_of(c.kind);
        let seg = vec![place(pts[c.v[0]]), place(pts[c.v[1]])];
        layers
            .iter_mut()
            .find(|l| l.role == role && l.name != "Fins")
            .unwrap()
            .paths
            .push(Path::open(seg));
    }
    let mut frame = layer(Role::Reference, Tool::none());
    frame.name = "Frame".into();
    frame.paths.push(Path::closed(vec![
        lo,
        lo + DVec2::X * size.x,
        lo + size,
        lo + DVec2::Y * size.y,
    ]));
    frame
        .labels
        .push(text(lo + DVec2::new(2.0, size.y - 5.0), 3.0, title));
    layers.push(frame);
    layers
}

/// How many pages the guide has (counted without drawing them): the cover, the map's page if
/// the map does not fit the cover, the tiles of both sides, the overview.
pub fn page_count(pattern: &CreasePattern, info: &GuideInfo) -> usize {
    let (lo, hi) = pattern.bbox_cp();
    let usable = info.paper_mm - DVec2::splat(2.0 * PAGE_MARGIN_MM);
    let (cols, rows, _) = stage::tile::grid(lo, hi, usable, PAGE_OVERLAP_MM);
    cols.saturating_mul(rows)
        .saturating_mul(2)
        .saturating_add(2 + usize::from(!map_on_cover(info, (cols, rows))))
}

/// The pages of the guide: the cover (and the page map on a page of its own when it does not
/// fit the cover), the front's tiles, the back's, the overview.
pub fn pages(pattern: &CreasePattern, info: &GuideInfo) -> Result<Vec<Job>, GuideError> {
    let paper = info.paper_mm;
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
    let count = cols
        .saturating_mul(rows)
        .saturating_mul(2)
        .saturating_add(3);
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
    let mut out = cover(pattern, info, (cols, rows));
    for (side, mirror) in [(SheetSide::Front, None), (SheetSide::Back, Some(cx))] {
        let cp = cp_job(pattern, info, mirror);
        let (blo, bhi) = match mirror {
            None => (lo, hi),
            Some(cx) => (
                DVec2::new(2.0 * cx - hi.x, lo.y),
                DVec2::new(2.0 * cx - lo.x, hi.y),
            ),
        };
        for mut tile in stage::tile(&cp, blo, bhi, PAGE_MARGIN_MM, PAGE_OVERLAP_MM) {
            tile.step = step_of(side);
            let t = tile.tile.unwrap();
            let mut notes = layer(Role::Reference, Tool::none());
            notes.name = "PageNotes".into();
            let what = match side {
                SheetSide::Front => "FRONT (crease pattern as drawn)",
                SheetSide::Back => "BACK - mirrored about the flip axis: lay it on the reverse",
            };
            notes.labels.push(text(
                DVec2::new(PAGE_MARGIN_MM, paper.y - 7.0),
                3.5,
                format!(
                    "{} - page {} of {} x {} - {what}",
                    info.name,
                    t.name(),
                    rows,
                    cols
                ),
            ));
            notes.labels.push(text(
                DVec2::new(PAGE_MARGIN_MM, 3.0),
                2.5,
                "1:1 - print at 100 % / actual size; glue the overlap bands, matching the ticks",
            ));
            // The orientation glyph next to the pattern's lower-left corner; on the back it is
            // at the mirrored corner and reads right only when the sheet was turned correctly.
            if t.row == 0
                && ((side == SheetSide::Front && t.col == 0)
                    || (side == SheetSide::Back && t.col + 1 == cols))
            {
                let at = DVec2::new(
                    if side == SheetSide::Front {
                        PAGE_MARGIN_MM + 4.0
                    } else {
                        paper.x - PAGE_MARGIN_MM - 10.0
                    },
                    PAGE_MARGIN_MM + 4.0,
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
    Ok(out)
}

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
    let mut map = layer(Role::Reference, Tool::none());
    map.name = "PageMap".into();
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
fn map_on_cover(info: &GuideInfo, (cols, rows): (usize, usize)) -> bool {
    let (_, top) = cover_views_top(info.paper_mm);
    let (_, size) = cover_map_box(info, top - 40.0);
    size.x / cols as f64 >= MIN_COVER_CELL_MM && (size.y - 5.0) / rows as f64 >= MIN_COVER_CELL_MM
}

/// The cover, and the page map's own page when the map does not fit the cover.
fn cover(pattern: &CreasePattern, info: &GuideInfo, (cols, rows): (usize, usize)) -> Vec<Job> {
    let paper = info.paper_mm;
    let (w, top) = cover_views_top(paper);
    let mut layers = Vec::new();
    let views: [(&str, Projection); 3] = [
        ("top", Box::new(|p: DVec3| DVec2::new(p.x, p.y))),
        ("side", Box::new(|p: DVec3| DVec2::new(p.x, p.z))),
        (
            "oblique",
            Box::new(|p: DVec3| {
                let (s, c) = 35f64.to_radians().sin_cos();
                let (x, y) = (c * p.x - s * p.y, s * p.x + c * p.y);
                let el = 30f64.to_radians();
                DVec2::new(x, p.z * el.cos() + y * el.sin())
            }),
        ),
    ];
    for (k, (title, project)) in views.iter().enumerate() {
        let lo = DVec2::new(PAGE_MARGIN_MM + k as f64 * (w + 5.0), top);
        layers.extend(view(pattern, project, lo, DVec2::splat(w), title));
    }
    let mut notes = layer(Role::Reference, Tool::none());
    notes.name = "Cover".into();
    notes.labels.push(text(
        DVec2::new(PAGE_MARGIN_MM, paper.y - 17.0),
        7.0,
        format!("{} - fold guide", info.name),
    ));
    let mut y = top - 10.0;
    layers.extend(legend(DVec2::new(PAGE_MARGIN_MM, y)));
    y -= 30.0;
    let (map_lo, map_size) = cover_map_box(info, y);
    let on_cover = map_on_cover(info, (cols, rows));
    let mut line = |s: String| {
        notes
            .labels
            .push(text(DVec2::new(PAGE_MARGIN_MM, y), 3.0, s));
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
    // 100 mm scale bar with 10 mm ticks, and a 40 mm test square.
    let mut scale = layer(Role::Cut, Tool::none());
    scale.name = "ScaleBar".into();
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
    layers.push(notes);
    if on_cover {
        layers.push(page_map(map_lo, map_size, (cols, rows)));
    }
    layers.push(scale);
    let mut cover = page(info, SheetSide::Front, layers);
    cover.caption = Some(format!(
        "{} fold guide - print at 100 % / actual size",
        info.name
    ));
    let mut out = vec![cover];
    if !on_cover {
        let mut title = layer(Role::Reference, Tool::none());
        title.name = "PageMapTitle".into();
        let words = format!("{} - page map ({rows} x {cols} pages per side)", info.name);
        // As large as 7 mm, as small as the page's width needs (Helvetica: ~0.55 em a char).
        let height =
            7f64.min((paper.x - 2.0 * PAGE_MARGIN_MM) / (0.55 * words.chars().count() as f64));
        title.labels.push(text(
            DVec2::new(PAGE_MARGIN_MM, paper.y - 17.0),
            height,
            words,
        ));
        let lo = DVec2::splat(PAGE_MARGIN_MM);
        let size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 15.0);
        out.push(page(
            info,
            SheetSide::Front,
            vec![title, page_map(lo, size, (cols, rows))],
        ));
    }
    out
}

fn overview(pattern: &CreasePattern, info: &GuideInfo) -> Job {
    let paper = info.paper_mm;
    let (lo, hi) = pattern.bbox_cp();
    let box_size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 20.0);
    let scale = (box_size.x / (hi.x - lo.x)).min(box_size.y / (hi.y - lo.y));
    let centre = (lo + hi) / 2.0;
    let mut job = cp_job(pattern, info, None).map_points(|p| paper / 2.0 + (p - centre) * scale);
    let mut notes = layer(Role::Reference, Tool::none());
    notes.name = "Overview".into();
    notes.labels.push(text(
        DVec2::new(PAGE_MARGIN_MM, paper.y - 12.0),
        6.0,
        format!(
            "{} - overview - NOT TO SCALE ({:.0} %)",
            info.name,
            scale * 100.0
        ),
    ));
    job.layers.push(notes);
    job.caption = Some(format!("{} overview - NOT TO SCALE", info.name));
    job
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelOptions, build};

    fn stool() -> CreasePattern {
        let design = crate::design::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/samples/stool.toml"
        )))
        .unwrap();
        build(&design, &ModelOptions::default()).unwrap().pattern
    }

    fn info() -> GuideInfo {
        GuideInfo {
            name: "stool".into(),
            paper_mm: DVec2::new(210.0, 297.0),
            material: "polypropylene-0.75mm".into(),
            sheet_mm: DVec2::splat(500.0),
            flip_axis: FlipAxis::Vertical,
            fins: vec![("R:2-8".into(), "tuck".into())],
            outside: "front".into(),
        }
    }

    #[test]
    fn every_crease_appears_whole_on_the_pages_it_crosses() {
        let pattern = stool();
        let info = info();
        let pages = pages(&pattern, &info).unwrap();
        let (lo, hi) = pattern.bbox_cp();
        let usable = info.paper_mm - DVec2::splat(2.0 * PAGE_MARGIN_MM);
        let (cols, rows, step) = stage::tile::grid(lo, hi, usable, PAGE_OVERLAP_MM);
        assert!(cols * rows > 1, "the stool does not fit one A4 page");
        // Front tile pages back in the CP frame: page (r, c) shows [t_lo, t_lo + usable].
        let front: Vec<&Job> = pages
            .iter()
            .filter(|p| p.tile.is_some() && p.side() == SheetSide::Front)
            .collect();
        assert_eq!(front.len(), cols * rows);
        let mut covered = 0.0;
        let mut total = 0.0;
        for c in &pattern.creases {
            let (a, b) = (pattern.cp[c.v[0]], pattern.cp[c.v[1]]);
            total += (b - a).length();
            // Its length on each page, summed over the pages, is at least the whole (overlaps repeat).
            let mut on_pages = 0.0;
            for page in &front {
                let t = page.tile.unwrap();
                let t_lo = lo + DVec2::new(t.col as f64 * step.x, t.row as f64 * step.y);
                let back = DVec2::splat(PAGE_MARGIN_MM) - t_lo;
                let role = role_of(c.kind);
                let shown: f64 = page
                    .layers
                    .iter()
                    .filter(|l| l.role == role && l.name != "PageNotes")
                    .flat_map(|l| l.paths.iter())
                    .filter(|p| {
                        // Pieces of this crease: both ends on the segment a-b.
                        p.points.iter().all(|q| {
                            let q = *q - back;
                            let d = b - a;
                            let t = ((q - a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
                            (a + d * t - q).length() < 1e-6
                        })
                    })
                    .map(|p| p.length())
                    .sum();
                on_pages += shown;
            }
            assert!(
                on_pages >= (b - a).length() - 1e-6,
                "crease {a}-{b}: {on_pages} of {} shown",
                (b - a).length()
            );
            covered += on_pages;
        }
        assert!(covered > total, "the overlap bands repeat content");
    }

    #[test]
    fn the_cover_has_a_100_mm_bar_and_the_overview_says_not_to_scale() {
        let pages = pages(&stool(), &info()).unwrap();
        let cover = &pages[0];
        let bar = cover.layers.iter().find(|l| l.name == "ScaleBar").unwrap();
        assert!((bar.paths[0].length() - 100.0).abs() < 1e-12);
        let last = pages.last().unwrap();
        assert!(last.caption.as_deref().unwrap().contains("NOT TO SCALE"));
        let back = pages.iter().filter(|p| p.side() == SheetSide::Back).count();
        let front = pages
            .iter()
            .filter(|p| p.side() == SheetSide::Front && p.tile.is_some())
            .count();
        assert_eq!(back, front, "the back is tiled like the front");
    }

    /// Every point of a layer's paths, and every label's anchor.
    fn points(l: &Layer) -> Vec<DVec2> {
        l.paths
            .iter()
            .flat_map(|p| p.points.iter().copied())
            .chain(l.labels.iter().map(|t| t.at))
            .collect()
    }

    #[test]
    fn the_page_map_stays_clear_of_the_notes_or_gets_its_own_page() {
        let pattern = stool();
        let info = info();
        // A small grid: on the cover, between the scale bar and the lowest line of the notes.
        let small = cover(&pattern, &info, (3, 2));
        assert_eq!(small.len(), 1);
        let notes = small[0].layers.iter().find(|l| l.name == "Cover").unwrap();
        let lowest_note = notes
            .labels
            .iter()
            .map(|t| t.at.y)
            .fold(f64::INFINITY, f64::min);
        let map = small[0]
            .layers
            .iter()
            .find(|l| l.name == "PageMap")
            .unwrap();
        let top = points(map)
            .iter()
            .map(|p| p.y)
            .fold(f64::NEG_INFINITY, f64::max);
        // Labels are anchored at their baseline: the "page map" title rises 3 mm above it.
        assert!(
            top + 3.0 < lowest_note,
            "map top {top} vs notes {lowest_note}"
        );
        let bar = small[0]
            .layers
            .iter()
            .find(|l| l.name == "ScaleBar")
            .unwrap();
        let bar_top = points(bar)
            .iter()
            .map(|p| p.y)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            points(map).iter().all(|p| p.y > bar_top),
            "map over the scale bar"
        );
        // A big grid: a page of its own, every cell on the page, labels up to the last tile.
        for grid in [(12, 9), (24, 6), (3, 30)] {
            let big = cover(&pattern, &info, grid);
            assert_eq!(big.len(), 2, "{grid:?}");
            assert!(big[0].layers.iter().all(|l| l.name != "PageMap"));
            let map = big[1].layers.iter().find(|l| l.name == "PageMap").unwrap();
            let paper = info.paper_mm;
            for p in points(map) {
                assert!(
                    p.cmpge(DVec2::splat(PAGE_MARGIN_MM - 1e-9)).all()
                        && p.cmple(paper - PAGE_MARGIN_MM + 1e-9).all(),
                    "{grid:?}: {p} off the page"
                );
            }
            let last = crate::job::TileId {
                row: grid.1 - 1,
                col: grid.0 - 1,
            };
            assert!(map.labels.iter().any(|t| t.text == last.name()), "{grid:?}");
            assert_eq!(map.paths.len(), grid.0 * grid.1);
        }
    }

    #[test]
    fn the_page_count_checked_is_the_page_count_made() {
        let pattern = stool();
        let mut info = info();
        // The stool on A4: 3 x 2 pages a side, the map on the cover.
        assert_eq!(pages(&pattern, &info).unwrap().len(), 14);
        assert_eq!(page_count(&pattern, &info), 14);
        // On 100 x 140 mm: 7 x 5 a side, and the map on a page of its own.
        info.paper_mm = DVec2::new(100.0, 140.0);
        assert_eq!(pages(&pattern, &info).unwrap().len(), 73);
        assert_eq!(page_count(&pattern, &info), 73);
    }
}
