//! The structure's energy in a state, its gradient and its Hessian: bars
//! `1/2 k (L - L0)^2`, hinges `1/2 K (rho - rho0)^2` and the contact penalty.

use super::contact::ContactPair;
use super::dihedral::{self, outer};
use super::structure::{Bar, BarStrain, Structure};
use glam::{DMat3, DVec3};

/// What the solver asks of a state.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Energy, N mm.
    pub energy: f64,
    /// Its gradient, 3 entries a vertex, N.
    pub gradient: Vec<f64>,
    /// Its Hessian as (row, column, value) with row >= column (duplicates add up), N/mm.
    pub hessian: Vec<(usize, usize, f64)>,
}

/// What drives a state: the hinges' rest angles, the angles to count from, the contacts.
#[derive(Debug, Clone, Copy)]
pub struct Load<'a> {
    /// Rest angle of each hinge, radians.
    pub rest: &'a [f64],
    /// An angle near each hinge's present one (how many half turns it has gone through).
    pub near: &'a [f64],
    /// Vertex-face contacts that are watched.
    pub contacts: &'a [ContactPair],
    /// Contact penalty stiffness, N/mm.
    pub contact_stiffness: f64,
    /// Constant forces on vertices, N (their potential is `-F . x`).
    pub forces: &'a [(usize, DVec3)],
}

/// Adds one element's blocks `h[a][b]` over `nodes` (lower triangle only).
fn push_blocks<const N: usize>(
    out: &mut Vec<(usize, usize, f64)>,
    nodes: [usize; N],
    h: &[[DMat3; N]; N],
) {
    for a in 0..N {
        for b in 0..N {
            for i in 0..3 {
                for j in 0..3 {
                    let (r, c) = (3 * nodes[a] + i, 3 * nodes[b] + j);
                    if r >= c {
                        out.push((r, c, h[a][b].col(j)[i]));
                    }
                }
            }
        }
    }
}

fn add(gradient: &mut [f64], v: usize, g: DVec3) {
    gradient[3 * v] += g.x;
    gradient[3 * v + 1] += g.y;
    gradient[3 * v + 2] += g.z;
}

/// A bar's energy, its gradient at its second end and (when asked) the Hessian block, for the
/// vector `d` from its first end to its second. With `k = E A / L0`:
/// engineering `1/2 k (L - L0)^2`, Green `1/2 k L0^2 e^2` with `e = (L^2 - L0^2) / 2 L0^2`.
fn bar_terms(strain: BarStrain, bar: &Bar, d: DVec3, hessian: bool) -> (f64, DVec3, DMat3) {
    let k = bar.stiffness;
    match strain {
        BarStrain::Engineering => {
            let len = d.length();
            let unit = d / len;
            let stretch = len - bar.rest;
            let h = if hessian {
                let along = outer(unit, unit);
                (along + (DMat3::IDENTITY - along) * (stretch / len)) * k
            } else {
                DMat3::ZERO
            };
            (0.5 * k * stretch * stretch, unit * (k * stretch), h)
        }
        BarStrain::Green => {
            let l0 = bar.rest;
            let e = (d.length_squared() - l0 * l0) / (2.0 * l0 * l0);
            let h = if hessian {
                (outer(d, d) / (l0 * l0) + DMat3::IDENTITY * e) * k
            } else {
                DMat3::ZERO
            };
            (0.5 * k * l0 * l0 * e * e, d * (k * e), h)
        }
    }
}

/// The energy alone (the line search's question).
pub fn energy(structure: &Structure, load: &Load, x: &[DVec3]) -> f64 {
    evaluate(structure, load, x, false).energy
}

/// Energy, gradient and (when asked) Hessian of the structure in state `x`.
pub fn evaluate(structure: &Structure, load: &Load, x: &[DVec3], hessian: bool) -> Evaluation {
    let mut out = Evaluation {
        energy: 0.0,
        gradient: vec![0.0; 3 * x.len()],
        hessian: Vec::new(),
    };
    for bar in &structure.bars {
        let [a, b] = bar.v;
        let (energy, g, k) = bar_terms(structure.strain, bar, x[b] - x[a], hessian);
        out.energy += energy;
        add(&mut out.gradient, a, -g);
        add(&mut out.gradient, b, g);
        if hessian {
            push_blocks(&mut out.hessian, [a, b], &[[k, -k], [-k, k]]);
        }
    }
    for (h, hinge) in structure.hinges.iter().enumerate() {
        let p = structure.hinge_points(hinge, x);
        let rho = dihedral::angle_near(&p, load.near[h]);
        let off = rho - load.rest[h];
        let k = hinge.stiffness;
        out.energy += 0.5 * k * off * off;
        let g = dihedral::gradient(&p);
        for (n, &v) in hinge.v.iter().enumerate() {
            add(&mut out.gradient, v, g[n] * (k * off));
        }
        if hessian {
            let second = dihedral::hessian(&p);
            let mut blocks = [[DMat3::ZERO; 4]; 4];
            for a in 0..4 {
                for b in 0..4 {
                    blocks[a][b] = (outer(g[a], g[b]) + second[a][b] * off) * k;
                }
            }
            push_blocks(&mut out.hessian, hinge.v, &blocks);
        }
    }
    for &(v, f) in load.forces {
        out.energy -= f.dot(x[v]);
        add(&mut out.gradient, v, -f);
    }
    for pair in load.contacts {
        let gap = pair.gap(x);
        if let Some((gap, g, nodes)) = gap {
            let k = load.contact_stiffness;
            out.energy += 0.5 * k * gap * gap;
            for n in 0..4 {
                add(&mut out.gradient, nodes[n], g[n] * (k * gap));
            }
        }
        if hessian {
            // Gauss-Newton: k grad(gap) grad(gap)^T, positive semi-definite; zeros while the
            // vertex is clear, so the matrix keeps one pattern through a solve.
            let mut blocks = [[DMat3::ZERO; 4]; 4];
            if let Some((_, g, _)) = gap {
                for a in 0..4 {
                    for b in 0..4 {
                        blocks[a][b] = outer(g[a], g[b]) * load.contact_stiffness;
                    }
                }
            }
            let [f0, f1, f2] = pair.face;
            push_blocks(&mut out.hessian, [pair.vertex, f0, f1, f2], &blocks);
        }
    }
    out
}
