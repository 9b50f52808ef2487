//! Stop-short (`Job -> Job`): a score ends short of a busy vertex (one where at least the
//! profile's `stop_short_min_creases` creases meet), so the grooves do not run into each
//! other and tear the sheet there; where many ends crowd round a vertex they are pulled back
//! further, until they are [`MIN_END_GAP_MM`] apart.

use super::split::scoring;
use crate::crease::CreaseKind;
use crate::job::{Job, Path, Segment};
use crate::profile::Material;
use glam::DVec2;
use std::collections::HashMap;

/// Score ends spread evenly round a busy vertex are at least this far apart, mm: many ends
/// crowded closer leave slivers of sheet between grooves that tear (on-surface's centre: 24
/// ends 0.26 mm apart on the 1 mm stop-short circle).
pub const MIN_END_GAP_MM: f64 = 1.0;
/// The farthest a score is pulled back from a busy vertex to spread its ends, mm.
pub const MAX_STOP_MM: f64 = 5.0;

/// The stop-short radius of every busy vertex of a crease pattern.
#[derive(Debug, Clone)]
pub struct StopShort {
    radius: HashMap<(i64, i64), f64>,
}

fn key(p: DVec2) -> (i64, i64) {
    ((p.x * 1e4).round() as i64, (p.y * 1e4).round() as i64)
}

impl StopShort {
    /// The radii of the busy vertices of `segments` (every crease counts towards a vertex's
    /// creases, scored or not): the largest stop-short of the scores that end there, or more
    /// where they are many: the radius at which `n` ends evenly spread round it (as at a centre)
    /// are [`MIN_END_GAP_MM`] apart, `gap / (2 sin(pi / n))`, up to [`MAX_STOP_MM`]. Two creases
    /// meeting at a narrow angle (a fin's tip) keep close ends: no pull-back that leaves the
    /// crease scored separates them.
    pub fn new(segments: &[Segment], material: &Material) -> StopShort {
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
        let mut ends: HashMap<(i64, i64), (f64, usize)> = HashMap::new();
        for s in segments {
            let Some(op) = scoring(s.kind, s.fold, material) else {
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
        let radius = ends
            .into_iter()
            .map(|(k, (base, n))| {
                let spread = if n < 2 {
                    0.0
                } else {
                    0.5 * MIN_END_GAP_MM / (std::f64::consts::PI / n as f64).sin()
                };
                (k, base.max(spread.min(MAX_STOP_MM)))
            })
            .collect();
        StopShort { radius }
    }

    /// `job` with every score shortened at its busy ends (by the vertex's radius, at least its
    /// own operation's stop-short); a score with nothing left is dropped. Paths that score no
    /// crease are left as they are.
    pub fn apply(&self, mut job: Job, material: &Material) -> Job {
        for layer in &mut job.layers {
            layer.paths = std::mem::take(&mut layer.paths)
                .into_iter()
                .filter_map(|p| self.shortened(p, material))
                .collect();
        }
        job
    }

    fn shortened(&self, path: Path, material: &Material) -> Option<Path> {
        let Some(fold) = path.fold else {
            return Some(path);
        };
        let Some(op) = scoring(fold.kind, fold.angle, material) else {
            return Some(path);
        };
        let stop_at = |p: DVec2| match self.radius.get(&key(p)) {
            Some(&r) if op.stop_short_mm > 0.0 => r.max(op.stop_short_mm),
            _ => 0.0,
        };
        let (a, b) = path.ends();
        let (cut_a, cut_b) = (stop_at(a), stop_at(b));
        let len = (b - a).length();
        if len <= cut_a + cut_b + 1e-6 {
            return None;
        }
        let d = (b - a) / len;
        Some(Path::score(a + d * cut_a, b - d * cut_b, fold))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::job::{Fold, Role};
    use crate::test_support::{TestJob, tool};

    #[test]
    fn scores_stop_short_of_a_busy_vertex_and_nothing_else_moves() {
        let m = crate::profile::material("polypropylene-0.75mm").unwrap();
        // Six creases meet at the origin; their far ends are free.
        let segments: Vec<Segment> = (0..6)
            .map(|k| Segment {
                a: DVec2::ZERO,
                b: DVec2::from_angle(k as f64) * 40.0,
                kind: CreaseKind::Mountain,
                fold: -1.0,
            })
            .collect();
        let stop = StopShort::new(&segments, &m);
        let fold = Fold {
            crease: 0,
            kind: CreaseKind::Mountain,
            angle: -1.0,
        };
        let far = segments[0].b;
        let job = TestJob::new("t", DVec2::splat(100.0))
            .layer(
                Role::Mountain,
                tool(1, 100.0),
                vec![
                    Path::score(DVec2::ZERO, far, fold),
                    // A score shorter than the stop-short is dropped.
                    Path::score(DVec2::ZERO, far * 1e-3, fold),
                ],
            )
            .layer(
                Role::Pins,
                tool(2, 300.0),
                vec![Path::open(vec![DVec2::ZERO, far])],
            )
            .build();
        let done = stop.apply(job, &m);
        let scores = &done.layers[0].paths;
        assert_eq!(scores.len(), 1);
        // Six ends spread round the vertex need 0.5 / sin(pi / 6) = 1 mm: the profile's own
        // stop-short where that is larger.
        let r = m.mountain.stop_short_mm.max(1.0);
        assert!((scores[0].points[0].length() - r).abs() < 1e-12);
        assert_eq!(scores[0].points[1], far);
        assert_eq!(scores[0].fold, Some(fold));
        assert_eq!(done.layers[1].paths[0].points, vec![DVec2::ZERO, far]);
    }
}
