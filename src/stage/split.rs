//! Split the crease pattern into the front and the back job (scoring side from the profile),
//! with stop-short at busy vertices and double scores for creases folded beyond the profile's
//! angle (thickness accommodation). The through-cuts are a third job, run after the back.

use crate::crease::CreaseKind;
use crate::job::{FlipAxis, Job, Layer, Path, Role, Segment, Step, Tool};
use crate::profile::{FlatCreases, Material, Operation, ScoringSide};
use glam::DVec2;
use std::collections::HashMap;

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

/// Double scores are at least this far apart, mm: a blade or stylus closer to its last groove
/// runs in it, scoring one groove twice (which tears paper).
pub const DOUBLE_SCORE_MIN_MM: f64 = 0.5;

fn key(p: DVec2) -> (i64, i64) {
    ((p.x * 1e4).round() as i64, (p.y * 1e4).round() as i64)
}

/// Shorten `a -> b` by `cut` at the ends where the vertex is busy; `None` if nothing is left.
fn shortened(a: DVec2, b: DVec2, cut_a: f64, cut_b: f64) -> Option<(DVec2, DVec2)> {
    let len = (b - a).length();
    if len <= cut_a + cut_b + 1e-6 {
        return None;
    }
    let d = (b - a) / len;
    Some((a + d * cut_a, b - d * cut_b))
}

/// Score ends spread evenly round a busy vertex are at least this far apart, mm: many ends
/// crowded closer leave slivers of sheet between grooves that tear (on-surface's centre: 24
/// ends 0.26 mm apart on the 1 mm stop-short circle).
pub const MIN_END_GAP_MM: f64 = 1.0;
/// The farthest a score is pulled back from a busy vertex to spread its ends, mm.
pub const MAX_STOP_MM: f64 = 5.0;

/// The scoring operation of a segment, `None` where it is not scored.
fn operation<'a>(s: &Segment, material: &'a Material) -> Option<&'a Operation> {
    match s.kind {
        CreaseKind::Mountain => Some(&material.mountain),
        CreaseKind::Valley => Some(&material.valley),
        CreaseKind::Flat => (material.flat_creases == FlatCreases::Light
            && s.fold.abs() > UNFOLDED_DEG.to_radians())
        .then_some(&material.flat),
        CreaseKind::Boundary | CreaseKind::BlankEdge => None,
    }
}

/// The stop-short radius of every busy vertex: the largest stop-short of the scores that end
/// there, or more where they are many: the radius at which `n` ends evenly spread round it (as
/// at a centre) are [`MIN_END_GAP_MM`] apart, `gap / (2 sin(pi / n))`, up to [`MAX_STOP_MM`]. Two creases meeting at a narrow angle (a fin's
/// tip) keep close ends: no pull-back that leaves the crease scored separates them.
fn stop_radii(
    segments: &[Segment],
    material: &Material,
    busy: &impl Fn(DVec2) -> bool,
) -> HashMap<(i64, i64), f64> {
    let mut ends: HashMap<(i64, i64), (f64, usize)> = HashMap::new();
    for s in segments {
        let Some(op) = operation(s, material) else {
            continue;
        };
        for v in [s.a, s.b] {
            if busy(v) && op.stop_short_mm > 0.0 {
                let e = ends.entry(key(v)).or_insert((0.0, 0));
                e.0 = f64::max(e.0, op.stop_short_mm);
                e.1 += 1;
            }
        }
    }
    ends.into_iter()
        .map(|(k, (base, n))| {
            let spread = if n < 2 {
                0.0
            } else {
                0.5 * MIN_END_GAP_MM / (std::f64::consts::PI / n as f64).sin()
            };
            (k, base.max(spread.min(MAX_STOP_MM)))
        })
        .collect()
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
    // Crease count per vertex, for stop-short.
    let mut degree: HashMap<(i64, i64), usize> = HashMap::new();
    for s in segments.iter().filter(|s| {
        matches!(
            s.kind,
            CreaseKind::Mountain | CreaseKind::Valley | CreaseKind::Flat
        )
    }) {
        *degree.entry(key(s.a)).or_default() += 1;
        *degree.entry(key(s.b)).or_default() += 1;
    }
    let busy =
        |p: DVec2| degree.get(&key(p)).copied().unwrap_or(0) >= material.stop_short_min_creases;
    let stop = stop_radii(segments, material, &busy);
    let mountains_in_front = material.scoring_side == ScoringSide::Convex;
    let mut mountain = Layer::new(Role::Mountain, tool_of(&material.mountain));
    let mut valley = Layer::new(Role::Valley, tool_of(&material.valley));
    let mut flat = Layer::new(Role::Flat, tool_of(&material.flat));
    flat.dash_mm = material.flat.perforation.map(|p| [p.on_mm, p.off_mm]);
    mountain.dash_mm = material.mountain.perforation.map(|p| [p.on_mm, p.off_mm]);
    valley.dash_mm = material.valley.perforation.map(|p| [p.on_mm, p.off_mm]);
    let mut cut = Layer::new(Role::Cut, tool_of(&material.cut));
    let mut through: Vec<(DVec2, DVec2)> = Vec::new();
    let double_above = material.double_score_above_deg.to_radians();
    for s in segments {
        if matches!(s.kind, CreaseKind::Boundary | CreaseKind::BlankEdge) {
            through.push((s.a, s.b));
            continue;
        }
        let Some(op) = operation(s, material) else {
            continue;
        };
        let target = match s.kind {
            CreaseKind::Mountain => &mut mountain,
            CreaseKind::Valley => &mut valley,
            _ => &mut flat,
        };
        let stop_at = |p: DVec2| match stop.get(&key(p)) {
            Some(&r) if op.stop_short_mm > 0.0 => r.max(op.stop_short_mm),
            _ => 0.0,
        };
        let (cut_a, cut_b) = (stop_at(s.a), stop_at(s.b));
        let Some((a, b)) = shortened(s.a, s.b, cut_a, cut_b) else {
            continue;
        };
        if s.fold.abs() > double_above && s.kind != CreaseKind::Flat {
            // Thickness accommodation: two scores one material thickness apart.
            let spacing = material.thickness_mm.max(DOUBLE_SCORE_MIN_MM);
            let n = (b - a).perp().normalize() * (0.5 * spacing);
            target.paths.push(Path::open(vec![a + n, b + n]));
            target.paths.push(Path::open(vec![a - n, b - n]));
        } else {
            target.paths.push(Path::open(vec![a, b]));
        }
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
        caption: None,
        layers,
    };
    let front = job(Step::Front, vec![front_scores, flat]);
    let back = job(Step::Back, vec![back_scores]);
    let cut = job(Step::Cut, vec![cut]);
    (front, back, cut)
}
