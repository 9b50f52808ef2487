//! `plot`: a design to plotter jobs (front, back and cut per sheet), a manifest and, if asked,
//! the fold guide, written into one folder as one step.

use super::deliver::{Written, default_folder, folder};
use super::{CommandError, Remark, in_file, input, internal, pdf_text_warning};
use crate::Design;
use crate::job::FlipAxis;
use crate::plot::{Format, Manifest, OutputFile, Plan, PlotError, PlotOptions};
use std::path::{Path, PathBuf};

/// What to plot and how; [`PlotRequest::new`] has the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotRequest {
    /// The material profile (a built-in's name or a file); `None`: the design's, else
    /// [`crate::plot::DEFAULT_PROFILE`].
    pub profile: Option<String>,
    /// The device profile; `None`: [`crate::plot::DEFAULT_DEVICE`].
    pub device: Option<String>,
    /// The stock sheet, mm; `None`: the design's, else [`crate::plot::DEFAULT_SHEET_MM`].
    pub sheet_mm: Option<(f64, f64)>,
    /// The axis the sheet is turned over about for the back.
    pub flip_axis: FlipAxis,
    /// The formats written, in this order (one asked twice is written once).
    pub formats: Vec<Format>,
    /// The margin on every side, mm: at least [`crate::stage::register::min_margin_mm`].
    pub margin_mm: f64,
    /// Write the fold guide (A4) beside the jobs.
    pub guide: bool,
    /// Send the nearest force a device has instead of refusing one out of its range.
    pub clamp_forces: bool,
    /// Tabs per outline, replacing the profile's (at most [`MAX_TABS`]).
    pub tabs: Option<usize>,
    /// The folder written; `None`: `out/<design name>`.
    pub out: Option<PathBuf>,
}

/// The most tabs an outline may be asked for.
pub const MAX_TABS: usize = 64;

impl PlotRequest {
    /// Every format, the design's profile and sheet, the default device and margin.
    pub fn new() -> PlotRequest {
        PlotRequest {
            profile: None,
            device: None,
            sheet_mm: None,
            flip_axis: FlipAxis::Vertical,
            formats: Format::ALL.to_vec(),
            margin_mm: crate::plot::DEFAULT_MARGIN_MM,
            guide: false,
            clamp_forces: false,
            tabs: None,
            out: None,
        }
    }
}

impl Default for PlotRequest {
    fn default() -> Self {
        PlotRequest::new()
    }
}

/// What a plot (or a testcut) wrote.
#[derive(Debug, Clone)]
pub struct PlotOutcome {
    /// The folder written.
    pub folder: PathBuf,
    /// Its manifest (also written, as `manifest.json`).
    pub manifest: Manifest,
    /// What the user should know, in the order found (before the write's own).
    pub remarks: Vec<Remark>,
    /// The files written and what the write did besides.
    pub written: Written,
}

/// Plot `design` as `request` says, into its folder.
pub fn run(design: &Design, request: &PlotRequest) -> Result<PlotOutcome, CommandError> {
    let (model, chosen) = super::built(design, &crate::ModelOptions::default())?;
    crate::plot::check_plottable(&model).map_err(in_file(&design.file))?;
    // The request's profile is the user's own (relative to where they are); the design's is
    // found beside the design.
    let profile_name = match &request.profile {
        Some(p) => p.clone(),
        None => design
            .profile()
            .map_err(input)?
            .unwrap_or_else(|| crate::plot::DEFAULT_PROFILE.into()),
    };
    let device_name = request
        .device
        .clone()
        .unwrap_or_else(|| crate::plot::DEFAULT_DEVICE.into());
    let mut material = crate::profile::material(&profile_name).map_err(input)?;
    if let Some(n) = request.tabs {
        if n > MAX_TABS {
            return Err(input(format!("tabs {n}: at most {MAX_TABS}")));
        }
        material.tabs = n;
    }
    let device = crate::profile::device(&device_name).map_err(input)?;
    let (w, h) = request
        .sheet_mm
        .or_else(|| design.sheet_mm())
        .unwrap_or(crate::plot::DEFAULT_SHEET_MM);
    let min_margin = crate::stage::register::min_margin_mm();
    if !(request.margin_mm.is_finite() && request.margin_mm >= min_margin) {
        return Err(input(format!(
            "margin {} mm: at least {min_margin} mm (the pin holes, check marks and the orientation glyph live in it)",
            crate::shown::number(request.margin_mm)
        )));
    }
    let options = PlotOptions {
        sheet_mm: glam::DVec2::new(w, h),
        flip_axis: request.flip_axis,
        margin_mm: request.margin_mm,
        clamp_forces: request.clamp_forces,
        ..PlotOptions::new(material, device)
    };
    let formats = &once_each(&request.formats);
    if formats.iter().any(|f| f.writer().sent_to_device()) {
        crate::plot::check_sheet_fits(options.sheet_mm, &options.device).map_err(input)?;
    }
    let mut remarks = chosen;
    if request.guide || formats.contains(&Format::Pdf) {
        remarks.extend(pdf_text_warning(&design.name));
    }
    let segs = crate::plot::segments(&model);
    crate::plot::check_size(&segs).map_err(in_file(&design.file))?;
    let step = 1.0 / options.device.motion.units_per_mm;
    crate::plot::check_resolution(&segs, step, &options.device.name)
        .map_err(in_file(&design.file))?;
    let plan = crate::plot::plan(&segs, &design.name, &options).map_err(|e| match e {
        e @ (PlotError::TooManyStrokes { .. } | PlotError::NoSeamPlacement { .. }) => {
            in_file(&design.file)(e)
        }
        e => input(e),
    })?;
    let mut files = crate::plot::render(&plan, &design.name, formats, &options).map_err(input)?;
    let mut manifest = Manifest::new(&design.name, &options, &plan, &files);
    if request.guide {
        let sheet = (w, h);
        let bytes = super::guide::pdf(
            design,
            &model,
            crate::guide::A4_MM,
            &options.material,
            sheet,
            options.flip_axis,
            Some(&plan),
        )?;
        let file = OutputFile::guide(format!("{}-guide.pdf", design.name), bytes);
        manifest.files.push(file.entry.clone());
        files.push(file);
    }
    let out = request
        .out
        .clone()
        .unwrap_or_else(|| default_folder(&design.name));
    let inputs = [
        design.file.as_path(),
        Path::new(&profile_name),
        Path::new(&device_name),
    ];
    write(out, &plan, files, manifest, remarks, &inputs)
}

/// `formats` without repeats, in their order.
pub(crate) fn once_each(formats: &[Format]) -> Vec<Format> {
    let mut out: Vec<Format> = Vec::new();
    for f in formats {
        if !out.contains(f) {
            out.push(*f);
        }
    }
    out
}

/// Write a plan's files and manifest into `out`, with the plan's warnings and notes after
/// `remarks`.
pub(crate) fn write(
    out: PathBuf,
    plan: &Plan,
    files: Vec<OutputFile>,
    manifest: Manifest,
    mut remarks: Vec<Remark>,
    inputs: &[&Path],
) -> Result<PlotOutcome, CommandError> {
    remarks.extend(plan.warnings.iter().map(|w| Remark::Warning(w.clone())));
    remarks.extend(plan.notes.iter().map(|n| Remark::Note(n.clone())));
    let mut json = serde_json::to_string_pretty(&manifest)
        .map_err(|e| internal("serialising the manifest", e))?;
    json.push('\n');
    let mut set: Vec<(String, &[u8])> = files
        .iter()
        .map(|f| (f.name.clone(), f.bytes.as_slice()))
        .collect();
    set.push(("manifest.json".into(), json.as_bytes()));
    let written = folder(&out, &set, "plot", inputs)?;
    Ok(PlotOutcome {
        folder: out,
        manifest,
        remarks,
        written,
    })
}

impl PlotOutcome {
    /// A line per job (strokes, lengths, lifts, time), the run order with what to do at the
    /// cutter before each file, and where the files are.
    pub fn summary(&self) -> String {
        let manifest = &self.manifest;
        let mut text = String::new();
        let mut seen = std::collections::BTreeSet::new();
        for e in &manifest.files {
            let Some(s) = &e.summary else { continue };
            let stem = e
                .file
                .rsplit_once('.')
                .map_or(e.file.as_str(), |(a, _)| a)
                .to_string();
            if !seen.insert(stem.clone()) {
                continue;
            }
            text.push_str(&format!(
                "{stem}: {} strokes, scored {:.1} mm, cut {:.1} mm, travel {:.1} mm, {} tool lifts, about {:.0} s\n",
                s.strokes, s.scored_mm, s.cut_mm, s.travel_mm, s.tool_lifts, s.estimated_s
            ));
        }
        text.push_str("run order:\n");
        for (k, r) in manifest.run_order.iter().enumerate() {
            text.push_str(&format!("  {}. {}: {}\n", k + 1, r.job, r.what));
            // A device without a force command runs one file per force, set on its panel.
            let of_job = |file: &str| {
                file.strip_prefix(r.job.as_str()).is_some_and(|rest| {
                    rest == ".hpgl"
                        || rest
                            .strip_prefix('-')
                            .is_some_and(|n| n.starts_with(|c: char| c.is_ascii_digit()))
                })
            };
            // A device with one holder runs one file per tool, changed by hand.
            for e in manifest.files.iter().filter(|e| of_job(&e.file)) {
                if !e.file.ends_with(".hpgl") {
                    continue;
                }
                let mut first = Vec::new();
                if let Some(tool) = &e.holder_tool {
                    first.push(format!("put {tool} in the holder"));
                }
                if let Some(g) = e.dial_force_g {
                    first.push(format!("set {g} g on the panel"));
                }
                if !first.is_empty() {
                    text.push_str(&format!(
                        "     {}, then send {}\n",
                        first.join(" and "),
                        e.file
                    ));
                }
            }
        }
        text.push_str(&format!(
            "{} files and manifest.json in {}\n",
            manifest.files.len(),
            self.folder.display()
        ));
        text
    }
}
