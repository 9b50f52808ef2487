//! The tucking stage (geometry S8, S11, S12): closed blank regions become fins, folded into
//! flaps outside or tucks inside; fins are tested for penetration; a search can choose the
//! t-points and roots.

pub mod choice;
mod classify;
pub mod contact;
pub mod error;
pub mod fin;
mod origin;
mod parts;
pub mod penetration;
mod root;
pub mod search;
pub mod trilateration;

pub use choice::{Alternative, TuckSpec, TuckedFin};
pub use contact::Contact;
pub use error::TuckError;
pub use fin::{Fin, FinClass, FinFace, FinVertex, Placement, Seam, SeamSide, Tip, build_fin};
pub use origin::FaceOrigin;
pub use penetration::{Hit, SurfaceSet, fin_hits, penetration_free};
pub use root::Root;
pub use search::{Prefer, SearchEntry, SearchResult, search};
