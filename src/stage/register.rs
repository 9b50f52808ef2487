//! Registration: pin holes cut on the front, check marks on the back at the same places (they
//! are symmetric about the flip axis, so they coincide after the flip, and not under the other
//! mirror or a half turn, so a wrong flip puts marks off their holes), an asymmetric
//! orientation glyph ("F") that reads right on each side only after the correct flip, and a
//! 100 mm reference square on a non-cutting layer, in a corner of the sheet that the part leaves
//! free (nothing of it is plotted, but a reader that imports the layer anyway must not cut
//! across the part).

use crate::job::{FlipAxis, Job, Label, Layer, Path, Role, Side, Tool};
use glam::DVec2;

/// Radius of the pin holes, mm.
pub const PIN_RADIUS_MM: f64 = 1.5;
/// Half-size of the back's check marks, mm.
pub const CHECK_MM: f64 = 3.0;

/// How far one pair of pins is moved along its edge, mm: a sheet turned over the wrong axis (or
/// turned round) puts two check marks this far off their holes, plainly visible beside marks
/// of [`CHECK_MM`].
pub const PIN_SHIFT_MM: f64 = 10.0;

/// Pin positions: the four corners inset by half the margin, the pair on the edge opposite the
/// first pin moved [`PIN_SHIFT_MM`] inward along that edge. The set is symmetric about the flip
/// axis only (not about the other centre line, nor under a half turn).
pub fn pin_positions(sheet: DVec2, margin: f64, flip: FlipAxis) -> [DVec2; 4] {
    let i = margin / 2.0;
    let d = PIN_SHIFT_MM;
    match flip {
        // Mirrored left to right: the top pair moves in from the corners.
        FlipAxis::Vertical => [
            DVec2::new(i, i),
            DVec2::new(sheet.x - i, i),
            DVec2::new(i + d, sheet.y - i),
            DVec2::new(sheet.x - i - d, sheet.y - i),
        ],
        // Mirrored top to bottom: the right pair moves in from the corners.
        FlipAxis::Horizontal => [
            DVec2::new(i, i),
            DVec2::new(sheet.x - i, i + d),
            DVec2::new(i, sheet.y - i),
            DVec2::new(sheet.x - i, sheet.y - i - d),
        ],
    }
}

fn circle(c: DVec2, r: f64) -> Path {
    Path::closed(
        (0..24)
            .map(|k| c + DVec2::from_angle(k as f64 * std::f64::consts::TAU / 24.0) * r)
            .collect(),
    )
}

/// Height of the orientation glyph, mm; it is centred on the row of pins.
pub const GLYPH_MM: f64 = 8.0;

/// The smallest margin that holds the marks, mm: the pins and the back's check marks sit on a
/// line half a margin in from the edge, and the glyph is centred on it, so half the margin must
/// take half the largest of them (8 mm for the glyph).
pub fn min_margin_mm() -> f64 {
    (2.0 * CHECK_MM).max(2.0 * PIN_RADIUS_MM).max(GLYPH_MM)
}

/// An "F", 8 mm high and 5 mm wide, with its lower left corner at `at`.
fn glyph(at: DVec2) -> Vec<Path> {
    let s = |x: f64, y: f64| at + DVec2::new(x, y);
    vec![
        Path::open(vec![s(0.0, 0.0), s(0.0, 8.0), s(5.0, 8.0)]),
        Path::open(vec![s(0.0, 4.0), s(3.5, 4.0)]),
    ]
}

/// Side of the reference square, mm.
pub const REFERENCE_MM: f64 = 100.0;
/// The least distance between the reference square and the part, mm.
pub const REFERENCE_CLEARANCE_MM: f64 = 3.0;

/// The lower-left corner of a spot for the reference square inside the margins that keeps
/// [`REFERENCE_CLEARANCE_MM`] from every path of `part` and lies outside its closed outlines:
/// the four corners of the usable area in turn; `None` when the part leaves no corner free.
pub fn reference_spot(sheet: DVec2, margin: f64, part: &[Path]) -> Option<DVec2> {
    let (lo, hi) = (
        DVec2::splat(margin),
        sheet - DVec2::splat(margin + REFERENCE_MM),
    );
    if hi.cmplt(lo).any() {
        return None;
    }
    let clear = REFERENCE_CLEARANCE_MM;
    [lo, DVec2::new(hi.x, lo.y), DVec2::new(lo.x, hi.y), hi]
        .into_iter()
        .find(|&at| {
            let (a, b) = (
                at - DVec2::splat(clear),
                at + DVec2::splat(REFERENCE_MM + clear),
            );
            let centre = at + DVec2::splat(REFERENCE_MM / 2.0);
            part.iter().all(|p| {
                let pts = p.drawn_points();
                let crosses = pts
                    .windows(2)
                    .any(|w| super::tile::clip_segment(w[0], w[1], a, b).is_some());
                !(crosses || p.closed && super::outline::inside(centre, &p.points))
            })
        })
}

/// Add registration to a job in the sheet frame (the back job already mirrored). `cut` and
/// `mark` are the tools of the pin holes and of the drawn marks; `part` is everything of the
/// part in the job's frame (both sides' scores and the cuts), which the reference square keeps
/// clear of.
pub fn register(mut job: Job, margin: f64, cut: Tool, mark: Tool, part: &[Path]) -> Job {
    let sheet = job.sheet_mm;
    let pins = pin_positions(sheet, margin, job.flip_axis);
    let mut reg = if job.side() == Side::Front {
        Layer::new(Role::Pins, cut)
    } else {
        Layer::new(Role::Registration, mark.clone())
    };
    let mut orient = Layer::new(Role::Orientation, mark);
    // The front glyph sits next to the lower-left pin; on the back, the same physical corner is
    // the mirror image, and the glyph there is drawn to read right when the back faces up.
    let front_at = DVec2::new(margin + 2.0, margin / 2.0 - 4.0);
    match job.side() {
        Side::Front => {
            reg.paths
                .extend(pins.iter().map(|&c| circle(c, PIN_RADIUS_MM)));
            orient.paths.extend(glyph(front_at));
        }
        Side::Back => {
            for c in pins {
                reg.paths.push(Path::open(vec![
                    c - DVec2::X * CHECK_MM,
                    c + DVec2::X * CHECK_MM,
                ]));
                reg.paths.push(Path::open(vec![
                    c - DVec2::Y * CHECK_MM,
                    c + DVec2::Y * CHECK_MM,
                ]));
            }
            let at = match job.flip_axis {
                FlipAxis::Vertical => DVec2::new(sheet.x - front_at.x - 5.0, front_at.y),
                FlipAxis::Horizontal => DVec2::new(front_at.x, sheet.y - front_at.y - 8.0),
            };
            orient.paths.extend(glyph(at));
        }
    }
    let mut reference = Layer::new(Role::Reference, Tool::none());
    if let Some(o) = reference_spot(sheet, margin, part) {
        let s = REFERENCE_MM;
        reference.paths.push(Path::closed(vec![
            o,
            o + DVec2::X * s,
            o + DVec2::new(s, s),
            o + DVec2::Y * s,
        ]));
        reference.labels.push(Label {
            at: o + DVec2::new(2.0, 2.0),
            height: 3.0,
            text: "100 mm".into(),
        });
    }
    // Registration runs first: the pins before the front's scores, and on the back the check
    // marks before any score, so a bad flip shows before anything is spoiled.
    job.layers.insert(0, orient);
    job.layers.insert(0, reg);
    job.layers.push(reference);
    job
}

#[cfg(test)]
mod pin_tests {
    use super::*;

    /// The largest distance from a pin of `a` to the nearest pin of `b`.
    fn miss(a: &[DVec2], b: &[DVec2]) -> f64 {
        a.iter()
            .map(|p| {
                b.iter()
                    .map(|q| p.distance(*q))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_pins_match_after_the_right_flip_only() {
        let sheet = DVec2::new(500.0, 300.0);
        for flip in [FlipAxis::Vertical, FlipAxis::Horizontal] {
            let pins = pin_positions(sheet, 15.0, flip);
            let about_x = |p: &DVec2| DVec2::new(sheet.x - p.x, p.y);
            let about_y = |p: &DVec2| DVec2::new(p.x, sheet.y - p.y);
            let (right, wrong): (Vec<DVec2>, Vec<DVec2>) = match flip {
                FlipAxis::Vertical => (
                    pins.iter().map(about_x).collect(),
                    pins.iter().map(about_y).collect(),
                ),
                FlipAxis::Horizontal => (
                    pins.iter().map(about_y).collect(),
                    pins.iter().map(about_x).collect(),
                ),
            };
            let turned: Vec<DVec2> = pins.iter().map(|p| sheet - *p).collect();
            assert!(miss(&right, &pins) < 1e-12, "{flip:?}");
            assert!(miss(&wrong, &pins) >= 5.0, "{flip:?}: the other mirror");
            assert!(miss(&turned, &pins) >= 5.0, "{flip:?}: a half turn");
            // Every pin stays on the line half a margin in from its edge.
            for p in pins {
                let to_edge = p.x.min(p.y).min(sheet.x - p.x).min(sheet.y - p.y);
                assert!((to_edge - 7.5).abs() < 1e-12, "{flip:?}: {p}");
            }
        }
    }
}
