//! Strokes as the ordering stage sees them: two ends, a direction and the pen-up travel of a
//! sequence. End ids number the ends of a layer's strokes: `2k` is the start of stroke `k` as
//! drawn, `2k + 1` its end.

use crate::job::Path;
use glam::DVec2;

/// A stroke's two ends in its current orientation: the pen goes down at `a` and up at `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ends {
    /// Where the pen goes down.
    pub a: DVec2,
    /// Where it comes up.
    pub b: DVec2,
}

impl Ends {
    /// The ends the other way round.
    pub fn flipped(self) -> Ends {
        Ends {
            a: self.b,
            b: self.a,
        }
    }
}

/// One place in an order: which stroke, and whether it is drawn from its end to its start.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OrientedStroke {
    /// The stroke's index.
    pub stroke: usize,
    /// Drawn from its end to its start.
    pub reversed: bool,
}

impl OrientedStroke {
    /// Stroke `stroke` as drawn.
    pub fn forward(stroke: usize) -> OrientedStroke {
        OrientedStroke {
            stroke,
            reversed: false,
        }
    }

    /// The stroke whose end `end` (an end id) the pen comes down at.
    pub fn entered_at(end: usize) -> OrientedStroke {
        OrientedStroke {
            stroke: end / 2,
            reversed: end % 2 == 1,
        }
    }

    /// The same stroke the other way round.
    pub fn turned(self) -> OrientedStroke {
        OrientedStroke {
            reversed: !self.reversed,
            ..self
        }
    }

    /// The end id the pen leaves the stroke at.
    pub fn exit(self) -> usize {
        2 * self.stroke + usize::from(!self.reversed)
    }

    /// Its ends in this orientation.
    pub fn ends(self, ends: &[Ends]) -> Ends {
        let e = ends[self.stroke];
        if self.reversed { e.flipped() } else { e }
    }
}

/// Reverse a run of an order, each stroke turned too (the pen drives the run backwards).
pub fn reverse_run(run: &mut [OrientedStroke]) {
    run.reverse();
    for s in run {
        *s = s.turned();
    }
}

/// The ends of every path.
pub fn ends_of(paths: &[Path]) -> Vec<Ends> {
    paths
        .iter()
        .map(|p| {
            let (a, b) = p.ends();
            Ends { a, b }
        })
        .collect()
}

/// The ends of an oriented sequence.
pub fn oriented(seq: &[OrientedStroke], ends: &[Ends]) -> Vec<Ends> {
    seq.iter().map(|s| s.ends(ends)).collect()
}

/// Pen-up travel of an order: origin leg, links, and the park leg when there is one (the last
/// device layer parks; an earlier layer's end is free).
pub fn travel(seq: &[Ends], origin: DVec2, park: Option<DVec2>) -> f64 {
    if seq.is_empty() {
        return park.map_or(0.0, |p| origin.distance(p));
    }
    let mut t = origin.distance(seq[0].a) + park.map_or(0.0, |p| seq[seq.len() - 1].b.distance(p));
    for w in seq.windows(2) {
        t += w[0].b.distance(w[1].a);
    }
    t
}
