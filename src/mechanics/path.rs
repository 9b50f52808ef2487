//! The fold path: the creases' rest angles driven from flat to the design's fold angles, each
//! increment solved from the last, so every state is one sheet.

use super::MechanicsError;
use super::contact::watched_pairs;
pub use super::order::FoldOrder;
use super::solve::Supports;
use super::structure::{SheetStiffness, Structure};
use super::walk::Walker;
use crate::crease::{CreaseKind, CreasePattern};
use crate::spatial::BoxIndex;
use crate::tuck::contact::{Contact, triangle_contact};
use glam::{DMat3, DVec3};

/// Increments of a path unless asked otherwise (a state every 5 %, 21 with the flat sheet).
pub const DEFAULT_STATES: usize = 20;
/// The most increments a path may have (work is bounded before it starts).
pub const MAX_STATES: usize = 200;

/// One state of the path.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldState {
    /// How far folded: the rest angles are this percentage of the design's fold angles.
    pub percent: f64,
    /// Every vertex, mm, placed so the centre face sits where the folded form has it.
    pub positions: Vec<DVec3>,
    /// Every crease's fold angle, radians (0 for the outline).
    pub angles: Vec<f64>,
    /// The largest edge strain `|L / L0 - 1|`.
    pub max_strain: f64,
    /// The largest bending of a facet (an almost flat crease's angle off its rest), radians.
    pub max_bending: f64,
    /// Vertex-face pairs (sharing no vertex) nearer than the sheet's thickness: faces touch.
    pub touching: usize,
    /// Face pairs sharing no vertex that pass through each other.
    pub crossings: usize,
}

/// The whole path, flat to folded.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldPath {
    /// The order its creases fold in.
    pub order: FoldOrder,
    /// States from 0 % to 100 %, the first the flat sheet.
    pub states: Vec<FoldState>,
    /// The largest edge strain over the path.
    pub max_strain: f64,
    /// The largest facet bending over the path, radians.
    pub max_bending: f64,
    /// The largest step back of a mountain or valley crease's angle over the path, radians.
    pub max_reversal: f64,
    /// How far the last state's vertices are from the designed folded form, mm (largest).
    pub final_distance_mm: f64,
    /// Newton steps over the path.
    pub newton_steps: usize,
}

/// How far the designed folded form may be from the last state, mm.
pub const FOLDED_FORM_TOL_MM: f64 = 0.1;

impl FoldPath {
    /// Whether it ends in the designed folded form and no faces cross on the way.
    pub fn reaches_folded_form(&self) -> bool {
        self.final_distance_mm <= FOLDED_FORM_TOL_MM && self.states.iter().all(|s| s.crossings == 0)
    }

    /// Smaller is better: reaching the folded form first, then the least strain.
    fn rank(&self) -> (bool, f64) {
        (!self.reaches_folded_form(), self.max_strain)
    }
}

/// The face the path holds still: the one nearest the centre of the crease pattern.
fn centre_face(pattern: &CreasePattern) -> usize {
    let centre = |f: usize| pattern.face2(f).iter().copied().sum::<glam::DVec2>() / 3.0;
    (0..pattern.faces.len())
        .min_by(|&a, &b| {
            centre(a)
                .length()
                .total_cmp(&centre(b).length())
                .then(a.cmp(&b))
        })
        .expect("a crease pattern has faces")
}

/// An orthonormal frame of a triangle: first edge, in-plane normal to it, face normal.
fn frame(t: [DVec3; 3]) -> DMat3 {
    let e1 = (t[1] - t[0]).normalize();
    let e3 = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
    DMat3::from_cols(e1, e3.cross(e1), e3)
}

/// The largest edge strain a path should need.
pub const STRAIN_GOAL: f64 = 0.01;

/// The fold path of a pattern: fins last first (as a person folds), then all together when
/// that falls short; the first that ends in the folded form with no faces crossing and under
/// [`STRAIN_GOAL`] is kept, else the best found (ending there first, then the least strain).
pub fn fold_path(
    pattern: &CreasePattern,
    sheet: &SheetStiffness,
    increments: usize,
) -> Result<FoldPath, MechanicsError> {
    let has_fins = pattern
        .faces
        .iter()
        .any(|f| matches!(f.origin, crate::crease::FaceOrigin::Fin { .. }));
    let orders: &[FoldOrder] = if has_fins {
        &[FoldOrder::FinsLast, FoldOrder::Together]
    } else {
        &[FoldOrder::Together]
    };
    let mut best: Option<FoldPath> = None;
    let mut failure = None;
    for &order in orders {
        match fold_path_in(pattern, sheet, increments, order) {
            Ok(p) => {
                let done = p.reaches_folded_form() && p.max_strain <= STRAIN_GOAL;
                if best.as_ref().is_none_or(|b| p.rank() < b.rank()) {
                    best = Some(p);
                }
                if done {
                    break;
                }
            }
            Err(e) => failure = failure.or(Some(e)),
        }
    }
    best.ok_or_else(|| failure.expect("a path or its failure"))
}

/// The fold path of a pattern in `increments` equal steps of the rest angles, in one order.
pub fn fold_path_in(
    pattern: &CreasePattern,
    sheet: &SheetStiffness,
    increments: usize,
    order: FoldOrder,
) -> Result<FoldPath, MechanicsError> {
    if increments == 0 || increments > MAX_STATES {
        return Err(MechanicsError::States {
            asked: increments,
            max: MAX_STATES,
        });
    }
    let structure = Structure::new(pattern, sheet);
    let root = centre_face(pattern);
    let face = structure.faces[root];
    // Work in a frame with the centre face's first edge along x from the origin.
    let to_work = frame(face.map(|v| structure.rest[v])).transpose();
    let origin = structure.rest[face[0]];
    let flat: Vec<DVec3> = structure
        .rest
        .iter()
        .map(|p| to_work * (*p - origin))
        .collect();
    let supports = Supports::statically_determinate(flat.len(), face);
    let (lo, hi) = pattern.bbox_cp();
    let walker = Walker {
        structure: &structure,
        supports,
        scale: (hi - lo).length().max(1.0),
        contact_stiffness: structure
            .bars
            .iter()
            .map(|b| b.stiffness)
            .fold(0.0, f64::max),
        range: 2.0 * sheet.thickness_mm,
        order,
    };
    let near = vec![0.0; structure.hinges.len()];
    let (walked, steps) = walker.walk(flat, near, 0.0, 100.0, increments)?;
    let states: Vec<FoldState> = walked
        .iter()
        .map(|(percent, x, near)| state(pattern, &structure, sheet, x, near, *percent, root))
        .collect();
    let last = states.last().expect("a path has states");
    let final_distance_mm = last
        .positions
        .iter()
        .zip(&pattern.folded)
        .map(|(a, b)| a.distance(*b))
        .fold(0.0, f64::max);
    Ok(FoldPath {
        order,
        max_strain: states.iter().map(|s| s.max_strain).fold(0.0, f64::max),
        max_bending: states.iter().map(|s| s.max_bending).fold(0.0, f64::max),
        max_reversal: reversal(pattern, &states),
        final_distance_mm,
        newton_steps: steps,
        states,
    })
}

/// The largest step back of a mountain or valley crease's angle against its direction.
fn reversal(pattern: &CreasePattern, states: &[FoldState]) -> f64 {
    let mut worst = 0.0f64;
    for (c, crease) in pattern.creases.iter().enumerate() {
        if !matches!(crease.kind, CreaseKind::Mountain | CreaseKind::Valley) {
            continue;
        }
        let sign = crease.fold.signum();
        let mut best = f64::NEG_INFINITY;
        for s in states {
            let a = sign * s.angles[c];
            best = best.max(a);
            worst = worst.max(best - a);
        }
    }
    worst
}

/// A state as reported: placed like the folded form, measured.
fn state(
    pattern: &CreasePattern,
    structure: &Structure,
    sheet: &SheetStiffness,
    x: &[DVec3],
    near: &[f64],
    percent: f64,
    root: usize,
) -> FoldState {
    let face = structure.faces[root];
    let here = face.map(|v| x[v]);
    let there = face.map(|v| pattern.folded[v]);
    let rot = frame(there) * frame(here).transpose();
    let positions: Vec<DVec3> = x.iter().map(|p| rot * (*p - here[0]) + there[0]).collect();
    let mut angles = vec![0.0; pattern.creases.len()];
    let mut max_bending = 0.0f64;
    for (h, hinge) in structure.hinges.iter().enumerate() {
        angles[hinge.crease] = near[h];
        if hinge.bending {
            max_bending = max_bending.max((near[h] - hinge.fold * percent / 100.0).abs());
        }
    }
    let max_strain = structure
        .bars
        .iter()
        .map(|b| (x[b.v[0]].distance(x[b.v[1]]) / b.rest - 1.0).abs())
        .fold(0.0, f64::max);
    let (touching, crossings) = meetings(structure, &positions, sheet.thickness_mm);
    FoldState {
        percent,
        positions,
        angles,
        max_strain,
        max_bending,
        touching,
        crossings,
    }
}

/// Vertex-face pairs nearer than `near` and face pairs that cross, among those sharing no vertex.
fn meetings(structure: &Structure, x: &[DVec3], near: f64) -> (usize, usize) {
    let touching = watched_pairs(structure, x, near).len();
    let tris: Vec<[DVec3; 3]> = structure.faces.iter().map(|f| f.map(|v| x[v])).collect();
    let index = BoxIndex::new(tris.iter().map(|t| {
        (
            t[0].min(t[1]).min(t[2]).to_array(),
            t[0].max(t[1]).max(t[2]).to_array(),
        )
    }));
    let (lo, hi) = x
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(l, h), p| {
            (l.min(*p), h.max(*p))
        });
    let tol = 1e-7 * (hi - lo).length().max(1.0);
    let mut crossings = 0;
    for (a, t) in tris.iter().enumerate() {
        let (lo, hi) = (t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2]));
        for b in index.meeting(lo.to_array(), hi.to_array()) {
            let shares = structure.faces[a]
                .iter()
                .any(|v| structure.faces[b].contains(v));
            if b > a && !shares && triangle_contact(t, &tris[b], tol) == Contact::Cross {
                crossings += 1;
            }
        }
    }
    (touching, crossings)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern_of(sample: &str) -> CreasePattern {
        let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
        let design = crate::design::load(std::path::Path::new(&file)).unwrap();
        crate::build(&design, &crate::ModelOptions::default())
            .unwrap()
            .pattern
    }

    fn polypropylene() -> SheetStiffness {
        SheetStiffness::of(&crate::profile::material("polypropylene-0.75mm").unwrap())
    }

    /// The samples whose path meets every goal: it ends in the folded form (within 0.1 mm), no
    /// faces cross, no edge strains 1 %.
    #[test]
    fn the_paths_of_the_samples_reach_the_folded_form_as_one_sheet() {
        for sample in ["stool", "dome", "flap-quad", "quad-blank-odd"] {
            let pattern = pattern_of(sample);
            let path = fold_path(&pattern, &polypropylene(), DEFAULT_STATES).unwrap();
            assert_eq!(path.states.len(), DEFAULT_STATES + 1);
            assert!(
                path.reaches_folded_form(),
                "{sample}: {}",
                path.final_distance_mm
            );
            assert!(
                path.max_strain < 0.01,
                "{sample}: strain {}",
                path.max_strain
            );
            // The first state is the flat sheet, moved rigidly.
            let flat = &path.states[0];
            assert!(flat.max_strain < 1e-12 && flat.angles.iter().all(|a| a.abs() < 1e-12));
            let last = path.states.last().unwrap();
            for (c, crease) in pattern.creases.iter().enumerate() {
                assert!(
                    (last.angles[c] - crease.fold).abs() < 1e-6,
                    "{sample} crease {c}"
                );
            }
        }
    }

    #[test]
    fn the_stool_folds_its_fins_last() {
        let path = fold_path(&pattern_of("stool"), &polypropylene(), DEFAULT_STATES).unwrap();
        assert_eq!(path.order, FoldOrder::FinsLast);
        // Folding everything together locks the fins half way (measured: the tip creases stop
        // at 76 of 180 degrees).
        let together = fold_path_in(
            &pattern_of("stool"),
            &polypropylene(),
            DEFAULT_STATES,
            FoldOrder::Together,
        )
        .unwrap();
        assert!(!together.reaches_folded_form());
    }

    #[test]
    fn a_path_has_a_bounded_number_of_states() {
        let pattern = pattern_of("dome");
        for n in [0, MAX_STATES + 1] {
            assert!(matches!(
                fold_path(&pattern, &polypropylene(), n),
                Err(MechanicsError::States { .. })
            ));
        }
    }
}
