//! The mechanics core against closed forms.

use super::energy::{Load, evaluate};
use super::solve::{Supports, solve};
use super::structure::{Bar, BarStrain, Hinge, Structure};
use super::{SheetStiffness, dihedral};
use glam::DVec3;

fn load<'a>(rest: &'a [f64], near: &'a [f64], forces: &'a [(usize, DVec3)]) -> Load<'a> {
    Load {
        rest,
        near,
        contacts: &[],
        contact_stiffness: 0.0,
        forces,
    }
}

fn free_except(count: usize, fixed: &[usize]) -> Supports {
    let mut free = vec![true; 3 * count];
    for &k in fixed {
        free[k] = false;
    }
    Supports { free }
}

#[test]
fn a_bar_under_a_load_stretches_by_f_l_over_e_a() {
    // E A / L0 = 1300 * 2 / 50 = 52 N/mm; 13 N along the bar stretches it by 0.25 mm.
    let structure = Structure {
        rest: vec![DVec3::ZERO, DVec3::new(50.0, 0.0, 0.0)],
        bars: vec![Bar {
            v: [0, 1],
            rest: 50.0,
            stiffness: 1300.0 * 2.0 / 50.0,
        }],
        hinges: vec![],
        faces: vec![],
        strain: BarStrain::Engineering,
    };
    let mut x = structure.rest.clone();
    let forces = [(1, DVec3::new(13.0, 0.0, 0.0))];
    let supports = free_except(2, &[0, 1, 2, 4, 5]);
    solve(
        &structure,
        &load(&[], &[], &forces),
        &supports,
        &mut x,
        50.0,
    )
    .unwrap();
    assert!((x[1].x - 50.25).abs() < 1e-12, "{}", x[1].x);
}

/// Two faces on the hinge 0-1 (along x), wing 2 in the plane, wing 3 free to turn.
fn one_hinge(stiffness: f64) -> Structure {
    let flat = vec![
        DVec3::ZERO,
        DVec3::new(40.0, 0.0, 0.0),
        DVec3::new(20.0, 30.0, 0.0),
        DVec3::new(15.0, -25.0, 0.0),
    ];
    let bar = |a: usize, b: usize| Bar {
        v: [a, b],
        rest: flat[a].distance(flat[b]),
        stiffness: 1e7,
    };
    Structure {
        bars: vec![bar(0, 1), bar(1, 2), bar(2, 0), bar(0, 3), bar(1, 3)],
        hinges: vec![Hinge {
            crease: 0,
            v: [0, 1, 2, 3],
            fold: 0.0,
            stiffness,
            bending: false,
            fin: false,
        }],
        faces: vec![[0, 1, 2], [1, 0, 3]],
        rest: flat,
        strain: BarStrain::Engineering,
    }
}

#[test]
fn a_hinge_under_a_moment_turns_by_m_over_k() {
    // A force F on the wing tip (25 mm from the axis) along +z: equilibrium where
    // K rho = F r cos(rho), solved here by bisection as the closed form.
    let k = 40.0;
    let structure = one_hinge(k);
    let (f, r) = (0.8, 25.0);
    let mut x = structure.rest.clone();
    // The face 0 1 2 is held; vertex 3 is free. Load control: the force in 100 increments.
    let supports = free_except(4, &[0, 1, 2, 3, 4, 5, 6, 7, 8]);
    for step in 1..=100 {
        let forces = [(3, DVec3::new(0.0, 0.0, f * f64::from(step) / 100.0))];
        solve(
            &structure,
            &load(&[0.0], &[0.0], &forces),
            &supports,
            &mut x,
            40.0,
        )
        .unwrap();
    }
    let rho = dihedral::angle(&structure.hinge_points(&structure.hinges[0], &x));
    let (mut lo, mut hi) = (0.0f64, 1.5f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if k * mid < f * r * mid.cos() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!((rho - lo).abs() < 1e-6, "{rho} vs {lo}");
    // A small moment: rotation M / K.
    let mut x = structure.rest.clone();
    let small = [(3, DVec3::new(0.0, 0.0, 1e-4))];
    solve(
        &structure,
        &load(&[0.0], &[0.0], &small),
        &supports,
        &mut x,
        40.0,
    )
    .unwrap();
    let rho = dihedral::angle(&structure.hinge_points(&structure.hinges[0], &x));
    assert!((rho / (1e-4 * r / k) - 1.0).abs() < 1e-6, "{rho}");
}

#[test]
fn energy_gradients_and_hessians_are_their_central_differences() {
    for strain in [BarStrain::Engineering, BarStrain::Green] {
        central_differences(strain);
    }
}

fn central_differences(strain: BarStrain) {
    let mut structure = one_hinge(40.0);
    structure.strain = strain;
    let mut x = structure.rest.clone();
    x[3] = DVec3::new(15.3, -20.0, 14.0);
    x[2].z += 0.7;
    x[1].x += 0.2;
    let rest = [0.4];
    let near = [0.5];
    let forces = [(2, DVec3::new(0.1, -0.2, 0.3))];
    let l = load(&rest, &near, &forces);
    let eval = evaluate(&structure, &l, &x, true);
    let mut dense = vec![0.0; 144];
    for &(r, c, v) in &eval.hessian {
        dense[r * 12 + c] += v;
        if r != c {
            dense[c * 12 + r] += v;
        }
    }
    let h = 1e-5;
    for k in 0..12 {
        let (mut plus, mut minus) = (x.clone(), x.clone());
        plus[k / 3][k % 3] += h;
        minus[k / 3][k % 3] -= h;
        let (ep, em) = (
            evaluate(&structure, &l, &plus, false),
            evaluate(&structure, &l, &minus, false),
        );
        let fd = (ep.energy - em.energy) / (2.0 * h);
        assert!(
            (eval.gradient[k] - fd).abs() < 1e-4 * (1.0 + fd.abs()),
            "{strain:?} g{k}"
        );
        for j in 0..12 {
            let fd = (ep.gradient[j] - em.gradient[j]) / (2.0 * h);
            let exact = dense[j * 12 + k];
            assert!(
                (exact - fd).abs() < 1e-4 * (1.0 + fd.abs()),
                "{strain:?} h{j},{k}: {exact} {fd}"
            );
        }
    }
}

/// A degree-4 vertex: sectors alpha, pi - alpha, pi - alpha, alpha between creases at 0,
/// alpha, pi and 2 pi - alpha (radius 50 mm); one triangle a sector.
fn miura_vertex(alpha: f64) -> Structure {
    let dirs = [
        0.0,
        alpha,
        std::f64::consts::PI,
        std::f64::consts::TAU - alpha,
    ];
    let mut flat = vec![DVec3::ZERO];
    flat.extend(
        dirs.iter()
            .map(|a| DVec3::new(a.cos(), a.sin(), 0.0) * 50.0),
    );
    let bar = |a: usize, b: usize| Bar {
        v: [a, b],
        rest: flat[a].distance(flat[b]),
        stiffness: 1e6,
    };
    let mut bars = vec![];
    let mut hinges = vec![];
    for i in 0..4 {
        let (a, b) = (1 + i, 1 + (i + 1) % 4);
        bars.push(bar(0, a));
        bars.push(bar(a, b));
        // Crease 0-a between the sector before it (a - 1, 0, a) and the one after (0, a, a + 1).
        let before = 1 + (i + 3) % 4;
        hinges.push(Hinge {
            crease: i,
            v: [0, a, b, before],
            fold: 0.0,
            stiffness: 1e-3,
            bending: false,
            fin: false,
        });
    }
    let faces = (0..4).map(|i| [0, 1 + i, 1 + (i + 1) % 4]).collect();
    Structure {
        rest: flat,
        bars,
        hinges,
        faces,
        strain: BarStrain::Engineering,
    }
}

#[test]
fn a_miura_vertex_folds_rigidly_with_tan_half_angles_in_ratio_cos_alpha() {
    let alpha = 60f64.to_radians();
    let mut structure = miura_vertex(alpha);
    // Drive the zigzag crease 1 (at alpha) hard; the straight line 0 / 2 follows.
    structure.hinges[1].stiffness = 1e4;
    let supports = Supports::statically_determinate(5, [0, 1, 2]);
    let mut x = structure.rest.clone();
    x[3].z += 1e-3;
    let mut near = vec![0.0; 4];
    for step in 1..=12 {
        let rho_z = -(step as f64) * 10f64.to_radians();
        // A mountain on the zigzag crease: the straight crease 0 (between the equal
        // small sectors) is the odd one (a valley), crease 2 a mountain.
        let rest = [0.0, rho_z, 0.0, 0.0];
        solve(
            &structure,
            &load(&rest, &near, &[]),
            &supports,
            &mut x,
            50.0,
        )
        .unwrap();
        for (h, hinge) in structure.hinges.iter().enumerate() {
            near[h] = dihedral::angle_near(&structure.hinge_points(hinge, &x), near[h]);
        }
        // Straight creases 0 and 2 fold equal and opposite, zigzag creases 1 and 3 alike, and
        // tan(rho_s / 2) = cos(alpha) tan(rho_z / 2).
        let half_tan = |a: f64| (a / 2.0).tan();
        assert!((near[0] + near[2]).abs() < 1e-6 && (near[1] - near[3]).abs() < 1e-6);
        let expected = alpha.cos() * half_tan(near[1]).abs();
        assert!(
            (half_tan(near[0]).abs() - expected).abs() < 1e-6,
            "step {step}"
        );
        assert!(near[0] > 0.0, "the odd crease is a valley");
    }
    let strain = structure
        .bars
        .iter()
        .map(|b| (x[b.v[0]].distance(x[b.v[1]]) / b.rest - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(strain < 1e-6, "{strain}");
}

#[test]
fn the_folded_design_at_rest_is_an_equilibrium() {
    for sample in ["stool", "hexagon-tuck", "on-surface"] {
        let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
        let design = crate::design::load(std::path::Path::new(&file)).unwrap();
        let pattern = crate::build(&design, &crate::ModelOptions::default())
            .unwrap()
            .pattern;
        let sheet = SheetStiffness::of(&crate::profile::material("polypropylene-0.75mm").unwrap());
        let structure = Structure::new(&pattern, &sheet);
        let rest: Vec<f64> = structure.hinges.iter().map(|h| h.fold).collect();
        let eval = evaluate(&structure, &load(&rest, &rest, &[]), &pattern.folded, false);
        let force = eval.gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
        // Energy and forces at the rounding level of the designed coordinates (1e-11 mm).
        assert!(
            eval.energy < 1e-12 && force < 1e-6,
            "{sample}: {} {force}",
            eval.energy
        );
    }
}

#[test]
fn the_contact_penalty_gradient_is_its_central_difference() {
    // A vertex 0.3 mm through a face it keeps the front of: energy 1/2 k gap^2. The gradient is
    // exact over all four vertices; the Hessian is Gauss-Newton, exact in the vertex's own
    // block (the gap is linear in the vertex).
    use super::contact::ContactPair;
    let structure = Structure {
        rest: vec![],
        bars: vec![],
        hinges: vec![],
        faces: vec![[0, 1, 2]],
        strain: BarStrain::Engineering,
    };
    let x = vec![
        DVec3::new(0.0, 0.0, 0.1),
        DVec3::new(40.0, 2.0, -0.3),
        DVec3::new(5.0, 30.0, 0.4),
        DVec3::new(12.0, 9.0, -0.2),
    ];
    let pairs = [ContactPair {
        vertex: 3,
        face: [0, 1, 2],
        side: 1.0,
    }];
    let l = Load {
        rest: &[],
        near: &[],
        contacts: &pairs,
        contact_stiffness: 50.0,
        forces: &[],
    };
    let eval = evaluate(&structure, &l, &x, true);
    assert!(eval.energy > 0.0);
    let h = 1e-6;
    for k in 0..12 {
        let (mut plus, mut minus) = (x.clone(), x.clone());
        plus[k / 3][k % 3] += h;
        minus[k / 3][k % 3] -= h;
        let (ep, em) = (
            evaluate(&structure, &l, &plus, false),
            evaluate(&structure, &l, &minus, false),
        );
        let fd = (ep.energy - em.energy) / (2.0 * h);
        assert!(
            (eval.gradient[k] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
            "g{k}: {} {fd}",
            eval.gradient[k]
        );
        if k >= 9 {
            for j in 9..12 {
                let fd = (ep.gradient[j] - em.gradient[j]) / (2.0 * h);
                let exact: f64 = eval
                    .hessian
                    .iter()
                    .filter(|(r, c, _)| (*r, *c) == (j.max(k), j.min(k)))
                    .map(|t| t.2)
                    .sum();
                assert!(
                    (exact - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                    "h{j},{k}: {exact} {fd}"
                );
            }
        }
    }
}
