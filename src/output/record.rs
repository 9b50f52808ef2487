//! The record of an output folder: every file a run of this user's wrote there, with the command
//! that wrote it and the SHA-256 of what it wrote. It is kept in the user's own state folder
//! (`records/<SHA-256 of the folder's canonical path>`), not in the output folder, so a copied
//! folder, a shared kit or another user cannot bring or change one. A later run removes an
//! earlier output only if the record lists it and its bytes are still the ones written.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const HEADER: &str = "tuckplot-record 1";

/// What the record says of one file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Written {
    /// The command that wrote it (`plot`, or `-` for a command that never removes).
    pub producer: String,
    /// SHA-256 of the bytes it wrote.
    pub hash: String,
}

/// The files of a record, by name.
pub type Record = BTreeMap<String, Written>;

/// Where the record of `dir` is kept under the user's state folder `state`.
pub fn path(state: &Path, dir: &Path) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStrExt;
    let canonical = dir.canonicalize().ok()?;
    let key = super::seal::sha256_hex(canonical.as_os_str().as_bytes());
    Some(state.join("records").join(key))
}

/// The record's text.
pub fn render(record: &Record) -> String {
    let mut s = format!("{HEADER}\n");
    for (name, w) in record {
        s.push_str(&format!("{}\t{}\t{name}\n", w.producer, w.hash));
    }
    s
}

/// A record read back; `None` if it is not one (a torn or foreign file is no record).
pub fn parse(text: &str) -> Option<Record> {
    let body = text.strip_prefix(HEADER)?.strip_prefix('\n')?;
    let mut record = Record::new();
    for line in body.lines() {
        let mut f = line.splitn(3, '\t');
        let (producer, hash, name) = (f.next()?, f.next()?, f.next()?);
        if !super::journal::plain(name) || name.starts_with(super::journal::PREFIX) {
            return None;
        }
        record.insert(
            name.to_string(),
            Written {
                producer: producer.to_string(),
                hash: hash.to_string(),
            },
        );
    }
    Some(record)
}

/// The record at `path`, if there is a readable one.
pub fn load(path: &Path) -> Option<Record> {
    let regular = path.symlink_metadata().ok()?.is_file();
    let text = crate::input::read_capped(path, 16 << 20).ok()?;
    regular.then(|| parse(&text)).flatten()
}

/// Keep `record` at `path`: written aside and renamed into place, so a reader sees the old
/// record or the new one.
pub fn store(path: &Path, record: &Record) -> std::io::Result<()> {
    use std::io::Write;
    use std::os::unix::fs::{DirBuilderExt, OpenOptionsExt};
    let dir = path.parent().unwrap_or(Path::new("."));
    std::fs::DirBuilder::new()
        .recursive(true)
        .mode(0o700)
        .create(dir)?;
    let mut tag = [0u8; 8];
    getrandom::fill(&mut tag).map_err(|e| std::io::Error::other(e.to_string()))?;
    let fresh = path.with_extension(format!("{}.new", super::seal::sha256_hex(&tag)));
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(0o600)
        .open(&fresh)?;
    let written = f
        .write_all(render(record).as_bytes())
        .and_then(|_| f.sync_all())
        .and_then(|_| std::fs::rename(&fresh, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&fresh);
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_reads_back_and_names_its_folder_by_its_canonical_path() {
        let dir = std::env::temp_dir().join(format!("tuckplot-record-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("out")).unwrap();
        let mut record = Record::new();
        record.insert(
            "stool-front.hpgl".into(),
            Written {
                producer: "plot".into(),
                hash: "ab".repeat(32),
            },
        );
        let at = path(&dir.join("state"), &dir.join("out")).unwrap();
        assert_eq!(
            path(&dir.join("state"), &dir.join("out/../out")),
            Some(at.clone())
        );
        store(&at, &record).unwrap();
        assert_eq!(load(&at), Some(record));
        assert_eq!(parse("tuckplot-record 1\nplot\tff\t../escape\n"), None);
        assert_eq!(parse("something else"), None);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
