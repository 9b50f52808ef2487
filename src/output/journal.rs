//! The journal of one commit: which temporary file becomes which output, and where the file it
//! replaces was kept. Written whole (and synced) before the first rename, marked committed after
//! the last, so a run killed at any step can be rolled back, or finished, from it alone.

use std::path::Path;

/// The journal's file name in the output folder; it doubles as the folder's lock.
pub const FILE: &str = ".tuckplot-journal";
/// Prefix of every temporary and backup file (the recovery touches nothing else).
pub const PREFIX: &str = ".tuckplot-";
const HEADER: &str = "tuckplot-journal 1";
const COMMIT: &str = "commit";

/// One output of a commit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The output's name in the folder.
    pub target: String,
    /// The new content's temporary name; `None` when the commit removes the target.
    pub temp: Option<String>,
    /// Where the file the commit replaces or removes is kept until the commit is done; `None`
    /// when there was none.
    pub backup: Option<String>,
    /// FNV-1a of the new content: the recovery removes a new target only if it is ours.
    pub hash: u64,
}

/// FNV-1a, 64 bit: tells our own file from one someone else put there since.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The journal's text (without the commit line).
pub fn render(entries: &[Entry]) -> String {
    let mut s = format!("{HEADER}\n");
    for e in entries {
        s.push_str(&format!(
            "{}\t{}\t{:016x}\t{}\n",
            e.temp.as_deref().unwrap_or("-"),
            e.backup.as_deref().unwrap_or("-"),
            e.hash,
            e.target
        ));
    }
    s
}

/// The line appended once every output is in place.
pub fn commit_line() -> String {
    format!("{COMMIT}\n")
}

/// A journal read back: its complete lines only (a run killed while writing it left none it
/// acted on). Entries naming anything but plain names, and temporaries or backups outside our
/// prefix, are dropped: a planted journal can at most move our own hidden files.
pub fn parse(text: &str) -> (Vec<Entry>, bool) {
    let complete = match text.rfind('\n') {
        Some(k) => &text[..=k],
        None => "",
    };
    let mut lines = complete.lines();
    if lines.next() != Some(HEADER) {
        return (Vec::new(), false);
    }
    let mut entries = Vec::new();
    let mut committed = false;
    for line in lines {
        if line == COMMIT {
            committed = true;
            continue;
        }
        let mut f = line.splitn(4, '\t');
        let (Some(temp), Some(backup), Some(hash), Some(target)) =
            (f.next(), f.next(), f.next(), f.next())
        else {
            continue;
        };
        fn ours(s: &str) -> Option<&str> {
            (s == "-" || (s.starts_with(PREFIX) && plain(s))).then_some(s)
        }
        let (Some(temp), Some(backup), Ok(hash)) =
            (ours(temp), ours(backup), u64::from_str_radix(hash, 16))
        else {
            continue;
        };
        if !plain(target) || target.starts_with(PREFIX) {
            continue;
        }
        let some = |s: &str| (s != "-").then(|| s.to_string());
        entries.push(Entry {
            target: target.to_string(),
            temp: some(temp),
            backup: some(backup),
            hash,
        });
    }
    (entries, committed)
}

/// A name of a file directly in the folder.
pub fn plain(name: &str) -> bool {
    !name.is_empty()
        && name != "."
        && name != ".."
        && !name.contains(['/', '\\', '\t', '\n', '\r', '\0'])
}

/// Put the folder back as the journal says: the old set if it was not committed, the new set
/// (without its backups) if it was. Every step is idempotent, so a recovery killed half-way is
/// finished by the next one.
pub fn recover(dir: &Path, entries: &[Entry], committed: bool) -> std::io::Result<()> {
    let exists = |name: &str| dir.join(name).symlink_metadata().is_ok();
    let remove = |name: &str| match std::fs::remove_file(dir.join(name)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    };
    for e in entries.iter().rev() {
        if !committed {
            match &e.backup {
                Some(b) if exists(b) => std::fs::rename(dir.join(b), dir.join(&e.target))?,
                Some(_) => {}
                // A new output that reached its place (its temporary is gone) goes, if it is
                // still the content we wrote.
                None => {
                    let placed = e.temp.as_deref().is_some_and(|t| !exists(t));
                    let path = dir.join(&e.target);
                    let regular = path.symlink_metadata().is_ok_and(|m| m.is_file());
                    if placed && regular && std::fs::read(&path).is_ok_and(|b| fnv1a(&b) == e.hash)
                    {
                        remove(&e.target)?;
                    }
                }
            }
        }
        if let Some(t) = &e.temp {
            remove(t)?;
        }
        if let Some(b) = &e.backup {
            remove(b)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_journal_reads_back_and_a_torn_or_planted_line_is_ignored() {
        let entries = vec![
            Entry {
                target: "a.hpgl".into(),
                temp: Some(".tuckplot-1.tmp".into()),
                backup: None,
                hash: 7,
            },
            Entry {
                target: "old.hpgl".into(),
                temp: None,
                backup: Some(".tuckplot-2.bak".into()),
                hash: 0,
            },
        ];
        let text = render(&entries);
        assert_eq!(parse(&text), (entries.clone(), false));
        let done = format!("{text}{}", commit_line());
        assert_eq!(parse(&done), (entries.clone(), true));
        // Killed while appending the commit line: not committed.
        assert_eq!(parse(&format!("{text}comm")), (entries.clone(), false));
        // A line pointing outside the folder, or at a file not ours, is dropped.
        let planted =
            format!("{text}../x\t-\t0\ta\n-\t/etc/passwd\t0\ta\n.tuckplot-3\t-\t0\t../../b\n");
        assert_eq!(parse(&planted).0, entries);
        assert_eq!(parse("not a journal\n").0, vec![]);
    }
}
