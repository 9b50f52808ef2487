//! Following a structure's equilibrium path under a growing load `lambda F`, through limit
//! points: the modified generalized displacement control method (MGDCM) of Leon, Paulino,
//! Pereira, Menezes and Lages (2011), after Yang and Shieh (1990), the scheme MERLIN2 uses.
//!
//! Each iteration solves `K [du_p, du_r] = [F, lambda F - f_int]`. The first iteration of an
//! increment takes `d lambda = s b sqrt(GSP)`, `GSP = |du_p^(1,1)|^2 / |du_p|^2` (so every
//! increment moves about as far), its sign `s` turning where `du_p` turns against the last
//! increment's (a limit point); later iterations keep `du_p^1 . du = 0`.

use super::MechanicsError;
use super::contact::ContactPair;
use super::energy::{Load, evaluate};
use super::solve::Supports;
use super::structure::Structure;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use glam::DVec3;

/// Iterations allowed in one increment before it is retried shorter.
const MAX_ITERATIONS: usize = 30;
/// Halvings of an increment's length before the path is given up.
const MAX_HALVINGS: usize = 10;
/// An iteration has converged when no free coordinate moves further than this fraction of
/// the structure's size.
const STEP_TOL_REL: f64 = 1e-11;
/// An increment that converges in this many iterations lets the next one be longer.
const EASY_ITERATIONS: usize = 4;
/// Refinements of the limit point by default (each with increments an eighth as long).
pub const LIMIT_REFINEMENTS: usize = 3;

/// What is followed: a structure on its supports, a reference load `F` (3 entries a vertex).
#[derive(Debug, Clone, Copy)]
pub struct Problem<'a> {
    /// The structure.
    pub structure: &'a Structure,
    /// Each hinge's rest angle, radians.
    pub rest: &'a [f64],
    /// Watched vertex-face contacts.
    pub contacts: &'a [ContactPair],
    /// Their penalty stiffness, N/mm.
    pub contact_stiffness: f64,
    /// The fixed coordinates.
    pub supports: &'a Supports,
    /// The reference load, N.
    pub reference: &'a [f64],
    /// The structure's size (for tolerances), mm.
    pub scale: f64,
}

/// How the path is stepped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepping {
    /// The first increment's load factor (MERLIN2's `InitialLoadFactor`).
    pub first: f64,
    /// The most increments.
    pub max_increments: usize,
    /// Stop at this load factor (found exactly, by load control from the increment past it).
    pub target: f64,
    /// Increments still taken past a limit point (the curve's fall).
    pub past_limit: usize,
    /// The largest change of the load factor in one increment (an increment that changes it
    /// more is retried shorter, so the curve has points where the part stiffens fast).
    pub max_step: f64,
    /// Refinements of a limit point, each with increments an eighth as long (0: the highest
    /// point of the path as followed).
    pub limit_refinements: usize,
}

/// A point of the path: a load factor and the structure's state in equilibrium with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// The load factor.
    pub lambda: f64,
    /// Every vertex, mm.
    pub x: Vec<DVec3>,
    /// An angle near each hinge's (how many half turns it has gone through).
    pub near: Vec<f64>,
    /// The first iteration's `du_p` of the increment that reached it (free coordinates).
    tangent: Vec<f64>,
}

impl Equilibrium {
    /// The unloaded structure at `x`.
    pub fn start(x: Vec<DVec3>, near: Vec<f64>) -> Equilibrium {
        Equilibrium {
            lambda: 0.0,
            x,
            near,
            tangent: Vec::new(),
        }
    }
}

/// The path followed.
#[derive(Debug, Clone, PartialEq)]
pub struct Followed {
    /// The points, from the start.
    pub points: Vec<Equilibrium>,
    /// The highest point before the load falls (a limit point), refined; `None` when the
    /// target is reached first.
    pub limit: Option<Equilibrium>,
    /// The equilibrium at the target load factor, when it is reached before a limit point.
    pub at_target: Option<Equilibrium>,
    /// Linear solves over the path.
    pub iterations: usize,
}

/// The tangent stiffness of the free coordinates, factored (sparse LU: past a limit point
/// `K` is not positive definite).
struct System {
    index: Vec<usize>,
    free: usize,
    symbolic: Option<SymbolicLu<usize>>,
}

impl System {
    fn new(supports: &Supports) -> System {
        let mut index = vec![usize::MAX; supports.free.len()];
        let mut free = 0;
        for (slot, _) in index.iter_mut().zip(&supports.free).filter(|(_, f)| **f) {
            *slot = free;
            free += 1;
        }
        System {
            index,
            free,
            symbolic: None,
        }
    }

    /// The internal force at `x` (free coordinates) and the solutions of `K y = b` for each
    /// right-hand side `rhs(f_int)`.
    fn solve(
        &mut self,
        problem: &Problem,
        x: &[DVec3],
        near: &[f64],
        rhs: &dyn Fn(&[f64]) -> Vec<Vec<f64>>,
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), MechanicsError> {
        let load = Load {
            rest: problem.rest,
            near,
            contacts: problem.contacts,
            contact_stiffness: problem.contact_stiffness,
            forces: &[],
        };
        let eval = evaluate(problem.structure, &load, x, true);
        let internal = self.restrict(&eval.gradient);
        let columns = rhs(&internal);
        let mut triplets = Vec::with_capacity(2 * eval.hessian.len());
        for &(r, c, v) in &eval.hessian {
            let (i, j) = (self.index[r], self.index[c]);
            if i == usize::MAX || j == usize::MAX {
                continue;
            }
            triplets.push(Triplet::new(i, j, v));
            if i != j {
                triplets.push(Triplet::new(j, i, v));
            }
        }
        let singular = MechanicsError::Singular { step: 0 };
        let matrix =
            SparseColMat::<usize, f64>::try_new_from_triplets(self.free, self.free, &triplets)
                .map_err(|_| singular.clone())?;
        let symbolic = match &self.symbolic {
            Some(s) => s.clone(),
            None => {
                let s = SymbolicLu::try_new(matrix.symbolic()).map_err(|_| singular.clone())?;
                self.symbolic = Some(s.clone());
                s
            }
        };
        let lu =
            Lu::try_new_with_symbolic(symbolic, matrix.as_ref()).map_err(|_| singular.clone())?;
        let mut b = faer::Mat::<f64>::zeros(self.free, columns.len());
        for (j, col) in columns.iter().enumerate() {
            for (i, v) in col.iter().enumerate() {
                b[(i, j)] = *v;
            }
        }
        let y = lu.solve(&b);
        let out: Vec<Vec<f64>> = (0..columns.len())
            .map(|j| (0..self.free).map(|i| y[(i, j)]).collect())
            .collect();
        if out.iter().flatten().any(|v| !v.is_finite()) {
            return Err(singular);
        }
        Ok((internal, out))
    }

    fn restrict(&self, full: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.free];
        for (k, &i) in self.index.iter().enumerate() {
            if i != usize::MAX {
                out[i] = full[k];
            }
        }
        out
    }

    fn moved(&self, x: &[DVec3], du: &[f64]) -> Vec<DVec3> {
        let mut y = x.to_vec();
        for (k, &i) in self.index.iter().enumerate() {
            if i != usize::MAX {
                y[k / 3][k % 3] += du[i];
            }
        }
        y
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn largest(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Each hinge's angle in `x`, counted on from `near`.
fn angles_near(structure: &Structure, x: &[DVec3], near: &[f64]) -> Vec<f64> {
    structure
        .hinges
        .iter()
        .zip(near)
        .map(|(h, &n)| super::dihedral::angle_near(&structure.hinge_points(h, x), n))
        .collect()
}

/// The displacement `K0^-1 F` of the structure at `x` under the reference load (the linear
/// response), every coordinate (0 at the supports).
pub fn linear_response(
    problem: &Problem,
    x: &[DVec3],
    near: &[f64],
) -> Result<Vec<DVec3>, MechanicsError> {
    let mut system = System::new(problem.supports);
    let f = system.restrict(problem.reference);
    let (_, y) = system.solve(problem, x, near, &|_| vec![f.clone()])?;
    let moved = system.moved(x, &y[0]);
    Ok(moved.iter().zip(x).map(|(a, b)| *a - *b).collect())
}

/// The MGDCM's memory across increments.
#[derive(Debug, Clone)]
struct Control {
    /// `|du_p|^2` of the path's first iteration.
    first_norm: f64,
    /// The sign of the load step.
    sign: f64,
}

/// One increment from `from`, of length factor `b`.
fn increment(
    system: &mut System,
    problem: &Problem,
    from: &Equilibrium,
    control: &mut Option<Control>,
    b: f64,
) -> Result<(Equilibrium, usize), MechanicsError> {
    let f = system.restrict(problem.reference);
    let mut x = from.x.clone();
    let mut lambda = from.lambda;
    let mut tangent = Vec::new();
    let mut ctl = control.clone();
    for iter in 0..MAX_ITERATIONS {
        let lam = lambda;
        let (_, y) = system.solve(problem, &x, &from.near, &|internal| {
            let r = f
                .iter()
                .zip(internal)
                .map(|(fi, gi)| lam * fi - gi)
                .collect();
            vec![f.clone(), r]
        })?;
        let (dup, dur) = (&y[0], &y[1]);
        let (dl, du): (f64, Vec<f64>) = if iter == 0 {
            let dl = match &mut ctl {
                None => {
                    ctl = Some(Control {
                        first_norm: dot(dup, dup),
                        sign: 1.0,
                    });
                    b
                }
                Some(c) => {
                    if !from.tangent.is_empty() {
                        c.sign *= dot(&from.tangent, dup).signum();
                    }
                    c.sign * b * (c.first_norm / dot(dup, dup)).sqrt()
                }
            };
            tangent = dup.clone();
            (dl, dup.iter().map(|v| dl * v).collect())
        } else {
            let dl = -dot(&tangent, dur) / dot(&tangent, dup);
            (dl, dup.iter().zip(dur).map(|(p, r)| dl * p + r).collect())
        };
        if !dl.is_finite() || du.iter().any(|v| !v.is_finite()) {
            return Err(MechanicsError::Diverged { step: iter });
        }
        x = system.moved(&x, &du);
        lambda += dl;
        if iter > 0 && largest(&du) <= STEP_TOL_REL * problem.scale {
            *control = ctl;
            let near = angles_near(problem.structure, &x, &from.near);
            return Ok((
                Equilibrium {
                    lambda,
                    x,
                    near,
                    tangent,
                },
                iter + 1,
            ));
        }
    }
    Err(MechanicsError::NotConverged {
        steps: MAX_ITERATIONS,
    })
}

/// Newton's method at a fixed load factor from `guess`.
fn at_load(
    system: &mut System,
    problem: &Problem,
    lambda: f64,
    guess: Vec<DVec3>,
    near: &[f64],
) -> Result<(Equilibrium, usize), MechanicsError> {
    let f = system.restrict(problem.reference);
    let mut x = guess;
    for iter in 0..MAX_ITERATIONS {
        let (_, y) = system.solve(problem, &x, near, &|internal| {
            vec![
                f.iter()
                    .zip(internal)
                    .map(|(fi, gi)| lambda * fi - gi)
                    .collect(),
            ]
        })?;
        x = system.moved(&x, &y[0]);
        if largest(&y[0]) <= STEP_TOL_REL * problem.scale {
            let near = angles_near(problem.structure, &x, near);
            return Ok((
                Equilibrium {
                    lambda,
                    x,
                    near,
                    tangent: Vec::new(),
                },
                iter + 1,
            ));
        }
    }
    Err(MechanicsError::NotConverged {
        steps: MAX_ITERATIONS,
    })
}

/// Newton at a fixed load may cycle where a contact switches on and off between its iterations;
/// then the point within this part of the target is found on the path instead.
const TARGET_REL: f64 = 1e-6;
/// The most shortenings of the increment that passed the target.
const TARGET_BISECTIONS: usize = 48;

/// The point of the path within [`TARGET_REL`] of the load factor `target`: the increment from
/// `from` (of length `passed`, which went past it) shortened by bisection.
fn near_target(
    system: &mut System,
    problem: &Problem,
    from: &Equilibrium,
    control: &Option<Control>,
    passed: f64,
    target: f64,
) -> Result<(Equilibrium, usize), MechanicsError> {
    let (mut lo, mut hi) = (0.0, passed);
    let mut iterations = 0;
    for _ in 0..TARGET_BISECTIONS {
        let b = 0.5 * (lo + hi);
        let mut trial = control.clone();
        let (eq, its) = increment(system, problem, from, &mut trial, b)?;
        iterations += its;
        if (eq.lambda - target).abs() <= TARGET_REL * target.abs() {
            return Ok((eq, iterations));
        }
        if eq.lambda < target {
            lo = b;
        } else {
            hi = b;
        }
    }
    Err(MechanicsError::NotConverged {
        steps: TARGET_BISECTIONS,
    })
}

/// One increment, retried shorter (halving `b`) while it fails or changes the load factor by
/// more than `max_step`; an easy one lets the next be longer, up to `longest`. Also returns the
/// length it took.
fn increment_or_shorter(
    system: &mut System,
    problem: &Problem,
    from: &Equilibrium,
    control: &mut Option<Control>,
    b: &mut f64,
    (max_step, longest): (f64, f64),
) -> Result<(Equilibrium, usize, f64), MechanicsError> {
    let mut last = None;
    let mut tried = 0;
    for _ in 0..=MAX_HALVINGS {
        let mut trial = control.clone();
        match increment(system, problem, from, &mut trial, *b) {
            Ok((eq, its)) if (eq.lambda - from.lambda).abs() <= max_step => {
                *control = trial;
                let used = *b;
                if its <= EASY_ITERATIONS && (eq.lambda - from.lambda).abs() < 0.5 * max_step {
                    *b = (*b * 1.5).min(longest);
                }
                return Ok((eq, its + tried, used));
            }
            Ok((_, its)) => {
                tried += its;
                last = Some(MechanicsError::NotConverged { steps: its });
                *b *= 0.5;
            }
            Err(e) => {
                last = Some(e);
                *b *= 0.5;
            }
        }
    }
    Err(last.expect("an attempt was made"))
}

/// Follows the path from `start` until the target load factor, or a limit point and
/// `past_limit` increments after it, or `max_increments`.
pub fn follow(
    problem: &Problem,
    start: Equilibrium,
    stepping: &Stepping,
) -> Result<Followed, MechanicsError> {
    let mut system = System::new(problem.supports);
    let mut control: Option<Control> = None;
    let mut b = stepping.first;
    let mut points = vec![start];
    let mut iterations = 0;
    let mut peak: Option<usize> = None;
    let mut at_target = None;
    while points.len() <= stepping.max_increments {
        let from = points.last().expect("a path has its start");
        let before = control.clone();
        let (next, its, used) = increment_or_shorter(
            &mut system,
            problem,
            from,
            &mut control,
            &mut b,
            (stepping.max_step, stepping.first),
        )?;
        iterations += its;
        let rising = next.lambda > from.lambda;
        if peak.is_none() && rising && next.lambda >= stepping.target {
            let t = (stepping.target - from.lambda) / (next.lambda - from.lambda);
            let guess = from
                .x
                .iter()
                .zip(&next.x)
                .map(|(a, c)| *a + (*c - *a) * t)
                .collect();
            let (eq, its) = match at_load(&mut system, problem, stepping.target, guess, &from.near)
            {
                Ok(found) => found,
                Err(MechanicsError::NotConverged { .. }) => {
                    near_target(&mut system, problem, from, &before, used, stepping.target)?
                }
                Err(e) => return Err(e),
            };
            iterations += its;
            points.push(eq.clone());
            at_target = Some(eq);
            break;
        }
        if peak.is_none() && !rising {
            peak = Some(points.len() - 1);
        }
        points.push(next);
        if let Some(p) = peak
            && points.len() > p + 1 + stepping.past_limit
        {
            break;
        }
    }
    let limit = match peak {
        Some(p) => Some(refine_limit(
            problem,
            &points,
            p,
            stepping,
            &mut iterations,
        )?),
        None => None,
    };
    Ok(Followed {
        points,
        limit,
        at_target,
        iterations,
    })
}

/// The highest point near `points[peak]`, followed again from the point before it with
/// shorter increments, `stepping.limit_refinements` times.
fn refine_limit(
    problem: &Problem,
    points: &[Equilibrium],
    peak: usize,
    stepping: &Stepping,
    iterations: &mut usize,
) -> Result<Equilibrium, MechanicsError> {
    let mut best = points[peak].clone();
    let mut from = points[peak.saturating_sub(1)].clone();
    if peak == 0 {
        return Ok(best);
    }
    let mut system = System::new(problem.supports);
    // The control as the main path had it: `b` in units of its first increment's step.
    let f = system.restrict(problem.reference);
    let (_, y) = system.solve(problem, &points[0].x, &points[0].near, &|_| vec![f.clone()])?;
    let first_norm = dot(&y[0], &y[0]);
    let mut longest = stepping.first;
    for _ in 0..stepping.limit_refinements {
        longest /= 8.0;
        let mut b = longest;
        let mut control = Some(Control {
            first_norm,
            sign: 1.0,
        });
        let mut here = from.clone();
        let mut before = from.clone();
        for _ in 0..64 {
            let (next, its, _) = increment_or_shorter(
                &mut system,
                problem,
                &here,
                &mut control,
                &mut b,
                (stepping.max_step, longest),
            )?;
            *iterations += its;
            if next.lambda <= here.lambda {
                break;
            }
            before = here;
            here = next;
        }
        if here.lambda > best.lambda {
            best = here.clone();
        }
        from = before;
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::structure::{Bar, BarStrain, Hinge};

    /// A two-bar (von Mises) truss: supports at `(-c, 0, 0)` and `(c, 0, 0)`, apex at
    /// `(0, 0, h)` loaded downward, Green bars of stiffness `k`.
    fn von_mises(c: f64, h: f64, k: f64) -> Structure {
        let rest = vec![
            DVec3::new(-c, 0.0, 0.0),
            DVec3::new(c, 0.0, 0.0),
            DVec3::new(0.0, 0.0, h),
        ];
        let bar = |a: usize| Bar {
            v: [a, 2],
            rest: rest[a].distance(rest[2]),
            stiffness: k,
        };
        Structure {
            bars: vec![bar(0), bar(1)],
            hinges: vec![],
            faces: vec![],
            rest,
            strain: BarStrain::Green,
        }
    }

    fn fixed_but(count: usize, free: &[usize]) -> Supports {
        let mut s = vec![false; 3 * count];
        for &k in free {
            s[k] = true;
        }
        Supports { free: s }
    }

    /// The truss of the closed-form tests: c = 100, h = 20, k = 50, its apex loaded downward
    /// (reference load 1 N), free to move in x and z only.
    struct Truss {
        h: f64,
        k: f64,
        l0sq: f64,
        p_max: f64,
        structure: Structure,
        supports: Supports,
        reference: Vec<f64>,
    }

    impl Truss {
        fn new() -> Truss {
            let (c, h, k) = (100.0, 20.0, 50.0);
            let l0sq = c * c + h * h;
            let mut reference = vec![0.0; 9];
            reference[8] = -1.0;
            Truss {
                h,
                k,
                l0sq,
                // P_max = 2 k h^3 / (3 sqrt(3) L0^2).
                p_max: 2.0 * k * h.powi(3) / (3.0 * 3f64.sqrt() * l0sq),
                structure: von_mises(c, h, k),
                supports: fixed_but(3, &[6, 8]),
                reference,
            }
        }

        fn problem(&self) -> Problem<'_> {
            Problem {
                structure: &self.structure,
                rest: &[],
                contacts: &[],
                contact_stiffness: 0.0,
                supports: &self.supports,
                reference: &self.reference,
                scale: 200.0,
            }
        }
    }

    #[test]
    fn a_two_bar_truss_snaps_through_at_its_closed_form_limit_load() {
        // P(z) = k z (h^2 - z^2) / L0^2, highest at z = h / sqrt 3:
        // P_max = 2 k h^3 / (3 sqrt(3) L0^2).
        let truss = Truss::new();
        let (h, k, l0sq, p_max) = (truss.h, truss.k, truss.l0sq, truss.p_max);
        let structure = &truss.structure;
        let problem = truss.problem();
        let stepping = Stepping {
            first: 0.1 * p_max,
            max_increments: 400,
            target: 2.0 * p_max,
            past_limit: 30,
            max_step: 0.1 * p_max,
            limit_refinements: LIMIT_REFINEMENTS,
        };
        let start = Equilibrium::start(structure.rest.clone(), vec![]);
        let path = follow(&problem, start, &stepping).unwrap();
        assert!(path.at_target.is_none());
        let limit = path.limit.as_ref().unwrap();
        assert!(
            ((limit.lambda - p_max) / p_max).abs() < 1e-4,
            "{} vs {p_max}",
            limit.lambda
        );
        assert!((limit.x[2].z - h / 3f64.sqrt()).abs() < 0.05 * h);
        // Every point, before and past the limit, is on the closed-form path.
        let mut fell = false;
        for p in &path.points {
            let z = p.x[2].z;
            let closed = k * z * (h * h - z * z) / l0sq;
            assert!((p.lambda - closed).abs() < 1e-9 * p_max, "{z}");
            fell |= p.lambda < 0.9 * p_max && z < h / 3f64.sqrt();
        }
        assert!(fell, "the path goes on past the limit point");
    }

    #[test]
    fn the_point_near_the_target_is_found_on_the_path_by_shortening_the_increment() {
        // The fallback of Newton at the load: from the unloaded truss, an increment past the
        // target shortened until its load is within TARGET_REL of it, on the closed-form path.
        let truss = Truss::new();
        let (h, k, l0sq, p_max) = (truss.h, truss.k, truss.l0sq, truss.p_max);
        let (structure, supports) = (&truss.structure, &truss.supports);
        let problem = truss.problem();
        let mut system = System::new(supports);
        let start = Equilibrium::start(structure.rest.clone(), vec![]);
        let target = 0.3 * p_max;
        let (eq, _) =
            near_target(&mut system, &problem, &start, &None, 0.5 * p_max, target).unwrap();
        assert!(
            (eq.lambda - target).abs() <= TARGET_REL * target,
            "{}",
            eq.lambda
        );
        assert_ne!(eq.lambda, target, "found on the path, not by load control");
        let z = eq.x[2].z;
        assert!((eq.lambda - k * z * (h * h - z * z) / l0sq).abs() < 1e-9 * p_max);
    }

    #[test]
    fn a_hinged_panel_under_a_tip_load_deflects_f_a2_over_k_l() {
        // Panel 0-1-3 turns about the hinge 0-1 (L = 40 mm, k = 0.5 N mm/rad per mm); a force
        // on its tip 3, a = 25 mm from the axis, along z. Linear: w = F a^2 / (k L). At the load:
        // k L rho = F a cos(rho).
        let (len, k, f) = (40.0, 0.5, 0.2);
        let rest = vec![
            DVec3::ZERO,
            DVec3::new(len, 0.0, 0.0),
            DVec3::new(20.0, 30.0, 0.0),
            DVec3::new(15.0, -25.0, 0.0),
        ];
        let bar = |a: usize, b: usize| Bar {
            v: [a, b],
            rest: rest[a].distance(rest[b]),
            stiffness: 1e9,
        };
        let structure = Structure {
            bars: vec![bar(0, 1), bar(1, 2), bar(2, 0), bar(0, 3), bar(1, 3)],
            hinges: vec![Hinge {
                crease: 0,
                v: [0, 1, 2, 3],
                fold: 0.0,
                stiffness: k * len,
                bending: false,
                fin: false,
            }],
            faces: vec![[0, 1, 2], [1, 0, 3]],
            rest: rest.clone(),
            strain: BarStrain::Green,
        };
        // 0, 1 and 2 held; 3 free.
        let supports = fixed_but(4, &[9, 10, 11]);
        let mut reference = vec![0.0; 12];
        reference[11] = f;
        let problem = Problem {
            structure: &structure,
            rest: &[0.0],
            contacts: &[],
            contact_stiffness: 0.0,
            supports: &supports,
            reference: &reference,
            scale: 50.0,
        };
        let a = 25.0;
        let u = linear_response(&problem, &rest, &[0.0]).unwrap();
        let w = f * a * a / (k * len);
        assert!((u[3].z.abs() - w).abs() < 1e-6 * w, "{} vs {w}", u[3].z);
        let stepping = Stepping {
            first: 0.1,
            max_increments: 100,
            target: 1.0,
            past_limit: 0,
            max_step: 0.1,
            limit_refinements: LIMIT_REFINEMENTS,
        };
        let path = follow(&problem, Equilibrium::start(rest, vec![0.0]), &stepping).unwrap();
        let end = path.at_target.unwrap();
        assert_eq!(end.lambda, 1.0);
        let rho = end.near[0].abs();
        assert!(
            (k * len * rho - f * a * rho.cos()).abs() < 1e-6,
            "{rho}: {} vs {}",
            k * len * rho,
            f * a * rho.cos()
        );
        assert!(rho > 0.2, "a large turn: {rho}");
    }
}
