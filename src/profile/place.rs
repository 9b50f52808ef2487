//! Where a key of a profile is written, for messages about its value (the TOML reader gives
//! places only for syntax and type errors; range checks come after it).

/// Line and column (1-based) of `key` (`table.key` for a key of a table) in a profile's text:
/// under a `[table]` header, as a dotted key `table.key = ...`, or inside an inline table
/// `table = { key = ... }`. `None` when the key is not written (its default was used).
pub fn line_of(text: &str, key: &str) -> Option<(usize, usize)> {
    let (table, leaf) = key.rsplit_once('.').unwrap_or(("", key));
    let assigns = |s: &str, k: &str| {
        s.strip_prefix(k)
            .is_some_and(|rest| rest.trim_start().starts_with('='))
    };
    let mut current = String::new();
    for (n, line) in text.lines().enumerate() {
        let body = line.trim_start();
        let indent = line.len() - body.len();
        let col = |byte: usize| line[..byte].chars().count() + 1;
        if body.starts_with('[') {
            current = body
                .trim_start_matches('[')
                .split(']')
                .next()
                .unwrap_or("")
                .trim()
                .to_string();
            continue;
        }
        if current == table && assigns(body, leaf) {
            return Some((n + 1, col(indent)));
        }
        if table.is_empty() || !current.is_empty() {
            continue;
        }
        if assigns(body, &format!("{table}.{leaf}")) {
            return Some((n + 1, col(indent)));
        }
        if assigns(body, table)
            && let Some(open) = body.find('{')
        {
            let inner = &body[open + 1..];
            let mut at = 0;
            for part in inner.split(',') {
                let p = part.trim_start();
                if assigns(p, leaf) {
                    let byte = indent + open + 1 + at + (part.len() - p.len());
                    return Some((n + 1, col(byte)));
                }
                at += part.len() + 1;
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_found_under_headers_dotted_and_inline() {
        let text = "name = \"x\"\nunits_per_mm = 0.5\n[mountain]\nforce_g = -1\n\n[valley]\n  force_g = 3 # c\ncut.passes = 9\nflat = { speed_mm_s = 1, force_g = 0 }\n";
        assert_eq!(line_of(text, "units_per_mm"), Some((2, 1)));
        assert_eq!(line_of(text, "mountain.force_g"), Some((4, 1)));
        assert_eq!(line_of(text, "valley.force_g"), Some((7, 3)));
        // After a header, a dotted or inline key belongs to that table, not the top level.
        assert_eq!(line_of(text, "cut.passes"), None);
        assert_eq!(line_of(text, "flat.force_g"), None);
        let top = "cut.passes = 9\nflat = { speed_mm_s = 1, force_g = 0 }\n[mountain]\n";
        assert_eq!(line_of(top, "cut.passes"), Some((1, 1)));
        assert_eq!(line_of(top, "flat.force_g"), Some((2, 26)));
        assert_eq!(line_of(top, "flat.speed_mm_s"), Some((2, 10)));
        assert_eq!(line_of(text, "lift_s"), None);
        // A key that begins another is not it.
        assert_eq!(
            line_of("units = 1\nunits_per_mm = 2\n", "units_per_mm"),
            Some((2, 1))
        );
    }
}
