//! The bar-and-hinge structure of a crease pattern (Filipov, Liu, Tachi, Schenk and Paulino,
//! "Bar and hinge models for scalable analysis of origami", Int. J. Solids Struct. 2017): a bar
//! on every edge, a rotational spring on every edge between two faces.

use crate::crease::{CreaseKind, CreasePattern};
use crate::profile::Material;
use glam::DVec3;

/// The sheet's stiffness, from its material profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SheetStiffness {
    /// Thickness `t`, mm.
    pub thickness_mm: f64,
    /// Young's modulus `E`, N/mm^2 (MPa).
    pub youngs_modulus_mpa: f64,
    /// Poisson's ratio `nu`.
    pub poisson_ratio: f64,
    /// Fold stiffness of a scored crease per mm of its length, N mm / rad / mm.
    pub crease_stiffness: f64,
}

/// The bending hinge's constant `C_B` of Filipov et al. 2017 (their fit to shell models).
const BENDING_CONSTANT: f64 = 0.6;

impl SheetStiffness {
    /// The stiffness of a material profile.
    pub fn of(material: &Material) -> SheetStiffness {
        SheetStiffness {
            thickness_mm: material.thickness_mm,
            youngs_modulus_mpa: material.youngs_modulus_mpa,
            poisson_ratio: material.poisson_ratio,
            crease_stiffness: material.crease_stiffness,
        }
    }

    /// The plate's bending stiffness `D = E t^3 / 12 (1 - nu^2)`, N mm.
    pub fn plate_bending(&self) -> f64 {
        let t = self.thickness_mm;
        self.youngs_modulus_mpa * t * t * t / (12.0 * (1.0 - self.poisson_ratio.powi(2)))
    }

    /// The rotational stiffness of a facet's bending hinge of length `d` (N mm / rad): Filipov
    /// 2017's `C_B D (d / t)^(1/3)`.
    pub fn facet_bending(&self, d: f64) -> f64 {
        BENDING_CONSTANT * self.plate_bending() * (d / self.thickness_mm).cbrt()
    }
}

/// A bar: an edge that keeps its length, `E A / L0` stiff.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bar {
    /// Its two vertices.
    pub v: [usize; 2],
    /// Its flat length, mm.
    pub rest: f64,
    /// Axial stiffness `E A / L0`, N/mm.
    pub stiffness: f64,
}

/// A rotational spring on an edge between two faces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hinge {
    /// The crease it sits on (index into the pattern's creases).
    pub crease: usize,
    /// `[u, w, c, d]` of [`super::dihedral`].
    pub v: [usize; 4],
    /// The designed fold angle, radians (valley > 0).
    pub fold: f64,
    /// Rotational stiffness, N mm / rad.
    pub stiffness: f64,
    /// A facet bending (almost flat crease) rather than a scored crease.
    pub bending: bool,
    /// On a fin (a face of the tucked blank space on either side).
    pub fin: bool,
}

/// How a bar measures its stretch (its energy is `1/2 E A L0 e^2`, so both agree to first order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BarStrain {
    /// `e = (L - L0) / L0`: the fold path's.
    Engineering,
    /// Green-Lagrange `e = (L^2 - L0^2) / (2 L0^2)`: MERLIN2's linear elastic bar (Liu and
    /// Paulino 2017), so a load analysis can be compared with it.
    Green,
}

/// The structure: its unstrained vertices, its bars and its hinges.
#[derive(Debug, Clone, PartialEq)]
pub struct Structure {
    /// Where nothing is strained, mm: the flat sheet for the fold path, the folded form for a
    /// load analysis.
    pub rest: Vec<DVec3>,
    /// One bar per edge, in crease order.
    pub bars: Vec<Bar>,
    /// One hinge per edge between two faces, in crease order.
    pub hinges: Vec<Hinge>,
    /// The faces (vertex ids, counter-clockwise in the crease pattern).
    pub faces: Vec<[usize; 3]>,
    /// How the bars measure stretch.
    pub strain: BarStrain,
}

impl Structure {
    /// The structure of a crease pattern made of a sheet of the given stiffness. Each face gives
    /// a third of its volume to each of its edges (`A L0 = t area / 3` summed over the faces on
    /// the edge), so the bars together hold the sheet's volume.
    pub fn new(pattern: &CreasePattern, sheet: &SheetStiffness) -> Structure {
        let flat: Vec<DVec3> = pattern.cp.iter().map(|p| p.extend(0.0)).collect();
        let area = |f: usize| {
            let [a, b, c] = pattern.face2(f);
            0.5 * crate::geometry::frame::cross2(b - a, c - a).abs()
        };
        let mut bars = Vec::with_capacity(pattern.creases.len());
        let mut hinges = Vec::new();
        for (k, crease) in pattern.creases.iter().enumerate() {
            let [a, b] = crease.v;
            let rest = flat[a].distance(flat[b]);
            let faces: &[usize] = if crease.faces[0] == crease.faces[1] {
                &crease.faces[..1]
            } else {
                &crease.faces
            };
            let volume: f64 =
                faces.iter().map(|&f| area(f)).sum::<f64>() * sheet.thickness_mm / 3.0;
            bars.push(Bar {
                v: crease.v,
                rest,
                stiffness: sheet.youngs_modulus_mpa * volume / (rest * rest),
            });
            if faces.len() == 2 {
                let [u, w] = crease.v;
                let other = |f: usize| {
                    *pattern.faces[f]
                        .v
                        .iter()
                        .find(|&&x| x != u && x != w)
                        .expect("a face has a third vertex")
                };
                let bending = crease.kind == CreaseKind::Flat;
                hinges.push(Hinge {
                    crease: k,
                    v: [u, w, other(crease.faces[0]), other(crease.faces[1])],
                    fold: crease.fold,
                    stiffness: if bending {
                        sheet.facet_bending(rest)
                    } else {
                        sheet.crease_stiffness * rest
                    },
                    bending,
                    fin: crease.faces.iter().any(|&f| {
                        matches!(
                            pattern.faces[f].origin,
                            crate::crease::FaceOrigin::Fin { .. }
                        )
                    }),
                });
            }
        }
        Structure {
            rest: flat,
            bars,
            hinges,
            faces: pattern.faces.iter().map(|f| f.v).collect(),
            strain: BarStrain::Engineering,
        }
    }

    /// The hinge's four points in a state.
    pub fn hinge_points(&self, hinge: &Hinge, x: &[DVec3]) -> super::dihedral::HingePoints {
        hinge.v.map(|v| x[v])
    }
}
