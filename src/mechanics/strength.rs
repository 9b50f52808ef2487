//! Strength: how well a folded part carries the default load (`tuckplot load` with no options:
//! the paper's 13 kg on sliding feet, faces in contact), and the strongest of several choices
//! (a tuck's, `prefer = "strong"`; a fit's candidates, `fit --rank strength`).
//!
//! Each choice is followed to the load or to its highest point (no refinement of the limit,
//! nothing past it); the strongest, and the first-ranked for comparison, are then analysed
//! fully. The linear deflection only sets mirror images aside; it is no screen, since it does
//! not rank parts by their collapse loads (`docs/mechanics.md`).

use super::SheetStiffness;
use super::load::{self, DEFAULT_KG, Feet, LoadError, Precision, STANDARD_GRAVITY};
use super::part::PanelBending;
use crate::crease::CreasePattern;
use crate::parallel::parallel_map;
use crate::tuck::{FinClass, Root};
use serde::Serialize;
use std::cmp::Ordering;

/// The default load, N: the paper's 13 kg child.
pub const LOAD_N: f64 = DEFAULT_KG * STANDARD_GRAVITY;
/// The default floor.
pub const FEET: Feet = Feet::Sliding;
/// The default panel hinges.
pub const PANEL: PanelBending = PanelBending::Filipov2017;
/// Faces in contact push on each other by default.
pub const CONTACT: bool = true;
/// Choices whose linear deflection is taken (to set mirror images aside) at most, spread evenly
/// over their ranking: the S12 grid's m = 2 regions have up to 144 choices.
pub const SCREENED: usize = 64;
/// Choices weighed at most, spread evenly over the distinct ones.
pub const WEIGHED: usize = 24;

/// How a folded part carries the default load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Strength {
    /// The load, N.
    pub load_n: f64,
    /// Mean downward displacement of the loaded vertices, linear response, mm.
    pub linear_deflection_mm: f64,
    /// The same at the load on the followed path; `None` when it collapses first.
    pub deflection_mm: Option<f64>,
    /// The load at the limit point when it comes below the load, N.
    pub collapse_load_n: Option<f64>,
}

impl Strength {
    /// The full analysis of `pattern` under the default load.
    pub fn of(pattern: &CreasePattern, sheet: &SheetStiffness) -> Result<Strength, LoadError> {
        Strength::at(pattern, sheet, Precision::Full)
    }

    /// The analysis of `pattern` under the default load, followed as closely as `precision`.
    pub fn at(
        pattern: &CreasePattern,
        sheet: &SheetStiffness,
        precision: Precision,
    ) -> Result<Strength, LoadError> {
        let case = load::case(pattern, sheet, PANEL, LOAD_N, CONTACT)?;
        let analysis = load::analyse_to(&case, FEET, precision)?;
        Ok(Strength {
            load_n: LOAD_N,
            linear_deflection_mm: analysis.linear_deflection_mm,
            deflection_mm: analysis.deflection_mm,
            collapse_load_n: analysis.collapse_load_n,
        })
    }

    /// Whether the part carries the load.
    pub fn holds(&self) -> bool {
        self.deflection_mm.is_some()
    }

    /// Stronger first: a part that holds before one that collapses (the smaller deflection at
    /// the load first), then the higher collapse load, then a path that reached neither.
    pub fn stronger(&self, other: &Strength) -> Ordering {
        let rank = |s: &Strength| match (s.deflection_mm, s.collapse_load_n) {
            (Some(d), _) => (0, d),
            (None, Some(n)) => (1, -n),
            (None, None) => (2, s.linear_deflection_mm),
        };
        let (a, b) = (rank(self), rank(other));
        a.0.cmp(&b.0).then(a.1.total_cmp(&b.1))
    }

    /// The figure the comparison rests on, in words: `holds 127.5 N at 0.65 mm` or
    /// `collapses at 60.8 N`.
    pub fn describe(&self) -> String {
        match (self.deflection_mm, self.collapse_load_n) {
            (Some(d), _) => format!("holds {:.1} N at {d:.2} mm", self.load_n),
            (None, Some(n)) => format!("collapses at {n:.1} N"),
            (None, None) => format!(
                "reaches neither the load nor a collapse ({:.2} mm linear)",
                self.linear_deflection_mm
            ),
        }
    }

    /// How much stronger than `other`, in words: the ratio of collapse loads, or of stiffness
    /// at the load (deflections), or which one holds.
    pub fn versus(&self, other: &Strength) -> String {
        match (
            self.deflection_mm,
            other.deflection_mm,
            self.collapse_load_n,
            other.collapse_load_n,
        ) {
            (Some(a), Some(b), _, _) => format!("{:.2} times as stiff at the load", b / a),
            (Some(_), None, _, _) => "holds where the other collapses".into(),
            (None, None, Some(a), Some(b)) => format!("{:.2} times the collapse load", a / b),
            (None, Some(_), _, _) => "collapses where the other holds".into(),
            _ => "not comparable (a path reached neither the load nor a collapse)".into(),
        }
    }
}

/// One choice weighed.
#[derive(Debug, Clone, PartialEq)]
pub struct Weighed {
    /// Its index among the choices (0: the first-ranked, the default).
    pub index: usize,
    /// Its path followed to the load or its highest point, or why it could not be.
    pub coarse: Result<Strength, String>,
    /// The full analysis (the chosen and the first-ranked only).
    pub full: Option<Result<Strength, String>>,
}

/// The outcome of weighing choices.
#[derive(Debug, Clone, PartialEq)]
pub struct Strongest {
    /// The choices weighed, in ranking order (the first is the default).
    pub weighed: Vec<Weighed>,
    /// Index into `weighed` of the strongest (the default when none could be analysed).
    pub chosen: usize,
    /// Screened choices left when mirror images are set aside.
    pub distinct: usize,
}

impl Strongest {
    /// The chosen choice's index among the choices.
    pub fn index(&self) -> usize {
        self.weighed[self.chosen].index
    }

    /// The full analysis of `weighed[k]`, when it was made and succeeded.
    pub fn strength(&self, k: usize) -> Option<Strength> {
        self.weighed[k].full.clone().and_then(Result::ok)
    }

    /// Why no choice could be analysed, if none could.
    pub fn failure(&self) -> Option<String> {
        if self.weighed.iter().any(|w| w.coarse.is_ok()) {
            return None;
        }
        self.weighed.iter().find_map(|w| w.coarse.clone().err())
    }
}

/// Up to `count` indices of `0..len` spread evenly, the first always among them.
fn spread(len: usize, count: usize) -> Vec<usize> {
    if len <= count {
        return (0..len).collect();
    }
    let mut picked: Vec<usize> = (0..count).map(|k| k * len / count).collect();
    picked.dedup();
    picked
}

/// A choice of t-points and roots and how the part carries the default load with it.
#[derive(Debug, Clone, PartialEq)]
pub struct TuckStrength {
    /// The t-points' parameters (empty for `extend`).
    pub s: Vec<f64>,
    /// The roots.
    pub roots: Vec<Root>,
    /// The fin's class.
    pub class: FinClass,
    /// The full analysis, when it could be made.
    pub strength: Option<Strength>,
}

/// A tuck chosen for strength (`prefer = "strong"`).
#[derive(Debug, Clone, PartialEq)]
pub struct StrongTuck {
    /// Region id.
    pub region: String,
    /// Distinct penetration-free fins among those screened (a mirror image of another counts
    /// once).
    pub choices: usize,
    /// Distinct choices weighed (followed to the load or their highest point).
    pub weighed: usize,
    /// The search's first choice (what `prefer` unset would give).
    pub default: TuckStrength,
    /// The strongest, now the fin.
    pub chosen: TuckStrength,
}

impl StrongTuck {
    /// The choice and how it compares with the default, in words.
    pub fn summary(&self) -> String {
        let say = |c: &TuckStrength| {
            c.strength
                .map_or("could not be analysed".into(), |s| s.describe())
        };
        let choice = |c: &TuckStrength| format!("s = {:?}, roots = {}", c.s, Root::list(&c.roots));
        if self.chosen == self.default {
            return format!(
                "the search's first choice ({}) is the strongest of {} weighed (of {} distinct): it {}",
                choice(&self.chosen),
                self.weighed,
                self.choices,
                say(&self.chosen)
            );
        }
        let than = match (self.chosen.strength, self.default.strength) {
            (Some(a), Some(b)) => a.versus(&b),
            _ => "the first could not be analysed".into(),
        };
        format!(
            "{} {}; the search's first choice ({}) {}: {than} ({} weighed of {} distinct)",
            choice(&self.chosen),
            say(&self.chosen),
            choice(&self.default),
            say(&self.default),
            self.weighed,
            self.choices
        )
    }
}

/// Two choices whose linear deflections agree this closely (relative) are taken to be mirror
/// images of each other (the same part, turned over its symmetry plane): one is weighed.
const MIRROR_REL: f64 = 1e-9;

/// Weigh `choices` (ranked best first; `pattern_of` builds each one's folded part, or says why
/// it cannot): up to [`SCREENED`] of them, mirror images set aside by their linear deflection, up
/// to [`WEIGHED`] of the rest
/// followed coarsely, the strongest (ties: the earlier ranked) and the first analysed fully; the
/// stronger of those two by the full analysis is chosen. `None` without choices.
pub fn strongest<C: Sync>(
    choices: &[C],
    pattern_of: &(dyn Fn(&C) -> Result<CreasePattern, String> + Sync),
    sheet: &SheetStiffness,
) -> Option<Strongest> {
    if choices.is_empty() {
        return None;
    }
    // The linear deflection of up to SCREENED choices, to set mirror images aside.
    let mut linear: Vec<Option<Result<f64, String>>> = vec![None; choices.len()];
    let screened = spread(choices.len(), SCREENED);
    let found = parallel_map(screened.clone(), |k| {
        let pattern = pattern_of(&choices[k])?;
        let case =
            load::case(&pattern, sheet, PANEL, LOAD_N, CONTACT).map_err(|e| e.to_string())?;
        load::linear_deflection(&case, FEET).map_err(|e| e.to_string())
    });
    for (&k, d) in screened.iter().zip(found) {
        linear[k] = Some(d);
    }
    let mut distinct: Vec<usize> = Vec::new();
    for &k in &screened {
        let mirrored = |j: &usize| match (&linear[*j], &linear[k]) {
            (Some(Ok(a)), Some(Ok(b))) => (a - b).abs() <= MIRROR_REL * a.abs().max(b.abs()),
            _ => false,
        };
        if k == 0 || !distinct.iter().any(mirrored) {
            distinct.push(k);
        }
    }
    let analysed = |index: usize, precision| {
        pattern_of(&choices[index])
            .and_then(|p| Strength::at(&p, sheet, precision).map_err(|e| e.to_string()))
    };
    let picked: Vec<usize> = spread(distinct.len(), WEIGHED)
        .into_iter()
        .map(|k| distinct[k])
        .collect();
    let mut weighed: Vec<Weighed> = parallel_map(picked, |index| Weighed {
        index,
        coarse: match &linear[index] {
            Some(Err(why)) => Err(why.clone()),
            _ => analysed(index, Precision::Coarse),
        },
        full: None,
    });
    let best = (0..weighed.len())
        .filter_map(|k| weighed[k].coarse.as_ref().ok().map(|s| (k, *s)))
        .min_by(|(a, sa), (b, sb)| sa.stronger(sb).then(a.cmp(b)))
        .map_or(0, |(k, _)| k);
    let mut finals = vec![0];
    if best != 0 {
        finals.push(best);
    }
    let fulls = parallel_map(finals.clone(), |k| {
        analysed(weighed[k].index, Precision::Full)
    });
    for (&k, full) in finals.iter().zip(fulls) {
        weighed[k].full = Some(full);
    }
    let chosen = match (weighed[0].full.clone(), weighed[best].full.clone()) {
        (Some(Ok(first)), Some(Ok(other))) if first.stronger(&other).is_le() => 0,
        (_, Some(Ok(_))) => best,
        _ => 0,
    };
    Some(Strongest {
        weighed,
        chosen,
        distinct: distinct.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strength(deflection: Option<f64>, collapse: Option<f64>) -> Strength {
        Strength {
            load_n: 100.0,
            linear_deflection_mm: 1.0,
            deflection_mm: deflection,
            collapse_load_n: collapse,
        }
    }

    #[test]
    fn holding_beats_collapsing_and_the_stiffer_or_later_collapse_wins() {
        let holds_stiff = strength(Some(0.5), None);
        let holds_soft = strength(Some(2.0), None);
        let collapses_late = strength(None, Some(80.0));
        let collapses_early = strength(None, Some(20.0));
        let lost = strength(None, None);
        let mut all = [
            lost,
            collapses_early,
            holds_soft,
            collapses_late,
            holds_stiff,
        ];
        all.sort_by(Strength::stronger);
        assert_eq!(
            all,
            [
                holds_stiff,
                holds_soft,
                collapses_late,
                collapses_early,
                lost
            ]
        );
        assert_eq!(
            holds_stiff.versus(&holds_soft),
            "4.00 times as stiff at the load"
        );
        assert_eq!(
            collapses_late.versus(&collapses_early),
            "4.00 times the collapse load"
        );
        assert_eq!(
            holds_soft.versus(&collapses_late),
            "holds where the other collapses"
        );
        assert_eq!(collapses_late.describe(), "collapses at 80.0 N");
        assert_eq!(holds_stiff.describe(), "holds 100.0 N at 0.50 mm");
    }

    #[test]
    fn the_screen_spreads_over_the_ranking_and_keeps_the_first() {
        assert_eq!(spread(3, 24), vec![0, 1, 2]);
        let picked = spread(100, 24);
        assert_eq!(picked.len(), 24);
        assert_eq!(picked[0], 0);
        assert!(picked.windows(2).all(|w| w[0] < w[1]));
        assert!(*picked.last().unwrap() >= 90);
    }
}
