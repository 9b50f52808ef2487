//! A 3D preview of the folded result as Wavefront OBJ (`inspect --obj FILE`): the folded mesh
//! with the surface and each fin as groups (faces of a crossing pair also in the group
//! `penetrating`), and every crease as a line element grouped by kind (mountain, valley, flat,
//! boundary, blank_edge), so a viewer can colour them.

use crate::crease::{CreaseKind, CreasePattern, FaceOrigin};
use crate::interchange::NotFinite;
use std::fmt::Write as _;

/// The OBJ text of the folded mesh; `penetrating[f]` puts face `f` in the group `penetrating`
/// too. Faces keep the mesh's order (the report's `mesh_face`). Numbers have a fixed format, so
/// the bytes are deterministic.
pub fn obj(pattern: &CreasePattern, name: &str, penetrating: &[bool]) -> Result<String, NotFinite> {
    if let Some(k) = pattern.folded.iter().position(|p| !p.is_finite()) {
        return Err(NotFinite {
            name: name.into(),
            what: format!("the folded position of vertex {k}"),
        });
    }
    let mut o = String::new();
    let _ = writeln!(o, "# tuckplot folded preview: {name}");
    let _ = writeln!(
        o,
        "# {} vertices, {} faces, {} edges; units mm",
        pattern.folded.len(),
        pattern.faces.len(),
        pattern.creases.len()
    );
    let _ = writeln!(o, "o {name}");
    for p in &pattern.folded {
        let _ = writeln!(o, "v {:.6} {:.6} {:.6}", clean(p.x), clean(p.y), clean(p.z));
    }
    let mut group = String::new();
    for (f, face) in pattern.faces.iter().enumerate() {
        let mut g = match face.origin {
            FaceOrigin::Surface { .. } => "surface".to_string(),
            FaceOrigin::Fin { fin, .. } => format!("fin{}", fin + 1),
        };
        if penetrating.get(f).copied().unwrap_or(false) {
            g.push_str(" penetrating");
        }
        if g != group {
            let _ = writeln!(o, "g {g}");
            group = g;
        }
        let v = face.v;
        let _ = writeln!(o, "f {} {} {}", v[0] + 1, v[1] + 1, v[2] + 1);
    }
    for kind in CreaseKind::ALL {
        let name = kind.style().name;
        let _ = writeln!(o, "g {name}");
        for c in pattern.creases.iter().filter(|c| c.kind == kind) {
            let _ = writeln!(o, "l {} {}", c.v[0] + 1, c.v[1] + 1);
        }
    }
    Ok(o)
}

/// The OBJ text of a model's folded mesh, its crossing pairs (every rotation copy) in the group
/// `penetrating`.
pub fn folded_obj(model: &crate::Model, name: &str) -> Result<String, NotFinite> {
    let order = model.strip.frame().order();
    let marks = crate::crease::crossings::marks(&model.pattern, &model.penetrations, order);
    obj(&model.pattern, name, &marks.faces)
}

/// `-0.000000` prints as `0.000000`.
fn clean(x: f64) -> f64 {
    if x.abs() < 5e-7 { 0.0 } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_non_finite_vertex_is_refused_by_name() {
        let text = "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [40.0, 36.0, 80.0, 90.0]\n";
        let design = crate::design::parse(std::path::Path::new("t.toml"), text).unwrap();
        let model = crate::build(&design, &crate::ModelOptions::default()).unwrap();
        let mut pattern = model.pattern.clone();
        assert!(obj(&pattern, "t", &[]).is_ok());
        pattern.folded[3].y = f64::NAN;
        let e = obj(&pattern, "t", &[]).unwrap_err();
        assert_eq!(e.what, "the folded position of vertex 3");
    }
}
