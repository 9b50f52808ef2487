//! The fold sequence: numbered steps, each a shaded view of a state of the simulated fold
//! path (the bar-and-hinge model of the sheet, one connected sheet in every state) with the
//! creases of the step drawn over it, and one line of text. Pre-crease the mountains, then the
//! valleys; collapse in four steps; then each fin goes in.

use super::{GuideInfo, PAGE_MARGIN_MM, fins::what_to_do, margin_text, page, reference, text};
use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use crate::job::{Path, Side};
use crate::mechanics::{FoldOrder, FoldPath};
use crate::render::View;
use crate::write::page::{Page, Shape};
use glam::DVec2;

/// Collapse steps: the rings of the strip, in this many groups from the centre out.
const RING_STEPS: usize = 4;

/// Steps on a page: two columns, three rows.
pub(super) const STEPS_PER_PAGE: usize = 6;

/// A crease that turns further than this in a step (radians, 2 degrees) is drawn in it.
const MOVES: f64 = 0.035;

/// How many steps a guide's sequence has.
pub(super) fn step_count(fins: usize) -> usize {
    2 + RING_STEPS + fins
}

/// One step: its text, the path state it shows, and the creases it highlights.
struct Step {
    text: String,
    state: Option<usize>,
    highlight: Vec<usize>,
}

/// The path state nearest `percent`.
fn state_at(path: &FoldPath, percent: f64) -> usize {
    (0..path.states.len())
        .min_by(|&a, &b| {
            let d = |k: usize| (path.states[k].percent - percent).abs();
            d(a).total_cmp(&d(b))
        })
        .expect("a path has states")
}

/// The steps of a pattern folded along `path` (without one, the collapse shows the folded
/// form only).
fn steps(pattern: &CreasePattern, info: &GuideInfo, path: Option<&FoldPath>) -> Vec<Step> {
    let n = pattern.creases.len();
    let fin_of = |c: usize| {
        pattern.creases[c]
            .faces
            .iter()
            .find_map(|&f| match pattern.faces[f].origin {
                FaceOrigin::Fin { fin, .. } => Some(fin),
                FaceOrigin::Surface { .. } => None,
            })
    };
    let scored = |c: usize| {
        matches!(
            pattern.creases[c].kind,
            CreaseKind::Mountain | CreaseKind::Valley
        )
    };
    let of_kind = |kind| {
        (0..n)
            .filter(|&c| pattern.creases[c].kind == kind)
            .collect()
    };
    let first = path.map(|_| 0);
    let mut out = vec![
        Step {
            text: "Pre-crease every mountain (red): fold, then unfold".into(),
            state: first,
            highlight: of_kind(CreaseKind::Mountain),
        },
        Step {
            text: "Pre-crease every valley (blue): fold, then unfold".into(),
            state: first,
            highlight: of_kind(CreaseKind::Valley),
        },
    ];
    let fins_last = path.is_some_and(|p| p.order == FoldOrder::FinsLast);
    let fins = if info.fins.is_empty() {
        ""
    } else if fins_last {
        ", fins behind"
    } else {
        ", fins with it"
    };
    let mut before = 0;
    for k in 1..=RING_STEPS {
        let percent = 80.0 * k as f64 / RING_STEPS as f64;
        let (state, highlight) = match path {
            Some(p) => {
                let at = state_at(p, percent);
                let turned =
                    |c: usize| (p.states[at].angles[c] - p.states[before].angles[c]).abs() > MOVES;
                let h = (0..n)
                    .filter(|&c| scored(c) && fin_of(c).is_none() && turned(c))
                    .collect();
                before = at;
                (Some(at), h)
            }
            None => (
                None,
                (0..n)
                    .filter(|&c| scored(c) && fin_of(c).is_none())
                    .collect(),
            ),
        };
        out.push(Step {
            text: format!("Collapse {k}/{RING_STEPS}: every crease to {percent:.0} %{fins}"),
            state,
            highlight,
        });
    }
    // The fins as they go in (the finished shape is on the cover).
    let going_in = path.map(|p| state_at(p, 90.0));
    for (fin, (region, class)) in info.fins.iter().enumerate() {
        out.push(Step {
            text: format!("Fold the fin of {region}: {}", what_to_do(class)),
            state: going_in,
            highlight: (0..n).filter(|&c| fin_of(c) == Some(fin)).collect(),
        });
    }
    out
}

/// The pages of the sequence, the first with a note on how the states are made.
pub(super) fn pages(pattern: &CreasePattern, info: &GuideInfo) -> Vec<Page> {
    let paper = info.paper_mm;
    let classes: Vec<&str> = info.fins.iter().map(|(_, c)| c.as_str()).collect();
    let view = View::oblique(35f64.to_radians(), 30f64.to_radians());
    let path = info.path.as_ref();
    let all = steps(pattern, info, path);
    let cell = DVec2::new(
        (paper.x - 2.0 * PAGE_MARGIN_MM - 6.0) / 2.0,
        (paper.y - 2.0 * PAGE_MARGIN_MM - 40.0) / 3.0,
    );
    // Each step's state and picture, made on all cores (the pictures are most of the work).
    let mut drawn = crate::parallel::parallel_map(all.iter().collect(), |step: &Step| {
        let mut state = pattern.clone();
        if let (Some(p), Some(k)) = (path, step.state) {
            state.folded = p.states[k].positions.clone();
        }
        let picture = crate::render::picture(&state, &classes, view);
        (state, picture)
    })
    .into_iter();
    let mut out = Vec::new();
    for (p, chunk) in all.chunks(STEPS_PER_PAGE).enumerate() {
        let mut notes = reference("Sequence");
        notes.labels.push(margin_text(
            paper.y - 17.0,
            6.0,
            format!("{} - how to fold it", info.name),
        ));
        if p == 0 {
            let (first, second) = match path {
                Some(path) => (
                    format!(
                        "States simulated in {} (bar and hinge model, {}): one sheet in every state;",
                        info.material,
                        path.order.as_str()
                    ),
                    format!(
                        "edges stretch {:.2} % at most{}.",
                        100.0 * path.max_strain,
                        if path.reaches_folded_form() {
                            ", no faces pass through each other"
                        } else {
                            "; the simulation falls short of the folded form"
                        }
                    ),
                ),
                None => (
                    "The sheet did not settle in the simulation: the collapse steps show the"
                        .to_string(),
                    "finished shape only.".to_string(),
                ),
            };
            notes.labels.push(margin_text(paper.y - 24.0, 2.5, first));
            notes.labels.push(margin_text(paper.y - 28.0, 2.5, second));
        }
        let mut layers = vec![notes];
        for (k, step) in chunk.iter().enumerate() {
            // A layer per step: its picture, its highlighted creases, its line of text.
            let mut views = reference("Step");
            let number = p * STEPS_PER_PAGE + k + 1;
            let lo = DVec2::new(
                PAGE_MARGIN_MM + (k % 2) as f64 * (cell.x + 6.0),
                PAGE_MARGIN_MM + (2 - k / 2) as f64 * cell.y,
            );
            let (state, picture) = drawn.next().expect("a picture per step");
            let size = (picture.hi - picture.lo).max(DVec2::splat(1e-9));
            let fit = ((cell.x - 4.0) / size.x).min((cell.y - 14.0) / size.y);
            let mid = (picture.lo + picture.hi) / 2.0;
            let place = |q: DVec2| {
                lo + DVec2::new(cell.x / 2.0, 8.0 + (cell.y - 12.0) / 2.0) + (q - mid) * fit
            };
            views.shapes.extend(picture.shapes.into_iter().map(|mut s| {
                s.path.points.iter_mut().for_each(|q| *q = place(*q));
                s
            }));
            for &c in &step.highlight {
                let crease = &state.creases[c];
                let [a, b] = crease.v.map(|v| place(view.project(state.folded[v])));
                let colour = match crease.kind {
                    CreaseKind::Mountain | CreaseKind::Valley => {
                        crate::render::line_colour(crease.kind)
                    }
                    _ => [106, 13, 173],
                };
                views.shapes.push(Shape {
                    path: Path::open(vec![a, b]),
                    fill: None,
                    stroke: Some((colour, 0.45)),
                });
            }
            let line = format!("{number}. {}", step.text);
            views
                .labels
                .push(text(lo + DVec2::new(0.0, 2.0), 2.2, line));
            layers.push(views);
        }
        let mut job = page(info, Side::Front, layers);
        job.caption = format!(
            "{} fold sequence - page {} - not to scale",
            info.name,
            p + 1
        );
        out.push(job);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stool() -> (CreasePattern, GuideInfo) {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/samples/stool.toml");
        let design = crate::design::load(std::path::Path::new(file)).unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let info = GuideInfo::of(
            "stool",
            &model,
            crate::guide::A4_MM,
            &crate::profile::material("polypropylene-0.75mm").unwrap(),
            (500.0, 500.0),
            crate::job::FlipAxis::Vertical,
            None,
        );
        (model.pattern, info)
    }

    fn with_path(mut info: GuideInfo, pattern: &CreasePattern) -> GuideInfo {
        let sheet = crate::mechanics::SheetStiffness::of(
            &crate::profile::material("polypropylene-0.75mm").unwrap(),
        );
        info.path = Some(crate::mechanics::fold_path(pattern, &sheet, 20).unwrap());
        info
    }

    /// The steps show states of the path: the flat sheet to pre-crease, the collapse at 20 to
    /// 80 %, the fin going in at the folded form; every collapse step draws the creases that
    /// turn in it.
    #[test]
    fn the_steps_show_the_simulated_states() {
        let (pattern, info) = stool();
        let info = with_path(info, &pattern);
        let path = info.path.as_ref().unwrap();
        let s = steps(&pattern, &info, Some(path));
        let shown: Vec<f64> = s
            .iter()
            .map(|x| path.states[x.state.unwrap()].percent)
            .collect();
        assert_eq!(shown, [0.0, 0.0, 20.0, 40.0, 60.0, 80.0, 90.0]);
        assert!(s[2].text.contains("20 %") && s[2].text.contains("fins behind"));
    }

    #[test]
    fn the_steps_pre_crease_collapse_and_fold_every_fin() {
        let (pattern, info) = stool();
        let info = with_path(info, &pattern);
        let s = steps(&pattern, &info, info.path.as_ref());
        assert_eq!(s.len(), step_count(info.fins.len()));
        assert!(s[0].text.contains("mountain") && s[1].text.contains("valley"));
        assert!(s.last().unwrap().text.contains("R:2-8: tuck inside"));
        assert!(
            s.iter().all(|x| !x.highlight.is_empty()),
            "every step shows its creases"
        );
    }
}
