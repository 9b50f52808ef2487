//! Triangle/triangle contact in 3D for the penetration test (geometry S11).

use crate::geometry::triangle::triangles_overlap;
use glam::{DVec2, DVec3};

/// How two triangles meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Contact {
    /// Apart, or touching only along shared vertices / edges.
    None,
    /// Lying on each other in one plane (allowed: flaps on the surface).
    Coplanar,
    /// An edge of one passes through the other: penetration.
    Cross,
}

fn unit_normal(t: &[DVec3; 3]) -> DVec3 {
    (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero()
}

/// Strictly inside the triangle (all barycentric coordinates above `1e-9`), for a point in its
/// plane.
fn strictly_inside(t: &[DVec3; 3], x: DVec3) -> bool {
    let v0 = t[1] - t[0];
    let v1 = t[2] - t[0];
    let v2 = x - t[0];
    let d00 = v0.dot(v0);
    let d01 = v0.dot(v1);
    let d11 = v1.dot(v1);
    let d20 = v2.dot(v0);
    let d21 = v2.dot(v1);
    let denom = d00 * d11 - d01 * d01;
    if denom <= 0.0 {
        return false;
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    let u = 1.0 - v - w;
    u > 1e-9 && v > 1e-9 && w > 1e-9
}

/// Whether an edge of `a` crosses the plane of `b` strictly at a point strictly inside `b`,
/// away (by `10 tol`) from every shared vertex.
fn edge_pierces(a: &[DVec3; 3], b: &[DVec3; 3], shared: &[DVec3], tol: f64) -> bool {
    let n = unit_normal(b);
    let dist: Vec<f64> = a.iter().map(|p| n.dot(*p - b[0])).collect();
    for e in 0..3 {
        let (i, j) = (e, (e + 1) % 3);
        let (di, dj) = (dist[i], dist[j]);
        if di.abs() <= tol || dj.abs() <= tol || di.signum() == dj.signum() {
            continue;
        }
        let x = a[i] + (a[j] - a[i]) * (di / (di - dj));
        if strictly_inside(b, x) && shared.iter().all(|s| (*s - x).length() > 10.0 * tol) {
            return true;
        }
    }
    false
}

/// Contact of two 3D triangles (S11). `tol` is the absolute plane-distance tolerance
/// (`tri_rel L`); vertices closer than `tol` count as shared.
pub fn triangle_contact(a: &[DVec3; 3], b: &[DVec3; 3], tol: f64) -> Contact {
    let mut shared_a = Vec::new();
    let mut shared_b = Vec::new();
    for (i, p) in a.iter().enumerate() {
        if let Some(j) = b.iter().position(|q| (*p - *q).length() <= tol) {
            shared_a.push(i);
            shared_b.push(j);
        }
    }
    match shared_a.len() {
        3 => return Contact::None,
        2 => {
            // A common edge: they meet only if folded onto each other.
            let s0 = a[shared_a[0]];
            let s1 = a[shared_a[1]];
            let e = (s1 - s0).normalize_or_zero();
            let third_a = a[3 - shared_a[0] - shared_a[1]];
            let third_b = b[3 - shared_b[0] - shared_b[1]];
            let perp = |v: DVec3| {
                let w = v - s0;
                (w - e * w.dot(e)).normalize_or_zero()
            };
            return if perp(third_a).dot(perp(third_b)) > 1.0 - 1e-12 {
                Contact::Coplanar
            } else {
                Contact::None
            };
        }
        _ => {}
    }
    let na = unit_normal(a);
    let nb = unit_normal(b);
    let coplanar = a.iter().all(|p| nb.dot(*p - b[0]).abs() <= tol)
        && b.iter().all(|q| na.dot(*q - a[0]).abs() <= tol);
    if coplanar {
        // Project both into the plane of `a` and use the 2D separating-axis test.
        let ex = (a[1] - a[0]).normalize_or_zero();
        let ey = na.cross(ex);
        let to2 = |p: DVec3| DVec2::new((p - a[0]).dot(ex), (p - a[0]).dot(ey));
        let a2 = a.map(to2);
        let b2 = b.map(to2);
        return if triangles_overlap(&a2, &b2, tol) {
            Contact::Coplanar
        } else {
            Contact::None
        };
    }
    let shared: Vec<DVec3> = shared_a.iter().map(|&i| a[i]).collect();
    if edge_pierces(a, b, &shared, tol) || edge_pierces(b, a, &shared, tol) {
        Contact::Cross
    } else {
        Contact::None
    }
}

/// Where two crossing triangles meet: the ends of their intersection segment (the farthest apart
/// of the points where an edge of one passes through the other), or `None` if no edge does.
pub fn crossing_segment(a: &[DVec3; 3], b: &[DVec3; 3], tol: f64) -> Option<[DVec3; 2]> {
    let mut points = Vec::new();
    for (s, t) in [(a, b), (b, a)] {
        let n = unit_normal(t);
        let dist = s.map(|p| n.dot(p - t[0]));
        for e in 0..3 {
            let (i, j) = (e, (e + 1) % 3);
            if dist[i].signum() == dist[j].signum() || (dist[i] - dist[j]).abs() <= tol {
                continue;
            }
            let x = s[i] + (s[j] - s[i]) * (dist[i] / (dist[i] - dist[j]));
            if inside_or_on(t, x, 1e-9) {
                points.push(x);
            }
        }
    }
    let mut best: Option<(f64, [DVec3; 2])> = None;
    for (k, &p) in points.iter().enumerate() {
        for &q in &points[k..] {
            let d = (p - q).length_squared();
            if best.is_none_or(|(e, _)| d > e) {
                best = Some((d, [p, q]));
            }
        }
    }
    best.map(|(_, ends)| ends)
}

/// Inside the triangle or on its boundary (barycentric coordinates at least `-eps`), for a
/// point in its plane.
fn inside_or_on(t: &[DVec3; 3], x: DVec3, eps: f64) -> bool {
    let (v0, v1, v2) = (t[1] - t[0], t[2] - t[0], x - t[0]);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let denom = d00 * d11 - d01 * d01;
    if denom <= 0.0 {
        return false;
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    v >= -eps && w >= -eps && 1.0 - v - w >= -eps
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOL: f64 = 1e-9;

    fn t(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [DVec3; 3] {
        [
            DVec3::from_array(a),
            DVec3::from_array(b),
            DVec3::from_array(c),
        ]
    }

    #[test]
    fn crossing_triangles_penetrate() {
        let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        let b = t([0.5, 0.5, -1.0], [0.5, 0.5, 1.0], [1.5, -1.0, 0.3]);
        assert_eq!(triangle_contact(&a, &b, TOL), Contact::Cross);
        assert_eq!(triangle_contact(&b, &a, TOL), Contact::Cross);
    }

    #[test]
    fn the_crossing_segment_is_where_the_triangles_meet() {
        // b stands across a: it meets the plane z = 0 along x = 0.5 for y in [-0.25, 0.5]
        // (a clips it at y >= 0 and at x + y <= 2).
        let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        let b = t([0.5, 0.5, -1.0], [0.5, 0.5, 1.0], [0.5, -1.0, 0.0]);
        let [p, q] = crossing_segment(&a, &b, TOL).unwrap();
        let (lo, hi) = if p.y < q.y { (p, q) } else { (q, p) };
        assert!((lo - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-12, "{lo}");
        assert!((hi - DVec3::new(0.5, 0.5, 0.0)).length() < 1e-12, "{hi}");
        // Apart: no segment.
        let c = t([5.0, 5.0, -1.0], [5.0, 5.0, 1.0], [6.0, 5.0, 0.0]);
        assert_eq!(crossing_segment(&a, &c, TOL), None);
    }

    #[test]
    fn touching_at_a_vertex_is_no_contact() {
        let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        let b = t([0.0, 0.0, 0.0], [-1.0, 0.5, 1.0], [-1.0, -0.5, -1.0]);
        assert_eq!(triangle_contact(&a, &b, TOL), Contact::None);
        // A vertex of b touching the interior of a from one side is no crossing either.
        let c = t([0.5, 0.5, 0.0], [0.5, 0.5, 1.0], [1.0, 0.2, 1.0]);
        assert_eq!(triangle_contact(&a, &c, TOL), Contact::None);
    }

    #[test]
    fn sharing_an_edge() {
        let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        // A hinge at an angle: no contact.
        let b = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, -1.0, 1.0]);
        assert_eq!(triangle_contact(&a, &b, TOL), Contact::None);
        // Folded flat onto a (the third vertices on the same side): coplanar contact.
        let c = t([2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, 1.0, 0.0]);
        assert_eq!(triangle_contact(&a, &c, TOL), Contact::Coplanar);
        // Flat but on the other side (unfolded): no contact.
        let d = t([2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, -1.0, 0.0]);
        assert_eq!(triangle_contact(&a, &d, TOL), Contact::None);
    }

    #[test]
    fn coplanar_overlap_and_apart() {
        let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        let b = t([0.2, 0.2, 0.0], [3.0, 0.3, 0.0], [0.3, 3.0, 0.0]);
        assert_eq!(triangle_contact(&a, &b, TOL), Contact::Coplanar);
        let c = t([5.0, 5.0, 0.0], [6.0, 5.0, 0.0], [5.0, 6.0, 0.0]);
        assert_eq!(triangle_contact(&a, &c, TOL), Contact::None);
    }
}
