//! The `tuckplot` command line: parse arguments, call the library, map errors to exit codes
//! (0 success, 2 a mistake in the input, 1 anything else).

use anyhow::Context;
use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use tuckplot::job::FlipAxis;
use tuckplot::plot::{Format, Manifest, PlotOptions};
use tuckplot::tuck::PreferClass;
use tuckplot::{ModelOptions, Report, Tolerances};

/// Fabrication pipeline for tucked axisymmetric origami on cutting plotters.
#[derive(Parser)]
#[command(name = "tuckplot", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Turn a tucked design into plotter jobs: front (mountain scores, outline cut last) and
    /// mirrored back (valley scores), as DXF, HPGL and PDF, with a manifest.
    Plot {
        /// The design file.
        design: PathBuf,
        /// Material profile: a built-in name (see `tuckplot profiles`) or a TOML file.
        #[arg(long)]
        profile: Option<String>,
        /// Device profile: a built-in name or a TOML file.
        #[arg(long)]
        device: Option<String>,
        /// Stock sheet: WxH in mm (500x500), in inches (12x12in, 12x24in: cutter mats) or a4,
        /// a3, a2.
        #[arg(long, value_name = "WxH")]
        sheet: Option<String>,
        /// The line the sheet is turned over for the back.
        #[arg(long, value_enum, default_value_t = FlipArg::Vertical)]
        flip_axis: FlipArg,
        /// Formats to write, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "dxf,hpgl,pdf,svg")]
        format: Vec<FormatArg>,
        /// Output folder (default out/<name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Margin on every side of the sheet, mm.
        #[arg(long, default_value_t = 12.0)]
        margin_mm: f64,
        /// Also write the fold guide PDF (A4) beside the jobs.
        #[arg(long)]
        guide: bool,
        /// Send the nearest force the device has where the profile's is out of its range (a
        /// warning), instead of refusing.
        #[arg(long)]
        clamp_forces: bool,
        /// Leave this many micro-tabs uncut in every closed outline (the profile's `tabs`
        /// otherwise; 0 for none), so the part stays in the sheet until snipped.
        #[arg(long, value_name = "N")]
        tabs: Option<usize>,
    },
    /// A printable fold guide (PDF): cover with views and notes, the crease pattern at 1:1
    /// tiled over the paper (front, then the back mirrored), and an overview.
    Guide {
        /// The design file.
        design: PathBuf,
        /// Paper: a4, letter, a3 or WxH in mm.
        #[arg(long, default_value = "a4")]
        paper: String,
        /// Output file (default out/<name>/<name>-guide.pdf).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Export the crease pattern (FOLD, SVG, ORIPA .cp) or the folded shape (OBJ, STL).
    Export {
        /// The design file.
        design: PathBuf,
        /// What to write.
        #[arg(long, value_enum)]
        format: ExportFormat,
        /// Output file (default out/<name>/<name>.<ext>).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// List the built-in material and device profiles, or show one.
    Profiles {
        #[command(subcommand)]
        what: Option<ProfilesCommand>,
    },
    /// Score a small calibration pattern (a cut square with mountain and valley scores and a
    /// perforated line) for tuning a profile.
    Testcut {
        /// Material profile to tune.
        #[arg(long, default_value = "polypropylene-0.75mm")]
        profile: String,
        /// Device profile.
        #[arg(long, default_value = "generic-hpgl")]
        device: String,
        /// Formats to write.
        #[arg(long, value_delimiter = ',', default_value = "dxf,hpgl,pdf,svg")]
        format: Vec<FormatArg>,
        /// Output folder (default out/testcut-<profile>-<device>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Send the nearest force the device has where the profile's is out of its range.
        #[arg(long)]
        clamp_forces: bool,
    },
    /// Build a design and print its vertices, regions, creases and sizes.
    Inspect {
        /// The design file (TOML, format = 1).
        design: PathBuf,
        /// Print the JSON report instead of the table.
        #[arg(long)]
        json: bool,
        /// With --json: add every edge of the full crease pattern as
        /// [x1, y1, x2, y2, kind, fold_deg] under "segments".
        #[arg(long, requires = "json")]
        segments: bool,
        /// Run the automatic search (S12) on this region and print its table (with --json: the
        /// search as JSON) instead of the report.
        #[arg(long, value_name = "REGION")]
        search: Option<String>,
        /// With --search: rank this class first ("tuck" or "flap").
        #[arg(long, value_name = "CLASS", requires = "search", value_parser = ["tuck", "flap"])]
        prefer: Option<String>,
        /// With --search: place the t-points by `extend` (only the roots vary).
        #[arg(long, requires = "search")]
        extend: bool,
        /// Write the folded mesh (surface and fins; creases grouped by kind) as Wavefront OBJ.
        #[arg(long, value_name = "FILE")]
        obj: Option<PathBuf>,
        /// Creases with |fold angle| below this many degrees count as almost flat (F).
        #[arg(long, default_value_t = 1.0, value_name = "DEG")]
        flat_deg: f64,
    },
}

#[derive(Subcommand)]
enum ProfilesCommand {
    /// Print the settings of a profile (material or device; built-in name or file).
    Show {
        /// The profile.
        name: String,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ExportFormat {
    Fold,
    Svg,
    Cp,
    Obj,
    Stl,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum FlipArg {
    Vertical,
    Horizontal,
}

#[derive(Clone, Copy, PartialEq, clap::ValueEnum)]
enum FormatArg {
    Dxf,
    Hpgl,
    Pdf,
    Svg,
}

impl FormatArg {
    fn format(self) -> Format {
        match self {
            FormatArg::Dxf => Format::Dxf,
            FormatArg::Hpgl => Format::Hpgl,
            FormatArg::Pdf => Format::Pdf,
            FormatArg::Svg => Format::Svg,
        }
    }
}

/// The asked formats, each once, in the order first asked (`dxf,dxf` would write one file of
/// the set twice).
fn formats_of(asked: &[FormatArg]) -> Vec<Format> {
    let mut out: Vec<Format> = Vec::new();
    for f in asked.iter().map(|f| f.format()) {
        if !out.contains(&f) {
            out.push(f);
        }
    }
    out
}

/// A mistake in the user's input: exit code 2.
#[derive(Debug)]
struct UserError(String);

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UserError {}

fn user<E: std::fmt::Display>(e: E) -> anyhow::Error {
    UserError(e.to_string()).into()
}

/// A `--sheet` value: `WxH` in mm (`500x500`, `500x500mm`), in inches (`12x12in`, the hobby
/// cutters' mats), or an ISO paper name (`a4`, `a3`, `a2`, portrait).
fn parse_sheet(s: &str) -> anyhow::Result<(f64, f64)> {
    let bad = || {
        user(format!(
            "--sheet {s}: expected WxH in mm (500x500), in inches (12x12in, 12x24in) or a4, a3, a2; each side in (0, 10000] mm"
        ))
    };
    let lower = s.trim().to_ascii_lowercase();
    let (w, h) = match lower.as_str() {
        "a4" => (210.0, 297.0),
        "a3" => (297.0, 420.0),
        "a2" => (420.0, 594.0),
        _ => {
            let (body, unit) = if let Some(b) = lower.strip_suffix("in") {
                (b, 25.4)
            } else {
                (lower.strip_suffix("mm").unwrap_or(&lower), 1.0)
            };
            let (w, h) = body.split_once('x').ok_or_else(bad)?;
            let (w, h): (f64, f64) = (
                w.trim().parse().map_err(|_| bad())?,
                h.trim().parse().map_err(|_| bad())?,
            );
            // To the micrometre: 12 in is 304.8 mm, not 304.79999999999995.
            let mm = |x: f64| (x * unit * 1e3).round() / 1e3;
            (mm(w), mm(h))
        }
    };
    if !(w > 0.0 && h > 0.0 && w <= 10_000.0 && h <= 10_000.0) {
        return Err(bad());
    }
    Ok((w, h))
}

/// Say so when a name has characters the PDFs' font cannot show (they are written as U+XXXX).
fn warn_pdf_text(name: &str) {
    if !name.chars().all(tuckplot::write::pdf::shows) {
        eprintln!(
            "warning: the PDFs' font (Helvetica, Latin-1) cannot show every character of {name:?}; the PDFs write it as {:?}",
            tuckplot::write::pdf::printable(name)
        );
    }
}

/// The smallest line a printed guide shows (a hundredth of a millimetre, under a printer's dot).
const GUIDE_STEP_MM: f64 = 0.01;
/// The smallest line an export keeps apart (its writers give a micrometre or finer, the SVG
/// size a micrometre).
const EXPORT_STEP_MM: f64 = 0.001;

/// Refuse an output path that is one of the inputs (it would replace the design).
fn not_an_input(out: &std::path::Path, inputs: &[&std::path::Path]) -> anyhow::Result<()> {
    let same = |a: &std::path::Path, b: &std::path::Path| match (a.canonicalize(), b.canonicalize())
    {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if inputs.iter().any(|i| same(out, i)) {
        return Err(user(format!(
            "--out {}: that is an input file; choose another output",
            out.display()
        )));
    }
    Ok(())
}

/// Write one output file (creating its folder) through a temporary file, and say so.
fn write_single(path: &std::path::Path, bytes: &[u8]) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            user(format!(
                "cannot create the output folder {}: {e}",
                dir.display()
            ))
        })?;
    }
    tuckplot::output::write_atomic(path, bytes)
        .map_err(|e| user(format!("cannot write {}: {e}", path.display())))?;
    write_stdout(&format!("wrote {}\n", path.display()))
}

/// Write the files of a plot into `out` (each through a temporary file) with its manifest, and
/// print a summary line per job.
fn write_plot(
    out: &std::path::Path,
    files: &[tuckplot::plot::OutputFile],
    manifest: &Manifest,
    inputs: &[&std::path::Path],
) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).map_err(|e| {
        user(format!(
            "cannot create the output folder {}: {e}",
            out.display()
        ))
    })?;
    let mut json = serde_json::to_string_pretty(manifest).context("serialising the manifest")?;
    json.push('\n');
    // All files and the manifest land together, or none does.
    let mut set: Vec<(String, &[u8])> = files
        .iter()
        .map(|f| (f.name.clone(), f.bytes.as_slice()))
        .collect();
    set.push(("manifest.json".into(), json.as_bytes()));
    for (name, _) in &set {
        not_an_input(&out.join(name), inputs)?;
    }
    // Files an earlier plot into this folder made and this one does not (a sheet fewer, a
    // format dropped) go in the same step, so the folder never holds jobs of two plots.
    let earlier = |dir: &std::path::Path| {
        let manifest = dir.join("manifest.json");
        std::fs::symlink_metadata(&manifest)
            .ok()
            .filter(|m| m.is_file())
            .and_then(|_| tuckplot::input::read_capped(&manifest, 1 << 20).ok())
            .map(|text| Manifest::listed_files(&text))
            .unwrap_or_default()
    };
    tuckplot::output::commit(out, &set, earlier).map_err(|e| {
        user(format!(
            "cannot write the files into {}: {e}",
            out.display()
        ))
    })?;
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
        for e in manifest.files.iter().filter(|e| of_job(&e.file)) {
            if let (Some(g), true) = (e.dial_force_g, e.file.ends_with(".hpgl")) {
                text.push_str(&format!(
                    "     set {g} g on the panel, then send {}\n",
                    e.file
                ));
            }
        }
    }
    text.push_str(&format!(
        "{} files and manifest.json in {}\n",
        files.len(),
        out.display()
    ));
    write_stdout(&text)
}

/// The fold guide PDF of a built model.
fn guide_pdf(
    design: &tuckplot::Design,
    model: &tuckplot::Model,
    paper: (f64, f64),
    material: &str,
    sheet: (f64, f64),
    flip_axis: FlipAxis,
) -> anyhow::Result<Vec<u8>> {
    let info = tuckplot::guide::GuideInfo {
        name: design.name.clone(),
        paper_mm: glam::DVec2::new(paper.0, paper.1),
        material: material.to_string(),
        sheet_mm: glam::DVec2::new(sheet.0, sheet.1),
        flip_axis,
        fins: model
            .fins
            .iter()
            .map(|f| (f.fin.region.clone(), f.fin.class.as_str().to_string()))
            .collect(),
        outside: model.outside.as_str().to_string(),
    };
    let pages = tuckplot::guide::pages(&model.pattern, &info)
        .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
    let refs: Vec<&tuckplot::job::Job> = pages.iter().collect();
    tuckplot::write::pdf::write(&refs, &format!("{} fold guide", design.name)).map_err(user)
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Plot {
            design,
            profile,
            device,
            sheet,
            flip_axis,
            format,
            out,
            margin_mm,
            guide,
            clamp_forces,
            tabs,
        } => {
            let design = tuckplot::design::load(&design).map_err(user)?;
            let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
            tuckplot::plot::check_plottable(&model)
                .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
            let fab = design.fabrication.clone();
            // A profile file named in the design is found beside the design, not in the
            // working folder (the command line's is the user's own, relative to where they are).
            let from_design = |name: String| {
                let is_file = name.ends_with(".toml") || name.contains('/');
                let beside = design.file.parent().map(|d| d.join(&name));
                match beside {
                    Some(p) if is_file && std::path::Path::new(&name).is_relative() => {
                        p.to_string_lossy().into_owned()
                    }
                    _ => name,
                }
            };
            let profile_name = profile
                .or_else(|| {
                    fab.as_ref()
                        .and_then(|f| f.profile.clone())
                        .map(from_design)
                })
                .unwrap_or_else(|| "polypropylene-0.75mm".into());
            let device_name = device.unwrap_or_else(|| "generic-hpgl".into());
            let mut material = tuckplot::profile::material(&profile_name).map_err(user)?;
            if let Some(n) = tabs {
                if n > 64 {
                    return Err(user(format!("--tabs {n}: at most 64")));
                }
                material.tabs = n;
            }
            let device = tuckplot::profile::device(&device_name).map_err(user)?;
            let (w, h) = match sheet {
                Some(s) => parse_sheet(&s)?,
                None => fab.and_then(|f| f.sheet_mm).unwrap_or((500.0, 500.0)),
            };
            let min_margin = tuckplot::stage::register::min_margin_mm();
            if !(margin_mm.is_finite() && margin_mm >= min_margin) {
                return Err(user(format!(
                    "--margin-mm {margin_mm}: at least {min_margin} mm (the pin holes, check marks and the orientation glyph live in it)"
                )));
            }
            let options = PlotOptions {
                material,
                device,
                sheet_mm: glam::DVec2::new(w, h),
                flip_axis: match flip_axis {
                    FlipArg::Vertical => FlipAxis::Vertical,
                    FlipArg::Horizontal => FlipAxis::Horizontal,
                },
                margin_mm,
                overlap_mm: 15.0,
                clamp_forces,
                max_strokes: tuckplot::plot::MAX_STROKES,
            };
            let formats = formats_of(&format);
            if guide || formats.contains(&Format::Pdf) {
                warn_pdf_text(&design.name);
            }
            let segs = tuckplot::plot::segments(&model);
            let in_file = |e| user(format!("{}: {e}", design.file.display()));
            tuckplot::plot::check_size(&segs).map_err(in_file)?;
            let step = 1.0 / options.device.units_per_mm;
            tuckplot::plot::check_resolution(&segs, step, &options.device.name).map_err(in_file)?;
            let plan =
                tuckplot::plot::plan(&segs, &design.name, &options).map_err(|e| match e {
                    e @ tuckplot::plot::PlotError::TooManyStrokes { .. } => in_file(e),
                    e => user(e),
                })?;
            for w in &plan.warnings {
                eprintln!("warning: {w}");
            }
            for n in &plan.notes {
                eprintln!("note: {n}");
            }
            let files =
                tuckplot::plot::render(&plan, &design.name, &formats, &options).map_err(user)?;
            let manifest = Manifest::new(&design.name, &options, &plan, &files);
            let out = out.unwrap_or_else(|| PathBuf::from("out").join(&design.name));
            let mut files = files;
            let mut manifest = manifest;
            if guide {
                let bytes = guide_pdf(
                    &design,
                    &model,
                    (210.0, 297.0),
                    &options.material.name,
                    (w, h),
                    options.flip_axis,
                )?;
                let name = format!("{}-guide.pdf", design.name);
                let entry = tuckplot::plot::ManifestEntry {
                    file: name.clone(),
                    format: Format::Pdf,
                    side: "guide".into(),
                    tile: None,
                    bytes: bytes.len(),
                    dial_force_g: None,
                    forces: Vec::new(),
                    summary: None,
                };
                manifest.files.push(entry.clone());
                files.push(tuckplot::plot::OutputFile { name, bytes, entry });
            }
            let inputs = [
                design.file.as_path(),
                std::path::Path::new(&profile_name),
                std::path::Path::new(&device_name),
            ];
            write_plot(&out, &files, &manifest, &inputs)?;
        }
        Command::Guide { design, paper, out } => {
            let paper = match paper.to_ascii_lowercase().as_str() {
                "a4" => (210.0, 297.0),
                "a3" => (297.0, 420.0),
                "letter" => (215.9, 279.4),
                other => parse_sheet(other)
                    .map_err(|_| user(format!("--paper {paper}: a4, letter, a3 or WxH in mm")))?,
            };
            if paper.0 < 100.0 || paper.1 < 140.0 {
                return Err(user(format!(
                    "--paper {} x {} mm: a guide page needs at least 100 x 140 mm",
                    paper.0, paper.1
                )));
            }
            let design = tuckplot::design::load(&design).map_err(user)?;
            let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
            // A guide folds what a plot would cut: an invalid, untucked or penetrating design
            // has no guide either.
            tuckplot::plot::check_plottable(&model)
                .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
            let segs = tuckplot::plot::segments(&model);
            tuckplot::plot::check_resolution(&segs, GUIDE_STEP_MM, "the printed guide")
                .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
            let fab = design.fabrication.clone();
            let material = fab
                .as_ref()
                .and_then(|f| f.profile.clone())
                .unwrap_or_else(|| "polypropylene-0.75mm".into());
            let sheet = fab.and_then(|f| f.sheet_mm).unwrap_or((500.0, 500.0));
            warn_pdf_text(&design.name);
            let bytes = guide_pdf(&design, &model, paper, &material, sheet, FlipAxis::Vertical)?;
            let path = out.unwrap_or_else(|| {
                PathBuf::from("out")
                    .join(&design.name)
                    .join(format!("{}-guide.pdf", design.name))
            });
            not_an_input(&path, &[&design.file])?;
            write_single(&path, &bytes)?;
        }
        Command::Export {
            design,
            format,
            out,
        } => {
            let design = tuckplot::design::load(&design).map_err(user)?;
            let model = tuckplot::build(&design, &ModelOptions::default()).map_err(user)?;
            let segs = tuckplot::plot::segments(&model);
            tuckplot::plot::check_resolution(&segs, EXPORT_STEP_MM, "the exported numbers")
                .map_err(|e| user(format!("{}: {e}", design.file.display())))?;
            let sheet = tuckplot::interchange::Sheet::new(&design.name, &model.pattern);
            let (ext, text) = match format {
                ExportFormat::Fold => ("fold", tuckplot::interchange::fold(&sheet)),
                ExportFormat::Svg => ("svg", tuckplot::interchange::svg(&sheet)),
                ExportFormat::Cp => ("cp", tuckplot::interchange::cp(&sheet)),
                ExportFormat::Obj => ("obj", tuckplot::preview::obj(&model.pattern, &design.name)),
                ExportFormat::Stl => ("stl", tuckplot::interchange::stl(&sheet)),
            };
            // A non-finite number is a bug upstream, not the user's: exit 1, nothing written.
            let text = text.context("internal error")?;
            let path = out.unwrap_or_else(|| {
                PathBuf::from("out")
                    .join(&design.name)
                    .join(format!("{}.{ext}", design.name))
            });
            not_an_input(&path, &[&design.file])?;
            write_single(&path, text.as_bytes())?;
        }
        Command::Profiles { what } => match what {
            None => {
                let mut text = String::from("material profiles:\n");
                for (n, _) in tuckplot::profile::MATERIALS {
                    let m = tuckplot::profile::material(n).map_err(user)?;
                    text.push_str(&format!("  {n:<24} {}\n", m.description));
                }
                text.push_str("device profiles:\n");
                for (n, _) in tuckplot::profile::DEVICES {
                    let d = tuckplot::profile::device(n).map_err(user)?;
                    text.push_str(&format!("  {n:<24} {}\n", d.description));
                }
                write_stdout(&text)?;
            }
            Some(ProfilesCommand::Show { name }) => {
                let text = tuckplot::profile::show(&name).map_err(user)?;
                write_stdout(&text)?;
            }
        },
        Command::Testcut {
            profile,
            device,
            format,
            out,
            clamp_forces,
        } => {
            let inputs = [PathBuf::from(&profile), PathBuf::from(&device)];
            let material = tuckplot::profile::material(&profile).map_err(user)?;
            let device = tuckplot::profile::device(&device).map_err(user)?;
            let name = format!("testcut-{}-{}", material.name, device.name);
            let options = PlotOptions {
                material,
                device,
                sheet_mm: glam::DVec2::splat(tuckplot::testcut::TESTCUT_SHEET_MM),
                flip_axis: FlipAxis::Vertical,
                margin_mm: 12.0,
                overlap_mm: 15.0,
                clamp_forces,
                max_strokes: tuckplot::plot::MAX_STROKES,
            };
            let formats = formats_of(&format);
            if formats.contains(&Format::Pdf) {
                warn_pdf_text(&name);
            }
            let plan = tuckplot::testcut::testcut_plan(&name, &options).map_err(user)?;
            for w in &plan.warnings {
                eprintln!("warning: {w}");
            }
            for n in &plan.notes {
                eprintln!("note: {n}");
            }
            let files = tuckplot::plot::render(&plan, &name, &formats, &options).map_err(user)?;
            let manifest = Manifest::new(&name, &options, &plan, &files);
            let out = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
            write_plot(&out, &files, &manifest, &[&inputs[0], &inputs[1]])?;
        }
        Command::Inspect {
            design,
            json,
            segments,
            search,
            prefer,
            extend,
            obj,
            flat_deg,
        } => {
            if !(0.0..180.0).contains(&flat_deg) {
                return Err(
                    UserError(format!("--flat-deg {flat_deg}: must be in [0, 180)")).into(),
                );
            }
            let design = tuckplot::design::load(&design).map_err(|e| UserError(e.to_string()))?;
            let options = ModelOptions {
                tol: Tolerances {
                    flat_deg,
                    ..Tolerances::default()
                },
            };
            let model = tuckplot::build(&design, &options).map_err(|e| UserError(e.to_string()))?;
            if let Some(region) = search {
                let prefer = prefer.as_deref().map(|p| {
                    if p == "tuck" {
                        PreferClass::Tuck
                    } else {
                        PreferClass::Flap
                    }
                });
                let result = tuckplot::model::search_region(&model, &region, extend, prefer)
                    .map_err(|e| {
                        UserError(format!("{}: --search {region}: {e}", design.file.display()))
                    })?;
                let text = if json {
                    let mut s =
                        serde_json::to_string_pretty(&result).context("serialising the search")?;
                    s.push('\n');
                    s
                } else {
                    tuckplot::report::search_table(&result)
                };
                write_stdout(&text)?;
                return Ok(());
            }
            if let Some(path) = &obj {
                not_an_input(path, &[&design.file])?;
                let text = tuckplot::preview::obj(&model.pattern, &design.name)
                    .context("internal error")?;
                tuckplot::output::write_atomic(path, text.as_bytes())
                    .map_err(|e| user(format!("cannot write {}: {e}", path.display())))?;
            }
            let mut report = Report::new(&design, &model);
            if segments {
                report = report.with_segments(&model);
            }
            let text = if json {
                let mut s =
                    serde_json::to_string_pretty(&report).context("serialising the report")?;
                s.push('\n');
                s
            } else {
                report.to_table(&model)
            };
            write_stdout(&text)?;
            if json {
                // The table lists its warnings; with --json they also go to stderr for people.
                for w in &report.warnings {
                    eprintln!("warning: {}", w.message);
                }
            }
        }
    }
    Ok(())
}

/// Write to standard output; a closed pipe (`| head`) is not an error.
fn write_stdout(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing to standard output"),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.downcast_ref::<UserError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
