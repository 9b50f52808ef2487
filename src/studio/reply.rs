//! The studio's answers to requests.

use serde_json::json;

/// An answer: status, content type and body.
pub struct Reply {
    /// HTTP status.
    pub status: u16,
    /// Its content type.
    pub content_type: &'static str,
    /// Its body.
    pub body: Vec<u8>,
}

impl Reply {
    /// `value` as JSON (written straight from it: a big view is not copied into a `Value`
    /// first).
    pub fn json(status: u16, value: &impl serde::Serialize) -> Reply {
        Reply {
            status,
            content_type: "application/json",
            body: serde_json::to_vec(value).expect("JSON of plain data"),
        }
    }

    /// A refusal with its reason, as JSON.
    pub fn refused(status: u16, why: &str) -> Reply {
        Reply::json(status, &json!({ "error": why }))
    }
}
