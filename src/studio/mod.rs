//! `tuckplot studio`: the design edited in a browser, driven by this library (the page draws;
//! every rebuild, check and search is the command line's own).
//!
//! * `doc.rs`: the design as the page edits it, and saving it into the user's file;
//! * `view.rs`: what the page draws, from a design and its model;
//! * `api.rs`: the requests; `server.rs`: the HTTP server and its checks; `assets.rs`: the
//!   page's files, embedded; `reply.rs`: the answers; `action.rs`: what the buttons run.
//!
//! Imports run one way: server -> api -> (doc, view, action, reply), and assets -> reply.

mod action;
mod api;
mod assets;
pub mod doc;
mod reply;
mod server;
pub mod view;

pub use action::{Action, Outcome, Runner, run};
pub use server::{MAX_BODY, Studio};
