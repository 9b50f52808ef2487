//! Triangles of the crease pattern's plane: the separating-axis overlap test the crease stage
//! (S7's "crease lines intersect") and the tucking stage's contacts both use.

use glam::DVec2;

/// Whether the interiors of two CP triangles overlap by more than `eps` on every axis of the
/// separating-axis test (edge normals of both). Touching along an edge or at a vertex is not
/// an overlap.
pub fn triangles_overlap(a: &[DVec2; 3], b: &[DVec2; 3], eps: f64) -> bool {
    for tri in [a, b] {
        for e in 0..3 {
            let d = tri[(e + 1) % 3] - tri[e];
            let len = d.length();
            if len == 0.0 {
                continue;
            }
            let axis = DVec2::new(-d.y, d.x) / len;
            let (amin, amax) = project(a, axis);
            let (bmin, bmax) = project(b, axis);
            if amax.min(bmax) - amin.max(bmin) <= eps {
                return false;
            }
        }
    }
    true
}

fn project(t: &[DVec2; 3], axis: DVec2) -> (f64, f64) {
    let d = [t[0].dot(axis), t[1].dot(axis), t[2].dot(axis)];
    (d[0].min(d[1]).min(d[2]), d[0].max(d[1]).max(d[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> [DVec2; 3] {
        [
            DVec2::new(a.0, a.1),
            DVec2::new(b.0, b.1),
            DVec2::new(c.0, c.1),
        ]
    }

    #[test]
    fn overlap_cases() {
        let eps = 1e-9;
        let base = t((0.0, 0.0), (1.0, 0.0), (0.0, 1.0));
        // Sharing an edge, on opposite sides: no overlap.
        assert!(!triangles_overlap(
            &base,
            &t((1.0, 0.0), (0.0, 1.0), (1.0, 1.0)),
            eps
        ));
        // Touching at a vertex: no overlap.
        assert!(!triangles_overlap(
            &base,
            &t((1.0, 0.0), (2.0, 0.0), (1.5, 1.0)),
            eps
        ));
        // Sharing an edge, folded onto each other: overlap.
        assert!(triangles_overlap(
            &base,
            &t((1.0, 0.0), (0.0, 1.0), (0.2, 0.2)),
            eps
        ));
        // Crossing.
        assert!(triangles_overlap(
            &base,
            &t((0.2, -0.5), (0.4, 0.9), (-0.3, 0.4)),
            eps
        ));
        // Disjoint.
        assert!(!triangles_overlap(
            &base,
            &t((2.0, 2.0), (3.0, 2.0), (2.0, 3.0)),
            eps
        ));
    }
}
