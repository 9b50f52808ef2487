//! Drag-knife handling of closed cuts for devices that take the path as sent (HPGL): an
//! overcut past the start, so the loop's ends are cut through, and, where the device profile
//! says the blade offset is ours to apply, the swivel compensation cutter drivers add. A drag
//! knife's tip trails the tool axis by the offset `r`: along an edge of direction `d` the axis
//! runs `r d` ahead of the tip, and at a corner sharper than the threshold it turns on an arc of
//! radius `r` around the corner point, which swings the tip onto the next edge.

use glam::DVec2;

/// How a device wants its closed cuts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knife {
    /// Blade offset to compensate, mm (0: the device does it, or a tangential knife).
    pub offset_mm: f64,
    /// Length cut again past the start of a closed path, mm.
    pub overcut_mm: f64,
    /// Corners turning more than this (radians) get a swivel arc.
    pub swivel_above: f64,
}

/// Largest arc step of a swivel, radians.
const ARC_STEP: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// The points the tool axis runs through for the closed polygon `points` (the start not
/// repeated): once round, then `overcut_mm` further along it, with the swivel compensation when
/// `offset_mm > 0`.
pub fn closed_path(points: &[DVec2], knife: &Knife) -> Vec<DVec2> {
    let mut tip: Vec<DVec2> = points.to_vec();
    tip.push(points[0]);
    // The overcut follows the path itself from the start.
    let mut left = knife.overcut_mm;
    let n = points.len();
    let mut k = 0;
    while left > 1e-9 && k < 4 * n {
        let (a, b) = (points[k % n], points[(k + 1) % n]);
        let len = a.distance(b);
        if len > 1e-12 {
            if len >= left {
                tip.push(a + (b - a) * (left / len));
                break;
            }
            tip.push(b);
            left -= len;
        }
        k += 1;
    }
    if knife.offset_mm > 0.0 {
        compensate(&tip, knife.offset_mm, knife.swivel_above)
    } else {
        tip
    }
}

/// The axis path for a tip path `tip` (open polyline) with blade offset `r`.
fn compensate(tip: &[DVec2], r: f64, swivel_above: f64) -> Vec<DVec2> {
    let mut pts: Vec<DVec2> = tip.to_vec();
    pts.dedup_by(|a, b| a.distance(*b) < 1e-9);
    if pts.len() < 2 {
        return pts;
    }
    let dirs: Vec<DVec2> = pts.windows(2).map(|w| (w[1] - w[0]).normalize()).collect();
    let mut out = vec![pts[0] + dirs[0] * r];
    for (i, d) in dirs.iter().enumerate() {
        let corner = pts[i + 1];
        out.push(corner + *d * r);
        let Some(next) = dirs.get(i + 1) else {
            break;
        };
        let turn = d.perp_dot(*next).atan2(d.dot(*next));
        if turn.abs() > swivel_above {
            let steps = (turn.abs() / ARC_STEP).ceil() as usize;
            let start = d.y.atan2(d.x);
            for s in 1..steps {
                let a = start + turn * s as f64 / steps as f64;
                out.push(corner + DVec2::from_angle(a) * r);
            }
        }
        out.push(corner + *next * r);
    }
    out.dedup_by(|a, b| a.distance(*b) < 1e-9);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec2> {
        // Starting mid-edge, as closed outlines do.
        vec![
            DVec2::new(5.0, 0.0),
            DVec2::new(10.0, 0.0),
            DVec2::new(10.0, 10.0),
            DVec2::new(0.0, 10.0),
            DVec2::new(0.0, 0.0),
        ]
    }

    #[test]
    fn the_overcut_runs_past_the_start_along_the_path() {
        let knife = Knife {
            offset_mm: 0.0,
            overcut_mm: 1.0,
            swivel_above: 0.5,
        };
        let p = closed_path(&square(), &knife);
        assert_eq!(p.first(), Some(&DVec2::new(5.0, 0.0)));
        assert_eq!(p[p.len() - 2], DVec2::new(5.0, 0.0), "once round");
        assert_eq!(p.last(), Some(&DVec2::new(6.0, 0.0)), "then 1 mm on");
        // An overcut longer than the first edge follows the corner.
        let long = Knife {
            overcut_mm: 7.0,
            ..knife
        };
        let p = closed_path(&square(), &long);
        assert_eq!(
            &p[p.len() - 2..],
            &[DVec2::new(10.0, 0.0), DVec2::new(10.0, 2.0)]
        );
    }

    #[test]
    fn the_swivel_keeps_the_axis_at_the_offset_from_each_corner() {
        let r = 0.25;
        let knife = Knife {
            offset_mm: r,
            overcut_mm: 0.0,
            swivel_above: 20f64.to_radians(),
        };
        let p = closed_path(&square(), &knife);
        // The axis leads the tip by r along the first edge.
        assert!((p[0] - DVec2::new(5.25, 0.0)).length() < 1e-12);
        // At the corner (10, 0) it overshoots by r, swings on an arc of radius r about the
        // corner (quarter turn: 9 steps of 10 deg) and leaves r up the next edge.
        let corner = DVec2::new(10.0, 0.0);
        let near: Vec<&DVec2> = p
            .iter()
            .filter(|q| (**q - corner).length() < r + 1e-9)
            .collect();
        assert_eq!(near.len(), 10, "overshoot, 8 arc points, lead-out");
        assert!(
            near.iter()
                .all(|q| ((**q - corner).length() - r).abs() < 1e-12)
        );
        assert!((*near[0] - DVec2::new(10.25, 0.0)).length() < 1e-12);
        assert!((*near[9] - DVec2::new(10.0, 0.25)).length() < 1e-12);
        // Four corners, each with its arc.
        assert_eq!(p.len(), 1 + 4 * 10 + 1);
    }

    #[test]
    fn shallow_corners_get_no_arc() {
        let knife = Knife {
            offset_mm: 0.25,
            overcut_mm: 0.0,
            swivel_above: 30f64.to_radians(),
        };
        // A 24-gon turns 15 deg at each corner: no arcs, two points per corner.
        let poly: Vec<DVec2> = (0..24)
            .map(|k| DVec2::from_angle(k as f64 * std::f64::consts::TAU / 24.0) * 10.0)
            .collect();
        let p = closed_path(&poly, &knife);
        assert_eq!(p.len(), 1 + 2 * 24 - 1);
    }
}
