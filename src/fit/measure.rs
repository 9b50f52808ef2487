//! What `fit` measures of a built design: its folded size, its sheet, whether its tucks work,
//! and how far it is from failing (the robustness margins).

use crate::crease::{CreasePattern, FaceOrigin, T_POINT};
use crate::model::Model;
use crate::tuck::FinClass;
use glam::{DVec2, DVec3};

/// Which class every fin must have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TuckWish {
    /// Every fin a tuck, inside the shape.
    Inside,
    /// Every fin a flap, outside the shape.
    Outside,
    /// Any class that does not pass through the surface (flap, tuck or on the surface).
    Any,
}

impl TuckWish {
    /// Whether a fin of `class` is what the user asked for.
    pub fn accepts(self, class: FinClass) -> bool {
        match self {
            TuckWish::Inside => class == FinClass::Tuck,
            TuckWish::Outside => class == FinClass::Flap,
            TuckWish::Any => class != FinClass::Mixed,
        }
    }

    /// The `prefer` of a searched `[[tuck]]` table.
    pub fn prefer(self) -> Option<&'static str> {
        match self {
            TuckWish::Inside => Some("tuck"),
            TuckWish::Outside => Some("flap"),
            TuckWish::Any => None,
        }
    }

    /// The wish as `--tucks` spells it.
    pub fn name(self) -> &'static str {
        match self {
            TuckWish::Inside => "inside",
            TuckWish::Outside => "outside",
            TuckWish::Any => "any",
        }
    }
}

/// Why a member does not do what was asked: its shape (it does not build, or its crease
/// pattern or surface is invalid) or its tucks (a fin of the wrong class, a penetration).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum Unmet {
    /// The shape: it does not build, or its crease pattern or surface is invalid.
    Shape(String),
    /// The tucks: a fin of the wrong class, or one that penetrates.
    Tucks(String),
}

impl std::fmt::Display for Unmet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Unmet::Shape(why) | Unmet::Tucks(why) => f.write_str(why),
        }
    }
}

/// The measures of one design.
#[derive(Debug, Clone, PartialEq)]
pub struct Measure {
    /// Folded extents (x, y, z), mm: the surface with its fins.
    pub folded: DVec3,
    /// The crease pattern's bounding box (w, h), mm.
    pub sheet: DVec2,
    /// Why the design does not do what was asked, or `None`.
    pub failure: Option<Unmet>,
    /// The fins' (region, class) in order.
    pub fins: Vec<(String, FinClass)>,
    /// The smallest angle of any fin face in the CP, degrees (`None` without fins).
    pub min_fin_angle_deg: Option<f64>,
    /// The smallest distance from a t-point (a fin's free corner) to a face of the surface,
    /// mm (`None` without fins).
    pub clearance_mm: Option<f64>,
}

impl Measure {
    /// Measure a built design; `regions` are those that must be tucked.
    pub fn of(model: &Model, regions: &[&str], wish: TuckWish) -> Measure {
        let (lo3, hi3) = model.pattern.bbox_3d();
        let (lo2, hi2) = model.pattern.bbox_cp();
        let fins: Vec<(String, FinClass)> = model
            .fins
            .iter()
            .map(|f| (f.fin.region.clone(), f.fin.class))
            .collect();
        let failure = failure(model, regions, wish, &fins);
        let min_fin_angle_deg = model
            .fins
            .iter()
            .map(|f| f.fin.min_face_angle_deg())
            .reduce(f64::min);
        Measure {
            folded: hi3 - lo3,
            sheet: hi2 - lo2,
            failure,
            fins,
            min_fin_angle_deg,
            clearance_mm: clearance(&model.pattern),
        }
    }

    /// The larger of the two horizontal extents: the width of the footprint (it fits a square
    /// of this side). With N not a multiple of 4 the other extent is smaller by the polygon.
    pub fn footprint(&self) -> f64 {
        self.folded.x.max(self.folded.y)
    }
}

fn failure(
    model: &Model,
    regions: &[&str],
    wish: TuckWish,
    fins: &[(String, FinClass)],
) -> Option<Unmet> {
    let shape = |s: String| Some(Unmet::Shape(s));
    if !model.cp_valid() {
        return shape("the crease pattern is invalid (an overlap or a crossing)".into());
    }
    if !model.surface_ok() {
        return shape("the surface passes through itself".into());
    }
    if let Some(r) = model
        .regions
        .iter()
        .map(|r| r.id())
        .find(|id| !fins.iter().any(|(f, _)| f == id))
    {
        return shape(format!("region {r} opens and is not tucked"));
    }
    if let Some(r) = regions.iter().find(|r| !fins.iter().any(|(f, _)| f == *r)) {
        return shape(format!("region {r} does not open"));
    }
    if let Some((r, class)) = fins.iter().find(|(_, c)| !wish.accepts(*c)) {
        return Some(Unmet::Tucks(format!(
            "the fin of {r} is {} (asked: {})",
            class.as_str(),
            wish.name()
        )));
    }
    if !model.penetration_free() {
        return Some(Unmet::Tucks(
            "a fin passes through the surface or another fin".into(),
        ));
    }
    None
}

/// The smallest distance from a t-point to a surface face.
fn clearance(pattern: &CreasePattern) -> Option<f64> {
    let mut t_points: Vec<DVec3> = Vec::new();
    for face in &pattern.faces {
        if matches!(face.origin, FaceOrigin::Fin { .. }) {
            for k in 0..3 {
                if face.strip[k] == T_POINT {
                    t_points.push(pattern.folded[face.v[k]]);
                }
            }
        }
    }
    let surface: Vec<[DVec3; 3]> = (0..pattern.faces.len())
        .filter(|&f| matches!(pattern.faces[f].origin, FaceOrigin::Surface { .. }))
        .map(|f| pattern.face3(f))
        .collect();
    t_points
        .iter()
        .flat_map(|&p| {
            surface
                .iter()
                .map(move |tri| point_triangle_distance(p, tri))
        })
        .reduce(f64::min)
}

/// The distance from `p` to the triangle `tri` (Ericson, Real-Time Collision Detection 5.1.5).
fn point_triangle_distance(p: DVec3, [a, b, c]: &[DVec3; 3]) -> f64 {
    let (ab, ac, ap) = (*b - *a, *c - *a, p - *a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return p.distance(*a);
    }
    let bp = p - *b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return p.distance(*b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return p.distance(*a + ab * (d1 / (d1 - d3)));
    }
    let cp = p - *c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return p.distance(*c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return p.distance(*a + ac * (d2 / (d2 - d6)));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return p.distance(*b + (*c - *b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    p.distance(*a + ab * v + ac * w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distance_to_a_triangle_is_to_its_face_edge_or_corner() {
        let tri = [DVec3::ZERO, DVec3::X * 2.0, DVec3::Y * 2.0];
        let d = |x: f64, y: f64, z: f64| point_triangle_distance(DVec3::new(x, y, z), &tri);
        assert!((d(0.5, 0.5, 3.0) - 3.0).abs() < 1e-12, "over the face");
        assert!(
            (d(-1.0, -1.0, 0.0) - 2f64.sqrt()).abs() < 1e-12,
            "the corner a"
        );
        assert!((d(1.0, -2.0, 0.0) - 2.0).abs() < 1e-12, "the edge ab");
        assert!(
            (d(2.0, 2.0, 0.0) - 2f64.sqrt()).abs() < 1e-12,
            "the edge bc"
        );
        assert!((d(3.0, 0.0, 0.0) - 1.0).abs() < 1e-12, "the corner b");
    }

    #[test]
    fn the_bundled_stool_tucks_inside_with_room_to_spare() {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/samples/stool.toml");
        let design = crate::design::load(std::path::Path::new(file)).unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let m = Measure::of(&model, &["R:2-8"], TuckWish::Inside);
        assert_eq!(m.failure, None);
        assert!((m.folded.z - 146.279).abs() < 0.01, "{}", m.folded);
        assert!((m.sheet.x - 468.62).abs() < 0.01, "{}", m.sheet);
        assert!(m.clearance_mm.unwrap() > 1.0, "{:?}", m.clearance_mm);
        // Asked for flaps, the same stool fails on its class.
        let m = Measure::of(&model, &["R:2-8"], TuckWish::Outside);
        assert_eq!(
            m.failure,
            Some(Unmet::Tucks(
                "the fin of R:2-8 is tuck (asked: outside)".into()
            ))
        );
    }
}
