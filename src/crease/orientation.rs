//! Which side of the sheet is the outside of the folded shape (geometry S8, orientation rule).

use super::mesh::{CreasePattern, FaceOrigin};
use glam::DVec3;
use serde::Serialize;

/// A side of the sheet. The front is the CP seen from `+z`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The CP as drawn (seen from `+z`).
    Front,
    /// The reverse of the sheet.
    Back,
}

impl Side {
    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Front => "front",
            Side::Back => "back",
        }
    }
}

/// `sigma_out` of S8 from the surface faces: the sign of
/// `V = sum n_area . (c_x, c_y, 0)`, falling back to `sum n_area.z` when `|V| <= 1e-9 A L`,
/// and to the front when that is zero too.
pub fn outside_side(pattern: &CreasePattern, scale: f64) -> Side {
    let mut v = 0.0;
    let mut nz = 0.0;
    let mut area = 0.0;
    for (f, face) in pattern.faces.iter().enumerate() {
        if !matches!(face.origin, FaceOrigin::Surface { .. }) {
            continue;
        }
        let [a, b, c] = pattern.face3(f);
        let n_area = 0.5 * (b - a).cross(c - a);
        let centroid = (a + b + c) / 3.0;
        v += n_area.dot(DVec3::new(centroid.x, centroid.y, 0.0));
        nz += n_area.z;
        area += n_area.length();
    }
    let sign = if v.abs() > 1e-9 * area * scale {
        v
    } else if nz.abs() > 1e-9 * area {
        nz
    } else {
        1.0
    };
    if sign > 0.0 { Side::Front } else { Side::Back }
}
