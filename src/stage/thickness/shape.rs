//! The thick part's shape: every face placed from the centre face by the hinges it is folded
//! about (breadth first, so each by the fewest hinges), its outer surface set against the
//! design's folded form.

use super::Thickness;
use super::closure::Motion;
use super::tree::Tree;
use crate::crease::{CreasePattern, Side};
use glam::{DMat3, DVec3};

/// What the thick part comes to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// Width, depth and height of its outer surface (x, y, z extents), mm.
    pub size_mm: DVec3,
    /// The farthest a corner of its outer surface lies from the design's folded vertex, mm.
    pub off_mm: f64,
    /// Faces placed (those joined to the centre face across creases).
    pub faces: usize,
}

/// The shape of the thick part `thickness` describes, for `pattern` (whose creases are the
/// segments it was solved from, in order) with `outside` its outer side: the centre face's
/// outer surface laid on the design's face; `None` without faces.
pub fn shape(thickness: &Thickness, pattern: &CreasePattern, outside: Side) -> Option<Shape> {
    let sheet = thickness.sheet();
    let faces = &sheet.faces;
    if pattern.creases.len() != sheet.ends.len() {
        return None;
    }
    let tree = Tree::new(sheet)?;
    // The design's folded point of each sheet vertex.
    let mut folded = vec![None; sheet.points.len()];
    for (i, c) in pattern.creases.iter().enumerate() {
        for k in 0..2 {
            folded[sheet.ends[i][k]] = Some(pattern.folded[c.v[k]]);
        }
    }
    let z = match outside {
        Side::Front => 0.0,
        Side::Back => -thickness.thickness(),
    };
    let corners = |f: usize| faces[f].v.map(|v| sheet.points[v].extend(z));
    let design = |f: usize| faces[f].v.map(|v| folded[v]);
    let [Some(a3), Some(b3), Some(c3)] = design(tree.root) else {
        return None;
    };
    let [a, b, c] = corners(tree.root);
    let frame = |a: DVec3, b: DVec3, c: DVec3| {
        let e1 = (b - a).normalize();
        let e3 = (b - a).cross(c - a).normalize();
        DMat3::from_cols(e1, e3.cross(e1), e3)
    };
    let rotation = frame(a3, b3, c3) * frame(a, b, c).transpose();
    let start = Motion {
        rotation,
        translation: a3 - rotation * a,
    };
    let mut lo = DVec3::INFINITY;
    let mut hi = DVec3::NEG_INFINITY;
    let mut off: f64 = 0.0;
    let mut count = 0;
    for (f, placed) in tree.place(sheet, thickness.placed()).iter().enumerate() {
        let Some((m, _)) = placed else { continue };
        let m = start.then(m);
        count += 1;
        for (p, d) in corners(f).into_iter().zip(design(f)) {
            let q = m.apply(p);
            lo = lo.min(q);
            hi = hi.max(q);
            if let Some(d) = d {
                off = off.max((q - d).length());
            }
        }
    }
    Some(Shape {
        size_mm: hi - lo,
        off_mm: off,
        faces: count,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::FlatCreases;

    fn model(sample: &str) -> crate::Model {
        let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
        let design = crate::design::load(std::path::Path::new(&file)).unwrap();
        crate::build(&design, &crate::ModelOptions::default()).unwrap()
    }

    #[test]
    fn a_sheet_of_no_thickness_folds_to_the_design() {
        // Every crease scored once on its line, no thickness: the faces placed from the centre
        // land on the folded form, and every loop closes.
        let mut m = crate::profile::material("paper-160gsm").unwrap();
        m.thickness_mm = 0.0;
        m.double_score_above_deg = 180.0;
        m.flat_creases = FlatCreases::Light;
        for sample in ["dome", "stool", "flap-quad"] {
            let model = model(sample);
            let segments = crate::plot::segments(&model);
            let th = Thickness::new(&segments, &m);
            let worst = th
                .vertices()
                .iter()
                .map(|v| v.before.mm())
                .fold(0.0, f64::max);
            let turn = th
                .vertices()
                .iter()
                .map(|v| v.before.rotation)
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-9 && turn < 1e-9,
                "{sample}: {worst} mm, {turn} rad"
            );
            let s = shape(&th, &model.pattern, model.outside).unwrap();
            assert_eq!(s.faces, th.sheet().faces.len(), "{sample}");
            assert!(s.off_mm < 1e-8, "{sample}: {} mm off", s.off_mm);
        }
    }
}
