//! The 3D and crease-pattern frames of geometry S2.
//!
//! * 3D: `z` is vertical, `P_0` is the origin. Odd points lie in the plane Pi1 (`x = 0`), even
//!   points (`i >= 2`) in Pi2, the vertical plane at `+theta` counter-clockwise seen from `+z`.
//! * CP: the same `x, y` as the 3D frame, so a flat state is its own crease pattern. Odd points
//!   lie on the bisector ray B along `b = (0, 1)`, even points on the boundary ray R along
//!   `d = (-sin theta, cos theta)`.
//!
//! Both frames carry unit normals that point *into* the half-wedge H (towards the other plane
//! or line), and the mirrors in those planes / lines.

use glam::{DVec2, DVec3};
use std::f64::consts::PI;

/// Which of the two symmetry planes (3D) or lines (CP) a vertex index belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Parity {
    /// Odd indices: plane Pi1 / bisector line B.
    Odd,
    /// Even indices: plane Pi2 / boundary line R.
    Even,
}

impl Parity {
    /// The parity of strip vertex `i` (`P_0` lies on both; it is reported as even).
    pub fn of(i: usize) -> Parity {
        if i % 2 == 1 {
            Parity::Odd
        } else {
            Parity::Even
        }
    }

    /// The CP line's name as region ids print it: `B` (odd) or `R` (even).
    pub fn line_name(self) -> &'static str {
        match self {
            Parity::Odd => "B",
            Parity::Even => "R",
        }
    }
}

/// The frames of an order-`N` design. `theta = pi / N` is the angle between Pi1 and Pi2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    order: usize,
    theta: f64,
}

impl Frame {
    /// A frame for rotational order `order` (`N >= 3`, checked by the caller).
    pub fn new(order: usize) -> Frame {
        debug_assert!(order >= 3, "order of symmetry must be at least 3");
        Frame {
            order,
            theta: PI / order as f64,
        }
    }

    /// N, the order of rotational symmetry.
    pub fn order(&self) -> usize {
        self.order
    }

    /// theta = pi / N (radians).
    pub fn theta(&self) -> f64 {
        self.theta
    }

    /// Horizontal unit vector of the symmetry plane of `parity` (the in-plane `u` direction).
    pub fn h(&self, parity: Parity) -> DVec3 {
        match parity {
            Parity::Odd => DVec3::new(0.0, 1.0, 0.0),
            Parity::Even => DVec3::new(-self.theta.sin(), self.theta.cos(), 0.0),
        }
    }

    /// Unit normal of the plane of `parity`, pointing into the half-wedge H.
    pub fn n(&self, parity: Parity) -> DVec3 {
        match parity {
            Parity::Odd => DVec3::new(-1.0, 0.0, 0.0),
            Parity::Even => DVec3::new(self.theta.cos(), self.theta.sin(), 0.0),
        }
    }

    /// The 3D point with in-plane coordinates `(u, v)` in the plane of `parity`.
    pub fn plane_point(&self, parity: Parity, u: f64, v: f64) -> DVec3 {
        self.h(parity) * u + DVec3::Z * v
    }

    /// Mirror in the 3D plane of `parity`: `X - 2 (X.n) n`.
    pub fn mirror3(&self, parity: Parity, x: DVec3) -> DVec3 {
        let n = self.n(parity);
        x - 2.0 * x.dot(n) * n
    }

    /// Unit direction of the CP ray of `parity` (`b` for odd, `d` for even).
    pub fn ray(&self, parity: Parity) -> DVec2 {
        match parity {
            Parity::Odd => DVec2::new(0.0, 1.0),
            Parity::Even => DVec2::new(-self.theta.sin(), self.theta.cos()),
        }
    }

    /// Unit normal of the CP line of `parity`, pointing into H (`m_B`, `m_R`).
    pub fn m(&self, parity: Parity) -> DVec2 {
        let n = self.n(parity);
        DVec2::new(n.x, n.y)
    }

    /// Mirror in the CP line of `parity`.
    pub fn mirror2(&self, parity: Parity, x: DVec2) -> DVec2 {
        let m = self.m(parity);
        x - 2.0 * x.dot(m) * m
    }

    /// Copy `(k, mirrored)` of the half-wedge: its rotation computed once, for many points.
    pub fn copy(&self, k: usize, mirrored: bool) -> WedgeCopy {
        WedgeCopy {
            frame: *self,
            mirrored,
            turn: {
                let (s, c) = (2.0 * k as f64 * self.theta).sin_cos();
                DVec2::new(c, s)
            },
        }
    }

    /// Copy `(k, mirrored)` of the half-wedge in the CP: `Rot(2 k theta) o M_B^m`.
    pub fn copy2(&self, k: usize, mirrored: bool, x: DVec2) -> DVec2 {
        self.copy(k, mirrored).map2(x)
    }

    /// Copy `(k, mirrored)` of the half-wedge in 3D: `Rz(2 k theta) o M_odd^m`.
    pub fn copy3(&self, k: usize, mirrored: bool, x: DVec3) -> DVec3 {
        self.copy(k, mirrored).map3(x)
    }
}

/// One copy `(k, mirrored)` of the half-wedge (S9), as [`Frame::copy`] makes it: its points are
/// [`rotate_z`]'s to the bit (the fins' copies turn by it), without a `sin_cos` each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WedgeCopy {
    frame: Frame,
    mirrored: bool,
    /// `(cos, sin)` of the rotation `2 k theta`.
    turn: DVec2,
}

impl WedgeCopy {
    /// The CP point: `Rot(2 k theta) o M_B^m`.
    pub fn map2(&self, x: DVec2) -> DVec2 {
        let x = if self.mirrored {
            self.frame.mirror2(Parity::Odd, x)
        } else {
            x
        };
        self.turn.rotate(x)
    }

    /// The 3D point: `Rz(2 k theta) o M_odd^m`.
    pub fn map3(&self, x: DVec3) -> DVec3 {
        let x = if self.mirrored {
            self.frame.mirror3(Parity::Odd, x)
        } else {
            x
        };
        let (c, s) = (self.turn.x, self.turn.y);
        DVec3::new(c * x.x - s * x.y, s * x.x + c * x.y, x.z)
    }
}

/// Rotation about the z axis by `angle` radians.
pub fn rotate_z(x: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    DVec3::new(c * x.x - s * x.y, s * x.x + c * x.y, x.z)
}

/// 2D cross product (z component of the 3D cross product).
pub fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The vertex order of strip triangle `T_i = (i-2, i-1, i)` that is counter-clockwise in the
/// CP seen from the front (S2): even `i`: `(i-2, i-1, i)`, odd `i`: `(i-2, i, i-1)`.
pub fn ccw_triangle(i: usize) -> [usize; 3] {
    debug_assert!(i >= 2);
    if i.is_multiple_of(2) {
        [i - 2, i - 1, i]
    } else {
        [i - 2, i, i - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame() -> Frame {
        Frame::new(8)
    }

    /// A copy's points are, to the bit, the mirror then `rotate_z` by `2 k theta` (as the fins'
    /// copies are made), and in the CP the same turn of the CP mirror.
    #[test]
    fn a_wedge_copy_is_the_turn_of_its_mirror_to_the_bit() {
        let f = Frame::new(48);
        let points = [DVec3::new(0.3, 188.7, -13.1), DVec3::new(-12.0, 7.25, 61.4)];
        for k in [0, 1, 7, 24, 47] {
            for mirrored in [false, true] {
                let copy = f.copy(k, mirrored);
                let angle = 2.0 * k as f64 * f.theta();
                for x in points {
                    let m = if mirrored {
                        f.mirror3(Parity::Odd, x)
                    } else {
                        x
                    };
                    assert_eq!(copy.map3(x), rotate_z(m, angle));
                    let p = DVec2::new(x.x, x.y);
                    let m = if mirrored {
                        f.mirror2(Parity::Odd, p)
                    } else {
                        p
                    };
                    let turned = rotate_z(m.extend(0.0), angle);
                    assert_eq!(copy.map2(p), DVec2::new(turned.x, turned.y));
                }
            }
        }
    }

    #[test]
    fn normals_point_into_the_half_wedge() {
        let f = frame();
        let inside = f.plane_point(Parity::Odd, 1.0, 0.0) + f.plane_point(Parity::Even, 1.0, 0.0);
        assert!(inside.dot(f.n(Parity::Odd)) > 0.0);
        assert!(inside.dot(f.n(Parity::Even)) > 0.0);
        for p in [Parity::Odd, Parity::Even] {
            assert!(f.h(p).dot(f.n(p)).abs() < 1e-15);
        }
    }

    #[test]
    fn rotation_by_two_theta_after_mirror_b_is_mirror_r() {
        // Rot(2 theta) o M_B = M_R, in the CP and in 3D (S2).
        let f = frame();
        let x = DVec2::new(0.3, 1.7);
        let lhs = f.copy2(1, true, x);
        let rhs = f.mirror2(Parity::Even, x);
        assert!((lhs - rhs).length() < 1e-14);
        let x3 = DVec3::new(0.3, 1.7, -0.4);
        let lhs3 = f.copy3(1, true, x3);
        let rhs3 = f.mirror3(Parity::Even, x3);
        assert!((lhs3 - rhs3).length() < 1e-14);
    }

    #[test]
    fn ccw_order_is_counter_clockwise_for_the_ray_layout() {
        let f = frame();
        let p = |i: usize| f.ray(Parity::of(i)) * (10.0 + 3.0 * i as f64);
        let p0 = DVec2::ZERO;
        for i in 2..8 {
            let [a, b, c] = ccw_triangle(i);
            let pt = |j: usize| if j == 0 { p0 } else { p(j) };
            assert!(cross2(pt(b) - pt(a), pt(c) - pt(a)) > 0.0, "T{i}");
        }
    }
}
