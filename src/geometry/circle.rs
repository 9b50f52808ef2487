//! Circle/circle intersection in a plane with the tangency band of geometry S1.

use glam::DVec2;

/// The result of intersecting two circles `|X - a| = r_a`, `|X - b| = r_b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CircleMeet {
    /// Two distinct points: `a + x e + y f` and `a + x e - y f` (with `y > 0`).
    Two(DVec2, DVec2),
    /// A tangent (the discriminant fell in the tangency band and was snapped to 0).
    One(DVec2),
    /// No common point: `disc = y^2` is below the band.
    Disjoint {
        /// `y^2 = r_a^2 - x^2` (negative).
        disc: f64,
    },
    /// Coincident circles (same centre within `merge`, same radius): a one-parameter family.
    Coincident,
    /// Concentric circles of different radii.
    Concentric {
        /// `r_a - r_b`.
        offset: f64,
    },
}

/// Intersect the circle about `a` of radius `ra` with the circle about `b` of radius `rb`.
///
/// `merge` is the absolute distance below which two centres (or two radii) count as equal
/// (`merge_rel * L`), `root_rel` the relative tangency band: with `r = min(ra, rb)`,
/// `y^2 <= -root_rel r^2` is no root and `|y^2| <= root_rel r^2` a tangent.
pub fn intersect(a: DVec2, ra: f64, b: DVec2, rb: f64, merge: f64, root_rel: f64) -> CircleMeet {
    let ab = b - a;
    let d = ab.length();
    if d <= merge {
        if (ra - rb).abs() <= merge {
            return CircleMeet::Coincident;
        }
        return CircleMeet::Concentric { offset: ra - rb };
    }
    let x = (d * d + ra * ra - rb * rb) / (2.0 * d);
    let y2 = ra * ra - x * x;
    let r = ra.min(rb);
    let band = root_rel * r * r;
    let e = ab / d;
    let f = DVec2::new(-e.y, e.x);
    let foot = a + e * x;
    if y2.abs() <= band {
        CircleMeet::One(foot)
    } else if y2 < 0.0 {
        CircleMeet::Disjoint { disc: y2 }
    } else {
        let y = y2.sqrt();
        CircleMeet::Two(foot + f * y, foot - f * y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MERGE: f64 = 1e-9;
    const ROOT: f64 = 1e-10;

    #[test]
    fn two_roots_at_the_right_distances() {
        let a = DVec2::new(1.0, 2.0);
        let b = DVec2::new(4.0, -1.0);
        match intersect(a, 3.0, b, 2.5, MERGE, ROOT) {
            CircleMeet::Two(p, q) => {
                for x in [p, q] {
                    assert!(((x - a).length() - 3.0).abs() < 1e-12);
                    assert!(((x - b).length() - 2.5).abs() < 1e-12);
                }
                assert!((p - q).length() > 1.0);
            }
            other => panic!("expected two roots, got {other:?}"),
        }
    }

    #[test]
    fn tangent_circles_snap_to_one_root() {
        let a = DVec2::ZERO;
        let b = DVec2::new(5.0, 0.0);
        // Externally tangent, with a rounding-sized perturbation in both directions.
        for eps in [0.0, 1e-13, -1e-13] {
            match intersect(a, 2.0 + eps, b, 3.0, MERGE, ROOT) {
                CircleMeet::One(p) => assert!((p - DVec2::new(2.0, 0.0)).length() < 1e-9),
                other => panic!("eps {eps}: expected a tangent, got {other:?}"),
            }
        }
    }

    #[test]
    fn disjoint_and_concentric_and_coincident() {
        let a = DVec2::ZERO;
        assert!(matches!(
            intersect(a, 1.0, DVec2::new(5.0, 0.0), 1.0, MERGE, ROOT),
            CircleMeet::Disjoint { disc } if disc < 0.0
        ));
        assert!(matches!(
            intersect(a, 1.0, a, 2.0, MERGE, ROOT),
            CircleMeet::Concentric { .. }
        ));
        assert_eq!(
            intersect(a, 1.0, a, 1.0, MERGE, ROOT),
            CircleMeet::Coincident
        );
    }
}
