//! Perforation: layers with a dash pattern become dashes of `on` cut and `off` gap (lyon walks
//! the path; the dash ends are then placed on the exact f64 polyline).

use crate::job::{Job, Path};
use glam::DVec2;
use lyon::algorithms::walk::{RepeatedPattern, WalkerEvent, walk_along_path};
use lyon::path::Path as LyonPath;
use lyon::path::math::point;

/// The point at arc length `d` along `pts`.
fn at(pts: &[DVec2], cumulative: &[f64], d: f64) -> (usize, DVec2) {
    let k = cumulative
        .partition_point(|&c| c <= d)
        .clamp(1, pts.len() - 1);
    let seg = cumulative[k] - cumulative[k - 1];
    let t = if seg > 0.0 {
        ((d - cumulative[k - 1]) / seg).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (k, pts[k - 1] + (pts[k] - pts[k - 1]) * t)
}

/// Dash one path: `on` mm drawn, `off` mm skipped, from its start.
pub fn dash(path: &Path, on: f64, off: f64) -> Vec<Path> {
    let pts = path.drawn_points();
    let mut cumulative = vec![0.0];
    for w in pts.windows(2) {
        cumulative.push(cumulative.last().unwrap() + (w[1] - w[0]).length());
    }
    let total = *cumulative.last().unwrap();
    // lyon walks the path and reports every dash boundary's arc length.
    let mut builder = LyonPath::builder();
    builder.begin(point(pts[0].x as f32, pts[0].y as f32));
    for p in &pts[1..] {
        builder.line_to(point(p.x as f32, p.y as f32));
    }
    builder.end(false);
    let lyon_path = builder.build();
    let mut boundaries: Vec<f64> = Vec::new();
    let intervals = [on as f32, off as f32];
    let mut pattern = RepeatedPattern {
        callback: |e: WalkerEvent| {
            boundaries.push(e.distance as f64);
            true
        },
        intervals: &intervals,
        index: 0,
    };
    walk_along_path(lyon_path.iter(), 0.0, 1e-3, &mut pattern);
    // lyon reports the boundaries on, off, on, ... as arc lengths (f32, so to about 1e-4 mm on
    // a sheet-sized path); the dash ends are placed on the exact f64 polyline.
    let mut dashes = Vec::new();
    for pair in boundaries.chunks(2) {
        let start = pair[0];
        let end = pair.get(1).copied().unwrap_or(total).min(total);
        if start >= total - 1e-9 || end <= start {
            continue;
        }
        let (i0, p0) = at(&pts, &cumulative, start);
        let (i1, p1) = at(&pts, &cumulative, end);
        let mut points = vec![p0];
        points.extend((i0..i1).map(|i| pts[i]));
        points.push(p1);
        points.dedup_by(|a, b| (*a - *b).length() < 1e-12);
        if points.len() >= 2 {
            dashes.push(Path::open(points));
        }
    }
    dashes
}

/// Replace every path of each dashed device layer by its dashes.
pub fn perforate(mut job: Job) -> Job {
    for layer in &mut job.layers {
        let Some([on, off]) = layer.dash_mm else {
            continue;
        };
        if !layer.cut_by_device {
            continue;
        }
        layer.paths = layer.paths.iter().flat_map(|p| dash(p, on, off)).collect();
    }
    job
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_keep_their_lengths() {
        let p = Path::open(vec![
            DVec2::ZERO,
            DVec2::new(10.0, 0.0),
            DVec2::new(10.0, 7.0),
        ]);
        let d = dash(&p, 3.0, 1.0);
        // 17 mm: dashes start at 0, 4, 8, 12, 16; the last is cut short at 1 mm.
        assert_eq!(d.len(), 5);
        for x in &d[..4] {
            assert!((x.length() - 3.0).abs() < 1e-4, "{}", x.length());
        }
        assert!((d[4].length() - 1.0).abs() < 1e-4);
        // The dash from 8 to 11 mm follows the corner at 10 mm.
        assert_eq!(d[2].points.len(), 3);
        assert!((d[2].points[1] - DVec2::new(10.0, 0.0)).length() < 1e-12);
    }
}
