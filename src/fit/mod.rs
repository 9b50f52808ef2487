//! `fit`: from a target size and a sheet to a design that plots. A family (a few parameters
//! over a template, [`family`]) is searched ([`search`]) for members that fold to the target's
//! proportion, tuck every blank region penetration-free with the class asked for, and fit the
//! sheet less its margins at the target's size ([`measure`]). Every candidate is a design text
//! built by the same model as every other command, so the file written is the one scored.

pub mod family;
pub mod measure;
pub mod search;

pub use family::Family;
pub use measure::{Measure, TuckWish, Unmet};

use crate::design;
use crate::model::{ModelOptions, build};
use crate::parallel::parallel_map;
use search::{Budget, Scored};
use std::fmt::Write;
use std::path::Path;

/// A fitted design folds within this relative error of the target's width and height.
pub const SIZE_TOLERANCE: f64 = 0.05;
/// Smallest folded width or height accepted, mm.
pub const MIN_SIZE_MM: f64 = 1.0;
/// Most candidates reported (each is written and built again).
pub const MAX_TOP: usize = 50;
/// Orders accepted (a work bound: each evaluation builds a mesh of about 4 N n faces).
pub const MAX_ORDER: usize = 48;
/// Fin faces thinner than this (degrees) count as fragile: ranked behind sturdier candidates.
pub const STURDY_FIN_DEG: f64 = 10.0;
/// So do t-points nearer the surface than this part of the target width.
pub const CLEARANCE_FRACTION: f64 = 0.02;
/// How much fragility weighs against the size error (at most this much is added).
const FRAGILITY_WEIGHT: f64 = 0.05;
/// Size errors below this count as none in the search, so that among members this close to
/// the target the sturdiest wins.
const SIZE_SLACK: f64 = SIZE_TOLERANCE / 2.0;
/// Among members equally sturdy and within the slack, the one nearer the target ranks first.
const NEARER_WEIGHT: f64 = 1e-3;
/// Candidates are distinct when some parameter differs by this part of its range.
const DISTINCT: f64 = 0.05;

/// Candidates weighed under the default load when ranking by strength (at least).
pub const STRENGTH_POOL: usize = 6;

/// What orders the candidates that meet the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Rank {
    /// The nearest the target size first (sturdier fins first among equals).
    Size,
    /// The strongest under the default load first (`tuckplot load` with no options).
    Strength,
}

/// The search's work: samples, refined starts, step and evaluations per start.
const BUDGET: Budget = Budget {
    samples: 320,
    refined: 8,
    min_step: 1.0 / 512.0,
    evaluations: 300,
};

/// What the user asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct FitRequest {
    /// The family of designs searched.
    pub family: Family,
    /// Rotational order N.
    pub order: usize,
    /// Stock sheet (w, h), mm.
    pub sheet: (f64, f64),
    /// Folded width (the footprint's larger extent) and height, mm.
    pub size: (f64, f64),
    /// Kept clear on every side of the sheet, mm.
    pub margin_mm: f64,
    /// Which fins are acceptable (inside, outside, any).
    pub tucks: TuckWish,
    /// Candidates reported.
    pub top: usize,
    /// Seed of the search's sampling: the same seed, the same candidates.
    pub seed: u64,
    /// What orders the candidates.
    pub rank: Rank,
}

/// A field of a [`FitRequest`], as errors name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitField {
    /// [`FitRequest::order`].
    Order,
    /// [`FitRequest::size`].
    Size,
    /// [`FitRequest::margin_mm`].
    MarginMm,
    /// [`FitRequest::sheet`].
    Sheet,
    /// [`FitRequest::top`].
    Top,
}

impl FitField {
    /// Its name in the request (`margin_mm`).
    pub fn name(self) -> &'static str {
        match self {
            FitField::Order => "order",
            FitField::Size => "size",
            FitField::MarginMm => "margin_mm",
            FitField::Sheet => "sheet",
            FitField::Top => "top",
        }
    }
}

/// Candidates reported by default.
pub const DEFAULT_TOP: usize = 5;
/// The search's seed by default.
pub const DEFAULT_SEED: u64 = 1;

impl FitRequest {
    /// `family` of `order` folded to `size` on the default sheet (less the default margin), any
    /// inside tucks, the default number of candidates and seed.
    pub fn new(family: Family, order: usize, size: (f64, f64)) -> FitRequest {
        FitRequest {
            family,
            order,
            sheet: crate::plot::DEFAULT_SHEET_MM,
            size,
            margin_mm: crate::plot::DEFAULT_MARGIN_MM,
            tucks: TuckWish::Inside,
            top: DEFAULT_TOP,
            seed: DEFAULT_SEED,
            rank: Rank::Size,
        }
    }
}

/// A request that cannot be met or makes no sense.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum FitError {
    #[error("invalid_input: {} {problem}", field.name())]
    /// A request's field out of range or inconsistent.
    InvalidInput {
        /// The field.
        field: FitField,
        /// Its value and the rule it breaks (`2 must be between 3 and 48`).
        problem: String,
    },
    /// Ranking by strength needs the default material, which did not load.
    #[error("strength: {0}")]
    Strength(String),
    /// The family reaches no member within the tolerance: `constraint` says what stops it,
    /// `closest` what came nearest.
    #[error("unreachable: {constraint}; {closest}")]
    Unreachable {
        /// What stops the family reaching the target.
        constraint: String,
        /// What came nearest.
        closest: String,
    },
}

/// One fitted design.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// The family's parameter values.
    pub values: Vec<f64>,
    /// Every length of the template times this.
    pub scale: f64,
    /// Measured on the written design.
    pub measure: Measure,
    /// The largest relative error of width and height against the target.
    pub size_error: f64,
    /// The design file, commented.
    pub design: String,
    /// How it carries the default load (ranking by strength only; `None` if it could not be
    /// analysed).
    pub strength: Option<crate::mechanics::strength::Strength>,
}

impl Candidate {
    /// The part of the sheet (less margins) the crease pattern covers.
    pub fn sheet_use(&self, request: &FitRequest) -> f64 {
        let usable = (request.sheet.0 - 2.0 * request.margin_mm)
            * (request.sheet.1 - 2.0 * request.margin_mm);
        self.measure.sheet.x * self.measure.sheet.y / usable
    }
}

/// The outcome of a fit: the best candidates, best first, and the work done.
#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    /// The best candidates, best first.
    pub candidates: Vec<Candidate>,
    /// How many members were built and measured.
    pub evaluated: usize,
    /// Ranking by strength: how the first compares with the candidate nearest the target size
    /// (`None` when that is the first, or either could not be analysed).
    pub stronger_than_nearest: Option<String>,
}

/// The scale and the size error of a member measured at scale 1, on the request's sheet:
/// the scale that balances the width and height errors, capped where the crease pattern
/// fills the sheet less its margins. Also whether the cap bound.
fn sizing(m: &Measure, request: &FitRequest) -> (f64, f64, bool) {
    let (w, h) = request.size;
    let (rw, rh) = (m.footprint() / w, m.folded.z / h);
    let balanced = 2.0 / (rw + rh);
    let usable = |side: f64, cp: f64| (side - 2.0 * request.margin_mm) / cp;
    // A part per million inside, so that the lengths rounded in the file stay inside too.
    let cap =
        usable(request.sheet.0, m.sheet.x).min(usable(request.sheet.1, m.sheet.y)) * (1.0 - 1e-6);
    let scale = balanced.min(cap);
    let error = (scale * rw - 1.0).abs().max((scale * rh - 1.0).abs());
    (scale, error, cap < balanced)
}

/// 0 for a sturdy member, up to 1 for thin fin faces and t-points touching the surface.
fn fragility(m: &Measure, scale: f64, request: &FitRequest) -> f64 {
    let thin = m
        .min_fin_angle_deg
        .map_or(0.0, |a| (1.0 - a / STURDY_FIN_DEG).max(0.0));
    let near = m.clearance_mm.map_or(0.0, |c| {
        (1.0 - c * scale / (CLEARANCE_FRACTION * request.size.0)).max(0.0)
    });
    (thin + near) / 2.0
}

/// The family's parameter values at a point of the unit cube.
fn values_at(family: Family, x: &[f64]) -> Vec<f64> {
    family
        .parameters()
        .iter()
        .zip(x)
        .map(|(p, t)| p.lo + t * (p.hi - p.lo))
        .collect()
}

/// A fin's choice as found: its region, `s` and `roots`.
type Choice = (String, Vec<f64>, Vec<crate::tuck::Root>);

/// The `[[tuck]]` tables: searched (during the search), or the choice found, written out.
enum Tucks<'a> {
    Searched(TuckWish),
    Chosen(&'a [Choice]),
}

fn design_text(request: &FitRequest, values: &[f64], scale: f64, tucks: Tucks) -> String {
    let mut t = format!("format = 1\nname = \"{}\"\n\n", name(request));
    t.push_str(&request.family.shape_text(request.order, values, scale));
    match tucks {
        Tucks::Searched(wish) => {
            for region in request.family.regions() {
                let _ = write!(t, "\n[[tuck]]\nregion = \"{region}\"\nsearch = true\n");
                if let Some(prefer) = wish.prefer() {
                    let _ = writeln!(t, "prefer = \"{prefer}\"");
                }
            }
        }
        Tucks::Chosen(fins) => {
            for (region, s, roots) in fins {
                let s: Vec<String> = s
                    .iter()
                    .map(|x| format!("{:?}", (x * 1e9).round() / 1e9))
                    .collect();
                let roots: Vec<String> = roots.iter().map(|r| r.value().to_string()).collect();
                let _ = write!(
                    t,
                    "\n[[tuck]]\nregion = \"{region}\"\ns = [{}]\nroots = [{}]\n",
                    s.join(", "),
                    roots.join(", ")
                );
            }
        }
    }
    let _ = write!(
        t,
        "\n[fabrication]\nsheet_mm = [{:?}, {:?}]\n",
        request.sheet.0, request.sheet.1
    );
    t
}

/// The design's name: family, order and target.
pub fn name(request: &FitRequest) -> String {
    format!(
        "{}-{}-{}x{}",
        request.family.name(),
        request.order,
        request.size.0,
        request.size.1
    )
}

/// Build a design text, or why the model refuses it: a `[[tuck]]` refused for its fin (no
/// trilateration, ...) is the tucks' failure; a region that is not a closed blank space, and
/// anything before the tucks, the shape's.
fn built(text: &str) -> Result<crate::Model, Unmet> {
    let design =
        design::parse(Path::new("fit.toml"), text).map_err(|e| Unmet::Shape(e.to_string()))?;
    build(&design, &ModelOptions::default()).map_err(|e| {
        let kind = e.source.kind();
        let why = format!("{kind} ({})", e.place);
        let no_region = matches!(kind, "not_a_closed_blank_polygon" | "invalid_tuck");
        if matches!(e.place, crate::model::BuildPlace::Tuck { .. }) && !no_region {
            Unmet::Tucks(why)
        } else {
            Unmet::Shape(why)
        }
    })
}

/// A member at scale 1 with its tucks searched: its measure and its fins' choices.
fn member(request: &FitRequest, values: &[f64]) -> Result<(Measure, Vec<Choice>), Unmet> {
    let model = built(&design_text(
        request,
        values,
        1.0,
        Tucks::Searched(request.tucks),
    ))?;
    let measure = Measure::of(&model, request.family.regions(), request.tucks);
    let choices = model
        .fins
        .iter()
        .map(|f| (f.fin.region.clone(), f.fin.s.clone(), f.fin.roots.clone()))
        .collect();
    Ok((measure, choices))
}

/// Why the member at `x` fails, if it does.
fn rejection(request: &FitRequest, x: &[f64]) -> Option<Unmet> {
    match member(request, &values_at(request.family, x)) {
        Ok((m, _)) => m.failure,
        Err(f) => Some(f),
    }
}

/// The search's objective: the size error beyond the slack plus a little for fragility;
/// infinite for a member that fails.
fn objective(request: &FitRequest, x: &[f64]) -> f64 {
    match member(request, &values_at(request.family, x)) {
        Ok((m, _)) if m.failure.is_none() => {
            let (scale, error, _) = sizing(&m, request);
            (error - SIZE_SLACK).max(0.0)
                + FRAGILITY_WEIGHT * fragility(&m, scale, request)
                + NEARER_WEIGHT * error
        }
        _ => f64::INFINITY,
    }
}

/// The part of a sheet a device reaches: the smaller of each side and the device's range.
pub fn usable_sheet((w, h): (f64, f64), device: &crate::profile::Device) -> (f64, f64) {
    (
        w.min(device.motion.range_mm[0]),
        h.min(device.motion.range_mm[1]),
    )
}

/// Refuse a request whose numbers are out of range, before any search (fit does it too).
pub fn check(request: &FitRequest) -> Result<(), FitError> {
    let bad = |field, problem| Err(FitError::InvalidInput { field, problem });
    let (sw, sh) = request.sheet;
    let (w, h) = request.size;
    if !(3..=MAX_ORDER).contains(&request.order) {
        return bad(
            FitField::Order,
            format!("{} must be between 3 and {MAX_ORDER}", request.order),
        );
    }
    // A folded size is below the sheet's, and at least a millimetre: the file's lengths are
    // written to 1e-6 mm.
    let sizes = MIN_SIZE_MM..=design::MAX_SHEET_MM;
    let n = crate::shown::number;
    if !(sizes.contains(&w) && sizes.contains(&h)) {
        return bad(
            FitField::Size,
            format!(
                "{}x{}: width and height must be between {MIN_SIZE_MM} and {} mm",
                n(w),
                n(h),
                design::MAX_SHEET_MM
            ),
        );
    }
    // The margin plot needs for its marks: a design fitted closer to the edge would not plot.
    let min_margin = crate::stage::register::min_margin_mm();
    if !(request.margin_mm >= min_margin && request.margin_mm.is_finite()) {
        return bad(
            FitField::MarginMm,
            format!(
                "{}: at least {min_margin} mm, as plot keeps (the pin holes, check marks and the orientation glyph live in it)",
                n(request.margin_mm)
            ),
        );
    }
    if !(sw > 2.0 * request.margin_mm && sh > 2.0 * request.margin_mm)
        || sw > design::MAX_SHEET_MM
        || sh > design::MAX_SHEET_MM
    {
        return bad(
            FitField::Sheet,
            format!(
                "{}x{}: each side must exceed twice the margin ({} mm) and be at most {} mm",
                n(sw),
                n(sh),
                n(request.margin_mm),
                design::MAX_SHEET_MM
            ),
        );
    }
    if !(1..=MAX_TOP).contains(&request.top) {
        return bad(
            FitField::Top,
            format!("{} must be between 1 and {MAX_TOP}", request.top),
        );
    }
    Ok(())
}

/// Fit the family to the request: the best `top` distinct candidates that meet the target, or
/// why none does.
pub fn fit(request: &FitRequest) -> Result<FitResult, FitError> {
    check(request)?;
    let dim = request.family.parameters().len();
    let evaluate = |xs: Vec<Vec<f64>>| parallel_map(xs, |x| objective(request, &x));
    let all: Vec<Scored> = search::search(dim, request.seed, BUDGET, &evaluate);
    let evaluated = all.len();
    let mut candidates: Vec<Candidate> = Vec::new();
    let mut closest: Option<(Candidate, bool)> = None;
    // Sorted by the objective, which is about the size error: past the first few that miss,
    // the rest miss too.
    let mut examined = 0;
    let pool = match request.rank {
        Rank::Size => request.top,
        Rank::Strength => request.top.max(STRENGTH_POOL),
    };
    for s in all.iter().filter(|s| s.value.is_finite()) {
        if candidates.len() >= pool || examined >= 4 * pool + 8 {
            break;
        }
        let values = values_at(request.family, &s.x);
        // Distinct candidates: parameters apart by more than the search's resolution.
        let same = |c: &Candidate| {
            c.values
                .iter()
                .zip(&values)
                .zip(request.family.parameters())
                .all(|((a, b), p)| (a - b).abs() < (p.hi - p.lo) * DISTINCT)
        };
        if candidates.iter().any(same) {
            continue;
        }
        examined += 1;
        let Some((candidate, capped)) = finished(request, &values) else {
            continue;
        };
        if candidate.size_error <= SIZE_TOLERANCE {
            candidates.push(candidate);
        } else if closest.is_none() {
            closest = Some((candidate, capped));
        }
    }
    if candidates.is_empty() {
        return Err(unreachable(request, closest, &all));
    }
    let stronger_than_nearest = match request.rank {
        Rank::Size => None,
        Rank::Strength => rank_by_strength(&mut candidates)?,
    };
    candidates.truncate(request.top);
    Ok(FitResult {
        candidates,
        evaluated,
        stronger_than_nearest,
    })
}

/// Weigh every candidate under the default load on the default material and put the strongest
/// first (a candidate that could not be analysed last; ties keep the size order). Says how the
/// first compares with the one nearest the target.
fn rank_by_strength(candidates: &mut Vec<Candidate>) -> Result<Option<String>, FitError> {
    let material = crate::profile::material(crate::plot::DEFAULT_PROFILE)
        .map_err(|e| FitError::Strength(e.to_string()))?;
    let sheet = crate::mechanics::SheetStiffness::of(&material);
    let weighed = parallel_map(std::mem::take(candidates), |mut c| {
        c.strength = built(&c.design)
            .ok()
            .and_then(|m| crate::mechanics::strength::Strength::of(&m.pattern, &sheet).ok());
        c
    });
    let nearest = weighed[0].clone();
    let mut order: Vec<(usize, Candidate)> = weighed.into_iter().enumerate().collect();
    order.sort_by(|(a, ca), (b, cb)| match (&ca.strength, &cb.strength) {
        (Some(x), Some(y)) => x.stronger(y).then(a.cmp(b)),
        (Some(_), None) => std::cmp::Ordering::Less,
        (None, Some(_)) => std::cmp::Ordering::Greater,
        (None, None) => a.cmp(b),
    });
    let first_was = order[0].0;
    *candidates = order.into_iter().map(|(_, c)| c).collect();
    for c in candidates.iter_mut() {
        let line = match &c.strength {
            Some(s) => format!(
                "# Under the default load ({:.1} N on sliding feet, {}): it {}.\n",
                s.load_n,
                material.name,
                s.describe()
            ),
            None => "# Under the default load: it could not be analysed.\n".into(),
        };
        if let Some(at) = c.design.find("#\n# Family parameters:") {
            c.design.insert_str(at, &line);
        }
    }
    Ok(
        match (first_was, &candidates[0].strength, &nearest.strength) {
            (0, _, _) => None,
            (_, Some(a), Some(b)) => Some(format!(
                "it {}; the candidate nearest the target size {}: {}",
                a.describe(),
                b.describe(),
                a.versus(b)
            )),
            _ => None,
        },
    )
}

/// A member written at its scale with its tucks as found, rebuilt and measured; and whether
/// the sheet capped its scale.
fn finished(request: &FitRequest, values: &[f64]) -> Option<(Candidate, bool)> {
    let (m, choices) = member(request, values).ok()?;
    let (scale, _, capped) = sizing(&m, request);
    let body = design_text(request, values, scale, Tucks::Chosen(&choices));
    let model = built(&body).ok()?;
    let measure = Measure::of(&model, request.family.regions(), request.tucks);
    if measure.failure.is_some() {
        return None;
    }
    let (w, h) = request.size;
    let size_error = (measure.footprint() / w - 1.0)
        .abs()
        .max((measure.folded.z / h - 1.0).abs());
    let design = format!("{}{body}", header(request, values, &measure, size_error));
    Some((
        Candidate {
            values: values.to_vec(),
            scale,
            measure,
            size_error,
            design,
            strength: None,
        },
        capped,
    ))
}

fn header(request: &FitRequest, values: &[f64], m: &Measure, error: f64) -> String {
    let (w, h) = request.size;
    let mut t = format!(
        "# {}: a {} of order {} fitted by `tuckplot fit` to {w} x {w} x {h} mm on a {} x {} mm sheet\n\
         # (margin {} mm, tucks {}, seed {}).\n#\n",
        name(request),
        request.family.name(),
        request.order,
        request.sheet.0,
        request.sheet.1,
        request.margin_mm,
        request.tucks.name(),
        request.seed
    );
    let _ = writeln!(
        t,
        "# Measured: folded {:.1} x {:.1} x {:.1} mm (within {:.1} % of the target); crease pattern {:.1} x {:.1} mm.",
        m.folded.x,
        m.folded.y,
        m.folded.z,
        error * 100.0,
        m.sheet.x,
        m.sheet.y
    );
    if !m.fins.is_empty() {
        let fins: Vec<String> = m
            .fins
            .iter()
            .map(|(r, c)| format!("{r} {}", c.as_str()))
            .collect();
        let _ = writeln!(
            t,
            "# Fins: {}, penetration-free; thinnest fin face {:.1} deg; t-points {:.1} mm from the surface.",
            fins.join(", "),
            m.min_fin_angle_deg.unwrap_or(0.0),
            m.clearance_mm.unwrap_or(0.0)
        );
    }
    let _ = writeln!(t, "#\n# Family parameters:");
    for (p, v) in request.family.parameters().iter().zip(values) {
        let _ = writeln!(t, "#   {} = {v:.4}: {}", p.name, p.doc);
    }
    t.push_str("#\n# Next: tuckplot inspect, plot, guide or studio on this file.\n");
    t
}

/// Why nothing met the target, with the closest member found.
fn unreachable(
    request: &FitRequest,
    closest: Option<(Candidate, bool)>,
    all: &[Scored],
) -> FitError {
    let (w, h) = request.size;
    match closest {
        Some((c, capped)) => {
            let m = &c.measure;
            let constraint = if capped {
                format!(
                    "the sheet: a {} folding to {w} x {h} mm needs a crease pattern larger than {} x {} mm less {} mm margins",
                    request.family.name(),
                    request.sheet.0,
                    request.sheet.1,
                    request.margin_mm
                )
            } else {
                format!(
                    "the proportion: no member of the {} family of order {} folds to height / width = {:.2} within {:.0} %",
                    request.family.name(),
                    request.order,
                    h / w,
                    SIZE_TOLERANCE * 100.0
                )
            };
            FitError::Unreachable {
                constraint,
                closest: format!(
                    "the closest found folds to {:.1} x {:.1} x {:.1} mm on a {:.1} x {:.1} mm crease pattern ({:.1} % off)",
                    m.folded.x,
                    m.folded.y,
                    m.folded.z,
                    m.sheet.x,
                    m.sheet.y,
                    c.size_error * 100.0
                ),
            }
        }
        None => no_member(request, all),
    }
}

/// Members sampled to say why none works.
const WHY_SAMPLES: usize = 64;

/// Why no member works: the tucks where some sampled member builds a valid shape (then the
/// commonest tuck failure), else the shape (its commonest failure).
fn no_member(request: &FitRequest, all: &[Scored]) -> FitError {
    let reasons: Vec<Unmet> = all
        .iter()
        .take(WHY_SAMPLES)
        .filter_map(|s| rejection(request, &s.x))
        .collect();
    let tucks = reasons.iter().any(|r| matches!(r, Unmet::Tucks(_)));
    let mut counts: std::collections::BTreeMap<&Unmet, usize> = Default::default();
    for r in reasons
        .iter()
        .filter(|r| matches!(r, Unmet::Tucks(_)) == tucks)
    {
        *counts.entry(r).or_default() += 1;
    }
    let (why, count) = counts
        .iter()
        .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
        .map_or(("none".to_string(), 0), |(r, n)| (r.to_string(), *n));
    let what = if tucks {
        format!(
            "the tucks: no member of the {} family of order {} tucks every blank region ({}) without penetration",
            request.family.name(),
            request.order,
            request.tucks.name()
        )
    } else {
        format!(
            "the shape: no member of the {} family of order {} builds a valid shape",
            request.family.name(),
            request.order
        )
    };
    FitError::Unreachable {
        constraint: format!(
            "{what} (the commonest reason: {why}, {count} of {} members sampled)",
            reasons.len()
        ),
        closest: "so there is no closest size to show".into(),
    }
}

#[cfg(test)]
mod tests;
