//! Which side of the sheet is the outside of the folded shape: `sigma_out` of geometry S8.

use super::strip::Strip;
use glam::DVec3;

/// `sigma_out` (S8) of the surface: the sign of `V = sum n_area . (c_x, c_y, 0)` over all faces
/// (CP-ccw normals, centroids), falling back to `sum n_area.z` when `|V| <= 1e-9 A L` and to
/// `+1` (front outside) when that vanishes too.
///
/// Both sums are invariant under the rotations and (with the reversed vertex order of mirrored
/// copies) the mirrors of the 2N copies, so they are computed on the strip and scaled by 2N.
pub fn outside_sign(strip: &Strip) -> f64 {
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
    if sign > 0.0 { 1.0 } else { -1.0 }
}
