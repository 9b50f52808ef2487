//! `fit`: search a family for a design that folds to a target size from a sheet, and write the
//! best as a design file.

use super::deliver::{Destination, Written, default_folder, single};
use super::{CommandError, Remark, input};
use crate::fit::{FitError, FitField, FitRequest, FitResult};

/// What to fit, with what device, and where the design goes.
#[derive(Debug, Clone, PartialEq)]
pub struct FitCommand {
    /// The search; its `sheet` is the stock, narrowed to what the device reaches.
    pub request: FitRequest,
    /// The device profile (a built-in's name or a file).
    pub device: String,
    /// The design file written; `None`: `out/<name>/<name>.toml`.
    pub out: Option<std::path::PathBuf>,
}

impl FitCommand {
    /// `request` for the default device, into the default file.
    pub fn new(request: FitRequest) -> FitCommand {
        FitCommand {
            request,
            device: crate::plot::DEFAULT_DEVICE.into(),
            out: None,
        }
    }
}

/// What a fit found and wrote.
#[derive(Debug, Clone)]
pub struct FitOutcome {
    /// The search as run (its sheet the one the device reaches).
    pub request: FitRequest,
    /// The candidates, best first.
    pub result: FitResult,
    /// What the user should know (the sheet narrowed to the device).
    pub remarks: Vec<Remark>,
    /// The best candidate's design file.
    pub written: Written,
}

/// Why a fit did not finish: a field of the request out of range (for the caller to name as its
/// user gave it), or anything else.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitRunError {
    /// A field of the request is out of range: nothing was searched.
    #[error("{} {problem}", field.name())]
    Field {
        /// The field.
        field: FitField,
        /// Its value and the rule it breaks.
        problem: String,
    },
    /// Any other failure.
    #[error(transparent)]
    Command(#[from] CommandError),
}

fn fit_error(e: FitError) -> FitRunError {
    match e {
        FitError::InvalidInput { field, problem } => FitRunError::Field { field, problem },
        e => FitRunError::Command(input(e)),
    }
}

/// Fit as `command` says: refuse a request out of range or a destination that cannot be written
/// before the search, not after it.
pub fn run(command: &FitCommand) -> Result<FitOutcome, FitRunError> {
    let device = crate::profile::device(&command.device).map_err(input)?;
    let stock = command.request.sheet;
    let sheet = crate::fit::usable_sheet(stock, &device);
    let mut remarks = Vec::new();
    if sheet != stock {
        remarks.push(Remark::Note(format!(
            "device {} reaches {} x {} mm: the design uses a {} x {} mm sheet",
            device.name, device.motion.range_mm[0], device.motion.range_mm[1], sheet.0, sheet.1
        )));
    }
    let request = FitRequest {
        sheet,
        ..command.request.clone()
    };
    let name = crate::fit::name(&request);
    let path = command
        .out
        .clone()
        .unwrap_or_else(|| default_folder(&name).join(format!("{name}.toml")));
    crate::fit::check(&request).map_err(fit_error)?;
    crate::output::check_writable(&path)
        .map_err(|e| input(format!("output file {}: {e}", path.display())))?;
    let result = crate::fit::fit(&request).map_err(fit_error)?;
    if let Some(gain) = &result.stronger_than_nearest {
        remarks.push(Remark::Note(format!(
            "ranked by strength, the first: {gain}"
        )));
    }
    let bytes = result.candidates[0].design.clone().into_bytes();
    let written = single(&Destination::Default, || path, bytes, &[])?;
    Ok(FitOutcome {
        request,
        result,
        remarks,
        written,
    })
}

impl FitOutcome {
    /// The candidates, best first: folded size and its error, the crease pattern and the part
    /// of the sheet it uses, the fins, the robustness margins.
    pub fn table(&self) -> String {
        let (request, result) = (&self.request, &self.result);
        let mut out = format!(
            "fit {} of order {} to {} x {} x {} mm on {} x {} mm (margin {} mm): {} candidates evaluated\n",
            request.family.name(),
            request.order,
            request.size.0,
            request.size.0,
            request.size.1,
            request.sheet.0,
            request.sheet.1,
            request.margin_mm,
            result.evaluated
        );
        let by_strength = request.rank == crate::fit::Rank::Strength;
        out.push_str(&format!(
            "{:>2}  {:>23}  {:>6}  {:>15}  {:>5}  {:<16}  {:>8}  {:>9}  {}{}\n",
            "#",
            "folded x y z (mm)",
            "error",
            "pattern (mm)",
            "sheet",
            "fins",
            "fin deg",
            "clear mm",
            if by_strength {
                format!("{:<26}  ", "strength")
            } else {
                String::new()
            },
            "parameters"
        ));
        for (k, c) in result.candidates.iter().enumerate() {
            let m = &c.measure;
            let fins = if m.fins.is_empty() {
                "none".to_string()
            } else {
                m.fins
                    .iter()
                    .map(|(r, class)| format!("{r} {}", class.as_str()))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let opt = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.1}"));
            let params: Vec<String> = request
                .family
                .parameters()
                .iter()
                .zip(&c.values)
                .map(|(p, v)| format!("{}={v:.3}", p.name))
                .collect();
            let strength = match (by_strength, &c.strength) {
                (false, _) => String::new(),
                (true, Some(s)) => format!("{:<26}  ", s.describe()),
                (true, None) => format!("{:<26}  ", "not analysed"),
            };
            out.push_str(&format!(
                "{:>2}  {:>7.1} {:>7.1} {:>7.1}  {:>5.1}%  {:>7.1} {:>7.1}  {:>4.0}%  {:<16}  {:>8}  {:>9}  {strength}{}\n",
                k + 1,
                m.folded.x,
                m.folded.y,
                m.folded.z,
                c.size_error * 100.0,
                m.sheet.x,
                m.sheet.y,
                c.sheet_use(request) * 100.0,
                fins,
                opt(m.min_fin_angle_deg),
                opt(m.clearance_mm),
                params.join(" ")
            ));
        }
        out
    }
}
