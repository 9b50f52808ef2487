//! Reading input files that may come from strangers: never more than a stated size, so a huge
//! file or a device (`/dev/zero`) cannot exhaust memory before validation begins.

use std::io::Read;
use std::path::Path;

/// The largest design file read, bytes (the biggest valid design, 2 000 radii with their edits
/// and tucks, is a few hundred kB).
pub const MAX_DESIGN_BYTES: u64 = 16 << 20;
/// The largest profile file read, bytes.
pub const MAX_PROFILE_BYTES: u64 = 1 << 20;

/// The text of `path`, refused (`InvalidData`, saying the limit) past `limit` bytes or when it
/// is not UTF-8.
pub fn read_capped(path: &Path, limit: u64) -> std::io::Result<String> {
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("the file is over the limit of {limit} bytes"),
        ));
    }
    String::from_utf8(bytes).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "the file is not UTF-8 text",
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_that_never_ends_is_read_only_to_the_limit() {
        if Path::new("/dev/zero").exists() {
            let e = read_capped(Path::new("/dev/zero"), 1000).unwrap_err();
            assert!(
                e.to_string().contains("over the limit of 1000 bytes"),
                "{e}"
            );
        }
    }
}
