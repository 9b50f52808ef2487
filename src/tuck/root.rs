//! Which of the two points a trilateration gives for a t-point (S8): a root, `+1` or `-1` in
//! design files and reports.

use serde::{Serialize, Serializer};

/// The root of a t-point's trilateration: `Plus` the point further along the line's normal
/// (or higher, where the two tie), `Minus` the other.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Root {
    /// `+1`: the default.
    Plus,
    /// `-1`.
    Minus,
}

impl Root {
    /// The root a file writes as `value`, if it is `1` or `-1`.
    pub fn of(value: i64) -> Option<Root> {
        match value {
            1 => Some(Root::Plus),
            -1 => Some(Root::Minus),
            _ => None,
        }
    }

    /// `1` or `-1`.
    pub fn value(self) -> i8 {
        match self {
            Root::Plus => 1,
            Root::Minus => -1,
        }
    }

    /// The other root.
    pub fn flipped(self) -> Root {
        match self {
            Root::Plus => Root::Minus,
            Root::Minus => Root::Plus,
        }
    }

    /// A list as files write it: `[1, -1]`.
    pub fn list(roots: &[Root]) -> String {
        let values: Vec<String> = roots.iter().map(|r| r.value().to_string()).collect();
        format!("[{}]", values.join(", "))
    }
}

impl Serialize for Root {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_i8(self.value())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_root_is_written_as_plus_or_minus_one() {
        assert_eq!(Root::of(1), Some(Root::Plus));
        assert_eq!(Root::of(-1), Some(Root::Minus));
        assert_eq!(Root::of(0), None);
        assert_eq!(Root::list(&[Root::Plus, Root::Minus]), "[1, -1]");
        assert_eq!(serde_json::to_string(&[Root::Minus]).unwrap(), "[-1]");
        assert_eq!(Root::Plus.flipped(), Root::Minus);
        // More `+1` first: the search's tie-break.
        assert!(vec![Root::Plus, Root::Minus] < vec![Root::Minus, Root::Plus]);
    }
}
