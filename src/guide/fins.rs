//! The fins on the crease-pattern pages: every fin face hatched, the t-points ringed, and every
//! copy of a fin labelled with its region and what to do with it, so the person folding finds
//! on the pattern what the cover's steps name.

use super::{text, text_box};
use crate::crease::{Crease, CreaseKind, CreasePattern, FaceOrigin};
use crate::job::{Label, Layer, Path, Role, Tool};
use glam::DVec2;
use std::collections::{BTreeMap, BTreeSet};

/// Hatch lines this far apart, mm, at 45 degrees.
const HATCH_MM: f64 = 2.5;

/// Height of a fin's label, mm.
const LABEL_MM: f64 = 3.0;

/// Radius of a t-point's ring, mm.
const RING_MM: f64 = 1.2;

/// A tip crease is marked by a rail this far to each side of it, mm.
pub(super) const TIP_RAIL_MM: f64 = 0.9;

/// What a person does with a fin of this class.
pub(super) fn what_to_do(class: &str) -> &'static str {
    match class {
        "tuck" => "tuck inside",
        "flap" => "flap outside",
        "on_surface" => "flap on the surface",
        _ => "mixed: passes through the surface!",
    }
}

/// The fin layers of a crease-pattern job; `mirror_x` mirrors them about `x = mirror_x` for
/// the back, as the creases are. `fins` names each fin's region and class, by fin index.
pub(super) fn fin_layers(
    pattern: &CreasePattern,
    fins: &[(String, String)],
    mirror_x: Option<f64>,
) -> Vec<Layer> {
    let place = |p: DVec2| match mirror_x {
        Some(cx) => DVec2::new(2.0 * cx - p.x, p.y),
        None => p,
    };
    let mut hatch = Layer {
        label: Some("FinHatch"),
        ..Layer::new(Role::Reference, Tool::none())
    };
    let mut marks = Layer {
        label: Some("FinLabels"),
        ..Layer::new(Role::Reference, Tool::none())
    };
    let mut tips = Layer {
        label: Some("FinTips"),
        ..Layer::new(Role::Reference, Tool::none())
    };
    // The tip creases of every copy of every fin: M or V by the stacking rule.
    let mut tip_kind: BTreeMap<usize, CreaseKind> = BTreeMap::new();
    for c in &pattern.creases {
        let Some(fin) = tip_of(pattern, c) else {
            continue;
        };
        tip_kind.insert(fin, c.kind);
        let (a, b) = (place(pattern.cp[c.v[0]]), place(pattern.cp[c.v[1]]));
        let side = (b - a).perp().normalize_or_zero() * TIP_RAIL_MM;
        for s in [side, -side] {
            tips.paths.push(Path::open(vec![a + s, b + s]));
        }
    }
    // The faces of every copy of every fin, and the vertices only fins have: the t-points.
    let mut copies: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
    let mut on_surface = BTreeSet::new();
    for (f, face) in pattern.faces.iter().enumerate() {
        match face.origin {
            FaceOrigin::Fin { fin, copy, .. } => copies.entry((fin, copy)).or_default().push(f),
            FaceOrigin::Surface { .. } => on_surface.extend(face.v),
        }
    }
    let mut rings: BTreeSet<usize> = BTreeSet::new();
    for faces in copies.values() {
        for &f in faces {
            let tri = pattern.face2(f).map(place);
            hatch.paths.extend(hatched(tri));
            rings.extend(
                pattern.faces[f]
                    .v
                    .iter()
                    .filter(|v| !on_surface.contains(*v)),
            );
        }
    }
    for &v in &rings {
        let c = place(pattern.cp[v]);
        marks.paths.push(Path::closed(
            (0..12)
                .map(|k| c + DVec2::from_angle(k as f64 * std::f64::consts::TAU / 12.0) * RING_MM)
                .collect(),
        ));
    }
    for ((fin, _), faces) in &copies {
        let Some((region, class)) = fins.get(*fin) else {
            continue;
        };
        let points: Vec<DVec2> = faces
            .iter()
            .flat_map(|&f| pattern.face2(f))
            .map(place)
            .collect();
        let centre = points.iter().copied().sum::<DVec2>() / points.len() as f64;
        let label = centred(centre, fin_label(region, class, tip_kind.get(fin).copied()));
        // Where copies crowd (near the centre) a label that would cover one already placed is
        // left out: the copies further out carry it.
        if !marks.labels.iter().any(|l| crowds(l, &label)) {
            marks.labels.push(label);
        }
    }
    vec![hatch, tips, marks]
}

/// The fin whose tip crease `c` is (the crease between the two mirrored halves of a copy).
pub(super) fn tip_of(pattern: &CreasePattern, c: &Crease) -> Option<usize> {
    let [a, b] = c.faces.map(|f| pattern.faces[f].origin);
    FaceOrigin::tip_between(a, b)
}

/// A fin's label on the pattern: its region, what to do with it, and its tip crease's kind
/// (the rails beside it mark which crease that is).
pub(super) fn fin_label(region: &str, class: &str, tip: Option<CreaseKind>) -> String {
    let what = what_to_do(class);
    match tip {
        Some(CreaseKind::Mountain) => format!("{region} {what}, tip M"),
        Some(CreaseKind::Valley) => format!("{region} {what}, tip V"),
        _ => format!("{region} {what}"),
    }
}

/// Whether two labels' boxes meet.
fn crowds(a: &Label, b: &Label) -> bool {
    let ((alo, ahi), (blo, bhi)) = (text_box(a), text_box(b));
    alo.x < bhi.x && blo.x < ahi.x && alo.y < bhi.y && blo.y < ahi.y
}

/// A label centred on `at` (its width estimated as the PDF writer's captions are).
fn centred(at: DVec2, s: String) -> Label {
    let width = 0.6 * LABEL_MM * s.chars().count() as f64;
    text(at - DVec2::new(width / 2.0, LABEL_MM / 2.0), LABEL_MM, s)
}

/// Hatch lines `x - y = k HATCH_MM` across a triangle (the same family on every face, so the
/// faces of a fin hatch as one region).
fn hatched(tri: [DVec2; 3]) -> Vec<Path> {
    let key = |p: DVec2| p.x - p.y;
    let (lo, hi) = tri
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(key(*p)), hi.max(key(*p)))
        });
    let mut out = Vec::new();
    let mut k = (lo / HATCH_MM).ceil();
    while k * HATCH_MM <= hi {
        let c = k * HATCH_MM;
        // Where the line x - y = c crosses the triangle's edges.
        let mut hits: Vec<DVec2> = Vec::new();
        for i in 0..3 {
            let (a, b) = (tri[i], tri[(i + 1) % 3]);
            let (ka, kb) = (key(a) - c, key(b) - c);
            if (ka <= 0.0) != (kb <= 0.0) {
                hits.push(a + (b - a) * (ka / (ka - kb)));
            }
        }
        if hits.len() == 2 && hits[0].distance(hits[1]) > 1e-6 {
            out.push(Path::open(vec![hits[0], hits[1]]));
        }
        k += 1.0;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hatch_lines_cross_a_triangle_edge_to_edge_at_their_spacing() {
        let tri = [DVec2::ZERO, DVec2::new(10.0, 0.0), DVec2::new(0.0, 10.0)];
        let lines = hatched(tri);
        // x - y runs from -10 to 10 over the triangle: k = -4..=4 at 2.5 mm (the corners at
        // +-10 give single points, dropped).
        assert_eq!(lines.len(), 7);
        for l in &lines {
            let [a, b] = [l.points[0], l.points[1]];
            assert!(
                (a.x - a.y - (b.x - b.y)).abs() < 1e-9,
                "one line of the family"
            );
            for p in [a, b] {
                assert!(
                    p.x >= -1e-9 && p.y >= -1e-9 && p.x + p.y <= 10.0 + 1e-9,
                    "{p}"
                );
            }
        }
    }
}
