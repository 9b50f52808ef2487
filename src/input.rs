//! Reading input files that may come from strangers: regular files only, opened without
//! blocking (a FIFO from an archive cannot hang a run), never from `/proc` or `/sys`, and never
//! more than a stated size, so a huge file cannot exhaust memory before validation begins.

use std::io::Read;
use std::path::Path;

/// The largest design file read, bytes (the biggest valid design, 2 000 radii with their edits
/// and tucks, is a few hundred kB).
pub const MAX_DESIGN_BYTES: u64 = 16 << 20;
/// The largest profile file read, bytes.
pub const MAX_PROFILE_BYTES: u64 = 1 << 20;

/// The text of `path`, refused (`InvalidData`, saying why) when it is not a regular file (a
/// FIFO, a device, a folder, a file of `/proc` or `/sys`), past `limit` bytes, or when it is
/// not UTF-8.
pub fn read_capped(path: &Path, limit: u64) -> std::io::Result<String> {
    use std::os::unix::fs::OpenOptionsExt;
    let refused = |why: String| std::io::Error::new(std::io::ErrorKind::InvalidData, why);
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY)
        .open(path)?;
    let kind = file.metadata()?.file_type();
    if !kind.is_file() {
        return Err(refused(format!(
            "it is {}, not a regular file (inputs are read from regular files only)",
            special(&kind)
        )));
    }
    if let Some(fs) = pseudo_file_system(&file) {
        return Err(refused(format!(
            "it is a file of {fs}, not a regular file (inputs are read from regular files only)"
        )));
    }
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(refused(format!(
            "the file is over the limit of {limit} bytes"
        )));
    }
    String::from_utf8(bytes).map_err(|_| refused("the file is not UTF-8 text".into()))
}

fn special(kind: &std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if kind.is_fifo() {
        "a FIFO (a pipe)"
    } else if kind.is_char_device() || kind.is_block_device() {
        "a device"
    } else if kind.is_dir() {
        "a folder"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "a special file"
    }
}

/// `/proc` or `/sys` if the open file is on one: their "regular" files are the kernel's (a
/// process's memory, endless or blocking reads).
fn pseudo_file_system(file: &std::fs::File) -> Option<&'static str> {
    use std::os::fd::AsRawFd;
    const PROC_SUPER_MAGIC: i64 = 0x9fa0;
    const SYSFS_MAGIC: i64 = 0x6265_6572;
    // SAFETY: fstatfs writes one statfs into the zeroed struct we own; the descriptor is open.
    let mut st: libc::statfs = unsafe { std::mem::zeroed() };
    if unsafe { libc::fstatfs(file.as_raw_fd(), &mut st) } != 0 {
        return None;
    }
    match st.f_type as i64 {
        PROC_SUPER_MAGIC => Some("/proc"),
        SYSFS_MAGIC => Some("/sys"),
        _ => None,
    }
}

/// 1-based (line, column) of a byte offset in `source` (column in characters).
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(source.len());
    let before = &source[..source.floor_char_boundary(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let s = "a = 1\nbb = 2\n";
        assert_eq!(line_column(s, 0), (1, 1));
        assert_eq!(line_column(s, 6), (2, 1));
        assert_eq!(line_column(s, 8), (2, 3));
    }

    #[test]
    fn devices_fifos_folders_and_proc_are_refused_without_blocking() {
        let e = read_capped(Path::new("/dev/zero"), 1000).unwrap_err();
        assert!(e.to_string().contains("it is a device"), "{e}");
        let e = read_capped(Path::new("/proc/self/status"), 1000).unwrap_err();
        assert!(e.to_string().contains("a file of /proc"), "{e}");
        let e = read_capped(Path::new("/tmp"), 1000).unwrap_err();
        assert!(e.to_string().contains("a folder"), "{e}");
        let dir = std::env::temp_dir().join(format!("tuckplot-input-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("design.toml");
        assert!(
            std::process::Command::new("mkfifo")
                .arg(&fifo)
                .status()
                .unwrap()
                .success()
        );
        // No writer: an ordinary open would block here for ever.
        let e = read_capped(&fifo, 1000).unwrap_err();
        assert!(e.to_string().contains("a FIFO"), "{e}");
        std::fs::write(dir.join("big.toml"), "x".repeat(1001)).unwrap();
        let e = read_capped(&dir.join("big.toml"), 1000).unwrap_err();
        assert!(
            e.to_string().contains("over the limit of 1000 bytes"),
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
