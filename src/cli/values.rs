//! The values the commands take that clap does not parse itself: sizes in mm or inches, sheet
//! names, margins, and where `--out` sends output.

use super::error::user;
use tuckplot::command::Destination;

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

/// Where `--out` sends a one-file command's output (`-`: standard output).
pub fn destination(out: Option<std::path::PathBuf>) -> Destination {
    match out {
        None => Destination::Default,
        Some(p) if p.as_os_str() == "-" => Destination::Stdout,
        Some(p) => Destination::Path(p),
    }
}

/// A `--margin-mm` value: at least what the pin holes, check marks and glyph need.
pub fn margin(margin_mm: f64) -> anyhow::Result<f64> {
    let least = tuckplot::stage::register::min_margin_mm();
    if !(margin_mm.is_finite() && margin_mm >= least) {
        return Err(user(format!(
            "--margin-mm {}: at least {least} mm (the pin holes, check marks and the orientation glyph live in it)",
            tuckplot::shown::number(margin_mm)
        )));
    }
    Ok(margin_mm)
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

/// `WIDTHxHEIGHT` in mm (or inches, `8.5x6in`).
pub fn parse_size(s: &str) -> anyhow::Result<(f64, f64)> {
    match parse_pair_mm(s) {
        Some((w, h)) if w > 0.0 && h > 0.0 && w.is_finite() && h.is_finite() => Ok((w, h)),
        _ => Err(user(format!(
            "--size {s}: expected WIDTHxHEIGHT in mm (220x150) or inches (8.5x6in)"
        ))),
    }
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
