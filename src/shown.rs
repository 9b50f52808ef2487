//! How messages show values a user gave: text cut to a bounded length, numbers short. Designs
//! and profiles are shared, so a message must not echo a 2 MiB name or the 309 digits of 1e308.

/// `text` quoted, and cut to its first 60 characters (with its length) when longer.
pub fn text(text: &str) -> String {
    const SHOWN: usize = 60;
    if text.chars().count() <= SHOWN {
        return format!("{text:?}");
    }
    let head: String = text.chars().take(SHOWN).collect();
    format!("{head:?}... ({} bytes)", text.len())
}

/// A number as a message shows it: plainly in [1e-4, 1e9), in exponent form outside (`1e308`,
/// `5e-324`).
pub fn number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e9).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_text_and_extreme_numbers_are_shown_short() {
        assert_eq!(text("stool"), "\"stool\"");
        let long = text(&"x".repeat(2 << 20));
        assert!(
            long.ends_with("... (2097152 bytes)") && long.len() < 90,
            "{long}"
        );
        assert_eq!(number(1e308), "1e308");
        assert_eq!(number(5e-324), "5e-324");
        assert_eq!(number(-300.0), "-300");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(f64::NAN), "NaN");
    }
}
