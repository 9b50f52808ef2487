//! Shaded pictures of the folded form: opaque faces, flat shaded, drawn far to near (the
//! painter's rule, by each face's centroid depth), each face followed by its own edges as thin
//! lines in their crease colours, so a nearer face covers the creases behind it. Vector output:
//! the guide's views (as page shapes, for the PDF) and an SVG (`export --format svg-3d`).
//!
//! Limit: the painter's rule orders faces by centroid, which can put a long face in front of a
//! nearer small one where faces of very different sizes overlap in depth.

use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use crate::job::Path;
use crate::write::page::Shape;
use glam::{DVec2, DVec3};
use std::collections::HashMap;
use std::fmt::Write as _;

/// A direction to look from: screen right and up (unit, orthogonal, in model space).
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Screen right.
    pub right: DVec3,
    /// Screen up.
    pub up: DVec3,
}

impl View {
    /// From above (+z), x to the right.
    pub const TOP: View = View {
        right: DVec3::X,
        up: DVec3::Y,
    };
    /// From the front (-y), z up.
    pub const SIDE: View = View {
        right: DVec3::X,
        up: DVec3::Z,
    };

    /// Turned `azimuth` about z and raised `elevation` (radians) from the side view.
    pub fn oblique(azimuth: f64, elevation: f64) -> View {
        let (s, c) = azimuth.sin_cos();
        let right = DVec3::new(c, -s, 0.0);
        let back = DVec3::new(s, c, 0.0);
        View {
            right,
            up: back * elevation.sin() + DVec3::Z * elevation.cos(),
        }
    }

    /// Into the screen: larger is farther.
    fn inward(&self) -> DVec3 {
        self.up.cross(self.right)
    }

    /// `p` on the screen: its right and up coordinates.
    pub fn project(&self, p: DVec3) -> DVec2 {
        DVec2::new(p.dot(self.right), p.dot(self.up))
    }

    fn depth(&self, p: DVec3) -> f64 {
        p.dot(self.inward())
    }
}

/// The colour of the paper, and of a fin by its class.
fn base(class: Option<&str>) -> [u8; 3] {
    match class {
        None => [222, 214, 196],
        Some("tuck") => [42, 157, 143],
        Some("flap") => [244, 162, 97],
        Some("on_surface") => [233, 196, 106],
        Some(_) => [230, 57, 70],
    }
}

/// The line colour of a crease kind (its style's).
pub(crate) fn line_colour(kind: CreaseKind) -> [u8; 3] {
    kind.style().colour
}

/// A picture in view coordinates (mm of the model, unscaled): shapes far to near.
pub struct Picture {
    /// The shapes, far to near.
    pub shapes: Vec<Shape>,
    /// Lower-left corner of their bounds.
    pub lo: DVec2,
    /// Upper-right corner of their bounds.
    pub hi: DVec2,
}

/// Pictures of more faces than this draw no crease lines on them.
pub const DENSE_FACES: usize = 4000;

/// The shaded picture of a crease pattern's folded form; `fin_class` names each fin's class
/// (with the creases drawn on the faces, up to [`DENSE_FACES`] faces).
pub fn picture(pattern: &CreasePattern, fin_class: &[&str], view: View) -> Picture {
    picture_coloured(pattern, view, &|f| {
        base(match pattern.faces[f].origin {
            FaceOrigin::Fin { fin, .. } => fin_class.get(fin).copied().or(Some("mixed")),
            FaceOrigin::Surface { .. } => None,
        })
    })
}

/// The shaded picture of a crease pattern's folded form, each face lit from `colour(face)`.
pub fn picture_coloured(
    pattern: &CreasePattern,
    view: View,
    colour: &dyn Fn(usize) -> [u8; 3],
) -> Picture {
    let kinds: HashMap<(usize, usize), CreaseKind> = pattern
        .creases
        .iter()
        .map(|c| ((c.v[0].min(c.v[1]), c.v[0].max(c.v[1])), c.kind))
        .collect();
    let light = (view.right * 0.3 + view.up * 0.6 - view.inward()).normalize();
    let mut order: Vec<(f64, usize)> = (0..pattern.faces.len())
        .map(|f| {
            let [a, b, c] = pattern.face3(f);
            (view.depth((a + b + c) / 3.0), f)
        })
        .collect();
    // Far first; ties by face, so the picture is reproducible.
    order.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
    let order = refined(pattern, view, order.into_iter().map(|(_, f)| f).collect());
    let dense_faces = DENSE_FACES;
    let mut shapes = Vec::with_capacity(4 * order.len());
    for f in order {
        let face = &pattern.faces[f];
        let [a, b, c] = pattern.face3(f);
        let n = (b - a).cross(c - a).normalize_or_zero();
        let lit = 0.5 + 0.5 * n.dot(light).abs();
        let fill = colour(f).map(|x| (f64::from(x) * lit).round().min(255.0) as u8);
        let pts = [a, b, c].map(|p| view.project(p));
        shapes.push(Shape {
            path: Path::closed(pts.to_vec()),
            fill: Some(fill),
            // A hairline of the face's own colour closes the seams between faces.
            stroke: Some((fill, 0.05)),
        });
        // A picture of thousands of faces shows the shape; lines on faces under a millimetre
        // would blacken it (and quadruple what it draws).
        for k in (0..3).filter(|_| dense_faces >= pattern.faces.len()) {
            let (u, v) = (face.v[k], face.v[(k + 1) % 3]);
            let Some(&kind) = kinds.get(&(u.min(v), u.max(v))) else {
                continue;
            };
            let width = if kind == CreaseKind::Flat { 0.12 } else { 0.2 };
            shapes.push(Shape {
                path: Path::open(vec![pts[k], pts[(k + 1) % 3]]),
                fill: None,
                stroke: Some((line_colour(kind), width)),
            });
        }
    }
    let (lo, hi) = pattern
        .folded
        .iter()
        .map(|&p| view.project(p))
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
    Picture { shapes, lo, hi }
}

/// The most pairs of faces whose screen boxes meet that the drawing order is refined over
/// (each is tested where the two faces overlap).
pub const MAX_REFINED_PAIRS: usize = 300_000;

/// The centroid order corrected where two faces overlap on the screen: at a point both cover,
/// the nearer must be drawn after the farther. The constraints are met by a topological sort
/// that keeps the centroid order where it is free (and breaks a cycle, which overlapping faces
/// can form, at its earliest face).
fn refined(pattern: &CreasePattern, view: View, order: Vec<usize>) -> Vec<usize> {
    let n = order.len();
    let tri: Vec<[DVec2; 3]> = order
        .iter()
        .map(|&f| pattern.face3(f).map(|p| view.project(p)))
        .collect();
    let depth3: Vec<[f64; 3]> = order
        .iter()
        .map(|&f| pattern.face3(f).map(|p| view.depth(p)))
        .collect();
    let boxes: Vec<(DVec2, DVec2)> = tri
        .iter()
        .map(|t| (t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2])))
        .collect();
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut needs = vec![0usize; n];
    // Pairs whose screen boxes overlap, through an R-tree: all pairs made it quadratic.
    let index =
        crate::spatial::BoxIndex::new(boxes.iter().map(|(lo, hi)| (lo.to_array(), hi.to_array())));
    let mut pairs = 0usize;
    for i in 0..n {
        let near = index.meeting(boxes[i].0.to_array(), boxes[i].1.to_array());
        pairs += near.len();
        // Faces stacked many deep on the screen: the centroid order stands, not a refinement
        // whose cost grows with the square of the faces.
        if pairs > MAX_REFINED_PAIRS {
            return order;
        }
        for j in near {
            if j <= i {
                continue;
            }
            let (a, b) = (boxes[i], boxes[j]);
            if a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y {
                continue;
            }
            let Some(q) = common_point(&tri[i], &tri[j]) else {
                continue;
            };
            let (di, dj) = (
                depth_at(&tri[i], &depth3[i], q),
                depth_at(&tri[j], &depth3[j], q),
            );
            // i is drawn first; where it is nearer, it must come after j.
            if di < dj - 1e-6 {
                after[j].push(i);
                needs[i] += 1;
            } else if dj < di - 1e-6 {
                after[i].push(j);
                needs[j] += 1;
            }
        }
    }
    let mut ready: std::collections::BTreeSet<usize> = (0..n).filter(|&k| needs[k] == 0).collect();
    let mut done = vec![false; n];
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let k = match ready.pop_first() {
            Some(k) => k,
            // A cycle: the earliest face not drawn yet goes next.
            None => (0..n).find(|&k| !done[k]).expect("a face is left"),
        };
        if done[k] {
            continue;
        }
        done[k] = true;
        out.push(order[k]);
        for &m in &after[k] {
            needs[m] = needs[m].saturating_sub(1);
            if needs[m] == 0 && !done[m] {
                ready.insert(m);
            }
        }
    }
    out
}

/// A point strictly inside both triangles, if they overlap: a vertex of one inside the other,
/// or the middle of where two edges cross.
fn common_point(a: &[DVec2; 3], b: &[DVec2; 3]) -> Option<DVec2> {
    let centre = |t: &[DVec2; 3]| (t[0] + t[1] + t[2]) / 3.0;
    for (t, o) in [(a, b), (b, a)] {
        // A point just inside t from each corner, so shared corners count as overlap only
        // when the faces really overlap there.
        for k in 0..3 {
            let q = t[k] + (centre(t) - t[k]) * 1e-3;
            if inside(q, o) && inside(q, t) {
                return Some(q);
            }
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            let (p, r) = (a[i], a[(i + 1) % 3] - a[i]);
            let (q, s) = (b[j], b[(j + 1) % 3] - b[j]);
            let d = r.perp_dot(s);
            if d.abs() < 1e-12 {
                continue;
            }
            let t = (q - p).perp_dot(s) / d;
            let u = (q - p).perp_dot(r) / d;
            if t > 1e-6 && t < 1.0 - 1e-6 && u > 1e-6 && u < 1.0 - 1e-6 {
                // Nudge the crossing towards both centres, into both triangles.
                let x = p + r * t;
                let y = x + ((centre(a) - x) + (centre(b) - x)) * 1e-3;
                if inside(y, a) && inside(y, b) {
                    return Some(y);
                }
            }
        }
    }
    None
}

/// Whether `q` lies strictly inside triangle `t` (either orientation).
fn inside(q: DVec2, t: &[DVec2]) -> bool {
    let s = |p: DVec2, r: DVec2| (r - p).perp_dot(q - p);
    let (d1, d2, d3) = (s(t[0], t[1]), s(t[1], t[2]), s(t[2], t[0]));
    (d1 > 1e-9 && d2 > 1e-9 && d3 > 1e-9) || (d1 < -1e-9 && d2 < -1e-9 && d3 < -1e-9)
}

/// The depth of a triangle (screen points `t`, their depths `d`) at screen point `q`.
fn depth_at(t: &[DVec2; 3], d: &[f64; 3], q: DVec2) -> f64 {
    let area = (t[1] - t[0]).perp_dot(t[2] - t[0]);
    if area.abs() < 1e-12 {
        return (d[0] + d[1] + d[2]) / 3.0;
    }
    let w1 = (q - t[0]).perp_dot(t[2] - t[0]) / area;
    let w2 = (t[1] - t[0]).perp_dot(q - t[0]) / area;
    d[0] + (d[1] - d[0]) * w1 + (d[2] - d[0]) * w2
}

/// A pattern too dense to be drawn folded (`export --format svg-3d`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "too_many_segments: the crease pattern has {creases} segments, over the limit of {limit} a folded picture is drawn for (as for the guide); use --format obj or stl for a viewer"
)]
pub struct TooManySegments {
    /// Creases of the pattern.
    pub creases: usize,
    /// [`crate::plot::MAX_SEGMENTS`].
    pub limit: usize,
}

/// The folded form shaded and seen obliquely, as an SVG 160 mm wide; refused, before any face
/// is drawn, past the guide's segment budget.
pub fn folded_svg(name: &str, model: &crate::Model) -> Result<String, TooManySegments> {
    let limit = crate::plot::MAX_SEGMENTS;
    if model.pattern.creases.len() > limit {
        return Err(TooManySegments {
            creases: model.pattern.creases.len(),
            limit,
        });
    }
    let view = View::oblique(35f64.to_radians(), 30f64.to_radians());
    let picture = marked_picture(model, view);
    Ok(svg(&picture, 160.0, &format!("{name}, folded")))
}

/// The colour of a penetration: the faces of a crossing pair and where they cross.
pub const PENETRATION: [u8; 3] = [230, 57, 70];

/// [`picture`] of a model with its penetrations marked: the faces of every crossing pair red,
/// and every crossing segment drawn over the picture in red with a ring at its middle, so a
/// crossing inside the form shows too.
pub fn marked_picture(model: &crate::Model, view: View) -> Picture {
    let classes: Vec<&str> = model.fins.iter().map(|f| f.fin.class.as_str()).collect();
    let order = model.strip.frame().order();
    let marks = crate::crease::crossings::marks(&model.pattern, &model.penetrations, order);
    let pattern = &model.pattern;
    let mut picture = picture_coloured(pattern, view, &|f| {
        if marks.faces[f] {
            return PENETRATION;
        }
        base(match pattern.faces[f].origin {
            FaceOrigin::Fin { fin, .. } => classes.get(fin).copied().or(Some("mixed")),
            FaceOrigin::Surface { .. } => None,
        })
    });
    let ring = 0.012 * (picture.hi - picture.lo).max_element();
    for [a, b] in marks.segments {
        let (p, q) = (view.project(a), view.project(b));
        picture.shapes.push(Shape {
            path: Path::open(vec![p, q]),
            fill: None,
            stroke: Some((PENETRATION, 0.8)),
        });
        let centre = (p + q) / 2.0;
        let circle = (0..=24)
            .map(|k| centre + DVec2::from_angle(std::f64::consts::TAU * k as f64 / 24.0) * ring)
            .collect();
        picture.shapes.push(Shape {
            path: Path::open(circle),
            fill: None,
            stroke: Some((PENETRATION, 0.4)),
        });
    }
    picture
}

/// The picture as an SVG document `width_mm` wide.
pub fn svg(picture: &Picture, width_mm: f64, title: &str) -> String {
    svg_above(picture, width_mm, title, 0.0, &|_| String::new())
}

/// [`svg`] with `below_mm` more at the bottom, filled by `below` (SVG elements, given the
/// height where that strip starts, in the picture's mm): a key or a caption.
pub fn svg_above(
    picture: &Picture,
    width_mm: f64,
    title: &str,
    below_mm: f64,
    below: &dyn Fn(f64) -> String,
) -> String {
    let size = (picture.hi - picture.lo).max(DVec2::splat(1e-9));
    let scale = width_mm / size.x;
    let height = size.y * scale;
    let total = height + below_mm;
    let at = |p: DVec2| {
        let q = (p - picture.lo) * scale;
        format!("{:.3},{:.3}", q.x, height - q.y)
    };
    let hex = |[r, g, b]: [u8; 3]| format!("#{r:02x}{g:02x}{b:02x}");
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width_mm:.1}mm\" height=\"{total:.1}mm\" viewBox=\"0 0 {width_mm:.3} {total:.3}\">"
    );
    let _ = writeln!(o, "<title>{}</title>", crate::write::svg::xml_escape(title));
    for s in &picture.shapes {
        let points: Vec<String> = s.path.points.iter().map(|&p| at(p)).collect();
        let stroke = s.stroke.map_or("none".to_string(), |(c, _)| hex(c));
        let width = s.stroke.map_or(0.0, |(_, w)| w * scale.max(1.0));
        match s.fill {
            Some(fill) => {
                let _ = writeln!(
                    o,
                    "<polygon points=\"{}\" fill=\"{}\" stroke=\"{stroke}\" stroke-width=\"{width:.3}\"/>",
                    points.join(" "),
                    hex(fill)
                );
            }
            None => {
                let _ = writeln!(
                    o,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width:.3}\" stroke-linecap=\"round\"/>",
                    points.join(" ")
                );
            }
        }
    }
    if below_mm > 0.0 {
        o.push_str(&below(height));
    }
    o.push_str("</svg>\n");
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dome-like design of `order` wedges and `rings` rings, built.
    fn rings(order: usize, rings: usize) -> crate::Model {
        let radii: Vec<String> = (0..rings)
            .map(|k| {
                format!(
                    "{:.1}",
                    40.0 + 4.0 * k as f64 - if k % 2 == 1 { 1.6 } else { 0.0 }
                )
            })
            .collect();
        let text = format!(
            "format = 1\nname = \"r\"\n[shape]\norder = {order}\nphi_deg = 125.0\nradii_mm = [{}]\n",
            radii.join(", ")
        );
        let design = crate::design::parse(std::path::Path::new("r.toml"), &text).unwrap();
        crate::build(&design, &crate::ModelOptions::default()).unwrap()
    }

    fn sample(text: &str) -> crate::Model {
        let design = crate::design::parse(std::path::Path::new("s.toml"), text).unwrap();
        crate::build(&design, &crate::ModelOptions::default()).unwrap()
    }

    #[test]
    fn the_folded_picture_marks_penetrations_in_red() {
        let red_lines = |svg: &str| {
            svg.lines()
                .filter(|l| l.starts_with("<polyline") && l.contains("stroke=\"#e63946\""))
                .count()
        };
        let red_faces = |svg: &str| {
            svg.lines()
                .filter(|l| l.starts_with("<polygon") && l.contains("fill=\"#"))
                .filter(|l| {
                    // Lit red: the green and blue channels stay in the paint's proportion.
                    let hex = &l[l.find("fill=\"#").unwrap() + 7..][..6];
                    let [r, g, b] =
                        [0, 2, 4].map(|k| u8::from_str_radix(&hex[k..k + 2], 16).unwrap());
                    r > 100 && u16::from(g) * 3 < u16::from(r) && u16::from(b) * 3 < u16::from(r)
                })
                .count()
        };
        let bad = sample(include_str!("../samples/gallery/fig7b-penetrating.toml"));
        let svg = folded_svg("fig7b", &bad).unwrap();
        // The segment and its ring in each of the 8 copies.
        assert_eq!(red_lines(&svg), 16);
        // The mixed fin's faces (2 x 2 x 8) and the 8 copies of the surface face it crosses.
        assert_eq!(red_faces(&svg), 2 * 2 * 8 + 8);
        let good = sample(include_str!("../samples/flap-quad.toml"));
        let svg = folded_svg("flap-quad", &good).unwrap();
        assert_eq!((red_lines(&svg), red_faces(&svg)), (0, 0));
    }

    #[test]
    fn a_dense_picture_draws_its_faces_without_their_creases_and_svg_3d_has_a_budget() {
        let view = View::oblique(35f64.to_radians(), 30f64.to_radians());
        let dense = rings(360, 8);
        assert!(dense.pattern.faces.len() > DENSE_FACES);
        assert_eq!(
            picture(&dense.pattern, &[], view).shapes.len(),
            dense.pattern.faces.len()
        );
        let sparse = rings(8, 8);
        assert!(picture(&sparse.pattern, &[], view).shapes.len() > 2 * sparse.pattern.faces.len());
        // Past the guide's segment budget the folded SVG is refused before any face is drawn.
        let over = rings(360, 20);
        let e = folded_svg("r", &over).unwrap_err();
        assert_eq!(e.creases, over.pattern.creases.len());
        assert!(e.creases > crate::plot::MAX_SEGMENTS);
        assert!(folded_svg("r", &dense).is_ok());
    }

    fn stool() -> (CreasePattern, Vec<String>) {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/samples/stool.toml");
        let design = crate::design::load(std::path::Path::new(file)).unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let classes = model
            .fins
            .iter()
            .map(|f| f.fin.class.as_str().to_string())
            .collect();
        (model.pattern, classes)
    }

    /// The share of creases the picture shows (not covered by a face drawn after them) that lie
    /// behind the surface there: a face nearer to the viewer covers the crease's midpoint.
    fn hidden_shown(pattern: &CreasePattern, shapes: &[Shape], view: View) -> f64 {
        let mut shown = 0usize;
        let mut hidden = 0usize;
        for c in &pattern.creases {
            let (a, b) = (pattern.folded[c.v[0]], pattern.folded[c.v[1]]);
            let mid3 = (a + b) / 2.0;
            let mid = view.project(mid3);
            // The last shape drawn over the midpoint: a line of this crease, or a face.
            let line = shapes.iter().rposition(|s| {
                s.fill.is_none() && {
                    let (p, q) = (s.path.points[0], s.path.points[1]);
                    (p.distance(view.project(a)) < 1e-9 && q.distance(view.project(b)) < 1e-9)
                        || (q.distance(view.project(a)) < 1e-9
                            && p.distance(view.project(b)) < 1e-9)
                }
            });
            let Some(line) = line else { continue };
            let covered = shapes[line + 1..]
                .iter()
                .any(|s| s.fill.is_some() && inside(mid, &s.path.points));
            if covered {
                continue;
            }
            shown += 1;
            // Hidden: some face in front of the midpoint (nearer than it by more than a hair).
            let nearer = (0..pattern.faces.len()).any(|f| {
                let p = pattern.face3(f);
                let t = p.map(|x| view.project(x));
                if !inside(mid, &t) {
                    return false;
                }
                depth_at(&t, &p.map(|x| view.depth(x)), mid) < view.depth(mid3) - 0.5
            });
            hidden += usize::from(nearer);
        }
        hidden as f64 / shown.max(1) as f64
    }

    /// The shaded oblique view shows almost no crease from behind the surface; the wireframe
    /// (every crease drawn, no faces) shows many: the check can tell them apart.
    #[test]
    fn the_shaded_view_is_not_see_through() {
        let (pattern, classes) = stool();
        let classes: Vec<&str> = classes.iter().map(String::as_str).collect();
        let view = View::oblique(35f64.to_radians(), 30f64.to_radians());
        let shaded = picture(&pattern, &classes, view);
        let wireframe: Vec<Shape> = shaded
            .shapes
            .iter()
            .filter(|s| s.fill.is_none())
            .cloned()
            .collect();
        let (ours, wire) = (
            hidden_shown(&pattern, &shaded.shapes, view),
            hidden_shown(&pattern, &wireframe, view),
        );
        eprintln!("hidden shown: shaded {ours}, wireframe {wire}");
        assert!(wire > 0.2, "the wireframe shows {wire} hidden creases");
        assert!(
            ours < 0.03,
            "the shaded view shows {ours} of its creases from behind"
        );
    }

    #[test]
    fn faces_are_drawn_far_to_near_each_followed_by_its_edges() {
        let (pattern, classes) = stool();
        let classes: Vec<&str> = classes.iter().map(String::as_str).collect();
        let p = picture(&pattern, &classes, View::TOP);
        let faces = p.shapes.iter().filter(|s| s.fill.is_some()).count();
        assert_eq!(faces, pattern.faces.len());
        assert_eq!(p.shapes.len(), 4 * faces, "every face with its three edges");
        assert!(p.shapes[0].fill.is_some() && p.shapes[1..4].iter().all(|s| s.fill.is_none()));
        let svg = svg(&p, 100.0, "stool");
        assert_eq!(svg.matches("<polygon").count(), faces);
    }
}
