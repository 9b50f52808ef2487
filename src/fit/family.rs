//! The shape families `fit` searches: each a few dimensionless parameters over a template design
//! (forward design, geometry S3, and edits, S4), written as design TOML so that what is scored
//! is exactly what the user gets.
//!
//! Lengths are written at a nominal size and scaled by one factor: every length of a design
//! scales (the tolerances are relative), so the proportion and the tucks are the family's
//! business and the size is one number.

use std::fmt::Write;

/// A family of shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Family {
    /// A flat seat (flat centre), corrugated walls going down to N feet, and two propagate edits
    /// that open a blank space between neighbouring wedges, tucked (the paper's stool).
    Stool,
    /// A developable dome, apex at the top (phi > 90 deg): a zig-zag crease pattern, no blank
    /// spaces.
    Dome,
    /// The dome's zig-zag opened upwards (phi < 90 deg): apex at the bottom, rim at the top.
    Bowl,
}

/// One parameter of a family: its name in the report and the design's comment, its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    /// Its name in the report and the design's comment.
    pub name: &'static str,
    /// Lowest value.
    pub lo: f64,
    /// Highest value.
    pub hi: f64,
    /// What it changes, one line.
    pub doc: &'static str,
}

const fn p(name: &'static str, lo: f64, hi: f64, doc: &'static str) -> Parameter {
    Parameter { name, lo, hi, doc }
}

const STOOL: [Parameter; 5] = [
    p(
        "wall_deg",
        95.0,
        170.0,
        "lean of the wall P1P3 from +z (free angle of step 3): more is a steeper, taller wall",
    ),
    p(
        "wall_stretch",
        0.5,
        1.6,
        "the ring spacing of the wall (rings 3-7) against the template",
    ),
    p(
        "foot_stretch",
        0.3,
        1.6,
        "the ring spacing of the feet and rim (rings 8-11)",
    ),
    p(
        "rim_peaks",
        0.5,
        3.0,
        "the outer rim's peaks (odd rings 9 and 11) against the rest of the feet",
    ),
    p(
        "tuck_size",
        0.3,
        2.2,
        "the two edits (P4, P6) that open the tucked blank space",
    ),
];

const DOME: [Parameter; 3] = [
    p(
        "phi_deg",
        92.0,
        170.0,
        "lean of P0P1 from +z: near 90 a flat cap, near 180 a tall dome",
    ),
    p(
        "ring_stretch",
        0.5,
        1.8,
        "the ring spacing against the template",
    ),
    p(
        "zigzag",
        0.6,
        1.4,
        "the first even radius against the template: the depth of the zig-zag",
    ),
];

const BOWL: [Parameter; 3] = [
    p(
        "phi_deg",
        10.0,
        88.0,
        "lean of P0P1 from +z: near 90 a shallow dish, small a deep bowl",
    ),
    DOME[1],
    DOME[2],
];

/// The bundled stool's radii (`samples/stool.toml`), the template of the stool family.
const STOOL_RADII: [f64; 11] = [
    71.67, 77.575, 97.52, 101.29, 122.84, 133.73, 147.55, 194.51, 178.73, 227.11, 234.31,
];
/// The bundled dome's radii (`samples/dome.toml`), the template of the dome and bowl.
const DOME_RADII: [f64; 9] = [40.0, 36.0, 81.8, 61.4, 121.6, 105.9, 142.6, 130.0, 179.5];
const DOME_BRANCH: [i8; 8] = [1, 1, 1, 1, 1, -1, 1, -1];
/// The stool's edits at their template size: (vertex, du, dv) in mm.
const STOOL_EDITS: [(usize, f64, f64); 2] = [(4, 6.71, -9.68), (6, 15.29, 1.1)];

/// The region the stool's edits open.
pub const STOOL_REGION: &str = "R:2-8";

/// A number as the design file writes it: rounded to 1e-6 mm (or deg), shortest form.
fn num(x: f64) -> String {
    let r = (x * 1e6).round() / 1e6;
    if r == 0.0 {
        "0.0".into()
    } else {
        format!("{r:?}")
    }
}

fn list(xs: impl IntoIterator<Item = String>) -> String {
    format!("[{}]", xs.into_iter().collect::<Vec<_>>().join(", "))
}

impl Family {
    /// Its name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Family::Stool => "stool",
            Family::Dome => "dome",
            Family::Bowl => "bowl",
        }
    }

    /// Its parameters.
    pub fn parameters(self) -> &'static [Parameter] {
        match self {
            Family::Stool => &STOOL,
            Family::Dome => &DOME,
            Family::Bowl => &BOWL,
        }
    }

    /// The blank regions a member opens, to be tucked.
    pub fn regions(self) -> &'static [&'static str] {
        match self {
            Family::Stool => &[STOOL_REGION],
            Family::Dome | Family::Bowl => &[],
        }
    }

    /// The `[shape]` table and the `[[edit]]` tables of the member with parameter `values`
    /// (one per parameter, in range), every length times `scale`.
    pub fn shape_text(self, order: usize, values: &[f64], scale: f64) -> String {
        let mut t = String::from("[shape]\n");
        let _ = writeln!(t, "order = {order}");
        match self {
            Family::Stool => {
                let (wall, wall_stretch, foot_stretch, rim, tuck) =
                    (values[0], values[1], values[2], values[3], values[4]);
                let theta = std::f64::consts::PI / order as f64;
                // rho_2 = rho_1 / cos(theta) exactly (flat centre); ring k beyond keeps the
                // template's spacing from ring k - 2, stretched.
                let mut radii = vec![STOOL_RADII[0], STOOL_RADII[0] / theta.cos()];
                // The template's rho_2 as its own flat centre snaps it (N = 8).
                let mut template = STOOL_RADII;
                template[1] = STOOL_RADII[0] / (std::f64::consts::PI / 8.0).cos();
                for i in 2..STOOL_RADII.len() {
                    let mut stretch = if i < 7 { wall_stretch } else { foot_stretch };
                    // Index i holds rho_{i+1}: even i are the odd rings.
                    if i >= 8 && i % 2 == 0 {
                        stretch *= rim;
                    }
                    let step = template[i] - template[i - 2];
                    radii.push(radii[i - 2] + stretch * step);
                }
                let _ = writeln!(t, "phi_deg = 90.0");
                let _ = writeln!(t, "flat_centre = true");
                let _ = writeln!(
                    t,
                    "radii_mm = {}",
                    list(radii.iter().map(|r| num(r * scale)))
                );
                let branch =
                    (0..STOOL_RADII.len() - 1).map(|k| if k % 2 == 0 { "-1" } else { "1" });
                let _ = writeln!(t, "branch = {}", list(branch.map(String::from)));
                let _ = writeln!(t, "free_angles_deg = {{ 3 = {} }}", num(wall));
                for (vertex, du, dv) in STOOL_EDITS {
                    let _ = write!(
                        t,
                        "\n[[edit]]\nvertex = {vertex}\ndu_mm = {}\ndv_mm = {}\n",
                        num(du * tuck * scale),
                        num(dv * tuck * scale)
                    );
                }
            }
            Family::Dome | Family::Bowl => {
                let (phi, stretch, zigzag) = (values[0], values[1], values[2]);
                let mut radii = vec![DOME_RADII[0], DOME_RADII[1] * zigzag];
                for i in 2..DOME_RADII.len() {
                    radii.push(radii[i - 2] + stretch * (DOME_RADII[i] - DOME_RADII[i - 2]));
                }
                let _ = writeln!(t, "phi_deg = {}", num(phi));
                let _ = writeln!(
                    t,
                    "radii_mm = {}",
                    list(radii.iter().map(|r| num(r * scale)))
                );
                let _ = writeln!(
                    t,
                    "branch = {}",
                    list(DOME_BRANCH.iter().map(|b| b.to_string()))
                );
            }
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the bundled stool's values and scale 1 the family writes the bundled stool's shape.
    #[test]
    fn the_stool_family_holds_the_bundled_stool() {
        let t = Family::Stool.shape_text(8, &[134.31, 1.0, 1.0, 1.0, 1.0], 1.0);
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/samples/stool.toml");
        let sample = crate::design::load(std::path::Path::new(file)).unwrap();
        let ours = crate::design::parse(
            std::path::Path::new("fit.toml"),
            &format!("format = 1\n{t}"),
        )
        .unwrap();
        for (a, b) in ours.shape.radii.iter().zip(&sample.shape.radii) {
            assert!((a - b).abs() < 1e-6, "{a} {b}");
        }
        assert_eq!(ours.shape.branch, sample.shape.branch);
        assert_eq!(ours.shape.free_angles, sample.shape.free_angles);
        let edits = |d: &crate::design::Design| -> Vec<_> {
            d.edits
                .iter()
                .map(|e| (e.edit.vertex, e.edit.du, e.edit.dv))
                .collect()
        };
        assert_eq!(edits(&ours), edits(&sample));
    }

    #[test]
    fn every_length_scales_and_no_angle_does() {
        let a = Family::Dome.shape_text(8, &[125.0, 1.0, 1.0], 1.0);
        let b = Family::Dome.shape_text(8, &[125.0, 1.0, 1.0], 2.0);
        assert!(a.contains("radii_mm = [40.0, 36.0, 81.8,"), "{a}");
        assert!(b.contains("radii_mm = [80.0, 72.0, 163.6,"), "{b}");
        assert!(a.contains("phi_deg = 125.0") && b.contains("phi_deg = 125.0"));
    }
}
