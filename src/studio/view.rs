//! What the studio page draws, built from a design and its model by the library itself (the
//! page computes no geometry): the report `inspect --json` prints, the folded mesh and the crease
//! pattern with every copy, the handles of the editable vertices with their planes, the
//! blank regions with their tucks, and the sheet.

use crate::crease::CreaseKind;
use crate::design::{Design, DesignError};
use crate::geometry::{Parity, RegionKind};
use crate::model::Model;
use crate::report::Report;
use crate::tuck::{FaceOrigin, FinClass};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The mesh is sent to the page to this, mm (a nanometre: nothing a screen shows, and far
/// fewer bytes than 17 digits); the handles, which drags are measured from, are sent whole.
pub const DRAWN_MM: f64 = 1e-6;
/// The angle sums' excess is sent to this, degrees (the report's own values are whole).
pub const DRAWN_DEG: f64 = 1e-9;

/// `x` to the nearest multiple of `step` (a power of ten below 1), never -0: divided by the
/// whole `1 / step`, so the JSON is the short decimal (22.1, not 22.099999999999998).
fn to_step(x: f64, step: f64) -> f64 {
    let per = (1.0 / step).round();
    (x * per).round() / per + 0.0
}

/// At most this many handles are drawn: past it (an N = 48 design of 200 rings would have
/// 9 552), only wedge 0's, so the page stays quick.
pub const HANDLE_BUDGET: usize = 2048;

/// The wedges a drag's view of a big pattern holds: those within `reach` wedges of wedge
/// `copy`, around the form either way (a drag redraws only the form near its handle).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Near {
    /// The wedge of the dragged handle (below the order N).
    pub copy: usize,
    /// How many wedges on each side of it.
    pub reach: usize,
}

impl Near {
    /// Whether wedge `copy` of a form of `order` wedges is held.
    pub fn holds(&self, copy: usize, order: usize) -> bool {
        let d = copy.abs_diff(self.copy) % order;
        d.min(order - d) <= self.reach
    }
}

/// The page's picture of a design.
#[derive(Debug, Clone, Serialize)]
pub struct View {
    /// As `inspect --json` prints it.
    pub report: Report,
    /// The number of wedges N.
    pub order: usize,
    /// The faces of one wedge (every wedge has as many): the form has `order` times this.
    pub wedge_faces: usize,
    /// Present in a drag's view: only these wedges' vertices, faces and creases are in `cp`,
    /// `folded`, `faces` and `creases` (numbered among themselves); the rest is the whole form's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub near: Option<Near>,
    /// Crease-pattern coordinates of every mesh vertex, mm, to [`DRAWN_MM`].
    pub cp: Vec<[f64; 2]>,
    /// Folded coordinates of every mesh vertex, mm, to [`DRAWN_MM`].
    pub folded: Vec<[f64; 3]>,
    /// Faces: three vertices and what the face is (`surface`, or the fin's class).
    pub faces: Vec<Face>,
    /// Where fin faces cross the surface or another fin: every crossing segment (all N copies),
    /// folded coordinates, mm.
    pub crossings: Vec<[[f64; 3]; 2]>,
    /// Creases: two vertices and the kind (`M`, `V`, `F`, `boundary`, `blank_edge`).
    pub creases: Vec<(usize, usize, &'static str)>,
    /// The editable vertices `P_2..P_n` in every wedge (by vertex, then wedge; wedge 0 only
    /// past [`HANDLE_BUDGET`]) and the planes they move in.
    pub handles: Vec<Handle>,
    /// Blank spaces and overlaps, every copy of each.
    pub regions: Vec<RegionView>,
    /// The closed blank regions, where a fin can go.
    pub tucks: Vec<TuckSite>,
    /// The stock sheet and whether the pattern fits it.
    pub sheet: SheetView,
}

/// A face of the folded form.
#[derive(Debug, Clone, Serialize)]
pub struct Face {
    /// Its vertices (indices of the folded form's vertices).
    pub v: [usize; 3],
    /// `surface`, or the class of its fin (`flap`, `tuck`, `on_surface`, `mixed`).
    pub class: &'static str,
    /// The wedge it is in (the rotation of wedge 0 it is a copy of), as a handle's `copy`.
    pub copy: usize,
    /// Whether it is one of a crossing pair (the report's `penetrations`, every copy); left
    /// out when it is not.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub penetrates: bool,
    /// At each corner, the angle sum of its vertex `p_i` less 360 deg (the report's, before
    /// tucking: below is a gap, above an excess), to [`DRAWN_DEG`]; `None` on the boundary and
    /// at t-points.
    pub sum_off_deg: [Option<f64>; 3],
}

/// A vertex the user may drag, in one wedge: `P_vertex` (copy 0) or its rotation by copy times
/// the wedge angle. It moves in the plane through the z axis and its ray, `du` along `h`
/// (radial) and `dv` along z; every copy's drag is the same edit of `P_vertex`.
#[derive(Debug, Clone, Serialize)]
pub struct Handle {
    /// The vertex index i of `P_i`.
    pub vertex: usize,
    /// The wedge: 0 is `P_i` itself.
    pub copy: usize,
    /// Where it is, mm.
    pub at: [f64; 3],
    /// The radial direction `h` of its plane (unit).
    pub h: [f64; 3],
    /// The plane's normal.
    pub n: [f64; 3],
    /// The design has an `[[edit]]` of this vertex.
    pub edited: bool,
    /// `P_2` of a flat centre: a propagate edit moves it along `u` only (the rim rule).
    pub rim: bool,
}

/// A region and its copies (the symmetric polygon of wedge 0 rotated N times), CP mm.
#[derive(Debug, Clone, Serialize)]
pub struct RegionView {
    /// Its id (`B:3-7`).
    pub id: String,
    /// Blank space or overlap.
    pub kind: RegionKind,
    /// Its polygon in each of the N wedges.
    pub copies: Vec<Vec<[f64; 2]>>,
}

/// A closed blank region: the segment `p_a p_b` on its symmetry line where the t-points go.
#[derive(Debug, Clone, Serialize)]
pub struct TuckSite {
    /// The region's id.
    pub region: String,
    /// Off-line chain vertices: the number of t-points.
    pub m: usize,
    /// `p_a` (CP mm).
    pub a: [f64; 2],
    /// `p_b` (CP mm).
    pub b: [f64; 2],
    /// The `[[tuck]]` table of the design that names it (index), if one does.
    pub spec: Option<usize>,
    /// The fin built there, if any: class and whether it penetrates.
    pub class: Option<FinClass>,
    /// Whether that fin penetrates the surface.
    pub penetrates: bool,
    /// Its t-points (CP) and parameters.
    pub t: Vec<[f64; 2]>,
    /// The t-points' parameters along `p_a p_b`.
    pub s: Vec<f64>,
    /// The trilateration root of each t-point (+1 or -1).
    pub roots: Vec<crate::tuck::Root>,
}

/// The sheet the design is plotted on.
#[derive(Debug, Clone, Serialize)]
pub struct SheetView {
    /// Width, mm.
    pub w: f64,
    /// Height, mm.
    pub h: f64,
    /// Margin kept clear on every side, mm.
    pub margin: f64,
    /// Whether the pattern fits inside the margins; else the tile grid.
    pub fits: bool,
    /// Tiles (columns, rows) when it does not fit.
    pub tiles: [usize; 2],
}

/// A design the page cannot show: the command line's error kind and message.
#[derive(Debug, Clone, Serialize)]
pub struct Problem {
    /// The error's kind (`untucked_blank`, ...).
    pub kind: String,
    /// The message as the command line prints it.
    pub message: String,
    /// The design field it is about, when one is named.
    pub field: String,
}

impl Problem {
    pub(super) fn of_design(e: &DesignError) -> Problem {
        Problem {
            kind: e.kind.to_string(),
            message: e.to_string(),
            field: e.field.clone(),
        }
    }
}

/// Validate and build design text (as the command line does) and the view of it.
pub fn build_view(file: &Path, text: &str) -> Result<(Design, Model, View), Problem> {
    let (design, model) = built(file, text)?;
    let view = view(&design, &model);
    Ok((design, model, view))
}

/// A design parsed and built as the command line builds it (strong tucks left unweighed).
pub fn built(file: &Path, text: &str) -> Result<(Design, Model), Problem> {
    let design = crate::design::parse(file, text).map_err(|e| Problem::of_design(&e))?;
    let mut model =
        crate::build(&design, &crate::ModelOptions::default()).map_err(|e| Problem {
            kind: e.source.kind().to_string(),
            message: e.to_string(),
            field: e.place.to_string(),
        })?;
    // Weighing a strong tuck's choices takes seconds: not on every edit.
    crate::strong::unweighed(&design, &mut model);
    Ok((design, model))
}

/// The view of a built design. Its report leaves out the thick sheet's closure, which the page
/// asks for once a view has settled ([`closure`]): the view never waits for the thickness solve.
pub fn view(design: &Design, model: &Model) -> View {
    drawn(design, model, None)
}

/// The view of a built design during a drag: only the wedges `near` holds are in its mesh
/// (the whole view when they are all of them).
pub fn view_near(design: &Design, model: &Model, near: Near) -> View {
    drawn(design, model, Some(near))
}

fn drawn(design: &Design, model: &Model, near: Option<Near>) -> View {
    let p = &model.pattern;
    let frame = model.strip.frame();
    let class_of = |f: &FaceOrigin| match f {
        FaceOrigin::Surface { .. } => "surface",
        FaceOrigin::Fin { fin, .. } => model.fins[*fin].fin.class.as_str(),
    };
    let flat_centre = crate::geometry::edit::is_flat_centre(&model.strip, &model.tol);
    let editable = model.strip.last() - 1;
    let copies = if editable * frame.order() <= HANDLE_BUDGET {
        frame.order()
    } else {
        1
    };
    let handles = (2..=model.strip.last())
        .flat_map(|i| {
            let edited = design.edits.iter().any(|e| e.edit.vertex == i);
            (0..copies).map(move |copy| {
                let turn = |x: glam::DVec3| frame.copy3(copy, false, x).to_array();
                Handle {
                    vertex: i,
                    copy,
                    at: turn(model.strip.folded[i]),
                    h: turn(frame.h(Parity::of(i))),
                    n: turn(frame.n(Parity::of(i))),
                    edited,
                    rim: flat_centre && i == 2,
                }
            })
        })
        .collect();
    let regions = model
        .regions
        .iter()
        .map(|r| RegionView {
            id: r.id(),
            kind: r.kind,
            copies: (0..frame.order())
                .map(|k| {
                    r.polygon
                        .iter()
                        .map(|&q| frame.copy2(k, false, q).to_array())
                        .collect()
                })
                .collect(),
        })
        .collect();
    let report = Report::new(design, model);
    let marks = crate::crease::crossings::marks(p, &model.penetrations, frame.order());
    let order = frame.order();
    let copy_of = |f: &crate::crease::mesh::Face| match f.origin {
        FaceOrigin::Surface { copy, .. } | FaceOrigin::Fin { copy, .. } => copy,
    };
    let near = near.filter(|n| 2 * n.reach + 1 < order);
    let held: Vec<bool> = p
        .faces
        .iter()
        .map(|f| near.is_none_or(|n| n.holds(copy_of(f), order)))
        .collect();
    // The whole form keeps the pattern's vertex numbers (a fold path's states are given by
    // them); a drag's view numbers its faces' vertices in the order its faces first use them.
    let (number, kept) = if near.is_none() {
        let all: Vec<usize> = (0..p.cp.len()).collect();
        (all.clone(), all)
    } else {
        let mut number = vec![usize::MAX; p.cp.len()];
        let mut kept = Vec::new();
        for (f, _) in p.faces.iter().zip(&held).filter(|(_, h)| **h) {
            for &v in &f.v {
                if number[v] == usize::MAX {
                    number[v] = kept.len();
                    kept.push(v);
                }
            }
        }
        (number, kept)
    };
    View {
        report,
        order,
        wedge_faces: p.faces.len() / order,
        near,
        cp: kept
            .iter()
            .map(|&v| p.cp[v].to_array().map(|c| to_step(c, DRAWN_MM)))
            .collect(),
        folded: kept
            .iter()
            .map(|&v| p.folded[v].to_array().map(|c| to_step(c, DRAWN_MM)))
            .collect(),
        faces: p
            .faces
            .iter()
            .zip(&marks.faces)
            .zip(&held)
            .filter(|(_, h)| **h)
            .map(|((f, &penetrates), _)| Face {
                v: f.v.map(|v| number[v]),
                class: class_of(&f.origin),
                copy: copy_of(f),
                penetrates,
                sum_off_deg: f.strip.map(|i| {
                    model
                        .sums
                        .get(i)
                        .map(|s| to_step(s.to_degrees() - 360.0, DRAWN_DEG))
                }),
            })
            .collect(),
        crossings: marks
            .segments
            .iter()
            .map(|s| s.map(|q| q.to_array()))
            .collect(),
        creases: p
            .creases
            .iter()
            .filter(|c| c.faces.iter().any(|&f| held[f]))
            .map(|c| (number[c.v[0]], number[c.v[1]], kind_name(c.kind)))
            .collect(),
        handles,
        regions,
        tucks: tuck_sites(design, model),
        sheet: sheet(design, model),
    }
}

/// The thick sheet's closure of the design's material, as `inspect` reports it (`None` for a
/// profile that cannot be read: that is the plot's error to give).
pub fn closure(design: &Design, model: &Model) -> Option<crate::report::ThicknessReport> {
    let material = crate::command::folding::material_of(design).ok()?;
    Report::new(design, model)
        .with_thickness(model, &material)
        .thickness
}

/// Each face's largest edge strain `|l - L| / L` at `positions` against its crease-pattern
/// edges (how much a state of the fold path stretches the sheet there).
pub fn face_strain(p: &crate::crease::CreasePattern, positions: &[glam::DVec3]) -> Vec<f64> {
    p.faces
        .iter()
        .map(|f| {
            (0..3)
                .map(|j| {
                    let (a, b) = (f.v[j], f.v[(j + 1) % 3]);
                    let rest = (p.cp[a] - p.cp[b]).length();
                    ((positions[a] - positions[b]).length() - rest).abs() / rest
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

fn kind_name(kind: CreaseKind) -> &'static str {
    kind.as_str()
}

/// Every closed blank region and what the design does there.
fn tuck_sites(design: &Design, model: &Model) -> Vec<TuckSite> {
    let crossing = |fin: usize| {
        model.fin_hits.iter().any(|h| {
            h.contact == crate::tuck::Contact::Cross
                && [h.probe, h.other]
                    .iter()
                    .any(|o| matches!(o, FaceOrigin::Fin { fin: f, .. } if *f == fin))
        })
    };
    model
        .regions
        .iter()
        .filter(|r| r.kind == RegionKind::Blank)
        .map(|r| {
            let id = r.id();
            let spec = design.tucks.iter().position(|t| t.spec.region == id);
            let fin = model.fins.iter().position(|f| f.fin.region == id);
            let built = fin.map(|k| &model.fins[k].fin);
            TuckSite {
                m: r.q.len(),
                a: model.strip.cp[r.a].to_array(),
                b: model.strip.cp[r.b.expect("blank regions are closed")].to_array(),
                spec,
                class: built.map(|f| f.class),
                penetrates: fin
                    .is_some_and(|k| crossing(k) || model.fins[k].fin.class == FinClass::Mixed),
                t: built.map_or(Vec::new(), |f| f.t.iter().map(|t| t.to_array()).collect()),
                s: built.map_or(Vec::new(), |f| f.s.clone()),
                roots: built.map_or(Vec::new(), |f| f.roots.clone()),
                region: id,
            }
        })
        .collect()
}

/// The design's sheet (or the default), and the tiles the pattern needs on it.
fn sheet(design: &Design, model: &Model) -> SheetView {
    let (w, h) = design.sheet_mm().unwrap_or(crate::plot::DEFAULT_SHEET_MM);
    let margin = crate::plot::DEFAULT_MARGIN_MM;
    let usable = glam::DVec2::new(w, h) - glam::DVec2::splat(2.0 * margin);
    // A sheet too small for a tile and its overlap has no grid (plot refuses it).
    let grid = (usable.min_element() > crate::plot::OVERLAP_MM).then(|| {
        crate::plot::tile_grid(
            model.pattern.bbox_cp(),
            glam::DVec2::new(w, h),
            margin,
            crate::plot::OVERLAP_MM,
        )
    });
    let (fits, tiles) = match grid {
        Some(None) => (true, [1, 1]),
        Some(Some((c, r))) => (false, [c, r]),
        None => (false, [0, 0]),
    };
    SheetView {
        w,
        h,
        margin,
        fits,
        tiles,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_view_of_the_stool_is_its_report_and_its_mesh() {
        let file = Path::new("samples/stool.toml");
        let text = include_str!("../../samples/stool.toml");
        let (design, model, view) = build_view(file, text).unwrap();
        assert_eq!(view.faces.len(), model.pattern.faces.len());
        assert_eq!(view.creases.len(), model.pattern.creases.len());
        let order = design.shape.order;
        assert_eq!(view.handles.len(), (model.strip.last() - 1) * order);
        // Copy k of a handle is P_i turned by k wedges, with its plane; the stool edits P4 and
        // P6 and its P2 is the rim of a flat centre.
        for h in &view.handles {
            let p = model.strip.folded[h.vertex];
            let angle = h.copy as f64 * std::f64::consts::TAU / order as f64;
            let turned = crate::geometry::frame::rotate_z(p, angle);
            assert!((glam::DVec3::from_array(h.at) - turned).length() < 1e-9);
            assert!(
                glam::DVec3::from_array(h.n)
                    .dot(glam::DVec3::from_array(h.at))
                    .abs()
                    < 1e-9
            );
            assert_eq!(h.edited, [4, 6].contains(&h.vertex), "P{}", h.vertex);
            assert_eq!(h.rim, h.vertex == 2, "P{}", h.vertex);
        }
        assert!(
            view.handles
                .chunks(order)
                .all(|c| c.iter().enumerate().all(|(k, h)| h.copy == k))
        );
        assert_eq!(view.tucks.len(), 1);
        let site = &view.tucks[0];
        assert_eq!((site.region.as_str(), site.spec), ("R:2-8", Some(0)));
        assert_eq!(site.s, vec![0.3, 0.7]);
        assert!(!site.penetrates);
        // The corners carry the report's angle sums: the stool's centre p0 is developable, its
        // p2 (where the hexagonal blank space opens) a gap.
        let off = |i: usize| view.report.vertices[i].angle_sum_deg.map(|d| d - 360.0);
        for (f, face) in model.pattern.faces.iter().zip(&view.faces) {
            for (j, &i) in f.strip.iter().enumerate() {
                let want = if i == crate::crease::mesh::T_POINT {
                    None
                } else {
                    off(i)
                };
                match (face.sum_off_deg[j], want) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-5, "p{i}: {a} vs {b}"),
                    (a, b) => assert_eq!(a.is_some(), b.is_some(), "p{i}"),
                }
            }
        }
        assert!(off(0).unwrap().abs() < 1e-9 && off(2).unwrap() < -1.0);
        // Wedge k's faces are wedge 0's turned by k wedges (centroids to 1e-6 mm).
        let centroid = |f: &Face| {
            f.v.iter()
                .map(|&v| glam::DVec3::from_array(view.folded[v]))
                .sum::<glam::DVec3>()
                / 3.0
        };
        let wedge0: Vec<glam::DVec3> = view
            .faces
            .iter()
            .filter(|f| f.copy == 0)
            .map(centroid)
            .collect();
        assert_eq!(wedge0.len() * order, view.faces.len());
        for f in &view.faces {
            let angle = -(f.copy as f64) * std::f64::consts::TAU / order as f64;
            let back = crate::geometry::frame::rotate_z(centroid(f), angle);
            let nearest = wedge0
                .iter()
                .map(|c| (*c - back).length())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 1e-6, "a face of wedge {}: {nearest}", f.copy);
        }
        let fins = view.faces.iter().filter(|f| f.class != "surface").count();
        assert_eq!(fins, 2 * 2 * site.m * design.shape.order);
        assert!(view.sheet.fits && view.sheet.tiles == [1, 1]);
        // The report and its closure are what inspect prints.
        let mut json = serde_json::to_value(&view.report).unwrap();
        json["thickness"] = serde_json::to_value(closure(&design, &model)).unwrap();
        assert_eq!(
            json,
            serde_json::to_value(Report::new(&design, &model).with_thickness(
                &model,
                &crate::profile::material("polypropylene-0.75mm").unwrap()
            ))
            .unwrap()
        );
        assert!(view.report.thickness.is_none());
    }

    /// A design with more handles than the budget shows wedge 0's only.
    #[test]
    fn past_the_budget_only_wedge_0_has_handles() {
        let radii: Vec<String> = (1..=60).map(|i| format!("{}", 20 + 2 * i)).collect();
        let text = format!(
            "format = 1\n[shape]\norder = 48\nphi_deg = 120.0\nradii_mm = [{}]\nbranch = [{}]\n",
            radii.join(", "),
            vec!["1"; 59].join(", ")
        );
        let (design, model) = built(Path::new("big.toml"), &text).unwrap();
        let view = view(&design, &model);
        assert!((model.strip.last() - 1) * 48 > HANDLE_BUDGET);
        assert_eq!(view.handles.len(), model.strip.last() - 1);
        assert!(view.handles.iter().all(|h| h.copy == 0));
    }

    /// A drag's view holds the wedges near the handle: the whole view's faces of those wedges,
    /// in its order, with their vertices numbered among themselves and the creases on them.
    #[test]
    fn a_near_view_is_the_whole_view_of_its_wedges() {
        let file = Path::new("samples/stool.toml");
        let (design, model) = built(file, include_str!("../../samples/stool.toml")).unwrap();
        let whole = view(&design, &model);
        let order = whole.order;
        assert_eq!((order, whole.wedge_faces * order), (8, whole.faces.len()));
        // The whole view's vertices are the pattern's, in its numbering.
        let faces: Vec<[usize; 3]> = whole.faces.iter().map(|f| f.v).collect();
        let pattern: Vec<[usize; 3]> = model.pattern.faces.iter().map(|f| f.v).collect();
        assert_eq!((whole.cp.len(), faces), (model.pattern.cp.len(), pattern));
        let near = Near { copy: 0, reach: 1 };
        let part = view_near(&design, &model, near);
        assert_eq!(part.near, Some(near));
        let wedges = |v: &View| {
            let mut c: Vec<usize> = v.faces.iter().map(|f| f.copy).collect();
            c.sort();
            c.dedup();
            c
        };
        assert_eq!(wedges(&part), vec![0, 1, 7]);
        assert_eq!(part.faces.len(), 3 * whole.wedge_faces);
        let corners = |v: &View, f: &Face| f.v.map(|i| (v.cp[i], v.folded[i]));
        let held: Vec<&Face> = whole
            .faces
            .iter()
            .filter(|f| near.holds(f.copy, order))
            .collect();
        assert_eq!(held.len(), part.faces.len());
        for (a, b) in held.iter().zip(&part.faces) {
            assert_eq!(corners(&whole, a), corners(&part, b));
            assert_eq!(
                (a.class, a.copy, a.sum_off_deg),
                (b.class, b.copy, b.sum_off_deg)
            );
        }
        // Every vertex is a held face's, and every crease of a held face is there once.
        let mut used = vec![false; part.cp.len()];
        part.faces
            .iter()
            .flat_map(|f| f.v)
            .for_each(|v| used[v] = true);
        assert!(used.iter().all(|&u| u) && part.folded.len() == part.cp.len());
        let key = |v: &View, (a, b, k): &(usize, usize, &'static str)| {
            let (p, q) = (v.cp[*a], v.cp[*b]);
            (format!("{p:?}{q:?}"), *k)
        };
        let on_held =
            |a: usize, b: usize| held.iter().any(|f| f.v.contains(&a) && f.v.contains(&b));
        let mut want: Vec<_> = whole
            .creases
            .iter()
            .filter(|c| on_held(c.0, c.1))
            .map(|c| key(&whole, c))
            .collect();
        let mut got: Vec<_> = part.creases.iter().map(|c| key(&part, c)).collect();
        want.sort();
        got.sort();
        assert_eq!(got, want);
        // The report, regions and handles are the whole form's.
        assert_eq!(part.handles.len(), whole.handles.len());
        assert_eq!(part.regions.len(), whole.regions.len());
        // A reach that takes every wedge is the whole view.
        let all = view_near(&design, &model, Near { copy: 5, reach: 4 });
        assert_eq!((all.near, all.faces.len()), (None, whole.faces.len()));
        assert!(Near { copy: 7, reach: 2 }.holds(1, 8) && !Near { copy: 7, reach: 2 }.holds(2, 8));
    }

    #[test]
    fn drawn_values_are_short_decimals_within_their_step() {
        assert_eq!(to_step(22.1, DRAWN_MM), 22.1);
        assert_eq!(
            serde_json::to_string(&to_step(22.099_999_999_999_998, DRAWN_MM)).unwrap(),
            "22.1"
        );
        assert_eq!(to_step(-4.49e-12, DRAWN_DEG).to_bits(), 0.0f64.to_bits());
        assert_eq!(to_step(-0.612_345_678_9, DRAWN_DEG), -0.612_345_679);
        for x in [0.1234567891, -77.77777777, 1234.5] {
            assert!((to_step(x, DRAWN_MM) - x).abs() <= 0.5 * DRAWN_MM + 1e-12);
        }
    }

    /// A face's strain is its largest edge's: none in the folded form, 10 % for a face whose
    /// edges all grow by a tenth.
    #[test]
    fn face_strain_is_the_largest_edge_strain() {
        let text = include_str!("../../samples/dome.toml");
        let (_, model, _) = build_view(Path::new("samples/dome.toml"), text).unwrap();
        let p = &model.pattern;
        assert!(face_strain(p, &p.folded).iter().all(|&e| e < 1e-9));
        let grown: Vec<glam::DVec3> = p.folded.iter().map(|x| *x * 1.1).collect();
        assert!(
            face_strain(p, &grown)
                .iter()
                .all(|&e| (e - 0.1).abs() < 1e-9)
        );
    }

    #[test]
    fn a_bad_design_gives_the_command_line_error() {
        let text = "format = 1\n[shape]\norder = 2\nphi_deg = 90.0\nradii_mm = [10.0, 20.0]\n";
        let e = build_view(Path::new("bad.toml"), text).unwrap_err();
        assert_eq!(e.kind, "invalid_input");
        assert_eq!(e.field, "shape.order");
        assert!(
            e.message.contains("order N = 2 must be between 3 and 360"),
            "{}",
            e.message
        );
    }
}
