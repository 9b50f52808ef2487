//! `tuckplot studio`: serve the design editor to a browser on this machine; its buttons run
//! the library's `plot`, `guide` and `export` on the saved design.

use super::common::*;
use std::io::Write;
use std::path::PathBuf;
use tuckplot::studio::Studio;

/// The arguments of `tuckplot studio`.
#[derive(clap::Args)]
pub struct StudioArgs {
    /// The design file to edit (saved in place).
    pub design: PathBuf,
    /// Port on 127.0.0.1 (0: any free one).
    #[arg(long, default_value_t = 0)]
    pub port: u16,
    /// Print the address but do not open a browser.
    #[arg(long)]
    pub no_open: bool,
}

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
    studio.serve(&tuckplot::studio::run);
    Ok(())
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
