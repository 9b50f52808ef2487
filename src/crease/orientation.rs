//! The sides of the sheet (which one is the outside: `geometry::orientation`, S8).

use serde::Serialize;

/// A side of the sheet. The front is the CP seen from `+z`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The CP as drawn (seen from `+z`).
    Front,
    /// The reverse of the sheet.
    Back,
}

impl Side {
    /// `sigma_out` of S8-S11 for the outside on this side: +1 front, -1 back.
    pub fn sign(self) -> f64 {
        match self {
            Side::Front => 1.0,
            Side::Back => -1.0,
        }
    }

    /// The name the report prints.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Front => "front",
            Side::Back => "back",
        }
    }
}
