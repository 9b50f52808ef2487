//! Which side of the sheet is the outside of the folded shape: `sigma_out` of geometry S8.

use super::strip::Strip;
use glam::DVec3;
use serde::Serialize;

/// The outside of the surface (S8): the front where `sigma_out` is `+1`. `sigma_out` is the
/// sign of `V = sum n_area . (c_x, c_y, 0)` over all faces (CP-ccw normals, centroids), falling
/// back to `sum n_area.z` when `|V| <= 1e-9 A L` and to `+1` (front outside) when that vanishes
/// too.
///
/// Both sums are invariant under the rotations and (with the reversed vertex order of mirrored
/// copies) the mirrors of the 2N copies, so they are computed on the strip and scaled by 2N.
pub fn outside(strip: &Strip) -> Side {
    let copies = 2.0 * strip.frame().order() as f64;
    let (mut v, mut nz, mut area) = (0.0, 0.0, 0.0);
    for i in 2..=strip.last() {
        let [a, b, c] = strip.triangle3(i);
        let n_area = 0.5 * (b - a).cross(c - a);
        let centroid = (a + b + c) / 3.0;
        v += n_area.dot(DVec3::new(centroid.x, centroid.y, 0.0));
        nz += n_area.z;
        area += n_area.length();
    }
    let (v, nz, area) = (v * copies, nz * copies, area * copies);
    let sign = if v.abs() > 1e-9 * area * strip.scale() {
        v
    } else if nz.abs() > 1e-9 * area {
        nz
    } else {
        1.0
    };
    if sign > 0.0 { Side::Front } else { Side::Back }
}

/// A side of the sheet: the outside of the folded form (S8) and the side of the stock sheet a
/// job works on. The front is the CP seen from `+z`; the back is the reverse, after turning the
/// sheet over the flip axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The CP as drawn (seen from `+z`).
    Front,
    /// The reverse of the sheet.
    Back,
}

impl Side {
    /// `sigma_out` of S8-S11 for the outside on this side: +1 front, -1 back.
    pub fn sign(self) -> f64 {
        match self {
            Side::Front => 1.0,
            Side::Back => -1.0,
        }
    }

    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Front => "front",
            Side::Back => "back",
        }
    }
}
