//! Trilateration: the points at given distances from three centres (geometry S8), with the
//! tangency band of S1.

use crate::tolerance::Tolerances;
use glam::DVec3;

/// The result of a trilateration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TriRoots {
    /// Two points, mirror images in the plane of the centres: `base + z ez`, `base - z ez`.
    Two(DVec3, DVec3),
    /// One point in the plane of the centres (`z^2` in the tangency band, snapped to 0).
    One(DVec3),
}

/// Why a trilateration has no root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TriFailure {
    /// The spheres have no common point: `z^2 < 0` beyond the band.
    NoSolution {
        /// `z^2 = r1^2 - x^2 - y^2`.
        z2: f64,
    },
    /// Two centres coincide.
    CoincidentCentres,
    /// The three centres lie on one line.
    CollinearCentres,
}

/// Points at distances `r` from the centres `c` (geometry S8):
/// `ex = (C2-C1)/d`, `i = ex.(C3-C1)`, `ey = unit(C3-C1-i ex)` (norm `jn`), `ez = ex x ey`,
/// `x = (r1^2 - r2^2 + d^2)/(2d)`, `y = (r1^2 - r3^2 + i^2 + jn^2)/(2 jn) - (i/jn) x`,
/// `z^2 = r1^2 - x^2 - y^2`. `merge` is the absolute coincidence tolerance (`merge_rel L`).
pub fn trilaterate(
    c: [DVec3; 3],
    r: [f64; 3],
    merge: f64,
    tol: &Tolerances,
) -> Result<TriRoots, TriFailure> {
    let d_vec = c[1] - c[0];
    let d = d_vec.length();
    if d <= merge || (c[2] - c[0]).length() <= merge || (c[2] - c[1]).length() <= merge {
        return Err(TriFailure::CoincidentCentres);
    }
    let ex = d_vec / d;
    let i = ex.dot(c[2] - c[0]);
    let ey_vec = c[2] - c[0] - ex * i;
    let jn = ey_vec.length();
    if jn <= merge {
        return Err(TriFailure::CollinearCentres);
    }
    let ey = ey_vec / jn;
    let ez = ex.cross(ey);
    let x = (r[0] * r[0] - r[1] * r[1] + d * d) / (2.0 * d);
    let y = (r[0] * r[0] - r[2] * r[2] + i * i + jn * jn) / (2.0 * jn) - (i / jn) * x;
    let z2 = r[0] * r[0] - x * x - y * y;
    let rmin = r[0].min(r[1]).min(r[2]);
    let band = tol.root_rel * rmin * rmin;
    let base = c[0] + ex * x + ey * y;
    if z2.abs() <= band {
        Ok(TriRoots::One(base))
    } else if z2 < 0.0 {
        Err(TriFailure::NoSolution { z2 })
    } else {
        let z = z2.sqrt();
        Ok(TriRoots::Two(base + ez * z, base - ez * z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn centres() -> [DVec3; 3] {
        [
            DVec3::ZERO,
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(1.0, 3.0, 0.0),
        ]
    }

    fn dist(p: DVec3, c: [DVec3; 3]) -> [f64; 3] {
        c.map(|x| (p - x).length())
    }

    #[test]
    fn two_roots_mirror_in_the_plane_of_the_centres() {
        let c = centres();
        let target = DVec3::new(1.5, 1.0, 2.0);
        let tol = Tolerances::default();
        match trilaterate(c, dist(target, c), 1e-9, &tol).unwrap() {
            TriRoots::Two(a, b) => {
                for p in [a, b] {
                    for (x, r) in c.iter().zip(dist(target, c)) {
                        assert!(((p - *x).length() - r).abs() < 1e-12);
                    }
                }
                assert!((a - target).length() < 1e-12 || (b - target).length() < 1e-12);
                assert!((a.z + b.z).abs() < 1e-12, "mirror images in z = 0");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_point_in_the_plane_is_one_snapped_root() {
        let c = centres();
        let tol = Tolerances::default();
        let target = DVec3::new(1.5, 1.0, 0.0);
        // Perturb one radius by rounding size: still one root.
        let mut r = dist(target, c);
        r[0] += 1e-14;
        match trilaterate(c, r, 1e-9, &tol).unwrap() {
            TriRoots::One(p) => assert!((p - target).length() < 1e-9),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn no_root_reports_z2_and_degenerate_centres_are_errors() {
        let c = centres();
        let tol = Tolerances::default();
        match trilaterate(c, [1.0, 1.0, 1.0], 1e-9, &tol) {
            Err(TriFailure::NoSolution { z2 }) => assert!(z2 < 0.0),
            other => panic!("{other:?}"),
        }
        let collinear = [DVec3::ZERO, DVec3::X, DVec3::new(2.0, 0.0, 0.0)];
        assert_eq!(
            trilaterate(collinear, [1.0, 1.0, 1.0], 1e-9, &tol),
            Err(TriFailure::CollinearCentres)
        );
        let coincident = [DVec3::ZERO, DVec3::ZERO, DVec3::Y];
        assert_eq!(
            trilaterate(coincident, [1.0, 1.0, 1.0], 1e-9, &tol),
            Err(TriFailure::CoincidentCentres)
        );
    }
}
