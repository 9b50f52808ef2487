//! The order the creases of a fold path fold in: the fraction of its fold angle each hinge
//! rests at as the path goes on.

use super::structure::Hinge;

/// The order the creases fold in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FoldOrder {
    /// Every crease at the same fraction of its fold angle.
    Together,
    /// The surface first: a fin's creases are at the square of the surface's fraction (a
    /// quarter of their angle at half way), so the fins fold in last.
    FinsLast,
}

impl FoldOrder {
    /// The orders the path tries, the plainest first.
    pub const ALL: [FoldOrder; 2] = [FoldOrder::Together, FoldOrder::FinsLast];

    /// The fraction of its fold angle a hinge rests at when the path is `percent` done.
    pub fn fraction(self, hinge: &Hinge, percent: f64) -> f64 {
        let f = (percent / 100.0).clamp(0.0, 1.0);
        match self {
            FoldOrder::FinsLast if hinge.fin => f * f,
            _ => f,
        }
    }

    /// What the guide and the report call it.
    pub fn as_str(self) -> &'static str {
        match self {
            FoldOrder::Together => "together",
            FoldOrder::FinsLast => "fins last",
        }
    }
}
