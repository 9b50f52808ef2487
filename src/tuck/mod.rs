//! The tucking stage (geometry S8, S11, S12): closed blank regions become fins, folded into
//! flaps outside or tucks inside; fins are tested for penetration; a search can choose the
//! t-points and roots.

pub mod choice;
pub mod contact;
pub mod error;
pub mod fin;
pub mod penetration;
pub mod search;
pub mod trilateration;

pub use choice::{Alternative, TuckedFin};
pub use contact::Contact;
pub use error::TuckError;
pub use fin::{Fin, FinClass, FinFace, FinVertex, Placement, Seam, SeamSide, Tip, build_fin};
pub use penetration::{Hit, Piece, SurfaceSet, fin_hits, penetration_free};
pub use search::{PreferClass, SearchEntry, SearchResult, search};
