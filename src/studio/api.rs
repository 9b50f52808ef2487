//! The studio's requests: the design as the file holds it, a rebuild of the page's document,
//! the search of a region, saving, and the commands of the buttons. Every design goes through
//! the command line's own parser and build, so the page sees the same errors.

use super::action::{Action, Outcome, Runner};
use super::doc::{DesignDoc, updated_text};
use super::reply::Reply;
use super::view::{Problem, build_view, built, view, view_near};
use crate::interchange::ExportFormat;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::UNIX_EPOCH;

/// The page's answer to a design it cannot show.
fn problem(p: &Problem) -> Reply {
    Reply::json(422, &json!({ "problem": p }))
}

/// What the server remembers between requests. Requests are answered at once on their
/// connections' threads: rebuilds only read it, and what writes holds `writing`.
pub struct State {
    design: PathBuf,
    /// The last command a button ran, whose files may be fetched.
    last_run: Mutex<Option<Outcome>>,
    /// Held by a save and by a button's command, so two never write at once.
    writing: Mutex<()>,
}

/// A lock whose holder panicked is still good: the data it guards is replaced whole.
fn locked<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

impl State {
    pub fn new(design: PathBuf) -> State {
        State {
            design,
            last_run: Mutex::new(None),
            writing: Mutex::new(()),
        }
    }

    fn text(&self) -> Result<String, Reply> {
        crate::input::read_capped(&self.design, crate::input::MAX_DESIGN_BYTES).map_err(|e| {
            Reply::refused(500, &format!("cannot read {}: {e}", self.design.display()))
        })
    }

    /// The text Save would write for `doc`: the user's file with what changed rewritten, so an
    /// error's line is the line in their file (the document's own text if the file is unreadable).
    fn text_of(&self, doc: &DesignDoc) -> String {
        match self.text() {
            Ok(original) => updated_text(&original, doc),
            Err(_) => doc.to_toml(),
        }
    }

    /// When the file last changed (ns since the epoch; 0 if unknown).
    fn mtime(&self) -> u128 {
        std::fs::metadata(&self.design)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.duration_since(UNIX_EPOCH).ok())
            .map_or(0, |d| d.as_nanos())
    }
}

/// The design file: its text, its document for the page (when it has the file's form) and the
/// view or the problem.
pub fn design(state: &State) -> Reply {
    let text = match state.text() {
        Ok(t) => t,
        Err(r) => return r,
    };
    let mut out = json!({
        "file": state.design.display().to_string(),
        "mtime": state.mtime().to_string(),
        "text": text,
        "doc": DesignDoc::of_text(&text),
        "exports": crate::interchange::ExportFormat::ALL.map(|f| f.name()),
        "crease_colours": crease_colours(),
        "save_problem": save_problem(&state.design),
    });
    match build_view(&state.design, &text) {
        Ok((_, _, view)) => out["view"] = json!(view),
        Err(p) => out["problem"] = json!(p),
    }
    Reply::json(200, &out)
}

/// Why Save cannot write the design file, said when the page opens it (not at the first Save):
/// a link (saving never follows one) or a read-only file.
fn save_problem(design: &std::path::Path) -> Option<String> {
    let meta = std::fs::symlink_metadata(design).ok()?;
    if meta.file_type().is_symlink() {
        return Some(format!(
            "{} is a symbolic link: Save never writes through a link; open the file it points to",
            design.display()
        ));
    }
    if meta.permissions().readonly() {
        return Some(format!("{} is read-only: Save is off", design.display()));
    }
    None
}

/// Each crease kind's colour as the page draws it (`#d62728`), by the label the view uses.
fn crease_colours() -> serde_json::Value {
    let mut out = serde_json::Map::new();
    for kind in crate::crease::CreaseKind::ALL {
        let style = kind.style();
        let [r, g, b] = style.colour;
        out.insert(style.label.into(), json!(format!("#{r:02x}{g:02x}{b:02x}")));
    }
    serde_json::Value::Object(out)
}

/// When the file last changed, for the page to reload a file edited elsewhere.
pub fn changed(state: &State) -> Reply {
    Reply::json(200, &json!({ "mtime": state.mtime().to_string() }))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BuildRequest {
    doc: DesignDoc,
}

/// `api/build`'s request: the document, and during a drag of a big pattern the wedges to send.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ViewRequest {
    doc: DesignDoc,
    #[serde(default)]
    near: Option<super::view::Near>,
}

fn parse<'a, T: Deserialize<'a>>(body: &'a [u8]) -> Result<T, Reply> {
    serde_json::from_slice(body).map_err(|e| Reply::refused(400, &format!("bad request: {e}")))
}

/// The view of the page's document (422 with the command line's error if it is not valid);
/// with `near`, only the wedges near a dragged handle are in its mesh.
pub fn build(state: &State, body: &[u8]) -> Reply {
    let request: ViewRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    match built(&state.design, &state.text_of(&request.doc)) {
        Ok((design, model)) => {
            #[derive(serde::Serialize)]
            struct Built {
                view: super::view::View,
            }
            let order = design.shape.order;
            let view = match request.near {
                None => view(&design, &model),
                Some(n) if n.copy < order => view_near(&design, &model, n),
                Some(n) => {
                    let why = format!("near.copy {} is not a wedge of N = {order}", n.copy);
                    return Reply::refused(400, &format!("bad request: {why}"));
                }
            };
            Reply::json(200, &Built { view })
        }
        Err(p) => problem(&p),
    }
}

/// The thick sheet's closure of the page's document (the report's `thickness`, as `inspect`
/// gives it; null without a readable profile): asked for once a view has settled, so no view
/// waits for the thickness solve.
pub fn closure(state: &State, body: &[u8]) -> Reply {
    let request: BuildRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    match built(&state.design, &state.text_of(&request.doc)) {
        Ok((design, model)) => Reply::json(
            200,
            &json!({ "thickness": super::view::closure(&design, &model) }),
        ),
        Err(p) => problem(&p),
    }
}

/// The simulated fold path of the page's document (for the fold slider): what `inspect --json`
/// reports of it and every state's vertices, mm.
pub fn fold(state: &State, body: &[u8]) -> Reply {
    let request: BuildRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    let (design, model) = match built(&state.design, &state.text_of(&request.doc)) {
        Ok(built) => built,
        Err(p) => return problem(&p),
    };
    let path =
        match crate::command::folding::path_of(&design, &model, crate::mechanics::DEFAULT_STATES) {
            Ok(Ok(path)) => path,
            Ok(Err(e)) => return Reply::refused(422, &format!("no fold path: {e}")),
            Err(e) => return Reply::refused(422, &e.to_string()),
        };
    let states: Vec<Value> = path
        .states
        .iter()
        .map(|s| {
            let coords: Vec<[f64; 3]> = s.positions.iter().map(|p| p.to_array()).collect();
            let strain = super::view::face_strain(&model.pattern, &s.positions);
            json!({ "percent": s.percent, "positions": coords, "face_strain": strain })
        })
        .collect();
    Reply::json(
        200,
        &json!({ "report": crate::report::FoldPathReport::of(&path), "states": states }),
    )
}

/// The folded part under the default load (as `tuckplot load` with no options): its report and
/// its two pictures (the load-deflection curve, the part shaded by strain energy).
pub fn load(state: &State, body: &[u8]) -> Reply {
    let request: BuildRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    let (design, _) = match built(&state.design, &state.text_of(&request.doc)) {
        Ok(built) => built,
        Err(p) => return problem(&p),
    };
    match crate::command::load::analysed(&design, &crate::command::load::LoadRequest::new()) {
        Ok(done) => Reply::json(
            200,
            &json!({
                "report": done.report,
                "curve_svg": done.curve_svg,
                "energy_svg": done.energy_svg,
                "remarks": done.remarks.iter().map(|r| match r {
                    crate::command::Remark::Warning(w) => format!("warning: {w}"),
                    crate::command::Remark::Note(n) => format!("note: {n}"),
                }).collect::<Vec<_>>(),
            }),
        ),
        Err(e) => Reply::refused(422, &e.to_string()),
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SearchRequest {
    doc: DesignDoc,
    region: String,
    #[serde(default)]
    prefer: Option<crate::tuck::Prefer>,
    #[serde(default)]
    extend: bool,
}

/// The search of a region (as `inspect --search`): every entry and the chosen one.
pub fn search(state: &State, body: &[u8]) -> Reply {
    let request: SearchRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    let (_, model) = match built(&state.design, &state.text_of(&request.doc)) {
        Ok(built) => built,
        Err(p) => return problem(&p),
    };
    match crate::model::search_region(&model, &request.region, request.extend, request.prefer) {
        Ok(result) => Reply::json(
            200,
            &json!({ "table": crate::report::search_table(&result), "result": result }),
        ),
        Err(e) => problem(&Problem {
            kind: e.kind().to_string(),
            message: format!("--search {}: {e}", request.region),
            field: String::new(),
        }),
    }
}

/// Save the document into the design file: the user's text with only what changed rewritten,
/// written whole or not at all. A document the design parser refuses is not saved.
pub fn save(state: &State, body: &[u8]) -> Reply {
    let request: BuildRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    let _writing = locked(&state.writing);
    let original = match state.text() {
        Ok(t) => t,
        Err(r) => return r,
    };
    let text = updated_text(&original, &request.doc);
    if let Err(e) = crate::design::parse(&state.design, &text) {
        return problem(&Problem::of_design(&e));
    }
    let done = match crate::output::write_atomic(&state.design, text.as_bytes()) {
        Ok(done) => done,
        Err(e) => return Reply::refused(500, &format!("cannot save: {e}")),
    };
    Reply::json(
        200,
        &json!({ "mtime": state.mtime().to_string(), "text": text, "warnings": done.warnings }),
    )
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RunRequest {
    action: String,
    #[serde(default)]
    format: Option<String>,
}

/// Run a button's command on the saved design; its manifest, when it wrote one.
pub fn run(state: &State, body: &[u8], runner: &Runner) -> Reply {
    let request: RunRequest = match parse(body) {
        Ok(r) => r,
        Err(r) => return r,
    };
    let action = match (request.action.as_str(), request.format.as_deref()) {
        ("plot", _) => Action::Plot,
        ("guide", _) => Action::Guide,
        ("export", Some(f)) => match ExportFormat::of(f) {
            Some(f) => Action::Export(f),
            None => return Reply::refused(400, &format!("no export format {f:?}")),
        },
        _ => return Reply::refused(400, "action is plot, guide or export (with a format)"),
    };
    let writing = locked(&state.writing);
    let outcome = runner(&state.design, action);
    drop(writing);
    let manifest = std::fs::read_to_string(outcome.folder.join("manifest.json"))
        .ok()
        .filter(|_| outcome.files.iter().any(|f| f == "manifest.json"))
        .and_then(|t| serde_json::from_str::<Value>(&t).ok());
    let reply = json!({
        "ok": outcome.ok,
        "message": outcome.message,
        "folder": outcome.folder.display().to_string(),
        "files": outcome.files,
        "manifest": manifest,
    });
    *locked(&state.last_run) = Some(outcome);
    Reply::json(200, &reply)
}

/// A file the last command wrote (only those, by plain name).
pub fn output_file(state: &State, name: &str) -> Reply {
    let last = locked(&state.last_run);
    let Some(run) = last.as_ref() else {
        return Reply::refused(404, "no command has run");
    };
    if crate::name::check(name).is_err() || !run.files.iter().any(|f| f == name) {
        return Reply::refused(404, "not a file of the last command");
    }
    match std::fs::read(run.folder.join(name)) {
        Ok(bytes) => Reply {
            status: 200,
            content_type: super::assets::content_type(name),
            body: bytes,
        },
        Err(e) => Reply::refused(404, &format!("{name}: {e}")),
    }
}
