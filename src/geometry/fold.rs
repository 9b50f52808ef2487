//! Signed fold angle of a crease between two triangles (geometry S10).
//!
//! Convention (FOLD-compatible): valley > 0, mountain < 0; valley means the front sides of the
//! paper (the CP seen from `+z`) come together.

use glam::DVec3;

/// Signed fold angle (radians) of the crease from `u` to `w`, where face F1 = `(u, w, c)` and
/// face F2 = `(w, u, d)` are both in CP-ccw order. First formula of S10:
/// `|rho| = atan2(|n1 x n2|, n1.n2)`, valley (> 0) if `n1.(d - u) > 0`.
pub fn fold_angle(u: DVec3, w: DVec3, c: DVec3, d: DVec3) -> f64 {
    let n1 = (w - u).cross(c - u).normalize();
    let n2 = (u - w).cross(d - w).normalize();
    let magnitude = n1.cross(n2).length().atan2(n1.dot(n2));
    if n1.dot(d - u) > 0.0 {
        magnitude
    } else {
        -magnitude
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lifting_the_far_face_towards_the_front_is_a_valley() {
        let u = DVec3::ZERO;
        let w = DVec3::X;
        let c = DVec3::new(0.5, 1.0, 0.0);
        for deg in [10.0_f64, 45.0, 90.0, 135.0, 170.0] {
            let a = deg.to_radians();
            let d = DVec3::new(0.5, -a.cos(), a.sin());
            assert!((fold_angle(u, w, c, d) - a).abs() < 1e-12, "{deg}");
            let d = DVec3::new(0.5, -a.cos(), -a.sin());
            assert!((fold_angle(u, w, c, d) + a).abs() < 1e-12, "{deg}");
        }
    }

    #[test]
    fn flat_is_zero() {
        let f = fold_angle(
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(0.2, 1.0, 0.0),
            DVec3::new(0.7, -2.0, 0.0),
        );
        assert!(f.abs() < 1e-15);
    }
}
