//! Strength: how well a folded part carries the default load (`tuckplot load` with no options:
//! the paper's 13 kg on sliding feet, faces in contact), and how two parts compare under it
//! (`fit --rank strength`).

use crate::crease::CreasePattern;
use crate::mechanics::SheetStiffness;
use crate::mechanics::load::{self, DEFAULT_KG, Feet, LoadError, STANDARD_GRAVITY};
use crate::mechanics::part::PanelBending;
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
    /// The analysis of `pattern` under the default load.
    pub fn of(pattern: &CreasePattern, sheet: &SheetStiffness) -> Result<Strength, LoadError> {
        let case = load::case(pattern, sheet, PANEL, LOAD_N, CONTACT)?;
        let analysis = load::analyse(&case, FEET)?;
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
}
