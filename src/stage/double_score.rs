//! Double scores (`Job -> Job`): a crease folded beyond the profile's `double_score_above_deg`
//! is scored twice, one material thickness apart, so the thick sheet has room to close the
//! fold (thickness accommodation).

use crate::crease::CreaseKind;
use crate::job::{Job, Path};
use crate::profile::Material;

/// Double scores are at least this far apart, mm: a blade or stylus closer to its last groove
/// runs in it, scoring one groove twice (which tears paper).
pub const DOUBLE_SCORE_MIN_MM: f64 = 0.5;

/// How far each of a crease's two scores lies from it, mm, where it is scored twice: a mountain
/// or valley folded beyond the profile's angle, its scores the thickness (at least
/// [`DOUBLE_SCORE_MIN_MM`]) apart.
pub fn half_spacing(kind: CreaseKind, angle: f64, material: &Material) -> Option<f64> {
    let above = material.double_score_above_deg.to_radians();
    (angle.abs() > above && matches!(kind, CreaseKind::Mountain | CreaseKind::Valley))
        .then(|| 0.5 * material.thickness_mm.max(DOUBLE_SCORE_MIN_MM))
}

/// `job` with every score [`half_spacing`] names replaced by two, one to each side.
pub fn double_score(mut job: Job, material: &Material) -> Job {
    for layer in &mut job.layers {
        layer.paths = std::mem::take(&mut layer.paths)
            .into_iter()
            .flat_map(
                |p| match p.fold.and_then(|f| half_spacing(f.kind, f.angle, material)) {
                    Some(half) => {
                        let fold = p.fold.expect("a score");
                        let (a, b) = p.ends();
                        let n = (b - a).perp().normalize() * half;
                        vec![
                            Path::score(a + n, b + n, fold),
                            Path::score(a - n, b - n, fold),
                        ]
                    }
                    _ => vec![p],
                },
            )
            .collect();
    }
    job
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::job::{Fold, Role};
    use crate::test_support::{TestJob, tool};
    use glam::DVec2;

    #[test]
    fn only_scores_folded_past_the_angle_are_doubled() {
        let m = crate::profile::material("polypropylene-0.75mm").unwrap();
        let above = m.double_score_above_deg.to_radians();
        let (a, b) = (DVec2::ZERO, DVec2::new(40.0, 0.0));
        let fold = |kind, angle| Fold {
            crease: 0,
            kind,
            angle,
        };
        let job = TestJob::new("t", DVec2::splat(100.0))
            .layer(
                Role::Mountain,
                tool(1, 100.0),
                vec![
                    Path::score(a, b, fold(CreaseKind::Mountain, -above - 0.1)),
                    Path::score(a, b, fold(CreaseKind::Mountain, -above + 0.1)),
                    Path::score(a, b, fold(CreaseKind::Flat, above + 0.1)),
                ],
            )
            .layer(Role::Cut, tool(2, 300.0), vec![Path::open(vec![a, b])])
            .build();
        let done = double_score(job, &m);
        let scores = &done.layers[0].paths;
        assert_eq!(
            scores.len(),
            4,
            "the first doubled, the others as they were"
        );
        // 0.75 mm apart, each half of it from the crease, and still knowing it.
        assert_eq!(
            scores[0].points,
            vec![DVec2::new(0.0, 0.375), DVec2::new(40.0, 0.375)]
        );
        assert_eq!(
            scores[1].points,
            vec![DVec2::new(0.0, -0.375), DVec2::new(40.0, -0.375)]
        );
        assert_eq!(scores[1].fold, scores[0].fold);
        assert_eq!(scores[2].points, vec![a, b]);
        assert_eq!(done.layers[1].paths, vec![Path::open(vec![a, b])]);
    }
}
