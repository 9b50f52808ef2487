//! The `[shape]` table: the order, phi, the radii and the choices of the forward design (S3).

use super::checker::Checker;
use super::raw::RawShape;
use super::{
    DesignError, FLAT_CENTRE_SNAP_MM, MAX_ORDER, MAX_ORDER_TIMES_RADII, MAX_RADII, MAX_RADIUS_MM,
    MIN_RADIUS_RATIO,
};
use crate::geometry::ForwardSpec;
use crate::shown::number as num;
use std::collections::BTreeMap;

pub(super) fn shape(ck: &Checker<'_>, raw: &RawShape) -> Result<ForwardSpec, DesignError> {
    let (order, phi) = order_and_phi(ck, raw)?;
    let mut radii = radii(ck, raw, order)?;
    if raw.flat_centre {
        flat_centre(ck, raw, order, phi, &mut radii)?;
    }
    let n = radii.len();
    Ok(ForwardSpec {
        order,
        phi: phi.to_radians(),
        branch: branch(ck, raw, n)?,
        free_angles: free_angles(ck, raw, n)?,
        radii,
    })
}

/// The order N and phi (degrees).
fn order_and_phi(ck: &Checker<'_>, raw: &RawShape) -> Result<(usize, f64), DesignError> {
    let order = *raw.order.get_ref();
    if order < 3 || order as usize > MAX_ORDER {
        return Err(ck.error(
            Some(raw.order.span()),
            "shape.order",
            "invalid_input",
            format!("order N = {order} must be between 3 and {MAX_ORDER}"),
        ));
    }
    let phi = ck.finite(&raw.phi_deg, "shape.phi_deg")?;
    // In radians too: 5e-324 deg is 0 rad.
    let rad = phi.to_radians();
    if !(phi > 0.0 && phi < 180.0 && rad > 0.0 && rad < std::f64::consts::PI) {
        return Err(ck.error(
            Some(raw.phi_deg.span()),
            "shape.phi_deg",
            "invalid_input",
            format!(
                "phi = {} deg must lie strictly between 0 and 180 (the angle of P0P1 from +z)",
                num(phi)
            ),
        ));
    }
    Ok((order as usize, phi))
}

/// The radii rho_1..rho_n, mm: positive, increasing along each ray, in range, within the size
/// budget with the order.
fn radii(ck: &Checker<'_>, raw: &RawShape, order: usize) -> Result<Vec<f64>, DesignError> {
    let radii_raw = raw.radii_mm.get_ref();
    if radii_raw.len() < 2 || radii_raw.len() > MAX_RADII {
        return Err(ck.error(
            Some(raw.radii_mm.span()),
            "shape.radii_mm",
            "invalid_input",
            format!(
                "{} radii given; a design needs between 2 and {MAX_RADII} (rho_1..rho_n)",
                radii_raw.len()
            ),
        ));
    }
    if order * radii_raw.len() > MAX_ORDER_TIMES_RADII {
        return Err(ck.error(
            Some(raw.radii_mm.span()),
            "shape.radii_mm",
            "design_too_large",
            format!(
                "order N = {order} with {} radii is N x n = {} ring steps; the size budget is {MAX_ORDER_TIMES_RADII} (about {} crease segments)",
                radii_raw.len(),
                order * radii_raw.len(),
                3 * MAX_ORDER_TIMES_RADII
            ),
        ));
    }
    let mut radii = Vec::with_capacity(radii_raw.len());
    for (k, r) in radii_raw.iter().enumerate() {
        let i = k + 1;
        let field = format!("shape.radii_mm[{k}] (rho_{i})");
        let v = ck.finite(r, &field)?;
        if v <= 0.0 {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {} mm must be positive", num(v)),
            ));
        }
        if i >= 3 && v <= radii[k - 2] {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {v} mm must be greater than rho_{} = {} mm (radii along each ray increase)", i - 2, radii[k - 2]),
            ));
        }
        if v > MAX_RADIUS_MM {
            return Err(ck.error(
                Some(r.span()),
                field,
                "invalid_input",
                format!("rho_{i} = {} mm exceeds {MAX_RADIUS_MM} mm", num(v)),
            ));
        }
        radii.push(v);
    }
    // Every tolerance is relative to the largest radius (S1): a radius below
    // MIN_RADIUS_RATIO of it is lost in the tolerances and would give a misleading error.
    let largest = radii.iter().copied().fold(0.0, f64::max);
    if let Some(k) = radii.iter().position(|&v| v < MIN_RADIUS_RATIO * largest) {
        return Err(ck.error(
            Some(radii_raw[k].span()),
            format!("shape.radii_mm[{k}] (rho_{})", k + 1),
            "invalid_input",
            format!(
                "rho_{} = {} mm is below {MIN_RADIUS_RATIO:e} of the largest radius ({largest} mm); the geometry's tolerances cannot resolve it",
                k + 1,
                radii[k]
            ),
        ));
    }
    Ok(radii)
}

/// S3 flat centre: the step for P3 is degenerate only if rho_2 = rho_1 / cos(theta) holds to
/// merge_rel L, far tighter than anyone types; a value close to it is snapped.
fn flat_centre(
    ck: &Checker<'_>,
    raw: &RawShape,
    order: usize,
    phi: f64,
    radii: &mut [f64],
) -> Result<(), DesignError> {
    let radii_raw = raw.radii_mm.get_ref();
    // S3 flat centre: the step for P3 is degenerate only if rho_2 = rho_1 / cos(theta)
    // holds to merge_rel L, far tighter than anyone types; snap a value close to it.
    let field = "shape.flat_centre";
    if phi != 90.0 {
        return Err(ck.error(
            Some(raw.phi_deg.span()),
            field,
            "invalid_input",
            format!("flat_centre = true needs phi_deg = 90, got {phi}"),
        ));
    }
    let exact = radii[0] / (std::f64::consts::PI / order as f64).cos();
    if (radii[1] - exact).abs() > FLAT_CENTRE_SNAP_MM {
        return Err(ck.error(
            Some(radii_raw[1].span()),
            "shape.radii_mm[1] (rho_2)",
            "invalid_input",
            format!(
                "flat_centre = true needs rho_2 = rho_1 / cos(180/N) = {exact:.6} mm (within {FLAT_CENTRE_SNAP_MM} mm), got {}",
                radii[1]
            ),
        ));
    }
    radii[1] = exact;
    if radii.len() >= 3 && radii[2] <= radii[0] {
        return Err(ck.error(
            Some(radii_raw[2].span()),
            "shape.radii_mm[2] (rho_3)",
            "invalid_input",
            "rho_3 must exceed rho_1",
        ));
    }
    Ok(())
}

/// The branch of every step (+1 or -1; empty: the default).
fn branch(ck: &Checker<'_>, raw: &RawShape, n: usize) -> Result<Vec<i8>, DesignError> {
    let mut branch = Vec::new();
    if let Some(b) = &raw.branch {
        if b.get_ref().len() != n - 1 {
            return Err(ck.error(
                Some(b.span()),
                "shape.branch",
                "invalid_input",
                format!(
                    "branch has {} entries; it needs n - 1 = {} (one per step i = 2..{n})",
                    b.get_ref().len(),
                    n - 1
                ),
            ));
        }
        for (k, x) in b.get_ref().iter().enumerate() {
            match *x.get_ref() {
                1 => branch.push(1),
                -1 => branch.push(-1),
                other => {
                    return Err(ck.error(
                        Some(x.span()),
                        format!("shape.branch[{k}] (step {})", k + 2),
                        "invalid_input",
                        format!("branch entries are +1 or -1, got {other}"),
                    ));
                }
            }
        }
    }
    Ok(branch)
}

/// The free angles of degenerate steps, radians, by step vertex.
fn free_angles(
    ck: &Checker<'_>,
    raw: &RawShape,
    n: usize,
) -> Result<BTreeMap<usize, f64>, DesignError> {
    let mut free_angles = BTreeMap::new();
    if let Some(fa) = &raw.free_angles_deg {
        for (key, v) in fa.get_ref() {
            let field = format!("shape.free_angles_deg.{key}");
            let i: usize = match key.parse() {
                Ok(i) if (2..=n).contains(&i) => i,
                _ => {
                    return Err(ck.error(
                        Some(fa.span()),
                        field,
                        "invalid_input",
                        format!("key `{key}` must be a step vertex between 2 and {n}"),
                    ));
                }
            };
            let a = ck.finite(v, &field)?;
            // An angle is meant once round: beyond that the number only loses precision.
            if a.abs() > 360.0 {
                return Err(ck.error(
                    Some(v.span()),
                    field,
                    "invalid_input",
                    if a.abs() < 1e6 {
                        format!("{a} deg must be in [-360, 360]")
                    } else {
                        format!("{a:e} deg must be in [-360, 360]")
                    },
                ));
            }
            free_angles.insert(i, a.to_radians());
        }
    }
    Ok(free_angles)
}
