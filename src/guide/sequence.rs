//! The fold sequence: numbered steps, each a shaded view of a partly folded state with the
//! creases of the step drawn over it, and one line of text. Pre-crease the mountains, then
//! the valleys; collapse ring by ring from the centre out; then each fin.
//!
//! A partly folded state keeps every face rigid and scales the fold angles: faces are laid out
//! from the centre along a spanning tree of faces, each turned about its shared crease by its
//! scaled fold angle. Such a state need not be exactly foldable: where two faces place a shared
//! vertex apart (the state is not rigidly foldable), the step says by how much.

use super::{GuideInfo, PAGE_MARGIN_MM, fins::what_to_do, margin_text, page, reference, text};
use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use crate::job::{Path, Side};
use crate::render::View;
use crate::write::page::{Page, Shape};
use glam::{DMat3, DVec2, DVec3};
use std::collections::VecDeque;

/// Collapse steps: the rings of the strip, in this many groups from the centre out.
const RING_STEPS: usize = 4;

/// Steps on a page: two columns, three rows.
pub(super) const STEPS_PER_PAGE: usize = 6;

/// A shared vertex placed further apart than this (mm) by two faces is reported.
const GAP_MM: f64 = 0.5;

/// How many steps a guide's sequence has.
pub(super) fn step_count(fins: usize) -> usize {
    2 + RING_STEPS + fins
}

/// One step: its text, the fold scale of every crease, and the creases it highlights.
struct Step {
    text: String,
    scale: Vec<f64>,
    highlight: Vec<usize>,
}

/// The steps of a pattern.
fn steps(pattern: &CreasePattern, info: &GuideInfo) -> Vec<Step> {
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
    // The ring of a surface crease: the largest strip index of its ends.
    let ring = |c: usize| {
        let k = pattern.creases[c].faces[0];
        let face = &pattern.faces[k];
        pattern.creases[c]
            .v
            .iter()
            .filter_map(|v| face.v.iter().position(|w| w == v).map(|i| face.strip[i]))
            .filter(|&s| s != crate::crease::T_POINT)
            .max()
            .unwrap_or(0)
    };
    let last_ring = (0..n)
        .filter(|&c| fin_of(c).is_none())
        .map(ring)
        .max()
        .unwrap_or(1);
    let of_kind = |kind| {
        (0..n)
            .filter(|&c| pattern.creases[c].kind == kind)
            .collect()
    };
    let mut out = vec![
        Step {
            text: "Pre-crease every mountain (red): fold, then unfold".into(),
            scale: vec![0.0; n],
            highlight: of_kind(CreaseKind::Mountain),
        },
        Step {
            text: "Pre-crease every valley (blue): fold, then unfold".into(),
            scale: vec![0.0; n],
            highlight: of_kind(CreaseKind::Valley),
        },
    ];
    for k in 1..=RING_STEPS {
        let upto = (last_ring * k).div_ceil(RING_STEPS);
        let from = (last_ring * (k - 1)).div_ceil(RING_STEPS);
        let surface = |c: usize| fin_of(c).is_none();
        out.push(Step {
            text: format!("Collapse ring {k}/{RING_STEPS}, centre out (to P{upto})"),
            scale: (0..n)
                .map(|c| f64::from(u8::from(surface(c) && ring(c) <= upto)))
                .collect(),
            highlight: (0..n)
                .filter(|&c| surface(c) && ring(c) > from && ring(c) <= upto)
                .collect(),
        });
    }
    for (fin, (region, class)) in info.fins.iter().enumerate() {
        out.push(Step {
            text: format!("Fold the fin of {region}: {}", what_to_do(class)),
            scale: (0..n)
                .map(|c| match fin_of(c) {
                    Some(f) => f64::from(u8::from(f <= fin)),
                    None => 1.0,
                })
                .collect(),
            highlight: (0..n).filter(|&c| fin_of(c) == Some(fin)).collect(),
        });
    }
    out
}

/// The pattern partly folded: every face rigid, turned from its parent face in a tree grown
/// from the face nearest the centre by `scale[c]` times crease `c`'s fold angle. Returns the
/// state (each vertex where its faces put it, on average) and the largest distance between
/// two faces' places for one vertex.
pub(super) fn partly_folded(pattern: &CreasePattern, scale: &[f64]) -> (CreasePattern, f64) {
    let faces = pattern.faces.len();
    let mut by_face: Vec<Vec<usize>> = vec![Vec::new(); faces];
    for (c, crease) in pattern.creases.iter().enumerate() {
        if crease.faces[0] != crease.faces[1] {
            by_face[crease.faces[0]].push(c);
            by_face[crease.faces[1]].push(c);
        }
    }
    let centre = |f: usize| pattern.face2(f).iter().copied().sum::<DVec2>() / 3.0;
    let root = (0..faces)
        .min_by(|&a, &b| {
            centre(a)
                .length()
                .total_cmp(&centre(b).length())
                .then(a.cmp(&b))
        })
        .expect("a pattern has faces");
    // Each face's rigid motion from the CP plane: x -> rot x + shift. The centre face sits
    // where the folded form has it, so every state is seen as the finished shape is.
    let mut motion: Vec<Option<(DMat3, DVec3)>> = vec![None; faces];
    motion[root] = Some(onto_folded(pattern, root));
    let mut queue = VecDeque::from([root]);
    while let Some(f) = queue.pop_front() {
        let (rot, shift) = motion[f].expect("placed");
        for &c in &by_face[f] {
            let crease = &pattern.creases[c];
            let g = if crease.faces[0] == f {
                crease.faces[1]
            } else {
                crease.faces[0]
            };
            if motion[g].is_some() {
                continue;
            }
            // Turn g about the crease line by the scaled fold angle, in the CP frame, then
            // carry it with f; the sense is the one that lays the fully folded state out as
            // the folded form itself (the tests check it vertex by vertex).
            let (a, b) = (
                pattern.cp[crease.v[0]].extend(0.0),
                pattern.cp[crease.v[1]].extend(0.0),
            );
            let mut axis = (b - a).normalize();
            if crease.faces[0] != f {
                axis = -axis;
            }
            let turn = DMat3::from_axis_angle(axis, -scale[c] * crease.fold);
            let local_shift = a - turn * a;
            motion[g] = Some((rot * turn, rot * local_shift + shift));
            queue.push_back(g);
        }
    }
    let mut sum = vec![DVec3::ZERO; pattern.cp.len()];
    let mut count = vec![0usize; pattern.cp.len()];
    let mut places: Vec<Vec<DVec3>> = vec![Vec::new(); pattern.cp.len()];
    for (f, face) in pattern.faces.iter().enumerate() {
        let (rot, shift) = motion[f].unwrap_or((DMat3::IDENTITY, DVec3::ZERO));
        for &v in &face.v {
            let p = rot * pattern.cp[v].extend(0.0) + shift;
            sum[v] += p;
            count[v] += 1;
            places[v].push(p);
        }
    }
    let mut state = pattern.clone();
    let mut gap = 0.0f64;
    for v in 0..state.cp.len() {
        if count[v] > 0 {
            state.folded[v] = sum[v] / count[v] as f64;
            for p in &places[v] {
                gap = gap.max(p.distance(places[v][0]));
            }
        }
    }
    (state, gap)
}

/// The rigid motion that takes face `f` from the CP plane to its place in the folded form.
fn onto_folded(pattern: &CreasePattern, f: usize) -> (DMat3, DVec3) {
    let [c0, c1, _] = pattern.face2(f).map(|p| p.extend(0.0));
    let [f0, f1, f2] = pattern.face3(f);
    let e1 = (c1 - c0).normalize();
    let flat = DMat3::from_cols(e1, DVec3::Z.cross(e1), DVec3::Z);
    let g1 = (f1 - f0).normalize();
    let g3 = (f1 - f0).cross(f2 - f0).normalize();
    let folded = DMat3::from_cols(g1, g3.cross(g1), g3);
    let rot = folded * flat.transpose();
    (rot, f0 - rot * c0)
}

/// The pages of the sequence, the first with a note on how the states are made.
pub(super) fn pages(pattern: &CreasePattern, info: &GuideInfo) -> Vec<Page> {
    let paper = info.paper_mm;
    let classes: Vec<&str> = info.fins.iter().map(|(_, c)| c.as_str()).collect();
    let view = View::oblique(35f64.to_radians(), 30f64.to_radians());
    let all = steps(pattern, info);
    let cell = DVec2::new(
        (paper.x - 2.0 * PAGE_MARGIN_MM - 6.0) / 2.0,
        (paper.y - 2.0 * PAGE_MARGIN_MM - 40.0) / 3.0,
    );
    // Each step's state and picture, made on all cores (the pictures are most of the work).
    let mut drawn = crate::parallel::parallel_map(all.iter().collect(), |step: &Step| {
        let (state, gap) = partly_folded(pattern, &step.scale);
        let picture = crate::render::picture(&state, &classes, view);
        (state, gap, picture)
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
            notes.labels.push(margin_text(
                paper.y - 24.0,
                2.5,
                "Partly folded states: fold angles scaled, faces kept rigid, laid out from the centre;",
            ));
            notes.labels.push(margin_text(
                paper.y - 28.0,
                2.5,
                "such a state need not be exactly foldable (a step says where faces come apart).",
            ));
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
            let (state, gap, picture) = drawn.next().expect("a picture per step");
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
            let mut line = format!("{number}. {}", step.text);
            if gap > GAP_MM {
                line.push_str(&format!(" - gaps {gap:.0} mm"));
            }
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
            "pp",
            (500.0, 500.0),
            crate::job::FlipAxis::Vertical,
        );
        (model.pattern, info)
    }

    /// Flat, the layout is the crease pattern; fully folded, every face agrees on its shared
    /// vertices and the shape is the folded form (its distances), so the turns are right.
    #[test]
    fn scale_zero_is_the_pattern_and_scale_one_the_folded_form() {
        let (pattern, _) = stool();
        let n = pattern.creases.len();
        let (flat, gap) = partly_folded(&pattern, &vec![0.0; n]);
        assert!(gap < 1e-9, "{gap}");
        // Flat: the crease pattern, moved rigidly (its distances kept, all in one plane).
        let d = |p: &CreasePattern, a: usize, b: usize| p.folded[a].distance(p.folded[b]);
        let m = pattern.cp.len();
        for (a, b) in [(0, 7), (3, m / 2), (10, m - 1), (m / 3, 2 * m / 3)] {
            assert!((d(&flat, a, b) - pattern.cp[a].distance(pattern.cp[b])).abs() < 1e-9);
        }
        // Folded: the folded form itself, every vertex where the model has it.
        let (folded, gap) = partly_folded(&pattern, &vec![1.0; n]);
        assert!(gap < 1e-6, "faces come apart by {gap} mm when fully folded");
        for v in 0..m {
            assert!(
                (folded.folded[v] - pattern.folded[v]).length() < 1e-6,
                "P{v}"
            );
        }
    }

    #[test]
    fn the_steps_pre_crease_collapse_and_fold_every_fin() {
        let (pattern, info) = stool();
        let s = steps(&pattern, &info);
        assert_eq!(s.len(), step_count(info.fins.len()));
        assert!(s[0].text.contains("mountain") && s[1].text.contains("valley"));
        assert!(s.last().unwrap().text.contains("R:2-8: tuck inside"));
        assert!(
            s.iter().all(|x| !x.highlight.is_empty()),
            "every step shows its creases"
        );
    }
}
