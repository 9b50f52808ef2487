//! Jobs as SVG. [`cutter`]: the file hobby-cutter software (Silhouette Studio, Cricut Design
//! Space, ScanNCut, LightBurn) and Inkscape import: millimetre units (`width="500mm"` with a
//! matching viewBox), the right way up, one group (an Inkscape layer) per operation with an id
//! and a colour, closed cuts as `Z`-closed paths, and nothing that is not cut or scored.

use crate::job::{Job, Role};
use std::fmt::Write as _;

/// The group id and colour of a layer in a cutter SVG (`None`: not in the file): the layer's
/// [`crate::job::Layer::style`].
pub fn cutter_group(layer: &crate::job::Layer) -> Option<(String, String)> {
    let style = layer.style();
    let [r, g, b] = style.rgb;
    (layer.role != Role::Reference).then(|| (style.name, format!("#{r:02x}{g:02x}{b:02x}")))
}

/// Text for XML character data and attribute values.
pub fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The cutter SVG of a job: its device layers in run order, Y turned up.
pub fn cutter(job: &Job) -> Result<String, super::WriteError> {
    super::check_finite(job)?;
    let (w, h) = (job.sheet_mm.x, job.sheet_mm.y);
    let mut o = String::new();
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"0 0 {w} {h}\">"
    );
    let _ = writeln!(o, "<title>{}</title>", xml_escape(&job.stem()));
    let mut seen: Vec<String> = Vec::new();
    for layer in job
        .layers
        .iter()
        .filter(|l| l.cut_by_device && !l.paths.is_empty())
    {
        let Some((id, colour)) = cutter_group(layer) else {
            continue;
        };
        // Ids are unique: a second layer of one role gets a number.
        let count = seen.iter().filter(|s| **s == id).count();
        seen.push(id.clone());
        let id = if count == 0 {
            id
        } else {
            format!("{id}-{}", count + 1)
        };
        let _ = writeln!(
            o,
            "<g id=\"{id}\" inkscape:groupmode=\"layer\" inkscape:label=\"{id}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"0.25\">"
        );
        for p in &layer.paths {
            let mut d = String::new();
            for (k, q) in p.points.iter().enumerate() {
                let _ = write!(
                    d,
                    "{}{:.4},{:.4}",
                    if k == 0 { "M" } else { " L" },
                    q.x,
                    h - q.y
                );
            }
            if p.closed {
                d.push_str(" Z");
            }
            let _ = writeln!(o, "<path d=\"{d}\"/>");
        }
        o.push_str("</g>\n");
    }
    // The sheet's frame, last and not to be cut: every job of a sheet then has the same
    // content bounds, so software that places an import by its bounds keeps them registered.
    let _ = writeln!(
        o,
        "<g id=\"{SHEET_FRAME}\" inkscape:groupmode=\"layer\" inkscape:label=\"{SHEET_FRAME} (do not cut)\" fill=\"none\" stroke=\"#808080\" stroke-width=\"0.25\">\n<path d=\"M0,0 L{w},0 L{w},{h} L0,{h} Z\"/>\n</g>"
    );
    o.push_str("</svg>\n");
    Ok(o)
}

/// The group of a cutter SVG that frames the sheet: never cut (hide or delete it after the
/// import has placed the jobs).
pub const SHEET_FRAME: &str = "SHEET_FRAME";

/// The cutter SVG writer: a file per job in mm at 1:1, a group per layer.
pub struct CutterSvg;

impl super::Writer for CutterSvg {
    fn extension(&self) -> &'static str {
        "svg"
    }
    fn about(&self) -> &'static str {
        "SVG per job in mm at 1:1, a group per layer (hobby cutters' software, Inkscape)"
    }
    fn reader(&self) -> &'static str {
        "vpype (page and bounds at 1:1), Inkscape (bounding box) and rsvg-convert"
    }
    fn job_files(
        &self,
        job: &Job,
        _device: &crate::profile::Device,
    ) -> Result<Vec<super::JobFile>, super::WriteError> {
        Ok(vec![super::JobFile::whole(job, cutter(job)?.into_bytes())])
    }
}
