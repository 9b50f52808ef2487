//! What the commands share: the user-error type (exit 2), argument parsing helpers, and the
//! steps that write files or standard output.

use anyhow::Context;
use std::io::Write;
use tuckplot::plot::Manifest;

/// A mistake in the user's input: exit code 2.
#[derive(Debug)]
pub struct UserError(pub String);

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UserError {}

pub fn user<E: std::fmt::Display>(e: E) -> anyhow::Error {
    UserError(e.to_string()).into()
}

/// `WxH` in mm (`220x150`, `220x150mm`) or in inches (`12x12in`), as millimetres rounded to
/// the micrometre (12 in is 304.8 mm, not 304.79999999999995); `None` if it is not that form.
pub fn parse_pair_mm(s: &str) -> Option<(f64, f64)> {
    let lower = s.trim().to_ascii_lowercase();
    let (body, unit) = match lower.strip_suffix("in") {
        Some(b) => (b, 25.4),
        None => (lower.strip_suffix("mm").unwrap_or(&lower), 1.0),
    };
    let (w, h) = body.split_once('x')?;
    let mm = |x: &str| {
        x.trim()
            .parse::<f64>()
            .ok()
            .map(|x| (x * unit * 1e3).round() / 1e3)
    };
    Some((mm(w)?, mm(h)?))
}

/// A `--sheet` value: `WxH` in mm (`500x500`, `500x500mm`), in inches (`12x12in`, the hobby
/// cutters' mats), or an ISO paper name (`a4`, `a3`, `a2`, portrait).
pub fn parse_sheet(s: &str) -> anyhow::Result<(f64, f64)> {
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
        _ => parse_pair_mm(&lower).ok_or_else(bad)?,
    };
    if !(w > 0.0 && h > 0.0 && w <= 10_000.0 && h <= 10_000.0) {
        return Err(bad());
    }
    Ok((w, h))
}

/// Say so when a name has characters the PDFs' font cannot show (they are written as U+XXXX).
pub fn warn_pdf_text(name: &str) {
    if !name.chars().all(tuckplot::write::pdf::shows) {
        warn(&format!(
            "the PDFs' font (Helvetica, Latin-1) cannot show every character of {name:?}; the PDFs write it as {:?}",
            tuckplot::write::pdf::printable(name)
        ));
    }
}

/// A line on standard error (`warning: ...`). A closed or full standard error (`2>/dev/full`)
/// loses the line but never stops the run or its files.
pub fn to_stderr(prefix: &str, text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{prefix}: {text}").and_then(|_| err.flush());
}

/// A warning on standard error.
pub fn warn(text: &str) {
    to_stderr("warning", text);
}

/// A note on standard error.
pub fn note(text: &str) {
    to_stderr("note", text);
}

/// Tell what a commit did besides writing: earlier outputs removed (standard output), the ones
/// kept and what it found and left alone (standard error).
pub fn report_commit(done: &tuckplot::output::Committed) -> anyhow::Result<()> {
    for w in &done.warnings {
        warn(w);
    }
    for k in &done.kept {
        note(k);
    }
    let mut text = String::new();
    for r in &done.removed {
        text.push_str(&format!(
            "removed {}: an earlier plot's output that this plot does not make\n",
            r.display()
        ));
    }
    write_stdout(&text)
}

/// The smallest line a printed guide shows (a hundredth of a millimetre, under a printer's dot).
pub const GUIDE_STEP_MM: f64 = 0.01;
/// The smallest line an export keeps apart (its writers give a micrometre or finer, the SVG
/// size a micrometre).
pub const EXPORT_STEP_MM: f64 = 0.001;

/// Refuse an output path that is one of the inputs (it would replace the design).
pub fn not_an_input(out: &std::path::Path, inputs: &[&std::path::Path]) -> anyhow::Result<()> {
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

/// Refuse `--out -` where the output is a folder or shares standard output with a report.
pub fn not_stdout(out: Option<&std::path::Path>, what: &str) -> anyhow::Result<()> {
    if out.is_some_and(|o| o.as_os_str() == "-") {
        return Err(user(format!(
            "--out -: {what} cannot go to standard output; give a path"
        )));
    }
    Ok(())
}

/// Write one output file (creating its folder) through a temporary file, and say so; `-` writes
/// it to standard output instead.
pub fn write_single(path: &std::path::Path, bytes: &[u8]) -> anyhow::Result<()> {
    if path.as_os_str() == "-" {
        return write_stdout_bytes(bytes);
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            user(format!(
                "cannot create the output folder {}: {e}",
                dir.display()
            ))
        })?;
    }
    let done = tuckplot::output::write_atomic(path, bytes)
        .map_err(|e| user(format!("cannot write {}: {e}", path.display())))?;
    report_commit(&done)?;
    write_stdout(&format!("wrote {}\n", path.display()))
}

/// Write the files of a plot into `out` (each through a temporary file) with its manifest, and
/// print a summary line per job.
pub fn write_plot(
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
    // format dropped) go in the same step, so the folder never holds jobs of two plots; only
    // those the user's record of the folder lists as a plot's and nobody changed since.
    let earlier = tuckplot::output::Earlier::Replace {
        producer: "plot",
        inputs,
    };
    let done = tuckplot::output::commit(out, &set, earlier).map_err(|e| {
        user(format!(
            "cannot write the files into {}: {e}",
            out.display()
        ))
    })?;
    report_commit(&done)?;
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
        files.len(),
        out.display()
    ));
    write_stdout(&text)
}

/// Whether descriptor 1 was closed when the process started (`>&-`). Rust's runtime opens
/// `/dev/null` in place of a closed descriptor before `main`, so this is read earlier, by a
/// function the loader runs from `.init_array` (as the `ctor` crate does).
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static CHECK_STDOUT_AT_START: extern "C" fn() = check_stdout_at_start;

#[cfg(target_os = "linux")]
extern "C" fn check_stdout_at_start() {
    // SAFETY: F_GETFD only reads the descriptor's flags; it fails (EBADF) on a closed one.
    if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
        STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

fn stdout_was_closed() -> bool {
    STDOUT_CLOSED.load(std::sync::atomic::Ordering::Relaxed)
}

/// Write to standard output; a closed pipe (`| head`) is not an error, a closed standard output
/// (`>&-`) or a full disk is.
pub fn write_stdout(text: &str) -> anyhow::Result<()> {
    write_stdout_bytes(text.as_bytes())
}

/// [`write_stdout`] for bytes.
pub fn write_stdout_bytes(bytes: &[u8]) -> anyhow::Result<()> {
    if bytes.is_empty() {
        return Ok(());
    }
    if stdout_was_closed() {
        anyhow::bail!(
            "writing to standard output: it was closed (`>&-`), the output would go nowhere"
        );
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing to standard output"),
    }
}
