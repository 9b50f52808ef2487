//! The `[[edit]]`, `[[tuck]]` and `[fabrication]` tables.

use super::checker::Checker;
use super::raw::TMode;
use super::raw::{RawEdit, RawFabrication, RawTuck};
use super::{DesignError, EditSpec, Fabrication, MAX_SHEET_MM, TuckTable};
use crate::geometry::{Edit, EditMode};
use crate::shown::number as num;
use crate::tuck::{Placement, TuckSpec};

/// The `e`-th `[[edit]]` table (from 1) of a strip of `n` radii.
pub(super) fn edit(
    ck: &Checker<'_>,
    e: usize,
    r: &RawEdit,
    n: usize,
) -> Result<EditSpec, DesignError> {
    let field = format!("edit[{e}]");
    let k = *r.vertex.get_ref();
    if k < 2 || k as usize > n {
        return Err(ck.error(
            Some(r.vertex.span()),
            format!("{field}.vertex"),
            "invalid_edit",
            format!("vertex {k} cannot move: only P_2..P_{n} can be edited (P_0 and P_1 are fixed, n = {n})"),
        ));
    }
    let du = r
        .du_mm
        .as_ref()
        .map(|v| ck.finite(v, &format!("{field}.du_mm")))
        .transpose()?
        .unwrap_or(0.0);
    let dv = r
        .dv_mm
        .as_ref()
        .map(|v| ck.finite(v, &format!("{field}.dv_mm")))
        .transpose()?
        .unwrap_or(0.0);
    let mode = match r.mode.as_ref().map(|m| (m.get_ref().as_str(), m.span())) {
        None | Some(("propagate", _)) => EditMode::Propagate,
        Some(("freeze", _)) => EditMode::Freeze,
        Some((other, span)) => {
            return Err(ck.error(
                Some(span),
                format!("{field}.mode"),
                "invalid_edit",
                format!("mode = \"{other}\" is unknown; use \"propagate\" (default) or \"freeze\""),
            ));
        }
    };
    let to_midpoint = match r.to.as_ref() {
        None => false,
        Some(t) if t.get_ref() == "midpoint" => {
            if r.du_mm.is_some() || r.dv_mm.is_some() {
                return Err(ck.error(
                    Some(t.span()),
                    format!("{field}.to"),
                    "invalid_edit",
                    "to = \"midpoint\" sets the move itself; remove du_mm and dv_mm",
                ));
            }
            true
        }
        Some(t) => {
            return Err(ck.error(
                Some(t.span()),
                format!("{field}.to"),
                "invalid_edit",
                format!(
                    "to = \"{}\" is unknown; the only target is \"midpoint\"",
                    t.get_ref()
                ),
            ));
        }
    };
    Ok(EditSpec {
        edit: Edit {
            vertex: k as usize,
            du,
            dv,
            mode,
        },
        line: ck.line_of(&r.vertex.span()),
        to_midpoint,
    })
}

/// Whether `id` has the form of a region id: `B:a-b`, `R:a-b` or `X:a-end`.
fn region_id_form(id: &str) -> bool {
    let Some((line, rest)) = id.split_once(':') else {
        return false;
    };
    let Some((a, b)) = rest.split_once('-') else {
        return false;
    };
    (line == "B" || line == "R")
        && a.parse::<usize>().is_ok()
        && (b == "end" || b.parse::<usize>().is_ok())
}

/// The `t`-th `[[tuck]]` table (from 1).
pub(super) fn tuck(ck: &Checker<'_>, t: usize, raw: &RawTuck) -> Result<TuckTable, DesignError> {
    let field = format!("tuck[{t}]");
    let region = raw.region.get_ref().trim().to_string();
    if !region_id_form(&region) {
        return Err(ck.error(
            Some(raw.region.span()),
            format!("{field}.region"),
            "invalid_tuck",
            format!("`{region}` is not a region id (expected B:a-b or R:a-b, as `inspect` prints)"),
        ));
    }
    let mut s = Vec::new();
    if let Some(list) = &raw.s {
        if raw.t_mode == TMode::Extend {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.s"),
                "invalid_tuck",
                "s is not used with t_mode = \"extend\"; remove it",
            ));
        }
        if list.get_ref().is_empty() {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.s"),
                "invalid_tuck",
                "s is empty; give m values or omit it",
            ));
        }
        for (j, v) in list.get_ref().iter().enumerate() {
            let f = format!("{field}.s[{j}]");
            let x = ck.finite(v, &f)?;
            if !(0.0..=1.0).contains(&x) {
                return Err(ck.error(
                    Some(v.span()),
                    f,
                    "invalid_tuck",
                    format!("s = {} must lie in [0, 1]", num(x)),
                ));
            }
            if let Some(&prev) = s.last()
                && x < prev
            {
                return Err(ck.error(
                    Some(v.span()),
                    f,
                    "invalid_tuck",
                    format!("s must not decrease: {x} follows {prev}"),
                ));
            }
            s.push(x);
        }
    }
    let mut roots = Vec::new();
    if let Some(list) = &raw.roots {
        for (j, v) in list.get_ref().iter().enumerate() {
            match crate::tuck::Root::of(*v.get_ref()) {
                Some(root) => roots.push(root),
                None => {
                    let other = v.get_ref();
                    return Err(ck.error(
                        Some(v.span()),
                        format!("{field}.roots[{j}]"),
                        "invalid_tuck",
                        format!("roots are +1 or -1, got {other}"),
                    ));
                }
            }
        }
        if !s.is_empty() && roots.len() != s.len() {
            return Err(ck.error(
                Some(list.span()),
                format!("{field}.roots"),
                "invalid_tuck",
                format!(
                    "{} roots for {} values of s; give one per t-point",
                    roots.len(),
                    s.len()
                ),
            ));
        }
    }
    if raw.prefer.is_some() && !raw.search {
        return Err(ck.error(
            Some(raw.region.span()),
            format!("{field}.prefer"),
            "invalid_tuck",
            "prefer only applies with search = true",
        ));
    }
    let placement = match raw.t_mode {
        TMode::Extend => Placement::Extend,
        TMode::S => Placement::S(s),
    };
    Ok(TuckTable {
        spec: TuckSpec {
            region,
            placement,
            roots,
            search: raw.search,
            prefer: raw.prefer,
        },
        line: ck.line_of(&raw.region.span()),
    })
}

/// The `[fabrication]` table.
pub(super) fn fabrication(
    ck: &Checker<'_>,
    raw: &RawFabrication,
) -> Result<Fabrication, DesignError> {
    let profile = match &raw.profile {
        Some(p) if p.get_ref().trim().is_empty() => {
            return Err(ck.error(
                Some(p.span()),
                "fabrication.profile",
                "invalid_input",
                "profile name is empty",
            ));
        }
        Some(p) => {
            let name = p.get_ref().trim();
            if let Err(why) = profile_reference(name) {
                return Err(ck.error(
                    Some(p.span()),
                    "fabrication.profile",
                    "invalid_input",
                    format!("profile {}: {why}", crate::shown::text(name)),
                ));
            }
            Some(name.to_string())
        }
        None => None,
    };
    let sheet_mm = match &raw.sheet_mm {
        None => None,
        Some(list) => {
            let v = list.get_ref();
            if v.len() != 2 {
                return Err(ck.error(
                    Some(list.span()),
                    "fabrication.sheet_mm",
                    "invalid_input",
                    format!("sheet_mm needs [width, height], got {} values", v.len()),
                ));
            }
            let mut wh = [0.0; 2];
            for (j, x) in v.iter().enumerate() {
                let f = format!("fabrication.sheet_mm[{j}]");
                let val = ck.finite(x, &f)?;
                if !(val > 0.0 && val <= MAX_SHEET_MM) {
                    return Err(ck.error(
                        Some(x.span()),
                        f,
                        "invalid_input",
                        format!("sheet side {} mm must be in (0, {MAX_SHEET_MM}]", num(val)),
                    ));
                }
                wh[j] = val;
            }
            Some((wh[0], wh[1]))
        }
    };
    Ok(Fabrication { profile, sheet_mm })
}

/// Whether a design may name `name` as its profile: a built-in's name, or a file beside the
/// design (a relative path going down only). Designs are shared, so an absolute or `../` path,
/// which would read any file on the reader's machine, is refused.
fn profile_reference(name: &str) -> Result<(), &'static str> {
    let is_file = name.ends_with(".toml") || name.contains(['/', '\\']);
    if !is_file {
        return Ok(());
    }
    let path = std::path::Path::new(name);
    let down_only = path
        .components()
        .all(|c| matches!(c, std::path::Component::Normal(_)));
    if name.contains('\\') || name.chars().any(char::is_control) || !down_only {
        return Err(
            "a design names a built-in profile or a file beside it (a relative path without `..`, `.` or `\\`); give another file with --profile",
        );
    }
    Ok(())
}
