//! A job's device strokes as SVG (for comparisons with vpype and other SVG plotter tools): one
//! Inkscape layer per job layer, one `<path>` per stroke in drawing order, millimetres, the
//! sheet frame's coordinates unchanged (no Y flip), so distances compare directly.

use crate::job::Job;
use std::fmt::Write as _;

/// The SVG text of a job's device layers.
pub fn strokes(job: &Job) -> Result<String, super::WriteError> {
    super::check_finite(job)?;
    let (w, h) = (job.sheet_mm.x, job.sheet_mm.y);
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"0 0 {w} {h}\">"
    );
    for (k, layer) in job.layers.iter().filter(|l| l.cut_by_device).enumerate() {
        let _ = writeln!(
            o,
            "<g inkscape:groupmode=\"layer\" inkscape:label=\"{}\" id=\"layer{}\">",
            layer.name,
            k + 1
        );
        for p in &layer.paths {
            let pts = p.drawn_points();
            let mut d = format!("M{:.4},{:.4}", pts[0].x, pts[0].y);
            for q in &pts[1..] {
                let _ = write!(d, " L{:.4},{:.4}", q.x, q.y);
            }
            let _ = writeln!(o, "<path d=\"{d}\" fill=\"none\" stroke=\"black\"/>");
        }
        o.push_str("</g>\n");
    }
    o.push_str("</svg>\n");
    Ok(o)
}
