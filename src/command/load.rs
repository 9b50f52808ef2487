//! `load`: will it hold? The folded part under a weight on its top faces, standing on the
//! floor: its report, the load-deflection curve and the part shaded by strain energy, and the
//! analysis case as a file MERLIN2 can rerun.

use super::deliver::{Destination, Written, default_folder, folder, single};
use super::{CommandError, Remark, in_file, input, internal};
use crate::Design;
use crate::crease::CreasePattern;
use crate::mechanics::SheetStiffness;
use crate::mechanics::load::{Feet, LoadAnalysis, LoadCase, MOST_STRAINED, analyse, case};
use crate::mechanics::part::{PANEL_BENDING_CONSTANT, PanelBending};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// What to analyse.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadRequest {
    /// The load on the top faces, N.
    pub newton: f64,
    /// The floor.
    pub feet: Feet,
    /// The panel hinges' stiffness.
    pub panel: PanelBending,
    /// The scored creases' stiffness per mm, N mm / rad / mm (the profile's when `None`).
    pub crease_stiffness: Option<f64>,
    /// Faces that touch push on each other (off: MERLIN2's analysis).
    pub contact: bool,
    /// Where the report and the pictures go (`out/<design>/` by default).
    pub out: Option<PathBuf>,
    /// Where the analysis case goes, if anywhere.
    pub case: Option<Destination>,
}

impl LoadRequest {
    /// The paper's load (a 13 kg child) on sliding feet, faces in contact.
    pub fn new() -> LoadRequest {
        LoadRequest {
            newton: crate::mechanics::strength::LOAD_N,
            feet: crate::mechanics::strength::FEET,
            panel: crate::mechanics::strength::PANEL,
            crease_stiffness: None,
            contact: crate::mechanics::strength::CONTACT,
            out: None,
            case: None,
        }
    }
}

impl Default for LoadRequest {
    fn default() -> Self {
        LoadRequest::new()
    }
}

/// A crease in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CreaseReport {
    /// Its index among the pattern's creases.
    pub crease: usize,
    /// "M" or "V".
    pub kind: crate::crease::CreaseKind,
    /// How far it turned from its folded angle, degrees.
    pub turn_deg: f64,
    /// The moment it carries, N mm.
    pub moment_nmm: f64,
}

/// A face in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaceReport {
    /// Its index among the pattern's faces.
    pub face: usize,
    /// Its edges' largest strain, percent.
    pub strain_percent: f64,
    /// Its strain energy, N mm.
    pub energy_nmm: f64,
}

/// The report of `tuckplot load` (`--json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadReport {
    /// The design.
    pub design: String,
    /// The material profile.
    pub profile: String,
    /// Young's modulus, MPa.
    pub youngs_modulus_mpa: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Thickness, mm.
    pub thickness_mm: f64,
    /// Scored creases' stiffness per mm, N mm / rad / mm.
    pub kf_per_mm: f64,
    /// Panel hinges' rule or stiffness per mm.
    pub kb_per_mm: serde_json::Value,
    /// The load, N.
    pub load_n: f64,
    /// "sliding", "pinned" or "friction".
    pub feet: &'static str,
    /// The friction coefficient, for friction feet.
    pub friction: Option<f64>,
    /// Whether faces in contact push on each other.
    pub contact: bool,
    /// Vertex-face pairs watched for contact.
    pub contact_pairs: usize,
    /// Vertices carrying the load.
    pub loaded_vertices: usize,
    /// Vertices on the floor.
    pub feet_vertices: usize,
    /// Whether the part carries the load.
    pub holds: bool,
    /// Mean downward displacement of the loaded vertices, linear response, mm.
    pub linear_deflection_mm: f64,
    /// The same at the load on the followed path; null when it collapses first.
    pub deflection_mm: Option<f64>,
    /// The load at the limit point, when it comes below the load; null otherwise.
    pub collapse_load_n: Option<f64>,
    /// Where friction feet began to slide, N.
    pub slip_load_n: Option<f64>,
    /// The load-deflection curve: [load N, deflection mm].
    pub path: Vec<[f64; 2]>,
    /// The most turned scored creases (at the load, else at the collapse).
    pub most_turned_creases: Vec<CreaseReport>,
    /// The most strained faces.
    pub most_strained_faces: Vec<FaceReport>,
    /// Linear solves the path took.
    pub iterations: usize,
}

/// The analysis case, for MERLIN2 or any bar-and-hinge code.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseFile {
    /// "tuckplot load case".
    pub format: &'static str,
    /// Node and triangle numbers count from this.
    pub index_base: usize,
    /// Nodes, mm: the folded form, stress free.
    pub nodes: Vec<[f64; 3]>,
    /// Triangles (node numbers).
    pub triangles: Vec<[usize; 3]>,
    /// The scored creases (crease hinges); every other edge between two triangles is a panel
    /// hinge.
    pub fold_edges: Vec<[usize; 2]>,
    /// Young's modulus, MPa.
    #[serde(rename = "E")]
    pub e: f64,
    /// Thickness, mm.
    pub thickness: f64,
    /// Poisson's ratio.
    pub nu: f64,
    /// Crease hinges' stiffness per mm, N mm / rad / mm.
    pub kf_per_mm: f64,
    /// "filipov2017" (`C_B D (L / t)^(1/3) / L`) or a number, N mm / rad / mm.
    pub kb_per_mm: serde_json::Value,
    /// The panel bending constant.
    #[serde(rename = "C_B")]
    pub c_b: f64,
    /// "green" (MERLIN2's linear elastic bar).
    pub bar_strain: &'static str,
    /// [node, fx, fy, fz], 1 = fixed.
    pub supports: Vec<[usize; 4]>,
    /// [node, Fx, Fy, Fz], N.
    pub loads: Vec<(usize, f64, f64, f64)>,
    /// The nodes whose mean downward displacement is the deflection.
    pub deflection_nodes: Vec<usize>,
    /// The floor.
    pub feet: serde_json::Value,
    /// The contact tuckplot adds (null without).
    pub contact: serde_json::Value,
}

/// What `load` did.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadOutcome {
    /// The report.
    pub report: LoadReport,
    /// The analysis itself.
    pub analysis: LoadAnalysis,
    /// What the user should know.
    pub remarks: Vec<Remark>,
    /// The report and the pictures, and the case file.
    pub written: Vec<Written>,
}

/// The stiffness of the sheet a request analyses.
fn sheet_of(
    design: &Design,
    request: &LoadRequest,
) -> Result<(String, SheetStiffness), CommandError> {
    let material = super::folding::material_of(design)?;
    let mut sheet = SheetStiffness::of(&material);
    if let Some(k) = request.crease_stiffness {
        if !(k.is_finite() && k > 0.0) {
            return Err(input(format!(
                "the crease stiffness must be a positive number of N mm / rad per mm ({k} given)"
            )));
        }
        sheet.crease_stiffness = k;
    }
    if let PanelBending::PerMm(k) = request.panel
        && !(k.is_finite() && k > 0.0)
    {
        return Err(input(format!(
            "the panel stiffness must be a positive number of N mm / rad per mm ({k} given)"
        )));
    }
    Ok((material.name.clone(), sheet))
}

fn kb_value(panel: PanelBending) -> serde_json::Value {
    match panel {
        PanelBending::Filipov2017 => "filipov2017".into(),
        PanelBending::PerMm(k) => k.into(),
    }
}

/// The analysis of a design and its pictures, before anything is written.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysed {
    /// The report.
    pub report: LoadReport,
    /// The analysis itself.
    pub analysis: LoadAnalysis,
    /// What the user should know.
    pub remarks: Vec<Remark>,
    /// The load-deflection curve, SVG.
    pub curve_svg: String,
    /// The folded part shaded by strain energy, SVG.
    pub energy_svg: String,
    /// The case analysed.
    pub case: LoadCase,
    /// The sheet's stiffness.
    pub sheet: SheetStiffness,
}

/// Analyse `design` under the load `request` asks for and draw it (its `out` and `case` are
/// not used: nothing is written).
pub fn analysed(design: &Design, request: &LoadRequest) -> Result<Analysed, CommandError> {
    let (profile, sheet) = sheet_of(design, request)?;
    let (model, chosen) = super::built(design, &crate::ModelOptions::default())?;
    crate::plot::check_plottable(&model).map_err(in_file(&design.file))?;
    let pattern = &model.pattern;
    let load_case = case(
        pattern,
        &sheet,
        request.panel,
        request.newton,
        request.contact,
    )
    .map_err(in_file(&design.file))?;
    let analysis = analyse(&load_case, request.feet).map_err(in_file(&design.file))?;
    let report = report_of(
        design, &profile, &sheet, request, &load_case, &analysis, pattern,
    );
    let mut remarks = chosen;
    if let Some(n) = report.collapse_load_n {
        remarks.push(Remark::Warning(format!(
            "the part collapses at {n:.1} N, under the {:.1} N asked for",
            request.newton
        )));
    }
    let curve_svg = crate::chart::svg(&crate::chart::Curve {
        title: &format!(
            "{}: load and deflection ({} feet{})",
            design.name,
            request.feet.as_str(),
            if request.contact { ", contact" } else { "" }
        ),
        path: &analysis.path,
        target_n: request.newton,
        collapse: report.collapse_load_n.map(|n| {
            let d = analysis
                .path
                .iter()
                .find(|p| p[0] == n)
                .map_or(0.0, |p| p[1]);
            [n, d]
        }),
    });
    let energy_svg = energy_svg(design, &model, &analysis);
    Ok(Analysed {
        report,
        analysis,
        remarks,
        curve_svg,
        energy_svg,
        case: load_case,
        sheet,
    })
}

/// Analyse `design` under the load `request` asks for; write the report and the pictures (and
/// the case file, if asked).
pub fn run(design: &Design, request: &LoadRequest) -> Result<LoadOutcome, CommandError> {
    let done = analysed(design, request)?;
    let json = serde_json::to_string_pretty(&done.report).map_err(|e| internal("the report", e))?;
    let out = request
        .out
        .clone()
        .unwrap_or_else(|| default_folder(&design.name));
    let png = |svg: &str| {
        crate::png::of_svg(svg, crate::png::WIDTH_PX).map_err(|e| internal("a picture", e))
    };
    let files: Vec<(String, Vec<u8>)> = vec![
        (
            format!("{}.load.json", design.name),
            (json + "\n").into_bytes(),
        ),
        (
            format!("{}.load-curve.png", design.name),
            png(&done.curve_svg)?,
        ),
        (
            format!("{}.load-curve.svg", design.name),
            done.curve_svg.into_bytes(),
        ),
        (
            format!("{}.load-energy.png", design.name),
            png(&done.energy_svg)?,
        ),
        (
            format!("{}.load-energy.svg", design.name),
            done.energy_svg.into_bytes(),
        ),
    ];
    let borrowed: Vec<(String, &[u8])> = files
        .iter()
        .map(|(n, b)| (n.clone(), b.as_slice()))
        .collect();
    let mut written = vec![folder(&out, &borrowed, "load", &[&design.file])?];
    if let Some(destination) = &request.case {
        let case_file = case_file(&done.case, &done.sheet, request);
        let text = serde_json::to_string_pretty(&case_file).map_err(|e| internal("the case", e))?;
        written.push(single(
            destination,
            || default_folder(&design.name).join(format!("{}.load-case.json", design.name)),
            (text + "\n").into_bytes(),
            &[&design.file],
        )?);
    }
    Ok(LoadOutcome {
        report: done.report,
        analysis: done.analysis,
        remarks: done.remarks,
        written,
    })
}

fn report_of(
    design: &Design,
    profile: &str,
    sheet: &SheetStiffness,
    request: &LoadRequest,
    load_case: &LoadCase,
    analysis: &LoadAnalysis,
    pattern: &CreasePattern,
) -> LoadReport {
    let mut faces = analysis.faces.clone();
    faces.sort_by(|a, b| {
        b.energy_nmm
            .total_cmp(&a.energy_nmm)
            .then(a.face.cmp(&b.face))
    });
    LoadReport {
        design: design.name.clone(),
        profile: profile.into(),
        youngs_modulus_mpa: sheet.youngs_modulus_mpa,
        poisson_ratio: sheet.poisson_ratio,
        thickness_mm: sheet.thickness_mm,
        kf_per_mm: sheet.crease_stiffness,
        kb_per_mm: kb_value(request.panel),
        load_n: request.newton,
        feet: request.feet.as_str(),
        friction: match request.feet {
            Feet::Friction(mu) => Some(mu),
            _ => None,
        },
        contact: request.contact,
        contact_pairs: load_case.contacts.len(),
        loaded_vertices: load_case.loaded.len(),
        feet_vertices: load_case.feet.len(),
        holds: analysis.holds(),
        linear_deflection_mm: analysis.linear_deflection_mm,
        deflection_mm: analysis.deflection_mm,
        collapse_load_n: analysis.collapse_load_n,
        slip_load_n: analysis.slip_load_n,
        path: analysis.path.clone(),
        most_turned_creases: analysis
            .creases
            .iter()
            .take(MOST_STRAINED)
            .map(|c| CreaseReport {
                crease: c.crease,
                kind: pattern.creases[c.crease].kind,
                turn_deg: c.turn.to_degrees(),
                moment_nmm: c.moment_nmm,
            })
            .collect(),
        most_strained_faces: faces
            .iter()
            .take(MOST_STRAINED)
            .map(|f| FaceReport {
                face: f.face,
                strain_percent: 100.0 * f.strain,
                energy_nmm: f.energy_nmm,
            })
            .collect(),
        iterations: analysis.iterations,
    }
}

fn case_file(load_case: &LoadCase, sheet: &SheetStiffness, request: &LoadRequest) -> CaseFile {
    let s = &load_case.structure;
    let supports: Vec<[usize; 4]> = load_case
        .feet
        .iter()
        .map(|&f| {
            let held = |axis: usize| usize::from(!load_case.sliding.free[3 * f + axis]);
            match request.feet {
                Feet::Sliding => [f, held(0), held(1), held(2)],
                _ => [f, 1, 1, 1],
            }
        })
        .collect();
    let reference = load_case.reference();
    CaseFile {
        format: "tuckplot load case",
        index_base: 0,
        nodes: s.rest.iter().map(|p| p.to_array()).collect(),
        triangles: s.faces.clone(),
        fold_edges: s
            .hinges
            .iter()
            .filter(|h| !h.bending)
            .map(|h| [h.v[0], h.v[1]])
            .collect(),
        e: sheet.youngs_modulus_mpa,
        thickness: sheet.thickness_mm,
        nu: sheet.poisson_ratio,
        kf_per_mm: sheet.crease_stiffness,
        kb_per_mm: kb_value(request.panel),
        c_b: PANEL_BENDING_CONSTANT,
        bar_strain: "green",
        supports,
        loads: load_case
            .loaded
            .iter()
            .map(|&(v, _)| {
                (
                    v,
                    reference[3 * v],
                    reference[3 * v + 1],
                    reference[3 * v + 2],
                )
            })
            .collect(),
        deflection_nodes: load_case.loaded.iter().map(|&(v, _)| v).collect(),
        feet: match request.feet {
            Feet::Friction(mu) => serde_json::json!({"model": "friction", "mu": mu,
                "sliding_supports": load_case.feet.iter().map(|&f| {
                    let held = |axis: usize| usize::from(!load_case.sliding.free[3 * f + axis]);
                    [f, held(0), held(1), held(2)]
                }).collect::<Vec<_>>()}),
            f => serde_json::json!({"model": f.as_str()}),
        },
        contact: if request.contact {
            serde_json::json!({
                "model": "vertex-face penalty, 1/2 k gap^2 past the face's plane",
                "stiffness_n_per_mm": load_case.contact_stiffness,
                "pairs": load_case.contacts.iter().map(|p| {
                    serde_json::json!([p.vertex, p.face[0], p.face[1], p.face[2], p.side])
                }).collect::<Vec<_>>(),
            })
        } else {
            serde_json::Value::Null
        },
    }
}

/// The folded part seen obliquely, each face shaded by its strain energy per area (paper
/// colour for none, dark red from the 90th percentile up).
fn energy_svg(design: &Design, model: &crate::Model, analysis: &LoadAnalysis) -> String {
    let pattern = &model.pattern;
    let density: Vec<f64> = analysis
        .faces
        .iter()
        .map(|f| {
            let [a, b, c] = pattern.face3(f.face);
            f.energy_nmm / (0.5 * (b - a).cross(c - a).length()).max(1e-12)
        })
        .collect();
    // The darkest colour at the 90th percentile: a few faces holding most of the energy would
    // leave the rest all pale.
    let mut sorted = density.clone();
    sorted.sort_by(f64::total_cmp);
    let top = sorted[(sorted.len() * 9 / 10).min(sorted.len() - 1)].max(1e-300);
    let ramp = |t: f64| -> [u8; 3] {
        let stops = [
            [222.0, 214.0, 196.0],
            [244.0, 162.0, 97.0],
            [230.0, 57.0, 70.0],
            [120.0, 0.0, 20.0],
        ];
        let s = t.clamp(0.0, 1.0) * 3.0;
        let k = (s.floor() as usize).min(2);
        let f = s - k as f64;
        [0, 1, 2].map(|i| (stops[k][i] + (stops[k + 1][i] - stops[k][i]) * f).round() as u8)
    };
    let view = crate::render::View::oblique(35f64.to_radians(), 30f64.to_radians());
    let picture =
        crate::render::picture_coloured(pattern, view, &|f| ramp((density[f] / top).powf(0.4)));
    // Where the energy is shown: at the load, or at the collapse when that came first.
    let at = analysis.collapse_load_n.map_or_else(
        || format!("at {:.1} N", analysis.load_n),
        |n| format!("at the collapse, {n:.1} N"),
    );
    // The key: the ramp from none to the darkest, and what it measures.
    let key = |top_y: f64| {
        let mut o = String::new();
        let (x0, width, y) = (10.0, 90.0, top_y + 4.0);
        for k in 0..30 {
            let t = k as f64 / 29.0;
            let [r, g, b] = ramp(t);
            let _ = writeln!(
                o,
                "<rect x=\"{:.3}\" y=\"{y:.3}\" width=\"{:.3}\" height=\"4\" fill=\"#{r:02x}{g:02x}{b:02x}\"/>",
                x0 + width * k as f64 / 30.0,
                width / 30.0 + 0.05
            );
        }
        let _ = writeln!(
            o,
            "<g font-family=\"sans-serif\" font-size=\"3.2\" fill=\"#222\">\
             <text x=\"{x0}\" y=\"{:.3}\">0</text>\
             <text x=\"{:.3}\" y=\"{:.3}\" text-anchor=\"end\">{} N mm/mm\u{b2} and up</text>\
             <text x=\"{x0}\" y=\"{:.3}\">strain energy per area {at}</text></g>",
            y + 8.5,
            x0 + width,
            y + 8.5,
            {
                // Three significant figures.
                let digits = (2 - top.log10().floor() as i32).clamp(0, 12) as usize;
                format!("{top:.digits$}")
            },
            y - 1.0,
        );
        o
    };
    crate::render::svg_above(
        &picture,
        160.0,
        &format!(
            "{}: strain energy per area {at} (darkest from {:.3e} N mm/mm^2)",
            design.name, top
        ),
        16.0,
        &key,
    )
}
