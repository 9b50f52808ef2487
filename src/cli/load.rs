//! `tuckplot load`: the folded part under a load (table or JSON), with its pictures.

use super::common::*;
use std::path::PathBuf;
use tuckplot::command::load::LoadRequest;
use tuckplot::mechanics::load::{Feet, STANDARD_GRAVITY};
use tuckplot::mechanics::part::PanelBending;

/// How the floor holds the feet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FeetArg {
    /// Frictionless: the feet slide.
    Sliding,
    /// The feet are held in every direction.
    Pinned,
}

/// The arguments of `tuckplot load`.
#[derive(clap::Args)]
pub struct LoadArgs {
    /// The design file.
    pub design: PathBuf,
    /// The load on the top faces, N.
    #[arg(
        long,
        value_name = "N",
        conflicts_with = "kg",
        allow_negative_numbers = true
    )]
    pub newton: Option<f64>,
    /// The load on the top faces as a mass, kg (default 13, the paper's child).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub kg: Option<f64>,
    /// How the floor holds the lowest vertices.
    #[arg(
        long,
        value_enum,
        default_value = "sliding",
        conflicts_with = "friction"
    )]
    pub feet: FeetArg,
    /// Coulomb friction between the feet and the floor (instead of --feet).
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// The scored creases' stiffness, N mm / rad per mm (default: the profile's).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub crease_stiffness: Option<f64>,
    /// The panel hinges' stiffness, N mm / rad per mm (default: Filipov 2017's rule).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub panel_stiffness: Option<f64>,
    /// Faces that touch do not push on each other (MERLIN2's analysis).
    #[arg(long)]
    pub no_contact: bool,
    /// Write the analysis case (nodes, triangles, supports, loads) as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,
    /// Folder for the report and the pictures (default out/<name>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the JSON report instead of the summary.
    #[arg(long)]
    pub json: bool,
}

/// Run `tuckplot load`.
pub fn run(args: LoadArgs) -> anyhow::Result<()> {
    if args.case.as_ref().is_some_and(|p| p.as_os_str() == "-") {
        return Err(user(
            "--case: give a file (standard output carries the report)",
        ));
    }
    let design = tuckplot::design::load(&args.design).map_err(user)?;
    let defaults = LoadRequest::new();
    let newton = match (args.newton, args.kg) {
        (Some(n), _) => n,
        (None, Some(kg)) => kg * STANDARD_GRAVITY,
        (None, None) => defaults.newton,
    };
    let request = LoadRequest {
        newton,
        feet: match (args.friction, args.feet) {
            (Some(mu), _) => Feet::Friction(mu),
            (None, FeetArg::Sliding) => Feet::Sliding,
            (None, FeetArg::Pinned) => Feet::Pinned,
        },
        panel: args
            .panel_stiffness
            .map_or(PanelBending::Filipov2017, PanelBending::PerMm),
        crease_stiffness: args.crease_stiffness,
        contact: !args.no_contact,
        out: args.out,
        case: args.case.map(tuckplot::command::Destination::Path),
    };
    let done = tuckplot::command::load::run(&design, &request).map_err(failed)?;
    for w in &done.written {
        report_commit(&w.committed)?;
    }
    if args.json {
        let json = serde_json::to_string_pretty(&done.report)?;
        write_stdout(&(json + "\n"))?;
    } else {
        let r = &done.report;
        let mut text = format!(
            "{}: {:.1} N on {} top vertices, {} feet {}{}\n",
            r.design,
            r.load_n,
            r.loaded_vertices,
            r.feet_vertices,
            r.feet,
            r.friction.map_or(String::new(), |mu| format!(" (mu {mu})"))
        );
        text.push_str(&format!(
            "  sheet: {} (E {} MPa, nu {}, t {} mm, crease {} N mm/rad per mm)\n",
            r.profile, r.youngs_modulus_mpa, r.poisson_ratio, r.thickness_mm, r.kf_per_mm
        ));
        text.push_str(&format!(
            "  linear deflection: {:.3} mm\n",
            r.linear_deflection_mm
        ));
        match (r.deflection_mm, r.collapse_load_n) {
            (Some(d), _) => text.push_str(&format!("  holds: deflection at the load {d:.3} mm\n")),
            (None, Some(n)) => text.push_str(&format!("  collapses at {n:.1} N\n")),
            (None, None) => text.push_str("  the path ended before the load\n"),
        }
        if let Some(n) = r.slip_load_n {
            text.push_str(&format!("  the feet slide from {n:.1} N\n"));
        }
        for c in &r.most_turned_creases {
            text.push_str(&format!(
                "  crease {} ({:?}): turned {:.2} deg, {:.1} N mm\n",
                c.crease, c.kind, c.turn_deg, c.moment_nmm
            ));
        }
        for w in &done.written {
            for p in &w.paths {
                text.push_str(&format!("wrote {}\n", p.display()));
            }
        }
        write_stdout(&text)?;
    }
    print_remarks(&done.remarks);
    Ok(())
}
