//! A mistake in the user's input (exit 2), as the binary tells it from its own faults (exit 1).

/// A mistake in the user's input: exit code 2.
#[derive(Debug)]
pub struct UserError(pub String);

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UserError {}

pub fn user<E: std::fmt::Display>(e: E) -> anyhow::Error {
    UserError(e.to_string()).into()
}
