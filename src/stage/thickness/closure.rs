//! Rigid prisms folded about hinges: the closure of the faces round an interior vertex.
//!
//! The flat sheet occupies `z` in `[-t, 0]`, its front at `z = 0`. A scored crease hinges on
//! the surface at its concave side (a valley on the front, a mountain on the back), along its
//! score line; a double score is two hinges, each at its own line, each folded half the angle;
//! a crease that is not scored does not fold. Walking the faces round a vertex and folding each
//! about the hinges crossed must bring the first face back onto itself: the loop's transform
//! is the identity. Its translation at the vertex is the misfit the sheet must take up by
//! bending (Belcastro and Hull's loop condition, with the axes where the thick sheet has them).

use super::sheet::{Ring, Sheet};
use glam::{DMat3, DVec2, DVec3};

/// A rigid motion `x -> rotation x + translation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// The rotation.
    pub rotation: DMat3,
    /// The translation, mm.
    pub translation: DVec3,
}

impl Motion {
    /// No motion.
    pub const IDENTITY: Motion = Motion {
        rotation: DMat3::IDENTITY,
        translation: DVec3::ZERO,
    };

    /// The rotation by `angle` (right-handed) about the line through `point` along `axis`
    /// (a unit vector).
    pub fn about(point: DVec3, axis: DVec3, angle: f64) -> Motion {
        let rotation = DMat3::from_axis_angle(axis, angle);
        Motion {
            rotation,
            translation: point - rotation * point,
        }
    }

    /// `self` after `then` (`x -> self(then(x))`).
    pub fn then(&self, then: &Motion) -> Motion {
        Motion {
            rotation: self.rotation * then.rotation,
            translation: self.rotation * then.translation + self.translation,
        }
    }

    /// Where it takes `x`.
    pub fn apply(&self, x: DVec3) -> DVec3 {
        self.rotation * x + self.translation
    }
}

/// One hinge line in the flat sheet: a point on it (in the surface it hinges on), its unit
/// direction in the sheet, and the angle it folds by (radians, valley > 0: the left of
/// `direction` turns towards the front, +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hinge {
    /// A point of the line, mm.
    pub point: DVec3,
    /// Unit direction, in the sheet's plane.
    pub direction: DVec3,
    /// Fold angle, radians.
    pub angle: f64,
}

/// How a crease folds in the thick sheet: its hinge lines as offsets from the crease line along
/// its unit normal (`perp` of `a -> b`), mm, and what each folds by. Empty: it does not fold.
#[derive(Debug, Clone, PartialEq)]
pub struct CreaseHinges {
    /// The surface the hinges lie on: `0` (front) or `-t` (back).
    pub z: f64,
    /// (offset from the crease line, fold angle) of each hinge.
    pub lines: Vec<(f64, f64)>,
}

impl CreaseHinges {
    /// A crease that does not fold.
    pub fn none() -> CreaseHinges {
        CreaseHinges {
            z: 0.0,
            lines: Vec::new(),
        }
    }
}

/// The misfit at one interior vertex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Misfit {
    /// Where the loop takes the vertex (on the sheet's middle surface) minus where it was, mm,
    /// in the frame of the ring's last face.
    pub gap: DVec3,
    /// The loop's rotation angle, radians (0 where every crease at the vertex folds as designed).
    pub rotation: f64,
}

impl Misfit {
    /// How far the sheet misses closing, mm.
    pub fn mm(&self) -> f64 {
        self.gap.length()
    }
}

/// The hinges crossed from the face clockwise of crease `i` at vertex `v` to the face
/// counter-clockwise of it, in the order they are crossed, each with the index of its line in
/// `hinges.lines`.
fn crossed(sheet: &Sheet, i: usize, v: usize, hinges: &CreaseHinges) -> Vec<(Hinge, usize)> {
    let [a, b] = sheet.ends[i];
    let normal = (sheet.points[b] - sheet.points[a]).perp().normalize();
    let u = sheet.direction(i, v);
    let origin = sheet.points[v];
    let mut lines: Vec<(DVec2, f64, usize)> = hinges
        .lines
        .iter()
        .enumerate()
        .map(|(j, &(offset, angle))| (origin + normal * offset, angle, j))
        .collect();
    // The face ahead is on the left of `u`: the hinge nearest the face behind is crossed first.
    lines.sort_by(|p, q| {
        u.perp_dot(p.0 - origin)
            .total_cmp(&u.perp_dot(q.0 - origin))
    });
    lines
        .into_iter()
        .map(|(p, angle, j)| {
            (
                Hinge {
                    point: p.extend(hinges.z),
                    direction: u.extend(0.0),
                    angle,
                },
                j,
            )
        })
        .collect()
}

/// Carry `motion` across crease `i` from its end `v` (into the face on the left of the
/// direction from `v`), calling `each` with every hinge line crossed (its index in
/// `hinges.lines`) and `d position / d offset` of the points beyond it: moving the axis by
/// `normal ds` adds `(I - R) normal ds` after the motions before.
pub fn fold_across(
    sheet: &Sheet,
    i: usize,
    v: usize,
    hinges: &CreaseHinges,
    motion: &mut Motion,
    mut each: impl FnMut(usize, DVec3),
) {
    let [a, b] = sheet.ends[i];
    let normal = (sheet.points[b] - sheet.points[a])
        .perp()
        .normalize()
        .extend(0.0);
    for (hinge, j) in crossed(sheet, i, v, hinges) {
        let m = Motion::about(hinge.point, hinge.direction, hinge.angle);
        each(j, motion.rotation * (normal - m.rotation * normal));
        *motion = motion.then(&m);
    }
}

/// The loop round `ring` with the hinges where `hinges` put them: the misfit, and its
/// derivative with respect to each hinge line's offset (`[k][j]`: line `j` of
/// `ring.creases[k]`; exact, the gap is linear in the offsets).
pub fn around(
    sheet: &Sheet,
    ring: &Ring,
    hinges: &[CreaseHinges],
    thickness: f64,
) -> (Misfit, Vec<Vec<DVec3>>) {
    let v = ring.vertex;
    let mut loop_motion = Motion::IDENTITY;
    let mut gradient: Vec<Vec<DVec3>> = ring
        .creases
        .iter()
        .map(|&i| vec![DVec3::ZERO; hinges[i].lines.len()])
        .collect();
    for (k, &i) in ring.creases.iter().enumerate() {
        fold_across(sheet, i, v, &hinges[i], &mut loop_motion, |j, g| {
            gradient[k][j] = g
        });
    }
    let centre = sheet.points[v].extend(-0.5 * thickness);
    let r = loop_motion.rotation;
    // atan2 of the skew and symmetric parts: accurate near 0, where acos of the trace is not.
    let sin = 0.5
        * DVec3::new(
            r.y_axis.z - r.z_axis.y,
            r.z_axis.x - r.x_axis.z,
            r.x_axis.y - r.y_axis.x,
        )
        .length();
    let cos = 0.5 * (r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0);
    let rotation = sin.atan2(cos);
    (
        Misfit {
            gap: loop_motion.apply(centre) - centre,
            rotation,
        },
        gradient,
    )
}
