//! Newton's method on the structure's energy: each step solves `H dx = -g` with a sparse
//! Cholesky factorisation (faer), shifting the diagonal while `H` is not positive definite,
//! and backtracks along `dx` until the energy drops (Armijo).

use super::MechanicsError;
use super::energy::{Load, energy, evaluate};
use super::structure::Structure;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use glam::DVec3;

/// Newton steps allowed for one solve.
const MAX_STEPS: usize = 50;
/// Converged when the largest free force is below this, N.
const FORCE_TOL_N: f64 = 1e-9;
/// ... or the step moves no vertex further than this fraction of the sheet's size.
const STEP_TOL_REL: f64 = 1e-11;

/// What a solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solved {
    /// Newton steps taken.
    pub steps: usize,
    /// The largest free force left, N.
    pub force_n: f64,
}

/// Which coordinates the solver may move (the others stay where they are: supports).
#[derive(Debug, Clone, PartialEq)]
pub struct Supports {
    /// `free[3 v + axis]`.
    pub free: Vec<bool>,
}

impl Supports {
    /// The six coordinates that hold a structure without stopping any deformation: all of
    /// vertex `a`, `b` across `a b` and out of the plane, `c` out of the plane, for a face
    /// `a b c` lying in the `z = 0` plane with `a b` along `x` (the caller places it so).
    pub fn statically_determinate(count: usize, [a, b, c]: [usize; 3]) -> Supports {
        let mut free = vec![true; 3 * count];
        for k in [3 * a, 3 * a + 1, 3 * a + 2, 3 * b + 1, 3 * b + 2, 3 * c + 2] {
            free[k] = false;
        }
        Supports { free }
    }
}

/// Moves `x` to the equilibrium of `structure` under `load` nearest to it.
pub fn solve(
    structure: &Structure,
    load: &Load,
    supports: &Supports,
    x: &mut [DVec3],
    scale: f64,
) -> Result<Solved, MechanicsError> {
    let n = 3 * x.len();
    // The free coordinates, numbered in order.
    let mut index = vec![usize::MAX; n];
    let mut free = 0;
    for (slot, _) in index.iter_mut().zip(&supports.free).filter(|(_, f)| **f) {
        *slot = free;
        free += 1;
    }
    let mut symbolic: Option<SymbolicLlt<usize>> = None;
    for step in 0..MAX_STEPS {
        let eval = evaluate(structure, load, x, true);
        let force = (0..n)
            .filter(|&k| supports.free[k])
            .map(|k| eval.gradient[k].abs())
            .fold(0.0, f64::max);
        if !force.is_finite() {
            return Err(MechanicsError::Diverged { step });
        }
        if force < FORCE_TOL_N {
            return Ok(Solved {
                steps: step,
                force_n: force,
            });
        }
        let mut triplets: Vec<Triplet<usize, usize, f64>> = eval
            .hessian
            .iter()
            .filter(|(r, c, _)| supports.free[*r] && supports.free[*c])
            .map(|&(r, c, v)| Triplet::new(index[r], index[c], v))
            .collect();
        let diagonal_max = triplets
            .iter()
            .filter(|t| t.row == t.col)
            .map(|t| t.val.abs())
            .fold(0.0, f64::max);
        let base = triplets.len();
        triplets.extend((0..free).map(|k| Triplet::new(k, k, 0.0)));
        let mut rhs = faer::Mat::<f64>::zeros(free, 1);
        for k in 0..n {
            if supports.free[k] {
                rhs[(index[k], 0)] = -eval.gradient[k];
            }
        }
        // Shift the diagonal until the matrix is positive definite (a descent direction).
        let mut shift = 0.0;
        let dx = loop {
            for t in &mut triplets[base..] {
                t.val = shift;
            }
            let matrix = SparseColMat::<usize, f64>::try_new_from_triplets(free, free, &triplets)
                .map_err(|_| MechanicsError::Singular { step })?;
            let sym = match &symbolic {
                Some(s) => s.clone(),
                None => {
                    let s = SymbolicLlt::try_new(matrix.symbolic(), faer::Side::Lower)
                        .map_err(|_| MechanicsError::Singular { step })?;
                    symbolic = Some(s.clone());
                    s
                }
            };
            match Llt::try_new_with_symbolic(sym, matrix.as_ref(), faer::Side::Lower) {
                Ok(llt) => break llt.solve(&rhs),
                Err(_) => {
                    shift = if shift == 0.0 {
                        1e-9 * diagonal_max.max(1e-12)
                    } else {
                        shift * 10.0
                    };
                    if shift > 1e6 * diagonal_max.max(1e-12) {
                        return Err(MechanicsError::Singular { step });
                    }
                }
            }
        };
        let step_of = |x0: &[DVec3], alpha: f64| -> Vec<DVec3> {
            let mut y = x0.to_vec();
            for (v, p) in y.iter_mut().enumerate() {
                for axis in 0..3 {
                    let k = 3 * v + axis;
                    if supports.free[k] {
                        p[axis] += alpha * dx[(index[k], 0)];
                    }
                }
            }
            y
        };
        let slope: f64 = (0..n)
            .filter(|&k| supports.free[k])
            .map(|k| eval.gradient[k] * dx[(index[k], 0)])
            .sum();
        let longest = (0..free).map(|i| dx[(i, 0)].abs()).fold(0.0, f64::max);
        let mut alpha = 1.0;
        let moved = loop {
            let y = step_of(x, alpha);
            let e = energy(structure, load, &y);
            // Rounding blurs energies near a minimum: a change within it counts as no rise.
            let blur = 1e-13 * eval.energy.abs();
            if e <= eval.energy + 1e-4 * alpha * slope + blur {
                break y;
            }
            alpha *= 0.5;
            if alpha < 1e-10 {
                return Err(MechanicsError::Stalled {
                    step,
                    force_n: force,
                });
            }
        };
        x.copy_from_slice(&moved);
        if alpha == 1.0 && longest < STEP_TOL_REL * scale {
            return Ok(Solved {
                steps: step + 1,
                force_n: force,
            });
        }
    }
    Err(MechanicsError::NotConverged { steps: MAX_STEPS })
}
