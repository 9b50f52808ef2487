//! Names that become parts of file and folder names (a design's `name` or file stem, a
//! profile's `name`): the one rule every command uses, since designs and profiles are shared
//! and a name must never lead a write out of the output folder.

/// Longest name, in characters.
pub const MAX_CHARS: usize = 100;
/// Longest name in bytes as the file system counts them (UTF-8): a file name may have 255, and
/// the longest suffix an output adds to the name (`-crease-pattern.dxf`, a tile's
/// `-back-AB12-3.hpgl`) stays under 55.
pub const MAX_BYTES: usize = 200;

/// Why a name cannot be part of a path.
pub fn check(name: &str) -> Result<(), &'static str> {
    if name.trim().is_empty() {
        return Err("is empty");
    }
    if name.chars().count() > MAX_CHARS {
        return Err("is longer than 100 characters");
    }
    if name.len() > MAX_BYTES {
        return Err(
            "is longer than 200 bytes in UTF-8 (file names hold 255, with the outputs' suffixes)",
        );
    }
    if name
        .chars()
        .any(|c| c.is_control() || c == '/' || c == '\\')
    {
        return Err("holds a control character or a path separator");
    }
    if name.starts_with('.') {
        return Err("starts with a dot (`.`, `..` and hidden names are refused)");
    }
    Ok(())
}

/// A name made usable from a file stem: control characters and separators become `_`, leading
/// dots go, and what is left is cut to [`MAX_CHARS`]; `design` if nothing is left.
pub fn from_stem(stem: &str) -> String {
    let cleaned: String = stem
        .chars()
        .map(|c| {
            if c.is_control() || c == '/' || c == '\\' {
                '_'
            } else {
                c
            }
        })
        .collect();
    let mut cleaned: String = cleaned
        .trim()
        .trim_start_matches('.')
        .chars()
        .take(MAX_CHARS)
        .collect();
    while cleaned.len() > MAX_BYTES {
        cleaned.pop();
    }
    if cleaned.trim().is_empty() {
        "design".into()
    } else {
        cleaned
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_would_escape_or_hide_are_refused_and_stems_are_cleaned() {
        for bad in ["", " ", ".", "..", ".hidden", "a/b", "a\\b", "x\ny", "/abs"] {
            assert!(check(bad).is_err(), "{bad:?}");
        }
        for good in ["stool", "R&D stool", "Hocker 22 cm", "テスト"] {
            assert!(check(good).is_ok(), "{good:?}");
        }
        assert_eq!(from_stem(".."), "design");
        assert_eq!(from_stem("..."), "design");
        assert_eq!(from_stem("a\nv 1 2 3"), "a_v 1 2 3");
        assert_eq!(from_stem(".stool"), "stool");
        assert!(check(&"ü".repeat(100)).is_ok(), "200 bytes");
        assert!(check(&"テ".repeat(67)).is_err(), "201 bytes");
        assert!(check(&"テ".repeat(100)).is_err(), "300 bytes");
        assert_eq!(from_stem(&"テ".repeat(100)).len(), 198);
        for stem in ["..", "x/..", "\u{7}", &"z".repeat(300), &"テ".repeat(100)] {
            assert!(check(&from_stem(stem)).is_ok(), "{stem:?}");
        }
    }
}
