//! `tuckplot fit`: search a family for a design that folds to a target size from a sheet;
//! print the best candidates and write the best as a design file.

use super::args::FitArgs;
use super::common::*;
use std::path::PathBuf;
use tuckplot::fit::{FitRequest, fit};

/// Run `tuckplot fit`.
pub fn run(args: FitArgs) -> anyhow::Result<()> {
    not_stdout(
        args.out.as_deref(),
        "the fitted design (standard output has the table)",
    )?;
    let size = parse_size(&args.size)?;
    // The usable sheet: the device reaches only its range (a roll cutter's width).
    let device = tuckplot::profile::device(&args.device).map_err(user)?;
    let (sw, sh) = parse_sheet(&args.sheet)?;
    let sheet = tuckplot::fit::usable_sheet((sw, sh), &device);
    if sheet != (sw, sh) {
        note(&format!(
            "device {} reaches {} x {} mm: the design uses a {} x {} mm sheet",
            device.name, device.range_mm[0], device.range_mm[1], sheet.0, sheet.1
        ));
    }
    let request = FitRequest {
        family: args.family,
        order: args.order,
        sheet,
        size,
        margin_mm: args.margin_mm,
        tucks: args.tucks,
        top: args.top,
        seed: args.seed,
    };
    let name = tuckplot::fit::name(&request);
    let path = args.out.unwrap_or_else(|| {
        PathBuf::from("out")
            .join(&name)
            .join(format!("{name}.toml"))
    });
    // A request out of range, or a destination that cannot be written, is refused before the
    // search, not after it.
    tuckplot::fit::check(&request).map_err(user)?;
    tuckplot::output::check_writable(&path)
        .map_err(|e| user(format!("--out {}: {e}", path.display())))?;
    let result = fit(&request).map_err(user)?;
    write_stdout(&table(&request, &result))?;
    write_single(&path, result.candidates[0].design.as_bytes())
}

/// `WIDTHxHEIGHT` in mm (or inches, `8.5x6in`).
fn parse_size(s: &str) -> anyhow::Result<(f64, f64)> {
    match parse_pair_mm(s) {
        Some((w, h)) if w > 0.0 && h > 0.0 && w.is_finite() && h.is_finite() => Ok((w, h)),
        _ => Err(user(format!(
            "--size {s}: expected WIDTHxHEIGHT in mm (220x150) or inches (8.5x6in)"
        ))),
    }
}

/// The candidates, best first: folded size and its error, the crease pattern and the part of
/// the sheet it uses, the fins, the robustness margins.
fn table(request: &FitRequest, result: &tuckplot::fit::FitResult) -> String {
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
    out.push_str(&format!(
        "{:>2}  {:>23}  {:>6}  {:>15}  {:>5}  {:<16}  {:>8}  {:>9}  {}\n",
        "#",
        "folded x y z (mm)",
        "error",
        "pattern (mm)",
        "sheet",
        "fins",
        "fin deg",
        "clear mm",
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
        out.push_str(&format!(
            "{:>2}  {:>7.1} {:>7.1} {:>7.1}  {:>5.1}%  {:>7.1} {:>7.1}  {:>4.0}%  {:<16}  {:>8}  {:>9}  {}\n",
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

#[cfg(test)]
mod tests {
    use super::parse_size;

    #[test]
    fn a_size_is_mm_or_inches_and_positive() {
        assert_eq!(parse_size("220x150").unwrap(), (220.0, 150.0));
        assert_eq!(parse_size(" 220 x 150mm ").unwrap(), (220.0, 150.0));
        assert_eq!(parse_size("8.5x6in").unwrap(), (215.9, 152.4));
        for bad in ["220", "0x150", "-1x2", "axb", "infx1", "1x2x3"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
    }
}
