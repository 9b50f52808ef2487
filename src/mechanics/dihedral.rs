//! The signed fold angle of a hinge as a function of its four points, with its exact gradient
//! and Hessian.
//!
//! Points `[u, w, c, d]`: the hinge runs from `u` to `w`, face 1 is `(u, w, c)` and face 2 is
//! `(w, u, d)`, both counter-clockwise in the crease pattern; the angle is the one of
//! [`crate::geometry::fold::fold_angle`] (valley > 0). The gradient is the one of Liu and Paulino
//! ("Nonlinear mechanics of non-rigid origami", Proc. R. Soc. A 473, 2017, eqs. 3.5-3.8, there
//! written for `theta = pi - rho`); the Hessian differentiates it term by term (the tests hold
//! both to central differences).

use glam::{DMat3, DVec3};

/// The four points of a hinge, in the order of the module text.
pub type HingePoints = [DVec3; 4];

/// `a b^T`.
pub fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// The matrix of `x -> v x x`.
pub fn cross_matrix(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// The two face normals (not unit): `n1 = e x (c - u)`, `n2 = (d - w) x e`, `e = w - u`.
fn normals(p: &HingePoints) -> (DVec3, DVec3) {
    let [u, w, c, d] = *p;
    let e = w - u;
    (e.cross(c - u), (d - w).cross(e))
}

/// The signed fold angle in `(-pi, pi]`.
pub fn angle(p: &HingePoints) -> f64 {
    let (n1, n2) = normals(p);
    let e = (p[1] - p[0]).normalize();
    (-n1.cross(n2).dot(e)).atan2(n1.dot(n2))
}

/// The angle taken within `pi` of `near` (a hinge folded through 180 degrees keeps counting).
pub fn angle_near(p: &HingePoints, near: f64) -> f64 {
    let raw = angle(p);
    let turns = ((near - raw) / std::f64::consts::TAU).round();
    raw + turns * std::f64::consts::TAU
}

/// `d angle / d point` for the four points.
pub fn gradient(p: &HingePoints) -> [DVec3; 4] {
    let [u, w, c, d] = *p;
    let (n1, n2) = normals(p);
    let e = w - u;
    let len = e.length();
    let gc = n1 * (len / n1.length_squared());
    let gd = n2 * (len / n2.length_squared());
    let tc = (c - u).dot(e) / e.length_squared();
    let td = (d - u).dot(e) / e.length_squared();
    [
        -(1.0 - tc) * gc - (1.0 - td) * gd,
        -tc * gc - td * gd,
        gc,
        gd,
    ]
}

/// The Jacobian of `v -> v / |v|^2`.
fn inverse_jacobian(v: DVec3) -> DMat3 {
    let s = v.length_squared();
    (DMat3::IDENTITY * s - outer(v, v) * 2.0) * (1.0 / (s * s))
}

/// `d^2 angle / d point_a d point_b` as `h[a][b]` (symmetric: `h[a][b] = h[b][a]^T`).
pub fn hessian(p: &HingePoints) -> [[DMat3; 4]; 4] {
    let [u, w, c, d] = *p;
    let (n1, n2) = normals(p);
    let e = w - u;
    let len = e.length();
    let e2 = e.length_squared();
    let unit = e / len;
    let (a, b, a2) = (c - u, d - w, d - u);
    let zero = DMat3::ZERO;
    // d n1 / d [u, w, c, d] and d n2 / d [u, w, c, d].
    let dn1 = [
        cross_matrix(a) - cross_matrix(e),
        -cross_matrix(a),
        cross_matrix(e),
        zero,
    ];
    let dn2 = [
        -cross_matrix(b),
        cross_matrix(e) + cross_matrix(b),
        zero,
        -cross_matrix(e),
    ];
    let dlen = [-unit, unit, DVec3::ZERO, DVec3::ZERO];
    let (f1, f2) = (n1 / n1.length_squared(), n2 / n2.length_squared());
    let (j1, j2) = (inverse_jacobian(n1), inverse_jacobian(n2));
    let (gc, gd) = (f1 * len, f2 * len);
    let tc = a.dot(e) / e2;
    let td = a2.dot(e) / e2;
    // d tc / d [u, w, c, d] and d td / d [u, w, c, d].
    let dtc = [
        (-e - a) / e2 + e * (2.0 * tc / e2),
        a / e2 - e * (2.0 * tc / e2),
        e / e2,
        DVec3::ZERO,
    ];
    let dtd = [
        (-e - a2) / e2 + e * (2.0 * td / e2),
        a2 / e2 - e * (2.0 * td / e2),
        DVec3::ZERO,
        e / e2,
    ];
    let mut h = [[zero; 4]; 4];
    for q in 0..4 {
        let dgc = outer(f1, dlen[q]) + j1 * dn1[q] * len;
        let dgd = outer(f2, dlen[q]) + j2 * dn2[q] * len;
        h[0][q] = -dgc * (1.0 - tc) + outer(gc, dtc[q]) - dgd * (1.0 - td) + outer(gd, dtd[q]);
        h[1][q] = -dgc * tc - outer(gc, dtc[q]) - dgd * td - outer(gd, dtd[q]);
        h[2][q] = dgc;
        h[3][q] = dgd;
    }
    // The exact Hessian is symmetric; average away the rounding.
    let mut s = h;
    for a in 0..4 {
        for b in 0..4 {
            s[a][b] = (h[a][b] + h[b][a].transpose()) * 0.5;
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::fold::fold_angle;

    /// A generic hinge, folded by `rho` about the x axis, with skewed wings.
    fn hinge(rho: f64) -> HingePoints {
        [
            DVec3::new(0.1, -0.05, 0.02),
            DVec3::new(10.3, 0.2, -0.1),
            DVec3::new(3.0, 6.0, 0.4),
            DVec3::new(6.5, -5.0 * rho.cos(), 5.0 * rho.sin()),
        ]
    }

    #[test]
    fn the_angle_is_the_fold_angle_of_the_crease_pattern() {
        for deg in [-170.0f64, -90.0, -20.0, 0.0, 15.0, 90.0, 175.0] {
            let p = hinge(deg.to_radians());
            assert!((angle(&p) - fold_angle(p[0], p[1], p[2], p[3])).abs() < 1e-12);
        }
    }

    #[test]
    fn past_a_half_turn_the_angle_keeps_counting() {
        let p = hinge(190f64.to_radians());
        let raw = angle(&p);
        assert!(raw < 0.0 && raw > -std::f64::consts::PI, "{raw}");
        assert_eq!(angle_near(&p, 0.0), raw);
        assert!((angle_near(&p, 3.0) - (raw + std::f64::consts::TAU)).abs() < 1e-15);
    }

    #[test]
    fn the_gradient_is_the_central_difference_of_the_angle() {
        for deg in [-150.0f64, -45.0, 1.0, 60.0, 170.0] {
            let p = hinge(deg.to_radians());
            let g = gradient(&p);
            let h = 1e-6;
            for v in 0..4 {
                for axis in 0..3 {
                    let (mut plus, mut minus) = (p, p);
                    plus[v][axis] += h;
                    minus[v][axis] -= h;
                    let fd =
                        (angle_near(&plus, angle(&p)) - angle_near(&minus, angle(&p))) / (2.0 * h);
                    assert!((g[v][axis] - fd).abs() < 1e-7, "{deg} v{v} {axis}");
                }
            }
        }
    }

    #[test]
    fn the_hessian_is_the_central_difference_of_the_gradient() {
        for deg in [-150.0f64, -45.0, 0.0, 60.0, 170.0] {
            let p = hinge(deg.to_radians());
            let hess = hessian(&p);
            let h = 1e-6;
            let mut worst = 0.0f64;
            for b in 0..4 {
                for axis in 0..3 {
                    let (mut plus, mut minus) = (p, p);
                    plus[b][axis] += h;
                    minus[b][axis] -= h;
                    let (gp, gm) = (gradient(&plus), gradient(&minus));
                    for a in 0..4 {
                        let fd = (gp[a] - gm[a]) / (2.0 * h);
                        let exact = hess[a][b].col(axis);
                        worst = worst.max((fd - exact).abs().max_element());
                    }
                }
            }
            assert!(worst < 1e-7, "{deg}: {worst}");
        }
    }

    #[test]
    fn rigid_motions_do_not_change_the_angle() {
        // The gradient is orthogonal to translations and to rotations about any axis.
        let p = hinge(0.7);
        let g = gradient(&p);
        let t: DVec3 = g.iter().copied().sum();
        assert!(t.length() < 1e-12);
        let r: DVec3 = (0..4).map(|k| p[k].cross(g[k])).sum();
        assert!(r.length() < 1e-10, "{r}");
    }
}
