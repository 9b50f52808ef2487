//! The folded part as a structure in MERLIN2's terms (Liu and Paulino, "Nonlinear mechanics of
//! non-rigid origami", Proc. R. Soc. A 2017, and Origami^7 2018; Filipov et al. 2017): stress
//! free in the folded form, so a load analysis of it can be rerun in MERLIN2 as it is.
//!
//! * a bar on every edge: each triangle gives each of its edges the area
//!   `t 2 S / (P (1 - nu))` (`S` its area, `P` its perimeter), Green-Lagrange strain;
//! * a crease hinge on every scored crease: moment `k L (theta - theta0)`;
//! * a panel hinge on every crease that is not scored: `k_b L` with
//!   `k_b = C_B D (L / t)^(1/3) / L` per mm (or a number the user gives), `C_B = 1`.

use super::dihedral;
use super::structure::{BarStrain, SheetStiffness, Structure};
use crate::crease::CreasePattern;

/// MERLIN2's panel bending constant `C_B` (its `GetMaterial` uses `D (L / t)^(1/3) / L`).
pub const PANEL_BENDING_CONSTANT: f64 = 1.0;

/// The stiffness of the panel hinges (the creases the profile does not score), per mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PanelBending {
    /// `C_B D (L / t)^(1/3) / L` (Filipov et al. 2017, MERLIN2's default).
    Filipov2017,
    /// A given stiffness, N mm / rad per mm of hinge.
    PerMm(f64),
}

impl PanelBending {
    /// The hinge's rotational stiffness per mm of a panel hinge of length `len`.
    pub fn per_mm(&self, sheet: &SheetStiffness, len: f64) -> f64 {
        match *self {
            PanelBending::Filipov2017 => {
                PANEL_BENDING_CONSTANT * sheet.plate_bending() * (len / sheet.thickness_mm).cbrt()
                    / len
            }
            PanelBending::PerMm(k) => k,
        }
    }
}

impl Structure {
    /// The folded part of a pattern: rest lengths and rest angles are the folded form's own.
    pub fn folded_part(
        pattern: &CreasePattern,
        sheet: &SheetStiffness,
        panel: PanelBending,
    ) -> Structure {
        let mut part = Structure::new(pattern, sheet);
        part.rest = pattern.folded.clone();
        part.strain = BarStrain::Green;
        let x = &part.rest;
        let mut area = vec![0.0; part.bars.len()];
        for (k, crease) in pattern.creases.iter().enumerate() {
            let faces: &[usize] = if crease.faces[0] == crease.faces[1] {
                &crease.faces[..1]
            } else {
                &crease.faces
            };
            for &f in faces {
                let [a, b, c] = pattern.faces[f].v.map(|v| x[v]);
                let s = 0.5 * (b - a).cross(c - a).length();
                let perimeter = a.distance(b) + b.distance(c) + c.distance(a);
                area[k] += sheet.thickness_mm * 2.0 * s / (perimeter * (1.0 - sheet.poisson_ratio));
            }
        }
        for (bar, a) in part.bars.iter_mut().zip(area) {
            bar.rest = x[bar.v[0]].distance(x[bar.v[1]]);
            bar.stiffness = sheet.youngs_modulus_mpa * a / bar.rest;
        }
        for hinge in &mut part.hinges {
            let len = x[hinge.v[0]].distance(x[hinge.v[1]]);
            let per_mm = if hinge.bending {
                panel.per_mm(sheet, len)
            } else {
                sheet.crease_stiffness
            };
            hinge.stiffness = per_mm * len;
            hinge.fold = dihedral::angle_near(&hinge.v.map(|v| x[v]), hinge.fold);
        }
        part
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crease::{Crease, CreaseKind, Face, FaceOrigin};
    use glam::DVec2;

    /// One face, lying in the plane as folded as it is flat.
    fn one_triangle(p: [[f64; 2]; 3]) -> CreasePattern {
        let cp: Vec<DVec2> = p.iter().map(|q| DVec2::from_array(*q)).collect();
        CreasePattern {
            folded: cp.iter().map(|q| q.extend(0.0)).collect(),
            cp,
            faces: vec![Face {
                v: [0, 1, 2],
                strip: [0, 1, 2],
                origin: FaceOrigin::Surface {
                    triangle: 0,
                    copy: 0,
                    mirrored: false,
                },
            }],
            creases: [[0, 1], [0, 2], [1, 2]]
                .map(|v| Crease {
                    v,
                    kind: CreaseKind::Boundary,
                    fold: 0.0,
                    faces: [0, 0],
                })
                .to_vec(),
        }
    }

    #[test]
    fn a_triangle_gives_each_edge_merlin2s_area() {
        // A 3-4-5 right triangle: S = 6, P = 12; t = 0.75, nu = 0.4: A = 0.75 * 12 / 7.2.
        let sheet = SheetStiffness {
            thickness_mm: 0.75,
            youngs_modulus_mpa: 1500.0,
            poisson_ratio: 0.4,
            crease_stiffness: 1.0,
        };
        let pattern = one_triangle([[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]]);
        let part = Structure::folded_part(&pattern, &sheet, PanelBending::Filipov2017);
        for bar in &part.bars {
            let area = bar.stiffness * bar.rest / 1500.0;
            assert!((area - 0.75 * 12.0 / 7.2).abs() < 1e-12, "{area}");
        }
        assert_eq!(part.strain, BarStrain::Green);
    }

    #[test]
    fn a_panel_hinge_is_c_b_d_cube_root_l_over_t() {
        let sheet = SheetStiffness {
            thickness_mm: 0.75,
            youngs_modulus_mpa: 1500.0,
            poisson_ratio: 0.4,
            crease_stiffness: 1.0,
        };
        let d = 1500.0 * 0.75f64.powi(3) / (12.0 * (1.0 - 0.16));
        let k = PanelBending::Filipov2017.per_mm(&sheet, 60.0) * 60.0;
        assert!((k - d * 80f64.cbrt()).abs() < 1e-9 * k, "{k}");
        assert_eq!(PanelBending::PerMm(2.5).per_mm(&sheet, 60.0), 2.5);
    }
}
