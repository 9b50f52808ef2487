//! The journal of one commit: which temporary file becomes which output, and where the file it
//! replaces was kept (with that file's hash). Written whole, sealed with the user's key and
//! synced before the first rename, marked committed after the last, so a run killed at any step
//! can be rolled back, or finished, from it alone. A journal without this user's seal (one that
//! came with a copied folder or a shared kit) is never played back.

use super::seal::{Seal, sha256_hex};
use std::path::Path;

/// The journal's file name in the output folder; it doubles as the folder's lock.
pub const FILE: &str = ".tuckplot-journal";
/// Prefix of every temporary and backup file (the recovery touches nothing else).
pub const PREFIX: &str = ".tuckplot-";
const HEADER: &str = "tuckplot-journal 2";
const SEAL: &str = "seal ";
const COMMIT: &str = "commit";

/// One output of a commit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The output's name in the folder.
    pub target: String,
    /// The new content's temporary name; `None` when the commit removes the target.
    pub temp: Option<String>,
    /// Where the file the commit replaces or removes is kept until the commit is done, and the
    /// SHA-256 of its content; `None` when there was none.
    pub backup: Option<(String, String)>,
    /// SHA-256 of the new content (empty for a removal): a new target is removed on rollback
    /// only if it is still ours.
    pub hash: String,
}

/// The journal's text (without the commit line): the entries, then the seal over them.
pub fn render(entries: &[Entry], seal: Option<&Seal>) -> String {
    let mut s = format!("{HEADER}\n");
    for e in entries {
        let (backup, backup_hash) = match &e.backup {
            Some((b, h)) => (b.as_str(), h.as_str()),
            None => ("-", "-"),
        };
        let hash = if e.hash.is_empty() { "-" } else { &e.hash };
        s.push_str(&format!(
            "{}\t{backup}\t{backup_hash}\t{hash}\t{}\n",
            e.temp.as_deref().unwrap_or("-"),
            e.target
        ));
    }
    let tag = seal.map_or_else(|| "-".to_string(), |k| k.tag(s.as_bytes()));
    s.push_str(&format!("{SEAL}{tag}\n"));
    s
}

/// The line appended once every output is in place.
pub fn commit_line() -> String {
    format!("{COMMIT}\n")
}

/// Why a journal found in a folder is not played back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Foreign {
    /// Not a journal of this version (or not a journal at all).
    NotAJournal,
    /// No seal, or not this user's.
    NotSealed,
    /// Sealed, but a line is not what a journal of ours holds.
    Malformed,
}

/// A journal read back: its entries and whether it was committed, if it carries this user's
/// seal and every line is one a run of ours writes.
pub fn parse(text: &str, seal: Option<&Seal>) -> Result<(Vec<Entry>, bool), Foreign> {
    let Some(body) = text.strip_prefix(HEADER).filter(|b| b.starts_with('\n')) else {
        return Err(Foreign::NotAJournal);
    };
    let seal_at = body.find(&format!("\n{SEAL}")).ok_or(Foreign::NotSealed)? + 1;
    let sealed = &text[..HEADER.len() + seal_at];
    let rest = &body[seal_at + SEAL.len()..];
    let (tag, after) = rest.split_once('\n').ok_or(Foreign::NotSealed)?;
    let Some(seal) = seal else {
        return Err(Foreign::NotSealed);
    };
    if !seal.verify(sealed.as_bytes(), tag) {
        return Err(Foreign::NotSealed);
    }
    // Killed while appending the commit line: not committed.
    let committed = after == format!("{COMMIT}\n");
    let mut entries = Vec::new();
    for line in sealed.lines().skip(1) {
        let f: Vec<&str> = line.split('\t').collect();
        let [temp, backup, backup_hash, hash, target] = f[..] else {
            return Err(Foreign::Malformed);
        };
        let ours = |s: &str| s == "-" || (s.starts_with(PREFIX) && plain(s));
        let digest =
            |s: &str| s == "-" || (s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit()));
        let target_ok = plain(target) && !target.starts_with(PREFIX);
        if !(ours(temp) && ours(backup) && digest(backup_hash) && digest(hash) && target_ok)
            || (backup == "-") != (backup_hash == "-")
        {
            return Err(Foreign::Malformed);
        }
        let some = |s: &str| (s != "-").then(|| s.to_string());
        entries.push(Entry {
            target: target.to_string(),
            temp: some(temp),
            backup: some(backup).zip(some(backup_hash)),
            hash: some(hash).unwrap_or_default(),
        });
    }
    Ok((entries, committed))
}

/// A name of a file directly in the folder.
pub fn plain(name: &str) -> bool {
    !name.is_empty()
        && name != "."
        && name != ".."
        && !name.contains(['/', '\\', '\t', '\n', '\r', '\0'])
}

/// The SHA-256 of the regular file `path` (not followed if it is a link), if it is one.
pub fn regular_hash(path: &Path) -> Option<String> {
    let meta = path.symlink_metadata().ok()?;
    if !meta.is_file() {
        return None;
    }
    std::fs::read(path).ok().map(|b| sha256_hex(&b))
}

/// Put the folder back as the journal says: the old set if it was not committed, the new set
/// (without its backups) if it was. A backup goes back only if it is a regular file with the
/// recorded hash, and only over the run's own new file (or where that is gone); anything else
/// is left as it is and named in the warnings returned. Every step is idempotent, so a recovery
/// killed half-way is finished by the next one.
pub fn recover(dir: &Path, entries: &[Entry], committed: bool) -> std::io::Result<Vec<String>> {
    let exists = |name: &str| dir.join(name).symlink_metadata().is_ok();
    let remove = |name: &str| match std::fs::remove_file(dir.join(name)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    };
    let mut warnings = Vec::new();
    for e in entries.iter().rev() {
        let target = dir.join(&e.target);
        let mut keep_backup = false;
        if !committed {
            match &e.backup {
                Some((b, h)) if exists(b) => {
                    let backup_ok = regular_hash(&dir.join(b)).as_deref() == Some(h.as_str());
                    // The target is the run's new file, the old one still linked, or gone.
                    let target_ok = match target.symlink_metadata() {
                        Err(_) => true,
                        Ok(_) => regular_hash(&target).is_some_and(|t| t == e.hash || &t == h),
                    };
                    if backup_ok && target_ok {
                        std::fs::rename(dir.join(b), &target)?;
                    } else {
                        keep_backup = true;
                        warnings.push(format!(
                            "{} was not put back from {}: {} changed since the run that kept it; both are left as they are",
                            target.display(),
                            dir.join(b).display(),
                            if backup_ok { "the file" } else { "the kept copy" }
                        ));
                    }
                }
                Some(_) => {}
                // A new output that reached its place (its temporary is gone) goes, if it is
                // still the content we wrote.
                None => {
                    let placed = e.temp.as_deref().is_some_and(|t| !exists(t));
                    if placed && regular_hash(&target).as_deref() == Some(e.hash.as_str()) {
                        remove(&e.target)?;
                    }
                }
            }
        }
        if let Some(t) = &e.temp {
            remove(t)?;
        }
        if let Some((b, _)) = &e.backup
            && !keep_backup
        {
            remove(b)?;
        }
    }
    Ok(warnings)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seal(tag: &str) -> Seal {
        let dir =
            std::env::temp_dir().join(format!("tuckplot-journal-{tag}-{}", std::process::id()));
        Seal::in_dir(&dir).unwrap()
    }

    #[test]
    fn a_journal_reads_back_only_under_its_users_seal_and_whole() {
        let key = seal("ours");
        let h = |s: &str| sha256_hex(s.as_bytes());
        let entries = vec![
            Entry {
                target: "a.hpgl".into(),
                temp: Some(".tuckplot-1.tmp".into()),
                backup: None,
                hash: h("a"),
            },
            Entry {
                target: "old.hpgl".into(),
                temp: None,
                backup: Some((".tuckplot-2.bak".into(), h("old"))),
                hash: String::new(),
            },
        ];
        let text = render(&entries, Some(&key));
        assert_eq!(parse(&text, Some(&key)), Ok((entries.clone(), false)));
        let done = format!("{text}{}", commit_line());
        assert_eq!(parse(&done, Some(&key)), Ok((entries.clone(), true)));
        // Killed while appending the commit line: not committed.
        assert_eq!(
            parse(&format!("{text}comm"), Some(&key)),
            Ok((entries.clone(), false))
        );
        // Another user's journal, an unsealed one, or one without our key: not ours.
        assert_eq!(parse(&text, Some(&seal("theirs"))), Err(Foreign::NotSealed));
        assert_eq!(parse(&text, None), Err(Foreign::NotSealed));
        assert_eq!(
            parse(&render(&entries, None), Some(&key)),
            Err(Foreign::NotSealed)
        );
        // A line added to a sealed journal breaks the seal.
        let planted = text.replacen(
            "\nseal ",
            &format!("\n-\t.tuckplot-9.bak\t{}\t-\tdesign.toml\nseal ", h("x")),
            1,
        );
        assert_eq!(parse(&planted, Some(&key)), Err(Foreign::NotSealed));
        // Killed while writing the journal: no seal line yet, nothing acted on.
        let torn = &text[..text.find("seal").unwrap()];
        assert_eq!(parse(torn, Some(&key)), Err(Foreign::NotSealed));
        assert_eq!(
            parse("tuckplot-journal 1\n", Some(&key)),
            Err(Foreign::NotAJournal)
        );
        assert_eq!(
            parse("not a journal\n", Some(&key)),
            Err(Foreign::NotAJournal)
        );
    }

    #[test]
    fn a_sealed_line_that_names_a_path_or_a_file_not_ours_is_refused() {
        let key = seal("lines");
        for (temp, backup, target) in [
            ("../x", "-", "a"),
            ("-", "/etc/passwd", "a"),
            (".tuckplot-3", "-", "../../b"),
            (".tuckplot-3", "-", ".tuckplot-other"),
        ] {
            let backup_hash = if backup == "-" {
                "-".to_string()
            } else {
                sha256_hex(b"")
            };
            let body = format!("{HEADER}\n{temp}\t{backup}\t{backup_hash}\t-\t{target}\n");
            let text = format!("{body}{SEAL}{}\n", key.tag(body.as_bytes()));
            assert_eq!(
                parse(&text, Some(&key)),
                Err(Foreign::Malformed),
                "{temp} {backup} {target}"
            );
        }
    }
}
