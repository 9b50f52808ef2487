//! `inspect`: the report of a design (a table or JSON), one region's tuck search, the OBJ.

use super::deliver::{Written, not_an_input};
use super::{CommandError, Remark, in_file, input, internal};
use crate::tuck::Prefer;
use crate::{Design, ModelOptions, Report, Tolerances};

/// What to report; [`InspectRequest::new`] has the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct InspectRequest {
    /// JSON instead of the table.
    pub json: bool,
    /// With every crease segment (JSON only).
    pub segments: bool,
    /// Instead of the report, every choice of fin for this region.
    pub search: Option<SearchRequest>,
    /// Also write the folded form as OBJ to this file.
    pub obj: Option<std::path::PathBuf>,
    /// The tolerances of the build (what counts as flat).
    pub tol: Tolerances,
    /// The material profile whose thickness the report closes (a built-in's name or a file);
    /// `None`: the design's, else the default.
    pub profile: Option<String>,
}

/// One region's search: which region, whether to go beyond the design's own choices, and the
/// class of fin ranked first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SearchRequest {
    /// The region's id (`r3`).
    pub region: String,
    /// Search every s and root, not only the design's.
    pub extend: bool,
    /// Rank this class first.
    pub prefer: Option<Prefer>,
}

impl InspectRequest {
    /// The table, with the default flat tolerance.
    pub fn new() -> InspectRequest {
        InspectRequest {
            json: false,
            segments: false,
            search: None,
            obj: None,
            tol: Tolerances::default(),
            profile: None,
        }
    }
}

impl Default for InspectRequest {
    fn default() -> Self {
        InspectRequest::new()
    }
}

/// What inspect found: the text for standard output, what else the user should know, and the
/// OBJ if one was written.
#[derive(Debug, Clone)]
pub struct InspectOutcome {
    /// The table or the JSON.
    pub text: String,
    /// The report's warnings, when the text is JSON (the table lists its own).
    pub remarks: Vec<Remark>,
    /// The OBJ file written.
    pub obj: Option<Written>,
}

/// Inspect `design` as `request` says.
pub fn run(design: &Design, request: &InspectRequest) -> Result<InspectOutcome, CommandError> {
    let options = ModelOptions { tol: request.tol };
    let built = crate::strong::build(design, &options).map_err(input)?;
    let model = built.model;
    if let Some(search) = &request.search {
        let result =
            crate::model::search_region(&model, &search.region, search.extend, search.prefer)
                .map_err(|e| in_file(&design.file)(format!("region {}: {e}", search.region)))?;
        let text = if request.json {
            pretty(&result, "serialising the search")?
        } else {
            crate::report::search_table(&result)
        };
        return Ok(InspectOutcome {
            text,
            remarks: Vec::new(),
            obj: None,
        });
    }
    // The OBJ goes where it is asked, into a folder that exists (none is made for it).
    let obj = match &request.obj {
        Some(path) => {
            not_an_input(path, &[&design.file])?;
            let text = crate::preview::folded_obj(&model, &design.name)
                .map_err(|e| internal("internal error", e))?;
            let committed = crate::output::write_atomic(path, text.as_bytes())
                .map_err(|e| input(format!("cannot write {}: {e}", path.display())))?;
            Some(Written {
                paths: vec![path.clone()],
                committed,
                stdout: None,
            })
        }
        None => None,
    };
    let material = match &request.profile {
        Some(name) => crate::profile::material(name).map_err(input)?,
        None => super::folding::material_of(design)?,
    };
    let mut report = Report::new(design, &model)
        .with_strength(&built.strong)
        .with_thickness(&model, &material);
    if request.segments {
        report = report.with_segments(&model);
    }
    let (text, remarks) = if request.json {
        let mut remarks: Vec<Remark> = report
            .warnings
            .iter()
            .map(|w| Remark::Warning(w.message.clone()))
            .collect();
        // The fold path of a design a plot would cut (an invalid one has no sheet to fold).
        if crate::plot::check_plottable(&model).is_ok() {
            match super::folding::path_of(design, &model, crate::mechanics::DEFAULT_STATES)? {
                Ok(path) => report.fold_path = Some(crate::report::FoldPathReport::of(&path)),
                Err(e) => remarks.push(Remark::Warning(format!("no fold path: {e}"))),
            }
        }
        let text = pretty(&report, "serialising the report")?;
        (text, remarks)
    } else {
        (report.to_table(&model), Vec::new())
    };
    Ok(InspectOutcome { text, remarks, obj })
}

/// `value` as pretty JSON and a newline.
fn pretty(value: &impl serde::Serialize, what: &str) -> Result<String, CommandError> {
    let mut s = serde_json::to_string_pretty(value).map_err(|e| internal(what, e))?;
    s.push('\n');
    Ok(s)
}
