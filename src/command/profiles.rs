//! `profiles`: the built-in material and device profiles, or one profile's settings.

use super::{CommandError, input};

/// Every built-in profile with its description: materials, then devices.
pub fn list() -> Result<String, CommandError> {
    let mut text = String::from("material profiles:\n");
    for (n, _) in crate::profile::MATERIALS {
        let m = crate::profile::material(n).map_err(input)?;
        text.push_str(&format!("  {n:<24} {}\n", m.description));
    }
    text.push_str("device profiles:\n");
    for (n, _) in crate::profile::DEVICES {
        let d = crate::profile::device(n).map_err(input)?;
        text.push_str(&format!("  {n:<24} {}\n", d.description));
    }
    Ok(text)
}

/// The settings of one profile (a built-in's name or a file; material or device).
pub fn show(name: &str) -> Result<String, CommandError> {
    crate::profile::show(name).map_err(input)
}
