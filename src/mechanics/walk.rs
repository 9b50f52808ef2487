//! Walking a structure along its rest angles, increment by increment, each solved from the
//! last (an increment that does not settle is halved).

use super::contact::watched_pairs;
use super::energy::Load;
use super::order::FoldOrder;
use super::solve::{Supports, solve};
use super::structure::Structure;
use super::{MechanicsError, dihedral};
use glam::DVec3;

/// An increment that does not converge is halved at most this often.
const MAX_HALVINGS: u32 = 4;

/// What walks the structure along its rest angles.
pub(super) struct Walker<'a> {
    pub structure: &'a Structure,
    pub supports: Supports,
    pub scale: f64,
    pub contact_stiffness: f64,
    pub range: f64,
    pub order: FoldOrder,
}

/// A state on the way: percent, positions, hinge angles.
pub(super) type Walked = (f64, Vec<DVec3>, Vec<f64>);

impl Walker<'_> {
    /// From state `x` (hinge angles `near`) at `from` percent to `to` percent in `increments`
    /// equal steps, each halved while it does not settle. Returns every step's state, the
    /// first included, and the Newton steps taken.
    pub fn walk(
        &self,
        mut x: Vec<DVec3>,
        mut near: Vec<f64>,
        from: f64,
        to: f64,
        increments: usize,
    ) -> Result<(Vec<Walked>, usize), MechanicsError> {
        let structure = self.structure;
        let mut out = vec![(from, x.clone(), near.clone())];
        let mut percent = from;
        let mut steps = 0;
        for k in 1..=increments {
            let target = from + (to - from) * k as f64 / increments as f64;
            let mut halvings = 0;
            while (target - percent).abs() > 1e-12 {
                let next = percent + (target - percent) / f64::from(1u32 << halvings);
                let rest: Vec<f64> = structure
                    .hinges
                    .iter()
                    .map(|h| h.fold * self.order.fraction(h, next))
                    .collect();
                let contacts = watched_pairs(structure, &x, self.range);
                let load = Load {
                    rest: &rest,
                    near: &near,
                    contacts: &contacts,
                    contact_stiffness: self.contact_stiffness,
                    forces: &[],
                };
                let mut trial = x.clone();
                match solve(structure, &load, &self.supports, &mut trial, self.scale) {
                    Ok(solved) => {
                        steps += solved.steps;
                        x = trial;
                        for (h, hinge) in structure.hinges.iter().enumerate() {
                            near[h] =
                                dihedral::angle_near(&structure.hinge_points(hinge, &x), near[h]);
                        }
                        percent = next;
                        halvings = 0;
                    }
                    Err(e) if halvings >= MAX_HALVINGS => return Err(e),
                    Err(_) => halvings += 1,
                }
            }
            out.push((target, x.clone(), near.clone()));
        }
        Ok((out, steps))
    }
}
