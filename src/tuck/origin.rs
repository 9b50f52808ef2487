//! Where a face of the folded form comes from.

use serde::Serialize;

/// Where a face comes from: a copy of a strip triangle or of a fin face. The crease pattern's
/// mesh holds every copy; the penetration test (S11) probes one layer of each fin
/// (`mirrored: false`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FaceOrigin {
    /// Copy `(copy, mirrored)` of strip triangle `T_triangle`.
    Surface {
        /// `i` of `T_i`.
        triangle: usize,
        /// `k` of the rotation `Rot(2 k theta)`.
        copy: usize,
        /// Whether the copy is mirrored (`M_B` before the rotation).
        mirrored: bool,
    },
    /// Face `face` of fin `fin`, rotation `copy`; `mirrored` is the half across the
    /// symmetry line (same 3D points, reversed order).
    Fin {
        /// Index of the fin in the model.
        fin: usize,
        /// Face index within the fin's half.
        face: usize,
        /// Rotation index.
        copy: usize,
        /// The mirrored half.
        mirrored: bool,
    },
}

impl FaceOrigin {
    /// Whether it belongs to wedge 0 (rotation `k = 0`), the probes of S11.
    pub fn in_wedge0(&self) -> bool {
        matches!(
            self,
            FaceOrigin::Surface { copy: 0, .. } | FaceOrigin::Fin { copy: 0, .. }
        )
    }

    /// The fin whose tip crease lies between faces of these origins: the two mirrored halves
    /// of one copy of one fin meet only there, on the symmetry line.
    pub fn tip_between(a: FaceOrigin, b: FaceOrigin) -> Option<usize> {
        match (a, b) {
            (
                FaceOrigin::Fin {
                    fin,
                    copy,
                    mirrored,
                    ..
                },
                FaceOrigin::Fin {
                    fin: fin_b,
                    copy: copy_b,
                    mirrored: mirrored_b,
                    ..
                },
            ) if fin == fin_b && copy == copy_b && mirrored != mirrored_b => Some(fin),
            _ => None,
        }
    }
}
