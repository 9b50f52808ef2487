//! Thickness (`Vec<Job> -> Vec<Job>`, a sheet's front and back): the scores of a sheet of the
//! material's thickness placed where its hinges close best round every interior vertex.
//!
//! The model is in [`closure`]. With every hinge on its crease line, the faces of a thick sheet
//! miss closing round a vertex that mixes mountains and valleys (their hinges lie on different
//! surfaces). Each scored crease gets a shift of its score line(s), parallel to the crease (a
//! double score also the change of its spacing), solved over the whole pattern at once: three
//! translation conditions per interior vertex, damped least squares ([`solve`]), each line
//! within [`MAX_SHIFT_MM`], every face keeping [`MIN_AREA_SHARE`] of its area. Parallel shifts
//! leave every hinge axis's direction as designed, so the loops' rotations still close and the
//! gaps are linear in the shifts (`docs/thickness.md` has the per-end variant measured).

pub mod closure;
pub mod shape;
pub mod sheet;
pub mod solve;
pub mod tree;

#[cfg(test)]
mod tests;

use super::double_score::DOUBLE_SCORE_MIN_MM;
use super::double_score::half_spacing;
use super::split::scoring;
use super::stop_short::MIN_END_GAP_MM;
use crate::job::{Job, Path, Role, Segment};
use crate::profile::Material;
use closure::{CreaseHinges, Misfit};
use glam::DVec2;
use sheet::{Face, Sheet};

/// No score moves further than this from where it was plotted, mm.
pub const MAX_SHIFT_MM: f64 = 2.0;
/// The weight of the shifts against the gaps (mm of gap per mm of shift), towards the last
/// proximal round's shifts: it keeps each round well conditioned, and a shift no gap asks for
/// is not made.
pub const DAMPING: f64 = 0.05;
/// Where the misfit stays above this, mm, the sheet bends: the guide marks the vertex, and a
/// profile with `relief_holes` cuts a hole there.
pub const BEND_ABOVE_MM: f64 = 0.2;
/// A relief hole's diameter is twice the misfit (the faces' corners may then miss each other by
/// it all round), at least this, mm: a smaller hole is not cut cleanly by a drag knife.
pub const RELIEF_MIN_DIAMETER_MM: f64 = 1.0;
/// ... and at most this, mm.
pub const RELIEF_MAX_DIAMETER_MM: f64 = 6.0;
/// Sides of a relief hole's polygon.
pub const RELIEF_SIDES: usize = 24;
/// A face keeps at least this share of its area between its shifted score lines.
pub const MIN_AREA_SHARE: f64 = 0.5;

/// The closure of one interior vertex, before (scores as the crease lines give them) and after
/// the shifts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VertexClosure {
    /// The vertex, CP mm.
    pub at: DVec2,
    /// Scores on the crease lines.
    pub before: Misfit,
    /// Scores shifted.
    pub after: Misfit,
}

/// The solved shifts of a crease pattern for one material.
#[derive(Debug, Clone)]
pub struct Thickness {
    sheet: Sheet,
    /// Each segment's hinges as the crease lines give them.
    plotted: Vec<CreaseHinges>,
    /// Each segment's hinges where the stage puts them.
    placed: Vec<CreaseHinges>,
    /// Each interior vertex's closure.
    vertices: Vec<VertexClosure>,
    /// The smallest share of its area a face keeps, plotted and placed.
    face_share: (f64, f64),
    /// Whether the solve reached its optimum.
    optimal: bool,
    /// The solve's work, multiply-adds (against [`solve::WORK_BUDGET`]).
    work: u64,
    thickness: f64,
}

/// How a segment folds in the thick sheet, scores on its line: no hinge where it is not scored,
/// else its score line(s) on the concave surface.
pub fn plotted_hinges(segment: &Segment, material: &Material) -> CreaseHinges {
    if scoring(segment.kind, segment.fold, material).is_none() || segment.fold == 0.0 {
        return CreaseHinges::none();
    }
    let z = if segment.fold > 0.0 {
        0.0
    } else {
        -material.thickness_mm
    };
    let lines = match half_spacing(segment.kind, segment.fold, material) {
        Some(h) => vec![(h, 0.5 * segment.fold), (-h, 0.5 * segment.fold)],
        None => vec![(0.0, segment.fold)],
    };
    CreaseHinges { z, lines }
}

/// The unknowns of one scored crease: its shift, and for a double score the change of its
/// half-spacing (line 0 at `+h`, line 1 at `-h`).
#[derive(Debug, Clone, Copy)]
struct Unknowns {
    shift: usize,
    spread: Option<usize>,
}

impl Unknowns {
    /// Each line's offset change as (column, coefficient) pairs.
    fn line(&self, j: usize) -> Vec<(usize, f64)> {
        match (self.spread, j) {
            (None, _) => vec![(self.shift, 1.0)],
            (Some(e), 0) => vec![(self.shift, 1.0), (e, 1.0)],
            (Some(e), _) => vec![(self.shift, 1.0), (e, -1.0)],
        }
    }
}

impl Thickness {
    /// Solve the shifts of `segments`' scores for `material`.
    pub fn new(segments: &[Segment], material: &Material) -> Thickness {
        let sheet = Sheet::new(segments);
        let plotted: Vec<CreaseHinges> = segments
            .iter()
            .map(|s| plotted_hinges(s, material))
            .collect();
        let t = material.thickness_mm;
        let mut unknowns: Vec<Option<Unknowns>> = vec![None; segments.len()];
        let mut count = 0;
        let mut constraints = Vec::new();
        for ring in &sheet.rings {
            for &i in &ring.creases {
                if unknowns[i].is_some() || plotted[i].lines.is_empty() {
                    continue;
                }
                let u = Unknowns {
                    shift: count,
                    spread: (plotted[i].lines.len() == 2).then_some(count + 1),
                };
                count += 1 + usize::from(u.spread.is_some());
                for j in 0..plotted[i].lines.len() {
                    constraints.push(solve::Constraint {
                        a: u.line(j),
                        lo: -MAX_SHIFT_MM,
                        hi: MAX_SHIFT_MM,
                    });
                }
                if let Some(e) = u.spread {
                    constraints.push(solve::Constraint {
                        a: vec![(e, 1.0)],
                        lo: 0.5 * DOUBLE_SCORE_MIN_MM - plotted[i].lines[0].0,
                        hi: f64::INFINITY,
                    });
                }
                unknowns[i] = Some(u);
            }
        }
        constraints.extend(face_rows(&sheet, &plotted, &unknowns));
        let mut entries = Vec::new();
        let mut r0 = Vec::new();
        let mut before = Vec::new();
        for (r, ring) in sheet.rings.iter().enumerate() {
            let (misfit, gradient) = closure::around(&sheet, ring, &plotted, t);
            before.push(misfit);
            r0.extend(misfit.gap.to_array());
            for (k, &i) in ring.creases.iter().enumerate() {
                let Some(u) = unknowns[i] else { continue };
                for (j, g) in gradient[k].iter().enumerate() {
                    for (column, c) in u.line(j) {
                        for (axis, v) in g.to_array().into_iter().enumerate() {
                            if v != 0.0 {
                                entries.push((3 * r + axis, column, c * v));
                            }
                        }
                    }
                }
            }
        }
        let solution = solve::Problem {
            entries,
            r0,
            damping: DAMPING,
            unknowns: count,
            constraints,
        }
        .solve();
        let mut placed = plotted.clone();
        for (i, h) in placed.iter_mut().enumerate() {
            let Some(u) = unknowns[i] else { continue };
            for (j, line) in h.lines.iter_mut().enumerate() {
                line.0 += u
                    .line(j)
                    .iter()
                    .map(|&(c, v)| v * solution.x[c])
                    .sum::<f64>();
            }
        }
        let vertices = sheet
            .rings
            .iter()
            .zip(before)
            .map(|(ring, before)| VertexClosure {
                at: sheet.points[ring.vertex],
                before,
                after: closure::around(&sheet, ring, &placed, t).0,
            })
            .collect();
        let face_share = (
            smallest_face_share(&sheet, &plotted),
            smallest_face_share(&sheet, &placed),
        );
        Thickness {
            sheet,
            plotted,
            placed,
            vertices,
            face_share,
            optimal: solution.optimal,
            work: solution.work,
            thickness: t,
        }
    }

    /// Every interior vertex's closure, in the sheet's vertex order.
    pub fn vertices(&self) -> &[VertexClosure] {
        &self.vertices
    }

    /// How far the stage moves each of segment `i`'s score lines along its unit normal
    /// (`perp` of `a -> b`), mm, in the order of its hinge lines.
    pub fn shifts(&self, i: usize) -> Vec<f64> {
        self.plotted[i]
            .lines
            .iter()
            .zip(&self.placed[i].lines)
            .map(|(a, b)| b.0 - a.0)
            .collect()
    }

    /// The sheet's thickness, mm.
    pub fn thickness(&self) -> f64 {
        self.thickness
    }

    /// The front and back (or any jobs of one sheet) with every score moved by its crease's
    /// shift; where two scores of one job now cross (near a vertex, where two lines moved
    /// towards each other) each ends [`CROSSING_GAP_MM`] short of the crossing, and score ends
    /// the stop-short had spread [`MIN_END_GAP_MM`] apart (on either side) stay that far apart;
    /// a score with nothing left is dropped.
    pub fn apply(&self, mut jobs: Vec<Job>) -> Vec<Job> {
        let before = score_ends(&jobs);
        for job in &mut jobs {
            for layer in &mut job.layers {
                for path in &mut layer.paths {
                    if let Some(fold) = path.fold {
                        let d = self.moved(fold.crease, path);
                        if d != 0.0 {
                            let (a, b) = path.ends();
                            let n = (b - a).perp().normalize() * d;
                            *path = Path::score(a + n, b + n, fold);
                        }
                    }
                }
            }
        }
        let ends = &self.sheet.ends;
        let neighbours = |i: usize, j: usize| match (ends.get(i), ends.get(j)) {
            (Some(a), Some(b)) => i != j && (a.contains(&b[0]) || a.contains(&b[1])),
            _ => false,
        };
        untangle(&mut jobs, &before, neighbours);
        jobs
    }

    /// The vertices where the sheet bends ([`BEND_ABOVE_MM`]), most first.
    pub fn bends(&self) -> Vec<&VertexClosure> {
        let mut v: Vec<&VertexClosure> = self
            .vertices
            .iter()
            .filter(|v| v.after.mm() > BEND_ABOVE_MM)
            .collect();
        v.sort_by(|a, b| b.after.mm().total_cmp(&a.after.mm()));
        v
    }

    /// `cut` with a relief hole at every bending vertex when the profile asks for them: a
    /// closed polygon of [`RELIEF_SIDES`] sides, its diameter twice the misfit (clamped to
    /// [`RELIEF_MIN_DIAMETER_MM`], [`RELIEF_MAX_DIAMETER_MM`]), in the job's cut layer.
    pub fn relieve(&self, mut cut: Job, material: &Material) -> Job {
        if !material.relief_holes {
            return cut;
        }
        let Some(layer) = cut.layers.iter_mut().find(|l| l.role == Role::Cut) else {
            return cut;
        };
        let mut holes: Vec<&VertexClosure> = self.bends();
        holes.sort_by(|a, b| a.at.x.total_cmp(&b.at.x).then(a.at.y.total_cmp(&b.at.y)));
        for v in holes {
            let r = 0.5 * relief_diameter(v.after.mm());
            layer.paths.push(Path::closed(
                (0..RELIEF_SIDES)
                    .map(|k| {
                        v.at + DVec2::from_angle(
                            std::f64::consts::TAU * k as f64 / RELIEF_SIDES as f64,
                        ) * r
                    })
                    .collect(),
            ));
        }
        cut
    }

    /// How far the stage moves `path`, a score of segment `i` (the line of its plotted offset
    /// from the crease), along the path's own normal.
    fn moved(&self, i: usize, path: &Path) -> f64 {
        let (Some(plotted), Some(placed)) = (self.plotted.get(i), self.placed.get(i)) else {
            return 0.0;
        };
        let [a, b] = self.sheet.ends[i];
        let (pa, pb) = (self.sheet.points[a], self.sheet.points[b]);
        let normal = (pb - pa).perp().normalize();
        let (s, e) = path.ends();
        let offset = normal.dot(0.5 * (s + e) - pa);
        let nearest = plotted
            .lines
            .iter()
            .enumerate()
            .min_by(|x, y| (x.1.0 - offset).abs().total_cmp(&(y.1.0 - offset).abs()));
        let Some((j, line)) = nearest else {
            return 0.0;
        };
        let along_crease = normal.dot((e - s).perp().normalize());
        (placed.lines[j].0 - line.0) * along_crease.signum()
    }

    /// The sheet the solve saw.
    pub fn sheet(&self) -> &Sheet {
        &self.sheet
    }

    /// Each segment's hinges on its crease line.
    pub fn plotted(&self) -> &[CreaseHinges] {
        &self.plotted
    }

    /// Each segment's hinges where the stage puts them.
    pub fn placed(&self) -> &[CreaseHinges] {
        &self.placed
    }

    /// The smallest share of its area any face keeps between its score lines: as the crease
    /// lines give them, and as placed.
    pub fn face_share(&self) -> (f64, f64) {
        self.face_share
    }

    /// Whether the solve reached its optimum (else the shifts are its last feasible point).
    pub fn optimal(&self) -> bool {
        self.optimal
    }

    /// The solve's work, multiply-adds (it stops at [`solve::WORK_BUDGET`]).
    pub fn work(&self) -> u64 {
        self.work
    }
}

/// Rounds of pulling back score ends that came too close.
const END_GAP_ROUNDS: usize = 200;
/// A score that would cross another of its side ends this far before the crossing, mm.
pub const CROSSING_GAP_MM: f64 = 0.5;

/// A straight score of one of the jobs: (job, layer, index, start, end, crease).
type ScoreAt = (usize, usize, usize, DVec2, DVec2, usize);

/// Every straight score of `jobs`.
fn score_ends(jobs: &[Job]) -> Vec<ScoreAt> {
    let mut out = Vec::new();
    for (j, job) in jobs.iter().enumerate() {
        for (l, layer) in job.layers.iter().enumerate() {
            for (k, p) in layer.paths.iter().enumerate() {
                if let (Some(f), 2, false) = (p.fold, p.points.len(), p.closed) {
                    out.push((j, l, k, p.points[0], p.points[1], f.crease));
                }
            }
        }
    }
    out
}

/// Where segments `ab` and `cd` cross inside both: the parameters along each.
fn crossing(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Option<(f64, f64)> {
    let (r, q) = (b - a, d - c);
    let denom = r.perp_dot(q);
    if denom.abs() < 1e-12 * r.length() * q.length() {
        return None;
    }
    let s = (c - a).perp_dot(q) / denom;
    let u = (c - a).perp_dot(r) / denom;
    let inside = |t: f64| t > 1e-9 && t < 1.0 - 1e-9;
    (inside(s) && inside(u)).then_some((s, u))
}

/// The scores of `jobs` (`before` as they were before the shifts) cut back where two of one
/// job of creases that share a vertex cross (the shifts, or a double score's offset, took
/// them across each other near it), and where the shifts brought ends closer than
/// [`MIN_END_GAP_MM`] that were at least that far apart (see [`Thickness::apply`]).
fn untangle(jobs: &mut [Job], before: &[ScoreAt], neighbours: impl Fn(usize, usize) -> bool) {
    let scores = score_ends(jobs);
    if scores.len() != before.len() {
        return;
    }
    let mut keep: Vec<(f64, f64)> = vec![(0.0, 1.0); scores.len()];
    for i in 0..scores.len() {
        for j in i + 1..scores.len() {
            let (ji, _, _, a, b, ci) = scores[i];
            let (jj, _, _, c, d, cj) = scores[j];
            if ji != jj || !neighbours(ci, cj) {
                continue;
            }
            let Some((s, u)) = crossing(a, b, c, d) else {
                continue;
            };
            for (k, t) in [(i, s), (j, u)] {
                let g = CROSSING_GAP_MM / (scores[k].4 - scores[k].3).length();
                if t < 0.5 {
                    keep[k].0 = keep[k].0.max(t + g);
                } else {
                    keep[k].1 = keep[k].1.min(t - g);
                }
            }
        }
    }
    let end_before = |i: usize, e: usize| if e == 0 { before[i].3 } else { before[i].4 };
    let end_at = |keep: &[(f64, f64)], i: usize, e: usize| {
        let (_, _, _, a, b, _) = scores[i];
        a + (b - a) * if e == 0 { keep[i].0 } else { keep[i].1 }
    };
    let mut watched = Vec::new();
    for i in 0..scores.len() {
        for j in i + 1..scores.len() {
            for (ei, ej) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                let was = end_before(i, ei).distance(end_before(j, ej));
                if (MIN_END_GAP_MM - 1e-9..MIN_END_GAP_MM + 2.0 * MAX_SHIFT_MM).contains(&was) {
                    watched.push((i, ei, j, ej));
                }
            }
        }
    }
    for _ in 0..END_GAP_ROUNDS {
        let mut moved = false;
        for &(i, ei, j, ej) in &watched {
            let gap = end_at(&keep, i, ei).distance(end_at(&keep, j, ej));
            if gap >= MIN_END_GAP_MM - 1e-9 {
                continue;
            }
            moved = true;
            let pull = (MIN_END_GAP_MM - gap) + 1e-4;
            for (k, e) in [(i, ei), (j, ej)] {
                let len = (scores[k].4 - scores[k].3).length();
                if e == 0 {
                    keep[k].0 += pull / len;
                } else {
                    keep[k].1 -= pull / len;
                }
            }
        }
        if !moved {
            break;
        }
    }
    let mut dropped: Vec<(usize, usize, usize)> = Vec::new();
    for (&(j, l, k, a, b, _), &(lo, hi)) in scores.iter().zip(&keep) {
        if lo == 0.0 && hi == 1.0 {
            continue;
        }
        if hi <= lo {
            dropped.push((j, l, k));
            continue;
        }
        jobs[j].layers[l].paths[k].points = vec![a + (b - a) * lo, a + (b - a) * hi];
    }
    for (j, l, k) in dropped.into_iter().rev() {
        jobs[j].layers[l].paths.remove(k);
    }
}

/// The diameter of the relief hole for a misfit of `misfit` mm.
pub fn relief_diameter(misfit: f64) -> f64 {
    (2.0 * misfit).clamp(RELIEF_MIN_DIAMETER_MM, RELIEF_MAX_DIAMETER_MM)
}

/// How far into face `f` the nearest hinge line of each of its sides lies (mm, > 0 inside),
/// each with the side's length and the segment: a triangle whose sides move in by `d_k`
/// stays similar, scaled by `1 - sum(l_k d_k) / 2A`.
fn inward(sheet: &Sheet, face: &Face, hinges: &[CreaseHinges]) -> [(usize, f64, f64, f64); 3] {
    std::array::from_fn(|k| {
        let e = face.edges[k];
        let (p, q) = (sheet.points[face.v[k]], sheet.points[face.v[(k + 1) % 3]]);
        let into = (q - p).perp().normalize();
        let [a, b] = sheet.ends[e];
        let sign = (sheet.points[b] - sheet.points[a])
            .perp()
            .normalize()
            .dot(into)
            .signum();
        let depth = hinges[e]
            .lines
            .iter()
            .map(|l| l.0 * sign)
            .fold(f64::NEG_INFINITY, f64::max);
        (
            e,
            (q - p).length(),
            sign,
            if depth.is_finite() { depth } else { 0.0 },
        )
    })
}

fn area(sheet: &Sheet, face: &Face) -> f64 {
    let [a, b, c] = face.v.map(|v| sheet.points[v]);
    0.5 * (b - a).perp_dot(c - a)
}

/// The smallest share of its area a face keeps between its hinge lines.
fn smallest_face_share(sheet: &Sheet, hinges: &[CreaseHinges]) -> f64 {
    sheet
        .faces
        .iter()
        .map(|f| {
            let sum: f64 = inward(sheet, f, hinges).iter().map(|s| s.1 * s.3).sum();
            let k = (1.0 - sum / (2.0 * area(sheet, f))).max(0.0);
            k * k
        })
        .fold(1.0, f64::min)
}

/// One row per face with a scored side: its sides' inward moves keep [`MIN_AREA_SHARE`] of it
/// (`sum(l_k d_k) <= 2A (1 - sqrt(share))`, linear in the unknowns while no two lines of a
/// double score cross).
fn face_rows(
    sheet: &Sheet,
    plotted: &[CreaseHinges],
    unknowns: &[Option<Unknowns>],
) -> Vec<solve::Constraint> {
    let room = 1.0 - MIN_AREA_SHARE.sqrt();
    let mut rows = Vec::new();
    for face in &sheet.faces {
        let sides = inward(sheet, face, plotted);
        let mut a: Vec<(usize, f64)> = Vec::new();
        for &(e, length, sign, _) in &sides {
            let Some(u) = unknowns[e] else { continue };
            // The line on the face's side: line 0 (+h) where the normal points in.
            let j = usize::from(sign < 0.0 && u.spread.is_some());
            for (c, v) in u.line(j) {
                a.push((c, length * sign * v));
            }
        }
        if a.is_empty() {
            continue;
        }
        let used: f64 = sides.iter().map(|s| s.1 * s.3).sum();
        rows.push(solve::Constraint {
            a,
            lo: f64::NEG_INFINITY,
            hi: 2.0 * area(sheet, face) * room - used,
        });
    }
    rows
}
