//! Damped linear least squares over a sparse matrix under linear constraints: minimise
//! `|r0 + J x|^2 + damping^2 |x|^2` subject to `lo_i <= a_i x <= hi_i`, by the primal active-set
//! method (Nocedal and Wright, Numerical Optimization, 2nd ed., algorithm 16.3). Each step's
//! equality-constrained problem is solved in the range space (ibid. 16.2): the Hessian is
//! factorised once (sparse Cholesky), and the working rows' Schur complement is a small dense
//! Cholesky factor updated as rows come and go.
//!
//! Constraints that `x = 0` breaks are made elastic: a slack `s >= 0` takes up the excess at a
//! cost of [`ELASTIC_COST`] per unit, so the solve still starts feasible and meets them
//! wherever it can (an exact penalty: it meets them whenever their multipliers are below it).

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use std::collections::BTreeMap;

/// The cost of a unit of excess on an elastic constraint, against the objective.
pub const ELASTIC_COST: f64 = 1e4;
/// Rounds of the proximal damping at most (each a warm-started active-set solve).
const PROXIMAL_ROUNDS: usize = 8;
/// Active-set steps allowed per variable and constraint.
const STEPS_PER_UNKNOWN: usize = 4;
/// The solve's work at most, in multiply-adds as [`Solution::work`] counts them (counted, not
/// timed, so a problem always stops at the same point): past it the solve returns its last
/// feasible point, not optimal. A step costs about the working rows times the unknowns, and a
/// big pattern takes more steps, so its solve would otherwise grow much faster than it.
pub const WORK_BUDGET: u64 = 4_000_000_000;

/// One linear constraint `lo <= a x <= hi` (either side may be infinite).
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    /// The entries of `a`: (column, value).
    pub a: Vec<(usize, f64)>,
    /// Lower limit.
    pub lo: f64,
    /// Upper limit.
    pub hi: f64,
}

/// The problem: `J` by its entries (`row`, `column`, value), `r0`, the damping, the number of
/// unknowns and the constraints (`0` must be inside every bound of a single unknown).
#[derive(Debug, Clone)]
pub struct Problem {
    /// Entries of `J`; repeated entries add up.
    pub entries: Vec<(usize, usize, f64)>,
    /// The residual at `x = 0`.
    pub r0: Vec<f64>,
    /// Weight of `|x|` (above 0: the problem has one solution).
    pub damping: f64,
    /// Number of unknowns.
    pub unknowns: usize,
    /// The constraints.
    pub constraints: Vec<Constraint>,
}

/// What the solve found.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The minimiser.
    pub x: Vec<f64>,
    /// Active-set steps taken.
    pub steps: usize,
    /// Whether the optimality conditions hold (false only when the steps or the work budget
    /// ran out; `x` is then the last feasible point, no worse than `0`).
    pub optimal: bool,
    /// The multiply-adds spent (the measure of [`WORK_BUDGET`]).
    pub work: u64,
    /// The constraints left unmet, each with its excess (elastic ones only).
    pub unmet: Vec<(usize, f64)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Side {
    Lo,
    Hi,
}

/// The problem with elastic slacks: `n` unknowns then one slack per elastic constraint.
struct Elastic {
    /// The Hessian of the objective / 2 by columns (`J^T J + damping^2 I`, slack diagonals).
    hessian: Vec<BTreeMap<usize, f64>>,
    /// The objective's gradient / 2 at 0.
    linear: Vec<f64>,
    /// Every constraint's row over unknowns and slacks, with its limits.
    rows: Vec<Constraint>,
    /// The slack of each elastic constraint.
    slack: Vec<(usize, usize)>,
}

impl Problem {
    /// The residual `r0 + J x`.
    pub fn residual(&self, x: &[f64]) -> Vec<f64> {
        let mut r = self.r0.clone();
        for &(row, c, v) in &self.entries {
            r[row] += v * x[c];
        }
        r
    }

    fn elastic(&self) -> Elastic {
        let n = self.unknowns;
        let mut by_row: BTreeMap<usize, Vec<(usize, f64)>> = BTreeMap::new();
        for &(r, c, v) in &self.entries {
            by_row.entry(r).or_default().push((c, v));
        }
        let mut hessian = vec![BTreeMap::new(); n];
        let mut linear = vec![0.0; n];
        for (r, row) in &by_row {
            for &(c, v) in row {
                linear[c] += v * self.r0[*r];
                for &(c2, v2) in row {
                    *hessian[c].entry(c2).or_insert(0.0) += v * v2;
                }
            }
        }
        for (c, col) in hessian.iter_mut().enumerate() {
            *col.entry(c).or_insert(0.0) += self.damping * self.damping;
        }
        let mut rows = self.constraints.clone();
        let mut slack = Vec::new();
        for (i, row) in rows.iter_mut().enumerate() {
            // At x = 0 the row is 0: an elastic slack where 0 is outside its limits.
            let sign = if row.hi < 0.0 {
                -1.0
            } else if row.lo > 0.0 {
                1.0
            } else {
                continue;
            };
            let s = n + slack.len();
            slack.push((i, s));
            row.a.push((s, sign));
            let mut col = BTreeMap::new();
            // A little curvature keeps the problem strictly convex in the slack.
            col.insert(s, 1.0);
            hessian.push(col);
            linear.push(0.5 * ELASTIC_COST);
        }
        // Every slack at least 0.
        for &(_, s) in &slack {
            rows.push(Constraint {
                a: vec![(s, 1.0)],
                lo: 0.0,
                hi: f64::INFINITY,
            });
        }
        Elastic {
            hessian,
            linear,
            rows,
            slack,
        }
    }

    /// The constrained minimiser (`J^T J + damping^2 I` must be positive definite; where it is
    /// not, `x = 0` and not optimal), within [`WORK_BUDGET`].
    pub fn solve(&self) -> Solution {
        self.solve_within(WORK_BUDGET)
    }

    /// [`Problem::solve`] with at most `budget` multiply-adds of work.
    pub fn solve_within(&self, budget: u64) -> Solution {
        let e = self.elastic();
        let total = e.hessian.len();
        if total == 0 {
            return Solution {
                x: Vec::new(),
                steps: 0,
                optimal: true,
                work: 0,
                unmet: Vec::new(),
            };
        }
        let mut x = vec![0.0; total];
        let unmet_at = |x: &[f64]| {
            e.slack
                .iter()
                .filter(|(_, s)| x[*s] > 1e-9)
                .map(|&(i, s)| (i, x[s]))
                .collect()
        };
        let give_up = |x: Vec<f64>, steps| Solution {
            x: x[..self.unknowns].to_vec(),
            steps,
            optimal: false,
            work: 0,
            unmet: unmet_at(&x),
        };
        let Some(h) = e.factor() else {
            return give_up(x, 0);
        };
        let mut work = Work {
            spent: 0,
            budget,
            hessian: e.hessian.iter().map(|c| c.len() as u64).sum(),
        };
        // The start: unknowns 0, each slack just what its constraint needs.
        for &(i, s) in &e.slack {
            let c = &self.constraints[i];
            x[s] = if c.hi < 0.0 { -c.hi } else { c.lo };
        }
        let mut working = Working::default();
        for (i, row) in e.rows.iter().enumerate() {
            if !work.left() {
                // Out of work before the first step: the start, which is feasible.
                return Solution {
                    work: work.spent,
                    ..give_up(x, 0)
                };
            }
            let at = dot(&row.a, &x);
            let side = if at == row.lo {
                Side::Lo
            } else if at == row.hi {
                Side::Hi
            } else {
                continue;
            };
            working.add(i, side, &e.rows, &h, total);
            work.add_row(&working, total);
        }
        let limit = STEPS_PER_UNKNOWN * (total + e.rows.len()).max(1);
        let mut optimal = false;
        let mut steps = 0;
        let damping2 = self.damping * self.damping;
        for _ in 0..PROXIMAL_ROUNDS {
            // The damping pulls towards the last round's x: each round as well conditioned as
            // the first, the rounds converge to a least-squares minimiser reached from 0.
            let centre: Vec<f64> = x[..self.unknowns].to_vec();
            let mut linear = e.linear.clone();
            for (l, c) in linear.iter_mut().zip(&centre) {
                *l -= damping2 * c;
            }
            let (taken, done) = active_set(
                &e,
                &h,
                &linear,
                &mut x,
                &mut working,
                limit - steps.min(limit),
                &mut work,
            );
            steps += taken;
            optimal = done;
            let moved = centre
                .iter()
                .zip(&x)
                .fold(0.0f64, |m, (c, v)| m.max((c - v).abs()));
            if !done || moved < 1e-10 {
                break;
            }
        }
        let unmet = unmet_at(&x);
        x.truncate(self.unknowns);
        Solution {
            x,
            steps,
            optimal,
            work: work.spent,
            unmet,
        }
    }
}

/// The working set of the range-space method: its rows, `H^-1 a_i` of each, and the Cholesky
/// factor `L` of `S = A H^-1 A^T` (kept up to date as rows come and go, so a step costs two
/// triangular solves and one solve with `H`).
#[derive(Default)]
struct Working {
    rows: Vec<(usize, Side)>,
    solved: Vec<Vec<f64>>,
    /// `L` by rows, each as long as the working set.
    l: Vec<Vec<f64>>,
}

impl Working {
    /// Add row `i` at `side`; false when it depends on the rows already there.
    fn add(&mut self, i: usize, side: Side, rows: &[Constraint], h: &Factor, n: usize) -> bool {
        let mut a = vec![0.0; n];
        for &(j, v) in &rows[i].a {
            a[j] += v;
        }
        let y = h.solve(&a);
        let s: Vec<f64> = self
            .rows
            .iter()
            .map(|&(r, _)| dot(&rows[r].a, &y))
            .collect();
        let diagonal = dot(&rows[i].a, &y);
        let k = self.rows.len();
        // Forward substitution: L l = s.
        let mut l = vec![0.0; k + 1];
        for r in 0..k {
            let sum: f64 = (0..r).map(|c| self.l[r][c] * l[c]).sum();
            l[r] = (s[r] - sum) / self.l[r][r];
        }
        let d2 = diagonal - l[..k].iter().map(|v| v * v).sum::<f64>();
        if d2 <= 1e-12 * diagonal.abs().max(1e-300) {
            return false;
        }
        l[k] = d2.sqrt();
        for row in &mut self.l {
            row.push(0.0);
        }
        self.l.push(l);
        self.rows.push((i, side));
        self.solved.push(y);
        true
    }

    /// Remove the `k`-th working row: drop its row of `L` and restore the triangle with Givens
    /// rotations of the columns after it.
    fn remove(&mut self, k: usize) {
        self.rows.remove(k);
        self.solved.remove(k);
        self.l.remove(k);
        let m = self.rows.len();
        for c in k..m {
            let (a, b) = (self.l[c][c], self.l[c][c + 1]);
            let r = a.hypot(b);
            let (cos, sin) = if r == 0.0 { (1.0, 0.0) } else { (a / r, b / r) };
            for row in self.l.iter_mut().skip(c) {
                let (x, y) = (row[c], row[c + 1]);
                row[c] = cos * x + sin * y;
                row[c + 1] = -sin * x + cos * y;
            }
        }
        for row in &mut self.l {
            row.pop();
        }
        for c in 0..m {
            if self.l[c][c] < 0.0 {
                for row in self.l.iter_mut().skip(c) {
                    row[c] = -row[c];
                }
            }
        }
    }

    /// The step to the minimiser on the working rows and their multipliers: `p = -H^-1 (g +
    /// A^T nu)` with `A p = 0`, so `S nu = -A H^-1 g`.
    fn step(&self, gradient: &[f64], rows: &[Constraint], h: &Factor) -> (Vec<f64>, Vec<f64>) {
        let z = h.solve(gradient);
        let k = self.rows.len();
        let b: Vec<f64> = self
            .rows
            .iter()
            .map(|&(r, _)| -dot(&rows[r].a, &z))
            .collect();
        let mut w = vec![0.0; k];
        for r in 0..k {
            let sum: f64 = (0..r).map(|c| self.l[r][c] * w[c]).sum();
            w[r] = (b[r] - sum) / self.l[r][r];
        }
        let mut nu = vec![0.0; k];
        for r in (0..k).rev() {
            let sum: f64 = (r + 1..k).map(|c| self.l[c][r] * nu[c]).sum();
            nu[r] = (w[r] - sum) / self.l[r][r];
        }
        let mut p: Vec<f64> = z.iter().map(|v| -v).collect();
        for (y, v) in self.solved.iter().zip(&nu) {
            for (pj, yj) in p.iter_mut().zip(y) {
                *pj -= v * yj;
            }
        }
        (p, nu)
    }
}

/// The Cholesky factorisation of the objective's Hessian.
struct Factor {
    llt: Llt<usize, f64>,
    n: usize,
}

impl Factor {
    fn solve(&self, b: &[f64]) -> Vec<f64> {
        let mut rhs = faer::Mat::<f64>::zeros(self.n, 1);
        for (j, v) in b.iter().enumerate() {
            rhs[(j, 0)] = *v;
        }
        let x = self.llt.solve(&rhs);
        (0..self.n).map(|j| x[(j, 0)]).collect()
    }
}

/// The work a solve has spent and may spend, in multiply-adds (a count of the dense and sparse
/// products a step makes, the Hessian's nonzeros standing for its factor's).
struct Work {
    spent: u64,
    budget: u64,
    hessian: u64,
}

impl Work {
    /// A working row added: one solve with `H` and a row of the Schur factor.
    fn add_row(&mut self, working: &Working, total: usize) {
        let k = working.rows.len() as u64;
        self.spent += 2 * self.hessian + k * (total as u64) + k * k;
    }

    /// One step: the gradient, a solve with `H`, the working rows' products and triangles,
    /// and the scan of every row for the blocking one.
    fn step(&mut self, working: &Working, total: usize, rows: usize) {
        let k = working.rows.len() as u64;
        self.spent += 3 * self.hessian + (k + 1) * (total as u64) + k * k + rows as u64;
    }

    fn left(&self) -> bool {
        self.spent < self.budget
    }
}

/// Active-set steps from `x` (feasible, `working` its active rows) to the minimiser of
/// `x^T H x / 2 + linear^T x`: the steps taken and whether it got there within `limit` steps
/// and the work left.
fn active_set(
    e: &Elastic,
    h: &Factor,
    linear: &[f64],
    x: &mut [f64],
    working: &mut Working,
    limit: usize,
    work: &mut Work,
) -> (usize, bool) {
    let total = x.len();
    let mut steps = 0;
    // Rows found to depend on the working ones (a double score's third bound where two hold):
    // they cannot block a step in the working rows' null space, whatever rounding says.
    let mut implied: Vec<usize> = Vec::new();
    // Rows in the working set or implied, by row (the blocking scan looks each row up).
    let mut skip = vec![false; e.rows.len()];
    while steps < limit && work.left() {
        steps += 1;
        work.step(working, total, e.rows.len());
        let gradient: Vec<f64> = (0..total)
            .map(|j| linear[j] + e.hessian[j].iter().map(|(&k, &v)| v * x[k]).sum::<f64>())
            .collect();
        let (p, nu) = working.step(&gradient, &e.rows, h);
        let scale = 1.0 + x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if p.iter().fold(0.0f64, |m, v| m.max(v.abs())) <= 1e-11 * scale {
            // At the working set's minimiser: done, or free the constraint that holds it back
            // the wrong way.
            let worst = working
                .rows
                .iter()
                .zip(&nu)
                .enumerate()
                .map(|(k, (&(_, side), &v))| (k, if side == Side::Hi { v } else { -v }))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match worst {
                Some((k, mu)) if mu < -1e-10 * (1.0 + gradient_norm(&gradient)) => {
                    working.remove(k);
                    implied.clear();
                }
                _ => return (steps, true),
            }
            continue;
        }
        // The longest step along p that keeps every other row within its limits.
        let mut alpha = 1.0;
        let mut blocking = None;
        skip.fill(false);
        for &i in working.rows.iter().map(|(i, _)| i).chain(&implied) {
            skip[i] = true;
        }
        for (i, row) in e.rows.iter().enumerate() {
            if skip[i] {
                continue;
            }
            let ap = dot(&row.a, &p);
            let ax = dot(&row.a, x);
            let (room, side) = if ap > 1e-14 {
                ((row.hi - ax) / ap, Side::Hi)
            } else if ap < -1e-14 {
                ((row.lo - ax) / ap, Side::Lo)
            } else {
                continue;
            };
            if room < alpha {
                alpha = room.max(0.0);
                blocking = Some((i, side));
            }
        }
        for (xj, pj) in x.iter_mut().zip(&p) {
            *xj += alpha * pj;
        }
        if let Some((i, side)) = blocking {
            if working.add(i, side, &e.rows, h, total) {
                work.add_row(working, total);
            } else {
                implied.push(i);
            }
        }
    }
    (steps, false)
}

fn dot(a: &[(usize, f64)], x: &[f64]) -> f64 {
    a.iter().map(|&(j, v)| v * x[j]).sum()
}

fn gradient_norm(g: &[f64]) -> f64 {
    g.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

impl Elastic {
    /// The Hessian's Cholesky factorisation; `None` where it is not positive definite.
    fn factor(&self) -> Option<Factor> {
        let n = self.hessian.len();
        let mut triplets = Vec::new();
        for (j, col) in self.hessian.iter().enumerate() {
            for (&k, &v) in col {
                if k >= j {
                    triplets.push(Triplet::new(k, j, v));
                }
            }
        }
        let matrix = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets).ok()?;
        let symbolic = SymbolicLlt::try_new(matrix.symbolic(), faer::Side::Lower).ok()?;
        let llt = Llt::try_new_with_symbolic(symbolic, matrix.as_ref(), faer::Side::Lower).ok()?;
        Some(Factor { llt, n })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bound(j: usize, lo: f64, hi: f64) -> Constraint {
        Constraint {
            a: vec![(j, 1.0)],
            lo,
            hi,
        }
    }

    #[test]
    fn without_active_bounds_the_rounds_reach_the_least_squares_solution() {
        // J = [[1, 0], [1, 1], [0, 2]], r0 = [-1, -2, -2]: J^T J x = -J^T r0 by hand:
        // [[2, 1], [1, 5]] x = [3, 6] gives x = (1, 1), and r0 + J x = 0. The damping (0.1)
        // shrinks the first round's step; the proximal rounds take the rest.
        let p = Problem {
            entries: vec![(0, 0, 1.0), (1, 0, 1.0), (1, 1, 1.0), (2, 1, 2.0)],
            r0: vec![-1.0, -2.0, -2.0],
            damping: 0.1,
            unknowns: 2,
            constraints: vec![bound(0, -10.0, 10.0), bound(1, -10.0, 10.0)],
        };
        let s = p.solve();
        assert!(s.optimal);
        // The rounds stop once one moves x by under 1e-10.
        assert!((s.x[0] - 1.0).abs() < 1e-9, "{:?}", s.x);
        assert!((s.x[1] - 1.0).abs() < 1e-9, "{:?}", s.x);
        // A direction J does not see is not moved: a third unknown with no entries stays 0.
        let q = Problem {
            unknowns: 3,
            constraints: vec![
                bound(0, -10.0, 10.0),
                bound(1, -10.0, 10.0),
                bound(2, -1.0, 1.0),
            ],
            ..p
        };
        assert_eq!(q.solve().x[2], 0.0);
    }

    #[test]
    fn a_bound_holds_and_the_rest_is_optimal_given_it() {
        // min (x0 - 3)^2 + (x1 - x0)^2 with |x0| <= 1: x0 = 1, x1 = 1 (free, exact).
        let p = Problem {
            entries: vec![(0, 0, 1.0), (1, 1, 1.0), (1, 0, -1.0)],
            r0: vec![-3.0, 0.0],
            damping: 0.0,
            unknowns: 2,
            constraints: vec![bound(0, -1.0, 1.0), bound(1, -5.0, 5.0)],
        };
        let s = p.solve();
        assert!(s.optimal);
        assert!(
            (s.x[0] - 1.0).abs() < 1e-12 && (s.x[1] - 1.0).abs() < 1e-12,
            "{:?}",
            s.x
        );
    }

    #[test]
    fn a_solve_past_its_work_budget_stops_feasible_and_no_worse_than_zero() {
        // A chain x_j - x_(j+1) = 1 pulled by x_0 = 40 with every |x_j| <= 1: many bounds
        // become active one step at a time.
        let n = 40;
        let mut entries = vec![(0, 0, 1.0)];
        for j in 0..n - 1 {
            entries.push((j + 1, j, 1.0));
            entries.push((j + 1, j + 1, -1.0));
        }
        let mut r0 = vec![-40.0];
        r0.extend(vec![-1.0; n - 1]);
        let p = Problem {
            entries,
            r0,
            damping: 0.05,
            unknowns: n,
            constraints: (0..n).map(|j| bound(j, -1.0, 1.0)).collect(),
        };
        // The rounds' proximal damping leads to a least-squares minimiser: judged by |r|^2.
        let f = |x: &[f64]| p.residual(x).iter().map(|r| r * r).sum::<f64>();
        let full = p.solve();
        assert!(full.optimal && full.steps > 10, "{full:?}");
        assert!(full.work > 0 && full.work < WORK_BUDGET);
        // The same budget as it spent: the same answer, to the bit.
        assert_eq!(p.solve_within(full.work), full);
        let half = p.solve_within(full.work / 2);
        assert!(!half.optimal && half.steps < full.steps, "{half:?}");
        assert!(half.work >= full.work / 2 && half.work < full.work);
        for c in &p.constraints {
            let v = dot(&c.a, &half.x);
            assert!(v >= c.lo - 1e-12 && v <= c.hi + 1e-12);
        }
        let zero = vec![0.0; n];
        assert_ne!(half.x, full.x);
        assert!(
            f(&full.x) <= f(&half.x) + 1e-9 && f(&half.x) < f(&zero),
            "{} {} {}",
            f(&full.x),
            f(&half.x),
            f(&zero)
        );
    }

    #[test]
    fn a_constraint_zero_breaks_is_met_from_an_elastic_start() {
        // min x0^2 + x1^2 with x0 + x1 >= 2: x = (1, 1), the slack back at 0.
        let p = Problem {
            entries: vec![(0, 0, 1.0), (1, 1, 1.0)],
            r0: vec![0.0, 0.0],
            damping: 0.0,
            unknowns: 2,
            constraints: vec![Constraint {
                a: vec![(0, 1.0), (1, 1.0)],
                lo: 2.0,
                hi: f64::INFINITY,
            }],
        };
        let s = p.solve();
        assert!(s.optimal && s.unmet.is_empty(), "{s:?}");
        assert!(
            (s.x[0] - 1.0).abs() < 1e-9 && (s.x[1] - 1.0).abs() < 1e-9,
            "{:?}",
            s.x
        );
        // One that cannot be met is met as far as the bounds allow, and said to be unmet.
        let q = Problem {
            constraints: vec![
                p.constraints[0].clone(),
                bound(0, -0.5, 0.5),
                bound(1, -0.5, 0.5),
            ],
            ..p
        };
        let s = q.solve();
        assert!(s.optimal, "{s:?}");
        assert_eq!(s.unmet.len(), 1);
        assert!((s.unmet[0].1 - 1.0).abs() < 1e-9, "{s:?}");
        assert!(
            (s.x[0] - 0.5).abs() < 1e-9 && (s.x[1] - 0.5).abs() < 1e-9,
            "{:?}",
            s.x
        );
    }

    #[test]
    fn random_problems_match_projected_gradient_descent() {
        // 300 small random least-squares problems with bounds and one general row: the active
        // set's objective is the minimum that a long projected descent onto the bounds reaches
        // when the row is slack there, and every limit holds.
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut compared = 0;
        for case in 0..300 {
            let (rows, cols) = (4, 3);
            let mut entries = Vec::new();
            for r in 0..rows {
                for c in 0..cols {
                    entries.push((r, c, next()));
                }
            }
            let bounds: Vec<(f64, f64)> = (0..cols)
                .map(|_| (-0.2 - next().abs(), 0.2 + next().abs()))
                .collect();
            let general = Constraint {
                a: (0..cols).map(|c| (c, next())).collect(),
                lo: -0.3,
                hi: 0.3,
            };
            let mut constraints: Vec<Constraint> = bounds
                .iter()
                .enumerate()
                .map(|(j, b)| bound(j, b.0, b.1))
                .collect();
            constraints.push(general.clone());
            let p = Problem {
                entries,
                r0: (0..rows).map(|_| 3.0 * next()).collect(),
                damping: 0.0,
                unknowns: cols,
                constraints,
            };
            let f = |x: &[f64]| {
                p.residual(x).iter().map(|r| r * r).sum::<f64>()
                    + p.damping * p.damping * x.iter().map(|v| v * v).sum::<f64>()
            };
            let s = p.solve();
            assert!(s.optimal, "case {case}");
            for c in &p.constraints {
                let v = dot(&c.a, &s.x);
                assert!(v >= c.lo - 1e-9 && v <= c.hi + 1e-9, "case {case}");
            }
            let mut y = vec![0.0; cols];
            for _ in 0..20_000 {
                let r = p.residual(&y);
                let mut grad = vec![0.0; cols];
                for &(row, c, v) in &p.entries {
                    grad[c] += 2.0 * v * r[row];
                }
                for c in 0..cols {
                    grad[c] += 2.0 * p.damping * p.damping * y[c];
                    y[c] = (y[c] - 0.02 * grad[c]).clamp(bounds[c].0, bounds[c].1);
                }
            }
            // Where the box's own minimum keeps the general row, the two minima agree.
            let g = dot(&general.a, &y);
            if g.abs() < 0.3 - 1e-6 {
                compared += 1;
                assert!(
                    f(&s.x) <= f(&y) + 1e-9,
                    "case {case}: {} > {}",
                    f(&s.x),
                    f(&y)
                );
            }
            assert!(
                f(&s.x) <= f(&vec![0.0; cols]) + 1e-12,
                "case {case}: no worse than 0"
            );
        }
        assert!(compared > 50, "{compared} compared");
    }
}
