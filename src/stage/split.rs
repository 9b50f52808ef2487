//! Split the crease pattern into the front and the back job (scoring side from the profile),
//! one whole score per scored crease, each knowing its crease (`Path::fold`), for the stages
//! that follow (stop-short, double scores). The through-cuts are a third job, run after the
//! back.

use crate::crease::CreaseKind;
use crate::job::{FlipAxis, Fold, Job, Layer, Path, Role, Segment, Step, Tool};
use crate::profile::{FlatCreases, Material, Operation, ScoringSide};
use glam::DVec2;

/// Resolve an operation's tool settings (force in grams; the HPGL writer converts to levels).
pub fn tool_of(op: &Operation) -> Tool {
    Tool {
        pen: op.tool,
        force: op.force_g,
        speed_mm_s: op.speed_mm_s,
        passes: op.passes,
    }
}

/// A crease folded by no more than this is not bent at all in the folded form (S1's coincidence
/// tolerance `fold180_deg`, on the flat side; for example the mirrored seam of an on-surface fin,
/// S10): it is never scored, since a score there only weakens the sheet.
const UNFOLDED_DEG: f64 = 1e-6;

/// The operation that scores a crease of this kind and fold angle, `None` where it is not
/// scored (cuts, and flat creases unless the profile scores them lightly).
pub fn scoring(kind: CreaseKind, fold: f64, material: &Material) -> Option<&Operation> {
    match kind {
        CreaseKind::Mountain => Some(&material.mountain),
        CreaseKind::Valley => Some(&material.valley),
        CreaseKind::Flat => (material.flat_creases == FlatCreases::Light
            && fold.abs() > UNFOLDED_DEG.to_radians())
        .then_some(&material.flat),
        CreaseKind::Boundary | CreaseKind::BlankEdge => None,
    }
}

/// Split segments into the (front, back, cut) jobs of a sheet in the CP frame (mm, unplaced):
/// the scores of each side, and the through-cuts as closed outlines (`outline::chain`) in a
/// job of their own that runs after the back, so nothing is freed before the last score.
pub fn split(
    segments: &[Segment],
    material: &Material,
    name: &str,
    sheet_mm: DVec2,
    flip_axis: FlipAxis,
) -> (Job, Job, Job) {
    let mountains_in_front = material.scoring_side == ScoringSide::Convex;
    let mut mountain = Layer::new(Role::Mountain, tool_of(&material.mountain));
    let mut valley = Layer::new(Role::Valley, tool_of(&material.valley));
    let mut flat = Layer::new(Role::Flat, tool_of(&material.flat));
    flat.dash_mm = material.flat.perforation.map(|p| [p.on_mm, p.off_mm]);
    mountain.dash_mm = material.mountain.perforation.map(|p| [p.on_mm, p.off_mm]);
    valley.dash_mm = material.valley.perforation.map(|p| [p.on_mm, p.off_mm]);
    let mut cut = Layer::new(Role::Cut, tool_of(&material.cut));
    let mut through: Vec<(DVec2, DVec2)> = Vec::new();
    for (crease, s) in segments.iter().enumerate() {
        if matches!(s.kind, CreaseKind::Boundary | CreaseKind::BlankEdge) {
            through.push((s.a, s.b));
            continue;
        }
        if scoring(s.kind, s.fold, material).is_none() {
            continue;
        }
        let target = match s.kind {
            CreaseKind::Mountain => &mut mountain,
            CreaseKind::Valley => &mut valley,
            _ => &mut flat,
        };
        let fold = Fold {
            crease,
            kind: s.kind,
            angle: s.fold,
        };
        target.paths.push(Path::score(s.a, s.b, fold));
    }
    let (front_scores, back_scores) = if mountains_in_front {
        (mountain, valley)
    } else {
        (valley, mountain)
    };
    cut.paths = super::outline::chain(&through);
    let job = |step, layers| Job {
        name: name.to_string(),
        sheet_mm,
        step,
        flip_axis,
        tile: None,
        thickness_mm: material.thickness_mm,
        layers,
    };
    let front = job(Step::Front, vec![front_scores, flat]);
    let back = job(Step::Back, vec![back_scores]);
    let cut = job(Step::Cut, vec![cut]);
    (front, back, cut)
}
