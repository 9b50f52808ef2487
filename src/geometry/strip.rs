//! The half-wedge strip: 3D points `P_0..P_n` and CP points `p_0..p_n` (S2).

use super::frame::{Frame, Parity, ccw_triangle, cross2};
use glam::{DVec2, DVec3};

/// The half-wedge strip H of a design: `P_i` in 3D, `p_i` in the crease pattern.
///
/// Invariants (S2, S14.3): `P_0 = 0`, odd `P_i` lie in Pi1 and even `P_i` in Pi2; `p_0 = 0` and
/// `p_1` lies on the bisector B. Triangles are `T_i = (i-2, i-1, i)` for `i = 2..=n`.
#[derive(Debug, Clone, PartialEq)]
pub struct Strip {
    frame: Frame,
    /// 3D points `P_0..P_n` (mm).
    pub folded: Vec<DVec3>,
    /// Crease-pattern points `p_0..p_n` (mm).
    pub cp: Vec<DVec2>,
}

impl Strip {
    /// A strip from its frame and points (the same count, at least 3).
    pub fn new(frame: Frame, folded: Vec<DVec3>, cp: Vec<DVec2>) -> Strip {
        debug_assert_eq!(folded.len(), cp.len());
        debug_assert!(folded.len() >= 3);
        Strip { frame, folded, cp }
    }

    /// The frame of this strip.
    pub fn frame(&self) -> &Frame {
        &self.frame
    }

    /// `n`, the index of the last vertex.
    pub fn last(&self) -> usize {
        self.folded.len() - 1
    }

    /// The model scale `L = max(|p_i|, |P_i|)` of S1.
    pub fn scale(&self) -> f64 {
        self.folded
            .iter()
            .map(|p| p.length())
            .chain(self.cp.iter().map(|p| p.length()))
            .fold(0.0, f64::max)
    }

    /// The 3D points of `T_i` in CP-ccw order.
    pub fn triangle3(&self, i: usize) -> [DVec3; 3] {
        ccw_triangle(i).map(|j| self.folded[j])
    }

    /// The CP points of `T_i` in CP-ccw order.
    pub fn triangle2(&self, i: usize) -> [DVec2; 3] {
        ccw_triangle(i).map(|j| self.cp[j])
    }

    /// Twice the signed CP area of `T_i` in CP-ccw order (positive unless the triangle flipped).
    pub fn cp_signed_area2(&self, i: usize) -> f64 {
        let [a, b, c] = self.triangle2(i);
        cross2(b - a, c - a)
    }

    /// Radial coordinate `u_i = P_i . h` of `P_i` in its plane.
    pub fn radial(&self, i: usize) -> f64 {
        self.folded[i].dot(self.frame.h(Parity::of(i)))
    }
}

/// Area of the 3D triangle `(a, b, c)`.
pub fn area3(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}
