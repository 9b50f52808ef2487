//! The guide's tests: every page of every sample's guide checked for what a person folding
//! needs (whole creases, fins labelled, tips railed, nothing drawn over anything else).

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
        pieces: Vec::new(),
        path: None,
        thickness: None,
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
    let front: Vec<&Page> = pages
        .iter()
        .filter(|p| p.tile.is_some() && p.side == Side::Front)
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
    assert!(last.caption.as_str().contains("NOT TO SCALE"));
    let back = pages.iter().filter(|p| p.side == Side::Back).count();
    let front = pages
        .iter()
        .filter(|p| p.side == Side::Front && p.tile.is_some())
        .count();
    assert_eq!(back, front, "the back is tiled like the front");
}

/// Every point of a layer's paths, and every label's anchor.
fn points(l: &PageLayer) -> Vec<DVec2> {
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
    let small = cover::cover(&pattern, &info, (3, 2));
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
        let big = cover::cover(&pattern, &info, grid);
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
        assert!(
            map.labels
                .iter()
                .any(|t| t.text == super::page_name(last, grid.0)),
            "{grid:?}"
        );
        assert_eq!(map.paths.len(), grid.0 * grid.1);
    }
}

#[test]
fn the_page_count_checked_is_the_page_count_made() {
    let pattern = stool();
    let mut info = info();
    // The stool on A4: 3 x 2 pages a side, the map on the cover, 7 steps on 2 pages.
    assert_eq!(pages(&pattern, &info).unwrap().len(), 16);
    assert_eq!(page_count(&pattern, &info), 16);
    // On the smallest paper the stool's cover fits (175 x 237 mm): 4 x 3 a side and the map on
    // a page of its own (1 + 1 + 2 x 12 + 2 + 1).
    info.paper_mm = DVec2::new(175.0, 237.0);
    assert_eq!(pages(&pattern, &info).unwrap().len(), 29);
    assert_eq!(page_count(&pattern, &info), 29);
    // A millimetre lower, the cover does not fit: refused, naming the size it needs.
    info.paper_mm = DVec2::new(175.0, 236.0);
    assert!(matches!(
        pages(&pattern, &info),
        Err(GuideError::PaperTooSmall { need_h, .. }) if need_h == 237.0
    ));
    info.paper_mm = DVec2::new(100.0, 140.0);
    assert!(matches!(
        pages(&pattern, &info),
        Err(GuideError::PaperTooSmall { need_w, .. }) if need_w == 175.0
    ));
}

/// A sample's name, its fins (region, class) and its guide's pages.
type SampleGuide = (String, Vec<(String, String)>, Vec<Page>);

/// The samples that plot.
const PLOTTING_SAMPLES: [&str; 6] = [
    "stool",
    "hexagon-tuck",
    "on-surface",
    "flap-quad",
    "search-rescue",
    "dome",
];

/// A sample's crease pattern and its guide's inputs on A4.
fn sample(name: &str) -> (CreasePattern, GuideInfo) {
    let file = format!("{}/samples/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let design = crate::design::load(std::path::Path::new(&file)).unwrap();
    let model = build(&design, &ModelOptions::default()).unwrap();
    let info = GuideInfo::of(
        name,
        &model,
        A4_MM,
        &crate::profile::material("polypropylene-0.75mm").unwrap(),
        (500.0, 500.0),
        FlipAxis::Vertical,
        None,
    );
    (model.pattern, info)
}

/// The guides of the samples that plot.
fn sample_guides() -> Vec<SampleGuide> {
    PLOTTING_SAMPLES
        .iter()
        .map(|name| {
            let (pattern, info) = sample(name);
            let fins = info.fins.clone();
            (name.to_string(), fins, pages(&pattern, &info).unwrap())
        })
        .collect()
}

/// Every fin is labelled, with what to do with it, on a crease-pattern page of each side,
/// and has its step in the fold sequence.
#[test]
fn every_fin_is_labelled_on_the_pattern_pages_of_both_sides() {
    for (name, fins, pages) in sample_guides() {
        for (region, class) in &fins {
            let want = format!("{region} {}, tip ", fins::what_to_do(class));
            for step in [Step::Front, Step::Back] {
                let found = pages
                    .iter()
                    .filter(|p| p.tile.is_some() && p.side == step.side())
                    .any(|p| {
                        p.layers
                            .iter()
                            .flat_map(|l| &l.labels)
                            .any(|l| l.text.starts_with(&want))
                    });
                assert!(found, "{name}: no {step:?} page says {want:?}");
            }
            // And the fold sequence has a step for it.
            let step = format!("Fold the fin of {region}: {}", fins::what_to_do(class));
            let in_sequence = pages.iter().flat_map(|p| &p.layers).flat_map(|l| &l.labels);
            assert!(
                in_sequence.filter(|l| l.text.contains(&step)).count() == 1,
                "{name}: no step {step:?}"
            );
        }
    }
}

/// No two texts of a page overlap, the caption the PDF writer adds included (its boxes
/// estimated as the writer sizes its fonts, erring wide).
#[test]
fn no_two_texts_of_a_page_overlap() {
    use crate::write::pdf::{CAPTION_ADVANCE, CAPTION_Y_MM, caption_place, caption_text};
    for (name, _, pages) in sample_guides() {
        for (k, page) in pages.iter().enumerate() {
            let mut boxes: Vec<(DVec2, DVec2, String)> = page
                .layers
                .iter()
                .flat_map(|l| &l.labels)
                .map(|l| {
                    let (lo, hi) = text_box(l);
                    (lo, hi, l.text.clone())
                })
                .collect();
            let caption = caption_text(page);
            let (x, size) = caption_place(page, &caption);
            let width = caption.chars().count() as f64 * CAPTION_ADVANCE * size;
            let lo = DVec2::new(x, CAPTION_Y_MM);
            boxes.push((lo, lo + DVec2::new(width, 0.72 * size), caption));
            for (i, a) in boxes.iter().enumerate() {
                for b in &boxes[i + 1..] {
                    let apart =
                        a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y;
                    assert!(apart, "{name} page {}: {:?} overlaps {:?}", k + 1, a.2, b.2);
                }
            }
        }
    }
}

/// On every cover, the blocks of different layers (a layer's drawing, and each of its
/// texts: the views and their frames, the legend, the notes, the page map, the scale bar and
/// the test square) are apart, but for a view and its labels inside its own frame.
#[test]
fn the_blocks_of_a_cover_do_not_overlap() {
    type Block<'a> = (DVec2, DVec2, usize, Option<&'a str>);
    // A4, letter, A3, a metre square, and the smallest each sample's cover fits (the narrowest
    // paper, the lowest height that is not refused).
    let mut guides = Vec::new();
    for name in PLOTTING_SAMPLES {
        let (pattern, mut info) = sample(name);
        for paper in [
            (210.0, 297.0),
            (215.9, 279.4),
            (297.0, 420.0),
            (1000.0, 1000.0),
        ] {
            info.paper_mm = DVec2::new(paper.0, paper.1);
            guides.push((name, info.paper_mm, pages(&pattern, &info).unwrap()));
        }
        let smallest = (150..=400)
            .find_map(|h| {
                info.paper_mm = DVec2::new(cover::MIN_COVER_WIDTH_MM, h as f64);
                pages(&pattern, &info).ok().map(|p| (info.paper_mm, p))
            })
            .expect("a height the cover fits");
        assert!(smallest.0.y <= 260.0, "{name}: {}", smallest.0);
        guides.push((name, smallest.0, smallest.1));
    }
    for (name, paper, pages) in &guides {
        let cover = &pages[0];
        let mut blocks: Vec<Block> = Vec::new();
        for (k, l) in cover.layers.iter().enumerate() {
            let points: Vec<DVec2> = l
                .paths
                .iter()
                .chain(l.shapes.iter().map(|s| &s.path))
                .flat_map(|p| p.points.iter().copied())
                .collect();
            if let (Some(lo), Some(hi)) = (
                points.iter().copied().reduce(DVec2::min),
                points.iter().copied().reduce(DVec2::max),
            ) {
                blocks.push((lo, hi, k, Some(l.name.as_str())));
            }
            for t in &l.labels {
                let (lo, hi) = text_box(t);
                blocks.push((lo, hi, k, Some(l.name.as_str())));
            }
        }
        let within = |p: &Block, q: &Block| {
            p.3 == Some("View")
                && q.3 == Some("Frame")
                && p.0.cmpge(q.0).all()
                && p.1.cmple(q.1).all()
        };
        for b in &blocks {
            assert!(
                b.0.cmpge(DVec2::splat(PAGE_MARGIN_MM - 1e-9)).all()
                    && b.1.cmple(*paper - PAGE_MARGIN_MM + 1e-9).all(),
                "{name} on {paper}: the cover's {:?} ({}, {}) leaves the page's margins",
                b.3,
                b.0,
                b.1
            );
        }
        for (i, a) in blocks.iter().enumerate() {
            for b in blocks[i + 1..].iter().filter(|b| b.2 != a.2) {
                let apart = a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y;
                assert!(
                    apart || within(a, b) || within(b, a),
                    "{name} on {paper}: the cover's {:?} ({}, {}) overlaps {:?} ({}, {})",
                    a.3,
                    a.0,
                    a.1,
                    b.3,
                    b.0,
                    b.1
                );
            }
        }
    }
}

/// Every copy of every fin's tip crease (between its mirrored halves) has a rail each side
/// of it on the pattern of both sides, and the fin's labels name the tip's kind.
#[test]
fn every_tip_crease_is_railed_and_its_kind_named() {
    let mut tips = 0;
    for name in PLOTTING_SAMPLES {
        let (pattern, info) = sample(name);
        let cx = (pattern.bbox_cp().0.x + pattern.bbox_cp().1.x) / 2.0;
        for mirror in [None, Some(cx)] {
            let job = cp_job(&pattern, &info, mirror, true);
            let layer = |label| job.layers.iter().find(|l| l.label == Some(label)).unwrap();
            let (rails, marks) = (layer("FinTips"), layer("FinLabels"));
            let place = |p: DVec2| mirror.map_or(p, |cx| DVec2::new(2.0 * cx - p.x, p.y));
            for c in &pattern.creases {
                let Some(fin) = fins::tip_of(&pattern, c) else {
                    continue;
                };
                tips += 1;
                let (a, b) = (place(pattern.cp[c.v[0]]), place(pattern.cp[c.v[1]]));
                let normal = (b - a).perp().normalize();
                let beside = |off: f64| {
                    rails.paths.iter().any(|r| {
                        let [p, q] = [r.points[0], r.points[1]];
                        p.distance(a + normal * off) < 1e-9 && q.distance(b + normal * off) < 1e-9
                    })
                };
                assert!(
                    beside(fins::TIP_RAIL_MM) && beside(-fins::TIP_RAIL_MM),
                    "{name}: tip crease {:?} not railed",
                    c.v
                );
                let (region, class) = &info.fins[fin];
                let kind = match c.kind {
                    CreaseKind::Mountain => "M",
                    CreaseKind::Valley => "V",
                    other => panic!("{name}: a tip crease is {other:?}"),
                };
                let label = format!("{region} {}, tip {kind}", fins::what_to_do(class));
                assert!(
                    marks.labels.iter().any(|l| l.text == label),
                    "{name}: no label {label:?}"
                );
            }
        }
    }
    assert!(tips > 0, "the samples have fins");
}

/// The bounding box of some points, if there are any.
fn bounds(points: impl Iterator<Item = DVec2>) -> Option<(DVec2, DVec2)> {
    points.fold(None, |b, p| match b {
        None => Some((p, p)),
        Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
    })
}

/// Whether the segment `a..b` meets the box `lo..hi` (clipped against its slabs).
fn meets(a: DVec2, b: DVec2, lo: DVec2, hi: DVec2) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, d, l, h) in [(a.x, b.x - a.x, lo.x, hi.x), (a.y, b.y - a.y, lo.y, hi.y)] {
        if d.abs() < 1e-12 {
            if p < l || p > h {
                return false;
            }
        } else {
            let (u, v) = ((l - p) / d, (h - p) / d);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    t0 <= t1
}

/// On every page but the cover (its own test): the drawings (the pattern; each step of the
/// sequence) keep clear of each other and of every text not their own (the page notes, the
/// caption), a step's line of text included; and no crease runs through the orientation
/// glyph. Boxes as in the text test.
#[test]
fn no_drawing_overlaps_a_text_or_another_drawing() {
    use crate::write::pdf::{CAPTION_ADVANCE, CAPTION_Y_MM, caption_place, caption_text};
    type Box2 = (DVec2, DVec2);
    let apart =
        |a: &Box2, b: &Box2| a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y;
    let mut checked = 0;
    for (name, _, pages) in sample_guides() {
        for (k, page) in pages.iter().enumerate().skip(1) {
            let notes = |l: &&PageLayer| {
                matches!(
                    l.name.as_str(),
                    "PageNotes" | "Overview" | "Sequence" | "PageMap" | "PageMapTitle"
                )
            };
            let mut texts: Vec<(Box2, String)> = page
                .layers
                .iter()
                .filter(notes)
                .flat_map(|l| &l.labels)
                .map(|l| (text_box(l), l.text.clone()))
                .collect();
            let caption = caption_text(page);
            let (x, size) = caption_place(page, &caption);
            let lo = DVec2::new(x, CAPTION_Y_MM);
            let width = caption.chars().count() as f64 * CAPTION_ADVANCE * size;
            texts.push(((lo, lo + DVec2::new(width, 0.72 * size)), caption));
            // The drawings: each step of a sequence page, else the whole pattern.
            let drawn: Vec<&PageLayer> = page.layers.iter().filter(|l| !notes(l)).collect();
            let groups: Vec<Vec<&PageLayer>> = if drawn.iter().all(|l| l.name == "Step") {
                drawn.iter().map(|l| vec![*l]).collect()
            } else {
                vec![drawn]
            };
            let mut boxes: Vec<Box2> = Vec::new();
            for group in &groups {
                let points = group
                    .iter()
                    .flat_map(|l| l.paths.iter().chain(l.shapes.iter().map(|s| &s.path)))
                    .flat_map(|p| p.points.iter().copied());
                let Some(b) = bounds(points) else {
                    continue;
                };
                for (t, s) in &texts {
                    assert!(apart(&b, t), "{name} page {}: a drawing under {s:?}", k + 1);
                }
                // A step's own line of text is below its picture, not on it.
                if groups.len() > 1 {
                    for l in group.iter().flat_map(|l| &l.labels) {
                        assert!(
                            apart(&b, &text_box(l)),
                            "{name} page {}: {:?}",
                            k + 1,
                            l.text
                        );
                    }
                }
                for other in &boxes {
                    assert!(apart(&b, other), "{name} page {}: two steps overlap", k + 1);
                }
                boxes.push(b);
            }
            // The orientation glyph: no crease of the pattern runs through it.
            for glyph in page.layers.iter().filter(|l| l.name == "PageNotes") {
                let points = glyph.paths.iter().flat_map(|p| p.points.iter().copied());
                let Some((lo, hi)) = bounds(points) else {
                    continue;
                };
                for l in page.layers.iter().filter(|l| !notes(l)) {
                    for p in &l.paths {
                        for w in p.points.windows(2) {
                            assert!(
                                !meets(w[0], w[1], lo, hi),
                                "{name} page {}: a line of {:?} runs through the glyph",
                                k + 1,
                                l.name
                            );
                        }
                    }
                }
                checked += 1;
            }
        }
    }
    assert!(
        checked >= 12,
        "every sample's two glyphs checked ({checked})"
    );
}

#[test]
fn a_segment_meets_a_box_when_it_crosses_or_touches_it() {
    let (lo, hi) = (DVec2::ZERO, DVec2::splat(1.0));
    assert!(meets(DVec2::new(-1.0, 0.5), DVec2::new(2.0, 0.5), lo, hi));
    assert!(meets(DVec2::splat(0.5), DVec2::splat(0.6), lo, hi));
    assert!(!meets(DVec2::new(-1.0, 1.5), DVec2::new(2.0, 1.5), lo, hi));
    assert!(!meets(DVec2::new(1.5, -1.0), DVec2::new(3.0, 0.4), lo, hi));
}

/// Every text of every page is on the page, where printers print (a fin's label by a tile's
/// edge used to run off it: the stool's "tip V" on its first pages).
#[test]
fn every_text_is_on_its_page() {
    for (name, _, pages) in sample_guides() {
        for (k, page) in pages.iter().enumerate() {
            for l in page.layers.iter().flat_map(|l| &l.labels) {
                let (lo, hi) = text_box(l);
                let edge = DVec2::splat(PRINTABLE_INSET_MM);
                assert!(
                    lo.cmpge(edge - 1e-9).all() && hi.cmple(page.size_mm - edge + 1e-9).all(),
                    "{name} page {}: {:?} runs off ({lo} .. {hi})",
                    k + 1,
                    l.text
                );
            }
        }
    }
}

/// A tiled plot's guide has a page of its pieces: each outlined with its id, each lap hatched;
/// the crease-pattern pages are named P1, P2, .., never like a piece.
#[test]
fn a_tiled_plots_guide_shows_its_pieces_and_its_pages_are_named_apart_from_them() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/samples/stool.toml");
    let design = crate::design::load(std::path::Path::new(file)).unwrap();
    let model = build(&design, &ModelOptions::default()).unwrap();
    let segs = crate::plot::segments(&model);
    let options = crate::plot::PlotOptions {
        sheet_mm: DVec2::splat(300.0),
        ..crate::plot::PlotOptions::new(
            crate::profile::material("polypropylene-0.75mm").unwrap(),
            crate::profile::device("generic-hpgl").unwrap(),
        )
    };
    let plan = crate::plot::plan(&segs, "stool", &options).unwrap();
    let (tiling, _) = plan.tiling.expect("tiled");
    let mut info = GuideInfo::of(
        "stool",
        &model,
        A4_MM,
        &crate::profile::material("polypropylene-0.75mm").unwrap(),
        (300.0, 300.0),
        FlipAxis::Vertical,
        None,
    );
    let untiled = pages(&model.pattern, &info).unwrap().len();
    info.pieces = tiling.pieces.clone();
    let pages = pages(&model.pattern, &info).unwrap();
    assert_eq!(pages.len(), untiled + 1);
    assert_eq!(page_count(&model.pattern, &info), pages.len());
    let page = pages.last().unwrap();
    let layer = |label| page.layers.iter().find(|l| l.name == label).unwrap();
    let ids: Vec<&str> = layer("Pieces")
        .labels
        .iter()
        .map(|l| l.text.as_str())
        .collect();
    assert_eq!(ids, ["A1", "A2", "B1", "B2"]);
    let laps = tiling.laps().count();
    let closed = layer("Pieces").paths.iter().filter(|p| p.closed).count();
    assert_eq!(closed, 4 + laps, "every piece and lap outlined");
    assert!(layer("Pieces").paths.len() > closed + laps, "laps hatched");
    let texts: Vec<(DVec2, DVec2)> = page
        .layers
        .iter()
        .flat_map(|l| &l.labels)
        .map(text_box)
        .collect();
    for (i, a) in texts.iter().enumerate() {
        for b in &texts[i + 1..] {
            assert!(a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y);
        }
    }
    // Page names: the notes of every pattern page say "page P<n>", and no page is called A1.
    let tiled: Vec<&Page> = pages.iter().filter(|p| p.tile.is_some()).collect();
    assert!(!tiled.is_empty());
    for p in tiled {
        let caption = p.caption.as_str();
        let name = caption
            .split(" - page ")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap();
        assert!(
            name.starts_with('P') && name[1..].parse::<usize>().is_ok(),
            "{caption}"
        );
    }
}
