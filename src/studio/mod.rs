//! `tuckplot studio`: the design edited in a browser, driven by this library (the page draws;
//! every rebuild, check and search is the command line's own).
//!
//! * `doc.rs`: the design as the page edits it, and saving it into the user's file;
//! * `view.rs`: what the page draws, from a design and its model;
//! * `api.rs`: the requests; `server.rs`: the HTTP server and its checks; `assets.rs`: the
//!   page's files, embedded.

mod api;
mod assets;
pub mod doc;
mod server;
pub mod view;

pub use server::{Action, MAX_BODY, Outcome, Runner, Studio};
