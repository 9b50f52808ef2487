//! The in-plane circle/circle step that places `P_i` (geometry S3.3), shared by forward design
//! (S3) and by propagate edits (S4.2).

use super::circle::{CircleMeet, intersect};
use super::error::NoRootReason;
use super::fold::fold_angle;
use super::frame::{Frame, Parity};
use crate::tolerance::Tolerances;
use glam::{DVec2, DVec3};

/// Where `P_i` may go, given `P_{i-2}`, `P_{i-1}` and the two CP distances.
#[derive(Debug, Clone, PartialEq)]
pub enum StepRoots {
    /// One or two isolated candidates.
    Points(Vec<DVec3>),
    /// The circles coincide: every point of this circle in the plane of `P_i` works.
    /// `centre` is `P_{i-2}`.
    Circle {
        /// Centre (3D), `P_{i-2}`.
        centre: DVec3,
        /// Radius, the CP distance `|p_i - p_{i-2}|`.
        radius: f64,
    },
}

/// A step without a solution: the reason and the number that shows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepFailure {
    /// Which condition failed.
    pub reason: NoRootReason,
    /// `r_b^2`, the discriminant `y^2` or the radius offset.
    pub value: f64,
}

/// One step of S3.3: place `P_i` at CP distance `r_prev2` from `prev2 = P_{i-2}` and `r_prev1`
/// from `prev1 = P_{i-1}`, in the plane of parity `i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The vertex `i` to place.
    pub i: usize,
    /// `P_{i-2}` (in the same plane).
    pub prev2: DVec3,
    /// `P_{i-1}` (in the other plane).
    pub prev1: DVec3,
    /// `|p_i - p_{i-2}|`.
    pub r_prev2: f64,
    /// `|p_i - p_{i-1}|`.
    pub r_prev1: f64,
}

impl Step {
    /// The step that places `P_i` after `folded[..i]`, its distances from the crease pattern
    /// `cp` (the strip keeps its CP while its 3D points are found again).
    pub fn of(i: usize, cp: &[DVec2], folded: &[DVec3]) -> Step {
        Step {
            i,
            prev2: folded[i - 2],
            prev1: folded[i - 1],
            r_prev2: (cp[i] - cp[i - 2]).length(),
            r_prev1: (cp[i] - cp[i - 1]).length(),
        }
    }
}

/// Candidates for `P_i` (S3.3); `scale` is `L`.
pub fn candidates(
    frame: &Frame,
    step: &Step,
    scale: f64,
    tol: &Tolerances,
) -> Result<StepRoots, StepFailure> {
    let Step {
        i,
        prev2,
        prev1,
        r_prev2: ra,
        r_prev1: rb3,
    } = *step;
    let parity = Parity::of(i);
    let h = frame.h(parity);
    let n = frame.n(parity);
    let a = DVec2::new(prev2.dot(h), prev2.z);
    let q = DVec2::new(prev1.dot(h), prev1.z);
    let w = prev1.dot(n).abs();
    let mut rb2 = rb3 * rb3 - w * w;
    if rb2 < -tol.root_rel * rb3 * rb3 {
        return Err(StepFailure {
            reason: NoRootReason::SphereMissesPlane,
            value: rb2,
        });
    }
    rb2 = rb2.max(0.0);
    let rb = rb2.sqrt();
    let to3 = |c: DVec2| frame.plane_point(parity, c.x, c.y);
    match intersect(a, ra, q, rb, tol.merge_rel * scale, tol.root_rel) {
        CircleMeet::Two(x, y) => Ok(StepRoots::Points(vec![to3(x), to3(y)])),
        CircleMeet::One(x) => Ok(StepRoots::Points(vec![to3(x)])),
        CircleMeet::Coincident => Ok(StepRoots::Circle {
            centre: prev2,
            radius: ra,
        }),
        CircleMeet::Disjoint { disc } => Err(StepFailure {
            reason: NoRootReason::CirclesDisjoint,
            value: disc,
        }),
        CircleMeet::Concentric { offset } => Err(StepFailure {
            reason: NoRootReason::ConcentricCircles,
            value: offset,
        }),
    }
}

/// The hinge fold of S3.4: the signed fold angle of crease `P_{i-2} P_{i-1}` between
/// F1 = `T_{i-1}` and F2 = `T_i` with `P_i = x` (both CP-ccw); for `i = 2`, F1 is the mirror of
/// `T_2`, `(P_0, M_odd(x), P_1)`. `pts` holds `P_0..P_{i-1}`.
pub fn hinge_fold(frame: &Frame, i: usize, pts: &[DVec3], x: DVec3) -> f64 {
    debug_assert!(i >= 2 && pts.len() >= i);
    if i == 2 {
        // F1 = (P0, M(x), P1) contains P1 -> P0; F2 = T2 = (P0, P1, x) contains P0 -> P1.
        return fold_angle(pts[1], pts[0], frame.mirror3(Parity::Odd, x), x);
    }
    if i.is_multiple_of(2) {
        // T_{i-1} (odd) = (i-3, i-1, i-2) contains i-1 -> i-2.
        fold_angle(pts[i - 1], pts[i - 2], pts[i - 3], x)
    } else {
        // T_{i-1} (even) = (i-3, i-2, i-1) contains i-2 -> i-1.
        fold_angle(pts[i - 2], pts[i - 1], pts[i - 3], x)
    }
}

/// Branch choice among candidates by the hinge-fold rule: `+1` takes the larger hinge fold,
/// `-1` the smaller (S3.4). `pts` holds `P_0..P_{i-1}`.
pub fn pick_branch(frame: &Frame, i: usize, pts: &[DVec3], cands: &[DVec3], branch: i8) -> DVec3 {
    if cands.len() == 1 {
        return cands[0];
    }
    let f0 = hinge_fold(frame, i, pts, cands[0]);
    let f1 = hinge_fold(frame, i, pts, cands[1]);
    let first_is_larger = f0 >= f1;
    if (branch >= 0) == first_is_larger {
        cands[0]
    } else {
        cands[1]
    }
}

/// The point of the degenerate circle (S3.3) at angle `alpha` from `+z` towards `+h`.
pub fn circle_point(frame: &Frame, i: usize, centre: DVec3, radius: f64, alpha: f64) -> DVec3 {
    centre + frame.plane_point(Parity::of(i), alpha.sin(), alpha.cos()) * radius
}

/// The point of the degenerate circle closest to `target` (used when propagating edits).
pub fn circle_point_closest(
    frame: &Frame,
    i: usize,
    centre: DVec3,
    radius: f64,
    target: DVec3,
) -> DVec3 {
    let h = frame.h(Parity::of(i));
    let du = (target - centre).dot(h);
    let dv = target.z - centre.z;
    let alpha = if du == 0.0 && dv == 0.0 {
        0.0
    } else {
        du.atan2(dv)
    };
    circle_point(frame, i, centre, radius, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::error::NoRootReason;

    fn frame() -> Frame {
        Frame::new(8)
    }

    #[test]
    fn a_sphere_that_misses_the_plane_is_reported() {
        // P_{i-1} = (0, 100, 0) is 100 sin(22.5 deg) = 38.3 mm from Pi2; a 10 mm edge cannot reach.
        let step = Step {
            i: 2,
            prev2: DVec3::ZERO,
            prev1: DVec3::new(0.0, 100.0, 0.0),
            r_prev2: 50.0,
            r_prev1: 10.0,
        };
        let e = candidates(&frame(), &step, 100.0, &Tolerances::default()).unwrap_err();
        assert_eq!(e.reason, NoRootReason::SphereMissesPlane);
        assert!(e.value < 0.0);
    }

    #[test]
    fn disjoint_circles_are_reported() {
        let step = Step {
            i: 2,
            prev2: DVec3::ZERO,
            prev1: DVec3::new(0.0, 100.0, 0.0),
            r_prev2: 5.0,
            r_prev1: 40.0,
        };
        let e = candidates(&frame(), &step, 100.0, &Tolerances::default()).unwrap_err();
        assert_eq!(e.reason, NoRootReason::CirclesDisjoint);
    }

    #[test]
    fn candidates_satisfy_both_distances() {
        let f = frame();
        let prev2 = f.plane_point(Parity::Even, 30.0, -5.0);
        let prev1 = f.plane_point(Parity::Odd, 45.0, -12.0);
        let step = Step {
            i: 4,
            prev2,
            prev1,
            r_prev2: 25.0,
            r_prev1: 30.0,
        };
        let StepRoots::Points(c) = candidates(&f, &step, 100.0, &Tolerances::default()).unwrap()
        else {
            panic!("degenerate");
        };
        assert_eq!(c.len(), 2);
        for x in c {
            assert!(((x - prev2).length() - 25.0).abs() < 1e-9);
            assert!(((x - prev1).length() - 30.0).abs() < 1e-9);
            assert!(x.dot(f.n(Parity::Even)).abs() < 1e-12);
        }
    }
}
