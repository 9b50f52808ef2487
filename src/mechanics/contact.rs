//! Face-face contact as a vertex-face penalty (the way Zhu and Filipov's SWOMPS and Origami
//! Simulator keep faces apart): a vertex over a face that it shares no vertex with keeps the
//! side of the face it had when the increment began; going through costs
//! `1/2 k gap^2`, `gap = -side (n . (p - a))`.

use super::structure::Structure;
use glam::DVec3;

/// A vertex watched against a face.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPair {
    /// The vertex.
    pub vertex: usize,
    /// The face's vertices (counter-clockwise in the crease pattern).
    pub face: [usize; 3],
    /// The side of the face the vertex keeps: +1 along the face's normal, -1 against it.
    pub side: f64,
}

/// Barycentric coordinates of the projection of `p` into triangle `t`.
fn barycentric(t: [DVec3; 3], p: DVec3) -> [f64; 3] {
    let (v0, v1, v2) = (t[1] - t[0], t[2] - t[0], p - t[0]);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let denom = d00 * d11 - d01 * d01;
    if denom <= 0.0 {
        return [-1.0; 3];
    }
    let v = (d11 * d20 - d01 * d21) / denom;
    let w = (d00 * d21 - d01 * d20) / denom;
    [1.0 - v - w, v, w]
}

/// Signed distance of `p` from the plane of `t` and its gradient over `[p, a, b, c]`.
pub fn plane_distance(t: [DVec3; 3], p: DVec3) -> (f64, [DVec3; 4]) {
    let [a, b, c] = t;
    let n = (b - a).cross(c - a);
    let len = n.length();
    let unit = n / len;
    let r = p - a;
    let d = unit.dot(r);
    let m = (r - unit * d) / len;
    let gb = (c - a).cross(m);
    let gc = m.cross(b - a);
    let ga = -(c - a).cross(m) + (b - a).cross(m) - unit;
    (d, [unit, ga, gb, gc])
}

impl ContactPair {
    /// How far the vertex has gone through the face (`> 0`), with the gradient of that over
    /// `[vertex, face...]`, and those four vertices; `None` when it has not, or is not over it.
    pub fn gap(&self, x: &[DVec3]) -> Option<(f64, [DVec3; 4], [usize; 4])> {
        let t = self.face.map(|v| x[v]);
        let p = x[self.vertex];
        if barycentric(t, p).iter().any(|&b| b < 0.0) {
            return None;
        }
        let (d, g) = plane_distance(t, p);
        let gap = -self.side * d;
        (gap > 0.0).then(|| {
            let [f0, f1, f2] = self.face;
            (gap, g.map(|v| v * -self.side), [self.vertex, f0, f1, f2])
        })
    }
}

/// The vertex-face pairs of a state worth watching: the vertex over the face (its projection
/// inside), within `range` of its plane but clearly on one side, and no vertex shared.
pub fn watched_pairs(structure: &Structure, x: &[DVec3], range: f64) -> Vec<ContactPair> {
    let boxes = structure.faces.iter().map(|f| {
        let t = f.map(|v| x[v]);
        let lo = t[0].min(t[1]).min(t[2]) - range;
        let hi = t[0].max(t[1]).max(t[2]) + range;
        (lo.to_array(), hi.to_array())
    });
    let index = crate::spatial::BoxIndex::new(boxes);
    let clear = 1e-9 * range.max(1.0);
    let mut pairs = Vec::new();
    for (v, p) in x.iter().enumerate() {
        for f in index.meeting(p.to_array(), p.to_array()) {
            let face = structure.faces[f];
            if face.contains(&v) {
                continue;
            }
            let t = face.map(|k| x[k]);
            if barycentric(t, *p).iter().any(|&b| b < 0.0) {
                continue;
            }
            let (d, _) = plane_distance(t, *p);
            if d.abs() > clear && d.abs() <= range {
                pairs.push(ContactPair {
                    vertex: v,
                    face,
                    side: d.signum(),
                });
            }
        }
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distance_gradient_is_its_central_difference() {
        let t = [
            DVec3::new(0.0, 0.0, 0.1),
            DVec3::new(4.0, 0.5, -0.2),
            DVec3::new(1.0, 3.0, 0.3),
        ];
        let p = DVec3::new(1.2, 1.1, 0.9);
        let (_, g) = plane_distance(t, p);
        let h = 1e-6;
        for k in 0..4 {
            for axis in 0..3 {
                let mut pts = [p, t[0], t[1], t[2]];
                pts[k][axis] += h;
                let plus = plane_distance([pts[1], pts[2], pts[3]], pts[0]).0;
                pts[k][axis] -= 2.0 * h;
                let minus = plane_distance([pts[1], pts[2], pts[3]], pts[0]).0;
                assert!(
                    (g[k][axis] - (plus - minus) / (2.0 * h)).abs() < 1e-8,
                    "{k} {axis}"
                );
            }
        }
    }

    #[test]
    fn a_vertex_through_its_face_has_a_gap_and_one_in_front_has_none() {
        let x = vec![
            DVec3::ZERO,
            DVec3::X * 4.0,
            DVec3::Y * 4.0,
            DVec3::new(1.0, 1.0, -0.25),
        ];
        let pair = ContactPair {
            vertex: 3,
            face: [0, 1, 2],
            side: 1.0,
        };
        let (gap, ..) = pair.gap(&x).expect("through");
        assert!((gap - 0.25).abs() < 1e-12);
        let kept = ContactPair { side: -1.0, ..pair };
        assert!(kept.gap(&x).is_none());
    }
}
