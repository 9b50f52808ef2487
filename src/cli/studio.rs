//! `tuckplot studio`: serve the design editor to a browser on this machine; its buttons run
//! this binary's own `plot`, `guide` and `export` on the saved design.

use super::args::{Cli, Command, StudioArgs};
use super::common::*;
use clap::Parser;
use std::io::Write;
use std::path::{Path, PathBuf};
use tuckplot::studio::{Action, Outcome, Studio};

/// Run `tuckplot studio`.
pub fn run(args: StudioArgs) -> anyhow::Result<()> {
    let StudioArgs {
        design,
        port,
        no_open,
    } = args;
    if !design.is_file() {
        return Err(user(format!("{}: no such design file", design.display())));
    }
    let studio = Studio::bind(design, port)
        .map_err(|e| user(format!("cannot listen on 127.0.0.1:{port}: {e}")))?;
    let url = studio.url();
    // Printed for whoever started it; if they closed standard output, the studio serves on.
    let mut out = std::io::stdout();
    let _ = writeln!(out, "tuckplot studio: {url}");
    let _ = writeln!(out, "(only this machine can reach it; stop it with Ctrl+C)");
    let _ = out.flush();
    if !no_open {
        open_browser(&url);
    }
    studio.serve(&run_action);
    Ok(())
}

/// A button's command, run as the command line runs it, into the usual folder.
fn run_action(design: &Path, action: Action) -> Outcome {
    let file = design.display().to_string();
    let argv: Vec<String> = match action {
        Action::Plot => vec!["plot".into(), file],
        Action::Guide => vec!["guide".into(), file],
        Action::Export(f) => vec!["export".into(), file, "--format".into(), f.name().into()],
    };
    let name = tuckplot::design::load(design)
        .map(|d| d.name)
        .unwrap_or_default();
    let folder = PathBuf::from("out").join(&name);
    let result = Cli::try_parse_from(std::iter::once("tuckplot".to_string()).chain(argv))
        .map_err(anyhow::Error::from)
        .and_then(|cli| match cli.command {
            Command::Plot(a) => super::plot::run(a),
            Command::Guide(a) => super::guide::run(a),
            Command::Export(a) => super::export::run(a),
            _ => unreachable!("the studio runs plot, guide and export"),
        });
    let files = match (&result, action) {
        (Err(_), _) => Vec::new(),
        (Ok(()), Action::Plot) => std::fs::read_to_string(folder.join("manifest.json"))
            .ok()
            .map(|t| tuckplot::plot::Manifest::listed_files(&t))
            .unwrap_or_default()
            .into_iter()
            .chain(["manifest.json".to_string()])
            .collect(),
        (Ok(()), Action::Guide) => vec![format!("{name}-guide.pdf")],
        (Ok(()), Action::Export(f)) => vec![format!("{name}.{}", f.extension())],
    };
    Outcome {
        ok: result.is_ok(),
        message: result.err().map_or(String::new(), |e| format!("{e:#}")),
        folder,
        files,
    }
}

/// Open `url` in the desktop's browser, if there is one (the URL is printed either way).
fn open_browser(url: &str) {
    for opener in ["xdg-open", "open"] {
        if std::process::Command::new(opener)
            .arg(url)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .is_ok()
        {
            return;
        }
    }
}
