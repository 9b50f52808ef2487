//! `tuckplot fit`: search a family for a design that folds to a target size from a sheet;
//! print the best candidates and write the best as a design file.

use super::args::FitArgs;
use super::common::*;
use tuckplot::command::fit::{FitCommand, FitRunError};
use tuckplot::fit::FitRequest;

/// Run `tuckplot fit`.
pub fn run(args: FitArgs) -> anyhow::Result<()> {
    not_stdout(
        args.out.as_deref(),
        "the fitted design (standard output has the table)",
    )?;
    let size = parse_size(&args.size)?;
    let mut request = FitRequest {
        margin_mm: args.margin_mm,
        tucks: args.tucks,
        top: args.top,
        seed: args.seed,
        ..FitRequest::new(args.family, args.order, size)
    };
    if let Some(sheet) = &args.sheet {
        request.sheet = parse_sheet(sheet)?;
    }
    let command = FitCommand {
        device: args.device,
        out: args.out,
        ..FitCommand::new(request)
    };
    let done = tuckplot::command::fit::run(&command).map_err(|e| match e {
        // A field is named as the user gave it: `--margin-mm 0: ...`.
        FitRunError::Field { field, problem } => {
            user(format!("--{} {problem}", field.name().replace('_', "-")))
        }
        FitRunError::Command(e) => failed(e),
    })?;
    print_remarks(&done.remarks);
    write_stdout(&done.table())?;
    print_written(&done.written)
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
