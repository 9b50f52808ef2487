//! A folded part under a load: the weight spread over its top faces, the floor under its
//! lowest vertices, the equilibrium path followed (MGDCM) to the load or to a limit point.
//!
//! The part is [`Structure::folded_part`]. The analysis frame is the design's, turned about
//! `z` only when two feet must lie on an axis to hold the part still on a sliding floor.

use super::MechanicsError;
use super::contact::{ContactPair, watched_pairs};
use super::follow::{Equilibrium, Problem, Stepping, follow, linear_response};
use super::part::PanelBending;
use super::solve::Supports;
use super::structure::{SheetStiffness, Structure};
use crate::crease::CreasePattern;
use glam::{DMat3, DVec3};
use thiserror::Error;

/// Standard gravity, N per kg.
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// The paper's load: the stool held a 13 kg child.
pub const DEFAULT_KG: f64 = 13.0;
/// How far a vertex may be from a face's plane in the folded form to be watched for contact,
/// in sheet thicknesses.
const CONTACT_RANGE_T: f64 = 10.0;
/// The first increment's share of the load (MERLIN2's initial load factor).
const FIRST_INCREMENT: f64 = 0.05;
/// The largest share of the load one increment may add.
const MAX_LOAD_STEP: f64 = 0.1;
/// The most increments of a path.
const MAX_INCREMENTS: usize = 400;
/// Increments past a limit point (the curve's fall).
const PAST_LIMIT: usize = 10;
/// Creases and faces reported as the most strained.
pub const MOST_STRAINED: usize = 5;

/// How the floor holds the feet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Feet {
    /// Frictionless: held vertically, free to slide (two held just enough to stop the part
    /// sliding or spinning as a whole).
    Sliding,
    /// Held in every direction.
    Pinned,
    /// Coulomb friction `mu`: held while the sideways force is under `mu` times the foot's
    /// share of the weight, then sliding against `mu` times it.
    Friction(f64),
}

impl Feet {
    /// The name in the report.
    pub fn as_str(&self) -> &'static str {
        match self {
            Feet::Sliding => "sliding",
            Feet::Pinned => "pinned",
            Feet::Friction(_) => "friction",
        }
    }
}

/// A load analysis that cannot be set up.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LoadError {
    /// The load is not a positive number of newtons.
    #[error("the load must be a positive number of newtons ({0} N given)")]
    Load(f64),
    /// A friction coefficient that is negative or not finite.
    #[error("the friction coefficient must be 0 or more ({0} given)")]
    Friction(f64),
    /// The lowest vertices cannot hold the part up.
    #[error(
        "the part does not stand: its {0} lowest vertices do not span a floor (it needs 3 not in a line)"
    )]
    DoesNotStand(usize),
    /// The path could not be followed.
    #[error(transparent)]
    Mechanics(#[from] MechanicsError),
}

/// What is analysed, in the analysis frame.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCase {
    /// The folded part (its `rest` is the folded form).
    pub structure: Structure,
    /// The loaded vertices and each one's share of the load (summing to 1).
    pub loaded: Vec<(usize, f64)>,
    /// The vertices standing on the floor.
    pub feet: Vec<usize>,
    /// The fixed coordinates on a sliding floor (feet held vertically, two held sideways).
    pub sliding: Supports,
    /// The fixed coordinates on a pinned floor.
    pub pinned: Supports,
    /// The load, N.
    pub load_n: f64,
    /// Watched vertex-face contacts (empty without contact).
    pub contacts: Vec<ContactPair>,
    /// Their penalty stiffness, N/mm.
    pub contact_stiffness: f64,
    /// The part's size, mm.
    pub scale: f64,
}

/// A crease's turn under the load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreaseTurn {
    /// The crease (index into the pattern's creases).
    pub crease: usize,
    /// Its angle's change from the folded form, radians.
    pub turn: f64,
    /// The moment it carries, N mm.
    pub moment_nmm: f64,
}

/// A face's strain under the load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceStrain {
    /// The face.
    pub face: usize,
    /// Its edges' largest strain `|L / L0 - 1|`.
    pub strain: f64,
    /// Its strain energy (half of each of its bars' and hinges'), N mm.
    pub energy_nmm: f64,
}

/// What the analysis found.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadAnalysis {
    /// The load asked for, N.
    pub load_n: f64,
    /// The floor.
    pub feet: Feet,
    /// The mean downward displacement of the loaded vertices under the linear response, mm.
    pub linear_deflection_mm: f64,
    /// The same at the load on the followed path; `None` when the part collapses first.
    pub deflection_mm: Option<f64>,
    /// The load at the limit point, N, when it comes before the load asked for.
    pub collapse_load_n: Option<f64>,
    /// The load where friction feet began to slide, N.
    pub slip_load_n: Option<f64>,
    /// The path: (load N, deflection mm), from the unloaded part.
    pub path: Vec<[f64; 2]>,
    /// Every vertex at the end (at the load, else at the limit point), analysis frame, mm.
    pub end: Vec<DVec3>,
    /// Every face's strain there.
    pub faces: Vec<FaceStrain>,
    /// The most turned scored creases there, most first.
    pub creases: Vec<CreaseTurn>,
    /// Linear solves over the path.
    pub iterations: usize,
}

impl LoadAnalysis {
    /// Whether the part carries the load.
    pub fn holds(&self) -> bool {
        self.deflection_mm.is_some()
    }
}

/// The load case of a folded pattern: `load_n` spread by area over its top faces, the floor
/// under its lowest vertices.
pub fn case(
    pattern: &CreasePattern,
    sheet: &SheetStiffness,
    panel: PanelBending,
    load_n: f64,
    contact: bool,
) -> Result<LoadCase, LoadError> {
    if !(load_n.is_finite() && load_n > 0.0) {
        return Err(LoadError::Load(load_n));
    }
    let mut structure = Structure::folded_part(pattern, sheet, panel);
    let x = &structure.rest;
    let (lo, hi) = x
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(l, h), p| {
            (l.min(*p), h.max(*p))
        });
    let scale = (hi - lo).length().max(1.0);
    let level = 1e-7 * scale;
    let feet: Vec<usize> = (0..x.len()).filter(|&v| x[v].z <= lo.z + level).collect();
    let loaded = top_shares(&structure, hi.z - level);
    // Two feet far apart hold the part still sideways; turn the frame so they lie on an axis.
    let a = feet[0];
    let b = *feet
        .iter()
        .max_by(|&&p, &&q| x[p].distance(x[a]).total_cmp(&x[q].distance(x[a])))
        .expect("a lowest vertex");
    let spread = feet
        .iter()
        .map(|&c| (x[b] - x[a]).cross(x[c] - x[a]).length())
        .fold(0.0, f64::max);
    if spread <= 1e-9 * scale * scale {
        return Err(LoadError::DoesNotStand(feet.len()));
    }
    let ab = x[b] - x[a];
    let along_y = ab.x.abs() <= 1e-12 * scale;
    if !along_y && ab.y.abs() > 1e-12 * scale {
        let turn = DMat3::from_rotation_z(-ab.y.atan2(ab.x));
        structure.rest = structure.rest.iter().map(|p| turn * *p).collect();
    }
    let n = structure.rest.len();
    let mut sliding = vec![true; 3 * n];
    let mut pinned = vec![true; 3 * n];
    for &f in &feet {
        sliding[3 * f + 2] = false;
        for axis in 0..3 {
            pinned[3 * f + axis] = false;
        }
    }
    sliding[3 * a] = false;
    sliding[3 * a + 1] = false;
    sliding[3 * b + if along_y { 0 } else { 1 }] = false;
    let contacts = if contact {
        watched_pairs(
            &structure,
            &structure.rest,
            CONTACT_RANGE_T * sheet.thickness_mm,
        )
    } else {
        Vec::new()
    };
    let contact_stiffness = structure
        .bars
        .iter()
        .map(|b| b.stiffness)
        .fold(0.0, f64::max);
    Ok(LoadCase {
        structure,
        loaded,
        feet,
        sliding: Supports { free: sliding },
        pinned: Supports { free: pinned },
        load_n,
        contacts,
        contact_stiffness,
        scale,
    })
}

/// Each top vertex's share of the load: the faces with every vertex at the top give a third of
/// their area to each; a part with no such face (a point on top) shares it among its top vertices.
fn top_shares(structure: &Structure, top: f64) -> Vec<(usize, f64)> {
    let x = &structure.rest;
    let mut share = vec![0.0; x.len()];
    for f in &structure.faces {
        if f.iter().all(|&v| x[v].z >= top) {
            let area = 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).length();
            for &v in f {
                share[v] += area / 3.0;
            }
        }
    }
    if share.iter().all(|&s| s == 0.0) {
        for (v, p) in x.iter().enumerate() {
            if p.z >= top {
                share[v] = 1.0;
            }
        }
    }
    let total: f64 = share.iter().sum();
    (0..x.len())
        .filter(|&v| share[v] > 0.0)
        .map(|v| (v, share[v] / total))
        .collect()
}

impl LoadCase {
    /// The load at load factor 1, 3 entries a vertex, N (downward on the top vertices).
    pub fn reference(&self) -> Vec<f64> {
        let mut f = vec![0.0; 3 * self.structure.rest.len()];
        for &(v, s) in &self.loaded {
            f[3 * v + 2] = -self.load_n * s;
        }
        f
    }

    /// The mean downward displacement of the loaded vertices in `x`, mm.
    pub fn deflection(&self, x: &[DVec3]) -> f64 {
        self.loaded
            .iter()
            .map(|&(v, _)| self.structure.rest[v].z - x[v].z)
            .sum::<f64>()
            / self.loaded.len() as f64
    }

    fn rest_angles(&self) -> Vec<f64> {
        self.structure.hinges.iter().map(|h| h.fold).collect()
    }

    fn problem<'a>(
        &'a self,
        rest: &'a [f64],
        supports: &'a Supports,
        reference: &'a [f64],
    ) -> Problem<'a> {
        Problem {
            structure: &self.structure,
            rest,
            contacts: &self.contacts,
            contact_stiffness: self.contact_stiffness,
            supports,
            reference,
            scale: self.scale,
        }
    }

    /// The support forces on the feet in equilibrium `eq` (fixed coordinates only), N.
    fn reactions(&self, problem: &Problem, eq: &Equilibrium) -> Vec<DVec3> {
        let load = super::energy::Load {
            rest: problem.rest,
            near: &eq.near,
            contacts: problem.contacts,
            contact_stiffness: problem.contact_stiffness,
            forces: &[],
        };
        let internal = super::energy::evaluate(problem.structure, &load, &eq.x, false).gradient;
        self.feet
            .iter()
            .map(|&f| {
                let at = |k: usize| internal[k] - eq.lambda * problem.reference[k];
                DVec3::new(at(3 * f), at(3 * f + 1), at(3 * f + 2))
            })
            .collect()
    }
}

/// How closely a path is followed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precision {
    /// A limit point refined and the curve followed past it.
    Full,
    /// The path up to the load or its highest point only (to compare designs).
    Coarse,
}

/// The analysis of a load case on a floor.
pub fn analyse(case: &LoadCase, feet: Feet) -> Result<LoadAnalysis, LoadError> {
    analyse_to(case, feet, Precision::Full)
}

/// The analysis of a load case on a floor, followed as closely as `precision` says.
pub fn analyse_to(
    case: &LoadCase,
    feet: Feet,
    precision: Precision,
) -> Result<LoadAnalysis, LoadError> {
    if let Feet::Friction(mu) = feet
        && !(mu.is_finite() && mu >= 0.0)
    {
        return Err(LoadError::Friction(mu));
    }
    let rest = case.rest_angles();
    let reference = case.reference();
    let stepping = Stepping {
        first: FIRST_INCREMENT,
        max_increments: MAX_INCREMENTS,
        target: 1.0,
        past_limit: match precision {
            Precision::Full => PAST_LIMIT,
            Precision::Coarse => 0,
        },
        max_step: MAX_LOAD_STEP,
        limit_refinements: match precision {
            Precision::Full => super::follow::LIMIT_REFINEMENTS,
            Precision::Coarse => 0,
        },
    };
    let start = Equilibrium::start(case.structure.rest.clone(), rest.clone());
    let supports = match feet {
        Feet::Sliding => &case.sliding,
        _ => &case.pinned,
    };
    let problem = case.problem(&rest, supports, &reference);
    let linear = linear_response(&problem, &start.x, &start.near)?;
    let mut linear_deflection = -mean_z(case, &linear);
    let mut followed = follow(&problem, start.clone(), &stepping)?;
    let mut slip_load_n = None;
    let mut points: Vec<(f64, Vec<DVec3>)> = Vec::new();
    if let Feet::Friction(mu) = feet {
        // Where the first foot's sideways force passes mu times its weight.
        let ratio = |eq: &Equilibrium| {
            case.reactions(&problem, eq)
                .iter()
                .map(|r| r.truncate().length() / r.z.max(1e-300))
                .fold(0.0, f64::max)
        };
        let slips = followed
            .points
            .iter()
            .skip(1)
            .position(|eq| ratio(eq) > mu)
            .map(|i| i + 1);
        if let Some(i) = slips {
            let before = &followed.points[i - 1];
            let after = &followed.points[i];
            let onset = if i == 1 {
                // Linear at first: the ratio is the same all along the first increment.
                Equilibrium::start(before.x.clone(), before.near.clone())
            } else {
                let (r0, r1) = (ratio(before), ratio(after));
                let t = ((mu - r0) / (r1 - r0)).clamp(0.0, 1.0);
                let lambda = before.lambda + t * (after.lambda - before.lambda);
                let pinned = Stepping {
                    target: lambda,
                    past_limit: 0,
                    ..stepping
                };
                let upto = follow(&problem, start.clone(), &pinned)?;
                upto.at_target.unwrap_or_else(|| before.clone())
            };
            // The friction forces grow with the load like the feet's weights did when they held.
            let held = case.reactions(&problem, if i == 1 { after } else { &onset });
            let lambda_held = if i == 1 { after.lambda } else { onset.lambda };
            let mut sliding_reference = reference.clone();
            for (&f, r) in case.feet.iter().zip(&held) {
                let side = r.truncate();
                if side.length() > 0.0 {
                    let push = side.normalize() * (mu * r.z / lambda_held);
                    sliding_reference[3 * f] += push.x;
                    sliding_reference[3 * f + 1] += push.y;
                }
            }
            let upto: Vec<(f64, Vec<DVec3>)> = followed
                .points
                .iter()
                .take_while(|eq| eq.lambda < onset.lambda)
                .map(|eq| (eq.lambda, eq.x.clone()))
                .collect();
            let problem = case.problem(&rest, &case.sliding, &sliding_reference);
            if i == 1 {
                let linear = linear_response(&problem, &onset.x, &onset.near)?;
                linear_deflection = -mean_z(case, &linear);
            }
            slip_load_n = Some(onset.lambda * case.load_n);
            let sliding = Stepping {
                first: FIRST_INCREMENT,
                ..stepping
            };
            let rest_of_path = follow(&problem, onset, &sliding)?;
            points = upto;
            followed = rest_of_path;
        }
    }
    points.extend(followed.points.iter().map(|eq| (eq.lambda, eq.x.clone())));
    let end = followed
        .at_target
        .as_ref()
        .or(followed.limit.as_ref())
        .unwrap_or_else(|| followed.points.last().expect("a path has points"));
    let mut path: Vec<[f64; 2]> = points
        .iter()
        .map(|(l, x)| [l * case.load_n, case.deflection(x)])
        .collect();
    if let Some(limit) = &followed.limit {
        // The refined limit point in its place on the curve.
        let at = [limit.lambda * case.load_n, case.deflection(&limit.x)];
        let k = path.iter().position(|p| p[1] > at[1]).unwrap_or(path.len());
        path.insert(k, at);
    }
    Ok(LoadAnalysis {
        load_n: case.load_n,
        feet,
        linear_deflection_mm: linear_deflection,
        deflection_mm: followed.at_target.as_ref().map(|eq| case.deflection(&eq.x)),
        collapse_load_n: followed
            .limit
            .as_ref()
            .filter(|_| followed.at_target.is_none())
            .map(|eq| eq.lambda * case.load_n),
        slip_load_n,
        path,
        faces: face_strains(case, &end.x, &end.near, &rest),
        creases: crease_turns(case, &end.near, &rest),
        end: end.x.clone(),
        iterations: followed.iterations,
    })
}

/// The deflection of the linear response alone (one solve; friction feet stick at first).
pub fn linear_deflection(case: &LoadCase, feet: Feet) -> Result<f64, LoadError> {
    let rest = case.rest_angles();
    let reference = case.reference();
    let start = Equilibrium::start(case.structure.rest.clone(), rest.clone());
    let supports = match feet {
        Feet::Sliding => &case.sliding,
        _ => &case.pinned,
    };
    let problem = case.problem(&rest, supports, &reference);
    let linear = linear_response(&problem, &start.x, &start.near)?;
    Ok(-mean_z(case, &linear))
}

fn mean_z(case: &LoadCase, u: &[DVec3]) -> f64 {
    case.loaded.iter().map(|&(v, _)| u[v].z).sum::<f64>() / case.loaded.len() as f64
}

/// Every face's largest edge strain and strain energy in `x`.
fn face_strains(case: &LoadCase, x: &[DVec3], near: &[f64], rest: &[f64]) -> Vec<FaceStrain> {
    let s = &case.structure;
    let mut faces: Vec<FaceStrain> = (0..s.faces.len())
        .map(|face| FaceStrain {
            face,
            strain: 0.0,
            energy_nmm: 0.0,
        })
        .collect();
    let mut on_edge: std::collections::HashMap<[usize; 2], Vec<usize>> = Default::default();
    for (f, v) in s.faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            on_edge.entry([a.min(b), a.max(b)]).or_default().push(f);
        }
    }
    for bar in &s.bars {
        let len = x[bar.v[0]].distance(x[bar.v[1]]);
        let strain = (len / bar.rest - 1.0).abs();
        let e = (len * len - bar.rest * bar.rest) / (2.0 * bar.rest * bar.rest);
        let energy = 0.5 * bar.stiffness * bar.rest * bar.rest * e * e;
        let key = [bar.v[0].min(bar.v[1]), bar.v[0].max(bar.v[1])];
        let around = on_edge.get(&key).map(Vec::as_slice).unwrap_or(&[]);
        for &f in around {
            faces[f].strain = faces[f].strain.max(strain);
            faces[f].energy_nmm += energy / around.len() as f64;
        }
    }
    for (h, hinge) in s.hinges.iter().enumerate() {
        let turn = super::dihedral::angle_near(&s.hinge_points(hinge, x), near[h]) - rest[h];
        let energy = 0.5 * hinge.stiffness * turn * turn;
        let key = [hinge.v[0].min(hinge.v[1]), hinge.v[0].max(hinge.v[1])];
        let around = on_edge.get(&key).map(Vec::as_slice).unwrap_or(&[]);
        for &f in around {
            faces[f].energy_nmm += energy / around.len() as f64;
        }
    }
    faces
}

/// The scored creases, most turned first.
fn crease_turns(case: &LoadCase, near: &[f64], rest: &[f64]) -> Vec<CreaseTurn> {
    let mut turns: Vec<CreaseTurn> = case
        .structure
        .hinges
        .iter()
        .enumerate()
        .filter(|(_, h)| !h.bending)
        .map(|(k, h)| CreaseTurn {
            crease: h.crease,
            turn: near[k] - rest[k],
            moment_nmm: h.stiffness * (near[k] - rest[k]),
        })
        .collect();
    turns.sort_by(|a, b| {
        b.turn
            .abs()
            .total_cmp(&a.turn.abs())
            .then(a.crease.cmp(&b.crease))
    });
    turns
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stool() -> CreasePattern {
        let file = format!("{}/samples/stool.toml", env!("CARGO_MANIFEST_DIR"));
        let design = crate::design::load(std::path::Path::new(&file)).unwrap();
        crate::build(&design, &crate::ModelOptions::default())
            .unwrap()
            .pattern
    }

    /// The sheet: E = 1500 MPa, nu = 0.4, t = 0.75 mm, crease stiffness `k`.
    fn sheet(k: f64) -> SheetStiffness {
        SheetStiffness {
            thickness_mm: 0.75,
            youngs_modulus_mpa: 1500.0,
            poisson_ratio: 0.4,
            crease_stiffness: k,
        }
    }

    /// The stool under 130 N without contact, crease stiffness `k`.
    fn stool_case(pattern: &CreasePattern, k: f64) -> LoadCase {
        case(pattern, &sheet(k), PanelBending::Filipov2017, 130.0, false).unwrap()
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    /// The stool under 130 N without contact (MERLIN2's case), as measured when it was built:
    /// (k, feet, linear mm, at the load mm or collapse N).
    #[test]
    fn the_stools_figures_stay_as_measured() {
        let pattern = stool();
        let table: [(f64, Feet, f64, Result<f64, f64>); 4] = [
            (0.1, Feet::Sliding, 14.9157, Err(21.4414)),
            (1.0, Feet::Sliding, 8.8241, Err(99.1295)),
            (10.0, Feet::Sliding, 2.6864, Ok(0.845170)),
            (1.0, Feet::Pinned, 7.3259, Ok(0.625736)),
        ];
        for (k, feet, linear, outcome) in table {
            let c = stool_case(&pattern, k);
            assert_eq!(c.feet.len(), 8);
            assert_eq!(c.loaded.len(), 17);
            let a = analyse(&c, feet).unwrap();
            let what = format!("k {k} {feet:?}: {a:?}");
            assert!(close(a.linear_deflection_mm, linear, 1e-5), "{what}");
            match outcome {
                Ok(d) => {
                    assert!(close(a.deflection_mm.unwrap(), d, 1e-5), "{what}");
                    assert!(a.collapse_load_n.is_none());
                }
                Err(n) => {
                    assert!(a.deflection_mm.is_none());
                    assert!(close(a.collapse_load_n.unwrap(), n, 1e-4), "{what}");
                    // The curve rises to the collapse load and falls past it.
                    let top = a.path.iter().map(|p| p[0]).fold(0.0, f64::max);
                    assert!(close(top, n, 1e-4) && a.path.last().unwrap()[0] < top);
                }
            }
            assert_eq!(a.path[0], [0.0, 0.0]);
        }
    }

    /// The stool's response has its D_8 symmetry: turned by 45 degrees, a vertex's displacement
    /// is its image's (pinned feet); on sliding feet, held still by two, the heights are.
    #[test]
    fn the_stools_response_is_symmetric() {
        let pattern = stool();
        let c = stool_case(&pattern, 1.0);
        let x0 = &c.structure.rest;
        // A vertex's image is the same corner of the next rotated copy of its face.
        use crate::crease::FaceOrigin;
        let next = |o: FaceOrigin| match o {
            FaceOrigin::Surface {
                triangle,
                copy,
                mirrored,
            } => FaceOrigin::Surface {
                triangle,
                copy: (copy + 1) % 8,
                mirrored,
            },
            FaceOrigin::Fin {
                fin,
                face,
                copy,
                mirrored,
            } => FaceOrigin::Fin {
                fin,
                face,
                copy: (copy + 1) % 8,
                mirrored,
            },
        };
        let mut image = vec![usize::MAX; x0.len()];
        for f in &pattern.faces {
            let g = pattern
                .faces
                .iter()
                .find(|g| g.origin == next(f.origin))
                .expect("every face has an image");
            for k in 0..3 {
                image[f.v[k]] = g.v[k];
            }
        }
        let turn = [1.0, -1.0]
            .map(|s| DMat3::from_rotation_z(s * std::f64::consts::FRAC_PI_4))
            .into_iter()
            .find(|t| (0..x0.len()).all(|v| x0[image[v]].distance(*t * x0[v]) < 1e-9))
            .expect("the images are the vertices turned by 45 degrees");
        for feet in [Feet::Pinned, Feet::Sliding] {
            let a = analyse(&c, feet).unwrap();
            let u: Vec<DVec3> = a.end.iter().zip(x0).map(|(p, q)| *p - *q).collect();
            let mut worst = 0.0f64;
            for (v, &w) in image.iter().enumerate() {
                let off = match feet {
                    Feet::Pinned => (turn * u[v] - u[w]).length(),
                    _ => (u[v].z - u[w].z).abs(),
                };
                worst = worst.max(off);
            }
            assert!(worst < 1e-6, "{feet:?}: {worst} mm");
        }
    }

    #[test]
    fn friction_holds_the_feet_until_it_cannot() {
        let pattern = stool();
        let c = stool_case(&pattern, 1.0);
        let pinned = analyse(&c, Feet::Pinned).unwrap();
        let sliding = analyse(&c, Feet::Sliding).unwrap();
        // The pinned feet need a sideways force of 0.059 to 0.070 of their weight.
        let held = analyse(&c, Feet::Friction(0.3)).unwrap();
        assert_eq!(held.deflection_mm, pinned.deflection_mm);
        assert!(held.slip_load_n.is_none());
        // Under 0.05 they slide from the start, against friction: stronger than sliding free.
        let slid = analyse(&c, Feet::Friction(0.05)).unwrap();
        assert_eq!(slid.slip_load_n, Some(0.0));
        let (free, rubbed) = (
            sliding.collapse_load_n.unwrap(),
            slid.collapse_load_n.unwrap(),
        );
        assert!(rubbed > free * 1.05, "{rubbed} {free}");
        assert!(matches!(
            analyse(&c, Feet::Friction(-1.0)),
            Err(LoadError::Friction(_))
        ));
    }

    #[test]
    fn a_load_must_be_positive() {
        let pattern = stool();
        for n in [0.0, -5.0, f64::NAN] {
            assert!(matches!(
                case(&pattern, &sheet(1.0), PanelBending::Filipov2017, n, false),
                Err(LoadError::Load(_))
            ));
        }
    }
}
