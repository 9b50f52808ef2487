//! Pictures of the pattern: the views of the folded shape and the reduced overview page.

use super::{GuideInfo, PAGE_MARGIN_MM, cp_job, margin_text, reference, text};
use crate::crease::{CreasePattern, FaceOrigin};
use crate::job::{Job, Layer, Path};
use crate::render::View;
use glam::DVec2;

/// The folded shape seen from `view`, shaded (opaque faces far to near, fins in their class
/// colour, creases on the faces they lie on), scaled into the box `(lo, size)` under its
/// title, each fin labelled with its region where its first copy is.
pub(super) fn view_box(
    pattern: &CreasePattern,
    info: &GuideInfo,
    view: View,
    lo: DVec2,
    size: DVec2,
    title: &str,
) -> Vec<Layer> {
    let classes: Vec<&str> = info.fins.iter().map(|(_, c)| c.as_str()).collect();
    let picture = crate::render::picture(pattern, &classes, view);
    let (a, b) = (picture.lo, picture.hi);
    let scale =
        ((size.x - 4.0) / (b.x - a.x).max(1e-9)).min((size.y - 10.0) / (b.y - a.y).max(1e-9));
    let centre = (a + b) / 2.0;
    let place =
        |p: DVec2| lo + DVec2::new(size.x / 2.0, (size.y - 6.0) / 2.0) + (p - centre) * scale;
    let mut shaded = reference("View");
    shaded.shapes = picture
        .shapes
        .into_iter()
        .map(|mut s| {
            s.path.points.iter_mut().for_each(|p| *p = place(*p));
            s
        })
        .collect();
    for (fin, (region, _)) in info.fins.iter().enumerate() {
        let points: Vec<DVec2> = pattern
            .faces
            .iter()
            .enumerate()
            .filter(
                |(_, f)| matches!(f.origin, FaceOrigin::Fin { fin: k, copy: 0, .. } if k == fin),
            )
            .flat_map(|(f, _)| pattern.face3(f))
            .map(|p| place(view.project(p)))
            .collect();
        if !points.is_empty() {
            let at = points.iter().copied().sum::<DVec2>() / points.len() as f64;
            shaded
                .labels
                .push(text(at + DVec2::new(1.5, 1.5), 2.2, region.clone()));
        }
    }
    let mut frame = reference("Frame");
    frame.paths.push(Path::closed(vec![
        lo,
        lo + DVec2::X * size.x,
        lo + size,
        lo + DVec2::Y * size.y,
    ]));
    frame
        .labels
        .push(text(lo + DVec2::new(2.0, size.y - 5.0), 3.0, title));
    vec![shaded, frame]
}

pub(super) fn overview(pattern: &CreasePattern, info: &GuideInfo) -> Job {
    let paper = info.paper_mm;
    let (lo, hi) = pattern.bbox_cp();
    let box_size = paper - DVec2::new(2.0 * PAGE_MARGIN_MM, 2.0 * PAGE_MARGIN_MM + 20.0);
    let scale = (box_size.x / (hi.x - lo.x)).min(box_size.y / (hi.y - lo.y));
    let centre = (lo + hi) / 2.0;
    let mut job =
        cp_job(pattern, info, None, false).map_points(|p| paper / 2.0 + (p - centre) * scale);
    let mut notes = reference("Overview");
    notes.labels.push(margin_text(
        paper.y - 12.0,
        6.0,
        format!(
            "{} - overview - NOT TO SCALE ({:.0} %)",
            info.name,
            scale * 100.0
        ),
    ));
    job.layers.push(notes);
    job.caption = Some(format!("{} overview - NOT TO SCALE", info.name));
    job
}
