//! Forward design (the "previous method", geometry S3): the crease pattern is a zig-zag between
//! two rays given by N and radii; the 3D strip follows from `phi` step by step.

use super::error::GeometryError;
use super::frame::{Frame, Parity};
use super::step::{Step, StepRoots, candidates, circle_point, pick_branch};
use super::strip::Strip;
use crate::tolerance::Tolerances;
use glam::{DVec2, DVec3};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Input of a forward design, in internal units (mm, radians).
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardSpec {
    /// N >= 3, the order of rotational symmetry.
    pub order: usize,
    /// Angle of `P_0 P_1` from `+z`, in `(0, pi)`.
    pub phi: f64,
    /// `rho_1..rho_n` (index 0 of this vector is `rho_1`).
    pub radii: Vec<f64>,
    /// Branch labels `+1/-1` for steps `i = 2..=n` (index 0 is step 2); empty = all `+1`.
    pub branch: Vec<i8>,
    /// Free angles (radians, from `+z` towards `+h`) for degenerate steps, by vertex index.
    pub free_angles: BTreeMap<usize, f64>,
}

impl ForwardSpec {
    /// Check the S3.6 `invalid_input` conditions.
    pub fn validate(&self) -> Result<(), GeometryError> {
        let bad =
            |reason: String, index: Option<usize>| GeometryError::InvalidInput { reason, index };
        if self.order < 3 {
            return Err(bad(
                format!("order N = {} must be at least 3", self.order),
                None,
            ));
        }
        if !(self.phi.is_finite() && self.phi > 0.0 && self.phi < PI) {
            return Err(bad(
                format!(
                    "phi = {} deg must lie strictly between 0 and 180",
                    self.phi.to_degrees()
                ),
                None,
            ));
        }
        let n = self.radii.len();
        if n < 2 {
            return Err(bad(
                format!("need at least 2 radii (n >= 2), got {n}"),
                None,
            ));
        }
        for (k, &r) in self.radii.iter().enumerate() {
            let i = k + 1;
            if !r.is_finite() || r <= 0.0 {
                return Err(bad(
                    format!("rho_{i} = {r} must be a positive finite length"),
                    Some(i),
                ));
            }
            if i >= 3 && r <= self.radii[k - 2] {
                return Err(bad(
                    format!(
                        "rho_{i} = {r} must exceed rho_{} = {}",
                        i - 2,
                        self.radii[k - 2]
                    ),
                    Some(i),
                ));
            }
        }
        if !self.branch.is_empty() && self.branch.len() != n - 1 {
            return Err(bad(
                format!(
                    "branch has {} entries, expected n - 1 = {}",
                    self.branch.len(),
                    n - 1
                ),
                None,
            ));
        }
        if let Some(&b) = self.branch.iter().find(|&&b| b != 1 && b != -1) {
            return Err(bad(
                format!("branch entries must be +1 or -1, got {b}"),
                None,
            ));
        }
        for (&i, &a) in &self.free_angles {
            if !(2..=n).contains(&i) {
                return Err(bad(
                    format!("free angle for vertex {i}: steps are 2..={n}"),
                    Some(i),
                ));
            }
            if !(a.is_finite() && a.abs() <= std::f64::consts::TAU) {
                return Err(bad(
                    format!("free angle for vertex {i} is not in [-360, 360] deg"),
                    Some(i),
                ));
            }
        }
        Ok(())
    }

    /// The branch label of step `i` (default `+1`).
    pub fn branch_of(&self, i: usize) -> i8 {
        self.branch.get(i - 2).copied().unwrap_or(1)
    }
}

/// The ray crease pattern of S3.1: `p_0 = 0`, odd `p_i = rho_i b`, even `p_i = rho_i d`.
pub fn ray_cp(frame: &Frame, radii: &[f64]) -> Vec<DVec2> {
    std::iter::once(DVec2::ZERO)
        .chain(
            radii
                .iter()
                .enumerate()
                .map(|(k, &r)| frame.ray(Parity::of(k + 1)) * r),
        )
        .collect()
}

/// Build the strip of a forward design (S3).
pub fn forward(spec: &ForwardSpec, tol: &Tolerances) -> Result<Strip, GeometryError> {
    forward_traced(spec, tol).map(|(strip, _)| strip)
}

/// [`forward`], also returning the steps that were degenerate (coincident circles), where a
/// free angle placed the vertex. A free angle given for any other step is not used.
pub fn forward_traced(
    spec: &ForwardSpec,
    tol: &Tolerances,
) -> Result<(Strip, Vec<usize>), GeometryError> {
    spec.validate()?;
    let mut degenerate = Vec::new();
    let frame = Frame::new(spec.order);
    let cp = ray_cp(&frame, &spec.radii);
    let n = cp.len() - 1;
    let scale = spec.radii.iter().copied().fold(0.0, f64::max);
    let mut folded = Vec::with_capacity(n + 1);
    folded.push(DVec3::ZERO);
    folded.push(frame.plane_point(Parity::Odd, spec.phi.sin(), spec.phi.cos()) * spec.radii[0]);
    for i in 2..=n {
        let roots = candidates(&frame, &Step::of(i, &cp, &folded), scale, tol).map_err(|f| {
            GeometryError::ForwardNoSolution {
                vertex: i,
                reason: f.reason,
                value: f.value,
            }
        })?;
        let x = match roots {
            StepRoots::Points(c) => pick_branch(&frame, i, &folded, &c, spec.branch_of(i)),
            StepRoots::Circle { centre, radius } => match spec.free_angles.get(&i) {
                Some(&alpha) => {
                    degenerate.push(i);
                    circle_point(&frame, i, centre, radius, alpha)
                }
                None => return Err(GeometryError::UnderdeterminedStep { vertex: i }),
            },
        };
        check_not_behind_axis(&frame, i, x, scale, tol)?;
        folded.push(x);
    }
    Ok((Strip::new(frame, folded, cp), degenerate))
}

/// S3.5: a vertex `i >= 2` with `u_i <= merge_rel L` lies beyond the z axis.
pub fn check_not_behind_axis(
    frame: &Frame,
    i: usize,
    x: DVec3,
    scale: f64,
    tol: &Tolerances,
) -> Result<(), GeometryError> {
    let u = x.dot(frame.h(Parity::of(i)));
    if i >= 2 && u <= tol.merge_rel * scale {
        return Err(GeometryError::BehindAxis { vertex: i, u });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form of S3.3 for `P_2` (both roots), used to check the general step.
    fn p2_closed_form(frame: &Frame, phi: f64, rho2: f64) -> [DVec3; 2] {
        let theta = frame.theta();
        let alpha0 = (phi.sin() * theta.cos()).atan2(phi.cos());
        let rr = (phi.cos().powi(2) + phi.sin().powi(2) * theta.cos().powi(2)).sqrt();
        let spread = (theta.cos() / rr).clamp(-1.0, 1.0).acos();
        [alpha0 + spread, alpha0 - spread]
            .map(|psi| frame.plane_point(Parity::Even, psi.sin(), psi.cos()) * rho2)
    }
    use crate::geometry::angles::angle_sums;

    fn spec(order: usize, phi_deg: f64, radii: &[f64]) -> ForwardSpec {
        ForwardSpec {
            order,
            phi: phi_deg.to_radians(),
            radii: radii.to_vec(),
            branch: vec![],
            free_angles: BTreeMap::new(),
        }
    }

    #[test]
    fn p2_general_step_matches_closed_form() {
        use crate::geometry::step::{Step, StepRoots, candidates};
        let tol = Tolerances::default();
        for &(order, phi_deg) in &[
            (3usize, 30.0),
            (8, 125.0),
            (8, 60.0),
            (24, 100.0),
            (5, 170.0),
            (12, 10.0),
        ] {
            let frame = Frame::new(order);
            let phi = f64::to_radians(phi_deg);
            let (rho1, rho2) = (40.0, 36.0);
            let cp = ray_cp(&frame, &[rho1, rho2]);
            let p1 = frame.plane_point(Parity::Odd, phi.sin(), phi.cos()) * rho1;
            let ra = (cp[2] - cp[0]).length();
            let rb = (cp[2] - cp[1]).length();
            let StepRoots::Points(general) = candidates(
                &frame,
                &Step {
                    i: 2,
                    prev2: DVec3::ZERO,
                    prev1: p1,
                    r_prev2: ra,
                    r_prev1: rb,
                },
                rho1,
                &tol,
            )
            .unwrap() else {
                panic!("N={order} phi={phi_deg}: degenerate step");
            };
            assert_eq!(
                general.len(),
                2,
                "N={order} phi={phi_deg}: two roots expected"
            );
            let closed = p2_closed_form(&frame, phi, rho2);
            for g in &general {
                let best = closed
                    .iter()
                    .map(|c| (*g - *c).length())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    best < 1e-9,
                    "N={order} phi={phi_deg}: general root {g} not in closed form {closed:?}"
                );
            }
            assert!((general[0] - general[1]).length() > 1e-6);
        }
    }

    #[test]
    fn the_two_branches_of_p2_are_the_two_roots() {
        let tol = Tolerances::default();
        let mut a = spec(8, 125.0, &[40.0, 36.0]);
        a.branch = vec![1];
        let mut b = a.clone();
        b.branch = vec![-1];
        let pa = forward(&a, &tol).unwrap().folded[2];
        let pb = forward(&b, &tol).unwrap().folded[2];
        let closed = p2_closed_form(&Frame::new(8), a.phi, 36.0);
        assert!((pa - pb).length() > 1e-6);
        for x in [pa, pb] {
            assert!(closed.iter().any(|c| (x - *c).length() < 1e-9));
        }
    }

    #[test]
    fn p2_closed_form_is_a_double_root_when_flat() {
        let frame = Frame::new(8);
        let [r0, r1] = p2_closed_form(&frame, std::f64::consts::FRAC_PI_2, 36.0);
        assert!((r0 - r1).length() < 1e-6);
    }

    #[test]
    fn flat_design_stays_flat() {
        let tol = Tolerances::default();
        let s = spec(
            8,
            90.0,
            &[40.0, 50.0, 70.0, 85.0, 100.0, 120.0, 130.0, 150.0],
        );
        let strip = forward(&s, &tol).unwrap();
        for (i, (pp, cp)) in strip.folded.iter().zip(&strip.cp).enumerate() {
            assert!(pp.z.abs() < 1e-9, "P{i} z = {}", pp.z);
            assert!((DVec2::new(pp.x, pp.y) - *cp).length() < 1e-9, "P{i}");
        }
    }

    #[test]
    fn order_3_and_24_build_developable() {
        let tol = Tolerances::default();
        for order in [3usize, 24] {
            let s = spec(order, 120.0, &[40.0, 45.0, 60.0, 70.0, 80.0, 95.0]);
            let strip = forward(&s, &tol).unwrap();
            let sums = angle_sums(&strip.folded, order);
            for (j, s) in sums.iter().enumerate().take(strip.last() - 1) {
                assert!(
                    (s.to_degrees() - 360.0).abs() < 1e-7,
                    "N={order} S{j} = {}",
                    s.to_degrees()
                );
            }
        }
    }

    #[test]
    fn invalid_inputs_are_rejected() {
        let tol = Tolerances::default();
        assert!(matches!(
            forward(&spec(2, 90.0, &[1.0, 2.0]), &tol),
            Err(GeometryError::InvalidInput { .. })
        ));
        assert!(matches!(
            forward(&spec(8, 0.0, &[1.0, 2.0]), &tol),
            Err(GeometryError::InvalidInput { .. })
        ));
        assert!(matches!(
            forward(&spec(8, 180.0, &[1.0, 2.0]), &tol),
            Err(GeometryError::InvalidInput { .. })
        ));
        assert!(matches!(
            forward(&spec(8, 90.0, &[10.0, 12.0, 9.0]), &tol),
            Err(GeometryError::InvalidInput { index: Some(3), .. })
        ));
        assert!(matches!(
            forward(&spec(8, 90.0, &[-1.0, 2.0]), &tol),
            Err(GeometryError::InvalidInput { .. })
        ));
    }

    #[test]
    fn flat_centre_needs_a_free_angle() {
        let tol = Tolerances::default();
        let frame = Frame::new(8);
        let rho1 = 50.0;
        let rho2 = rho1 / frame.theta().cos();
        let s = spec(8, 90.0, &[rho1, rho2, 90.0, 110.0]);
        assert_eq!(
            forward(&s, &tol),
            Err(GeometryError::UnderdeterminedStep { vertex: 3 })
        );
        let mut s2 = s.clone();
        s2.free_angles.insert(3, 150f64.to_radians());
        let (strip, degenerate) = forward_traced(&s2, &tol).unwrap();
        assert_eq!(degenerate, vec![3]);
        // The centre (P0, P1, P2) is flat, P3 tilts down.
        for i in 0..3 {
            assert!(strip.folded[i].z.abs() < 1e-9);
        }
        assert!(strip.folded[3].z < -1.0);
    }
}
