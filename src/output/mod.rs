//! Writing output files: every command's one path onto the disk. A set of files lands whole or
//! not at all, through a journal in the output folder (see [`journal`] and the README's
//! "Writing files"):
//!
//! 1. the folder is locked (its journal file, created exclusively and held with `flock`); a
//!    journal left by a killed run of this user's is played back first (rolled back, or finished
//!    if committed); one without the user's seal ([`seal`]) is moved aside, not played back;
//! 2. destinations that are not regular files (symlinks, folders, FIFOs, devices) are refused;
//! 3. the journal is written and synced, then each new file is created exclusively (`O_EXCL`)
//!    under an unpredictable hidden name, written and synced;
//! 4. each file it replaces is kept as a hard link (renamed aside where links are not
//!    supported), then the new file is renamed over it, so every output is at each instant
//!    either its old or its new content;
//! 5. the journal is marked committed, the kept files are removed and the journal goes.
//!
//! The folder's [`record`], in the user's state folder, lists what our runs wrote there; a set
//! that replaces an earlier run's removes only files the record lists for the same command whose
//! bytes are unchanged.
//!
//! Testing hooks: `TUCKPLOT_TEST_DISK_FULL_AFTER=N` makes writes fail with ENOSPC once this
//! process has written N bytes (after writing up to N, so a partial temporary exists);
//! `TUCKPLOT_TEST_KILL_AT_STEP=K` aborts the process (no cleanup runs, as with SIGKILL) just
//! before the K-th step that changes the folder from the journal's link into place on
//! (1-based).

pub mod journal;
pub mod record;
pub mod seal;

use journal::Entry;
use seal::Seal;
use std::hash::{BuildHasher, Hasher};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Why a set of files could not be written (the folder is then as it was).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A target that is not a plain file (a link, a folder, a device).
    #[error("{path} is {what}, not a regular file: refusing to write over it")]
    NotARegularFile {
        /// The target.
        path: PathBuf,
        /// What it is.
        what: &'static str,
    },
    /// Another run holds the folder's journal.
    #[error(
        "another tuckplot run is writing into {dir} (it holds {dir}/{}); try again when it is done",
        journal::FILE
    )]
    Busy {
        /// The folder.
        dir: PathBuf,
    },
    /// A name that is not a plain file name of the folder.
    #[error("{name:?} cannot be an output file name")]
    BadName {
        /// The name.
        name: String,
    },
    /// One name given to two files of a set.
    #[error("{name} is twice in one set of outputs")]
    Twice {
        /// The name.
        name: String,
    },
    /// The system refused a read or write.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Bytes of output written by this process (for the disk-full testing hook).
static WRITTEN: AtomicU64 = AtomicU64::new(0);
/// Folder-changing steps taken by this process (for the kill testing hook).
static STEPS: AtomicU64 = AtomicU64::new(0);

/// Write all of `bytes` to `f`, or fail as a full disk would under the testing hook.
fn write_bytes(f: &mut std::fs::File, bytes: &[u8]) -> std::io::Result<()> {
    let limit = std::env::var("TUCKPLOT_TEST_DISK_FULL_AFTER")
        .ok()
        .and_then(|v| v.parse::<u64>().ok());
    let Some(limit) = limit else {
        return f.write_all(bytes);
    };
    let before = WRITTEN.fetch_add(bytes.len() as u64, Ordering::SeqCst);
    if before + bytes.len() as u64 <= limit {
        return f.write_all(bytes);
    }
    let room = limit.saturating_sub(before) as usize;
    f.write_all(&bytes[..room.min(bytes.len())])?;
    Err(std::io::Error::from_raw_os_error(28))
}

/// One step that changes the folder; under the kill hook, the process dies before the K-th.
fn step() {
    let k = STEPS.fetch_add(1, Ordering::SeqCst) + 1;
    let kill_at = std::env::var("TUCKPLOT_TEST_KILL_AT_STEP")
        .ok()
        .and_then(|v| v.parse::<u64>().ok());
    if kill_at == Some(k) {
        std::process::abort();
    }
}

/// A hidden name no one can guess ahead (std's hasher keys are random per process).
fn unpredictable(suffix: &str) -> String {
    static COUNT: AtomicU64 = AtomicU64::new(0);
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u64(COUNT.fetch_add(1, Ordering::SeqCst));
    h.write_u32(std::process::id());
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    h.write_u128(nanos);
    format!("{}{:016x}.{suffix}", journal::PREFIX, h.finish())
}

/// What is at a destination, if it is not something we may replace.
fn not_regular(m: &std::fs::Metadata) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_file() {
        None
    } else if t.is_symlink() {
        Some("a symbolic link")
    } else if t.is_dir() {
        Some("a folder")
    } else if t.is_fifo() {
        Some("a FIFO")
    } else if t.is_block_device() || t.is_char_device() {
        Some("a device")
    } else {
        Some("a socket or special file")
    }
}

/// What a set of files does with the outputs an earlier run wrote into its folder.
#[derive(Debug, Clone, Copy)]
pub enum Earlier<'a> {
    /// Leave them.
    Keep,
    /// Remove those that runs of `producer` wrote there and this set does not make again, if
    /// their bytes are still the ones written and none is one of `inputs`.
    Replace {
        /// The command (`plot`).
        producer: &'a str,
        /// The run's input files, never removed.
        inputs: &'a [&'a Path],
    },
}

/// What a commit did besides writing its files: for the command to tell the user.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Committed {
    /// Earlier outputs removed (the set does not make them again).
    pub removed: Vec<PathBuf>,
    /// Earlier outputs left in place, each with why.
    pub kept: Vec<String>,
    /// What was found and not acted on (a journal not this user's, a kept file changed since),
    /// or could not be done (the record not kept).
    pub warnings: Vec<String>,
}

/// Whether `path` can be written before the work that makes its content starts (nothing is
/// created): nothing but a regular file is there, and its folder, or the nearest folder above it
/// that exists, takes new entries.
pub fn check_writable(path: &Path) -> Result<(), OutputError> {
    use std::os::unix::ffi::OsStrExt;
    if let Some(what) = path.symlink_metadata().ok().as_ref().and_then(not_regular) {
        return Err(OutputError::NotARegularFile {
            path: path.to_path_buf(),
            what,
        });
    }
    let mut dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    while dir.symlink_metadata().is_err() {
        dir = match dir.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
    }
    if !dir.is_dir() {
        return Err(io(dir)(std::io::Error::from(
            std::io::ErrorKind::NotADirectory,
        )));
    }
    let c =
        std::ffi::CString::new(dir.as_os_str().as_bytes()).map_err(|_| OutputError::BadName {
            name: dir.display().to_string(),
        })?;
    // SAFETY: access reads the NUL-terminated path we own.
    if unsafe { libc::access(c.as_ptr(), libc::W_OK | libc::X_OK) } != 0 {
        return Err(io(dir)(std::io::Error::last_os_error()));
    }
    Ok(())
}

/// Write `bytes` to `path`: a set of one file in its folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<Committed, OutputError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| OutputError::BadName {
            name: path.display().to_string(),
        })?;
    commit(dir, &[(name, bytes)], Earlier::Keep)
}

/// Write a set of files into `dir` as one step (see the module's rule).
pub fn write_all_atomic(dir: &Path, files: &[(String, &[u8])]) -> Result<Committed, OutputError> {
    commit(dir, files, Earlier::Keep)
}

/// Write `files` into `dir`, and remove the earlier outputs `earlier` says go, as one step:
/// afterwards the folder holds the old set or the new one, never a mix.
pub fn commit(
    dir: &Path,
    files: &[(String, &[u8])],
    earlier: Earlier,
) -> Result<Committed, OutputError> {
    let mut seen = std::collections::BTreeSet::new();
    for name in files.iter().map(|(n, _)| n) {
        if !journal::plain(name) || name.starts_with(journal::PREFIX) || name == journal::FILE {
            return Err(OutputError::BadName { name: name.clone() });
        }
        if !seen.insert(name.as_str()) {
            return Err(OutputError::Twice { name: name.clone() });
        }
    }
    // Refused destinations are refused before the folder is touched (again under the lock).
    for (name, _) in files {
        let path = dir.join(name);
        if let Some(what) = path.symlink_metadata().ok().as_ref().and_then(not_regular) {
            return Err(OutputError::NotARegularFile { path, what });
        }
    }
    let (lock, mut done) = lock(dir)?;
    let seal = Seal::load();
    let record_path = seal::state_dir().and_then(|state| record::path(&state, dir));
    let (record, stale) = earlier_outputs(dir, record_path.as_deref(), &seen, earlier, &mut done);
    // Until the journal is complete nothing else is written: a failure there leaves no trace.
    let entries = match plan_entries(dir, files, &stale) {
        Ok(entries) => entries,
        Err(e) => {
            let _ = std::fs::remove_file(&lock.path);
            return Err(e);
        }
    };
    let result = commit_locked(dir, &lock, files, &entries, seal.as_ref());
    // The record follows the commit, under the same lock. Killed in between, it misses the new
    // files (they are then never removed) or lists replaced ones with their old hashes (they
    // are then kept as changed): both err on the side of keeping.
    if result.is_ok()
        && let (Some(mut record), Some(path)) = (record, record_path)
    {
        let producer = match earlier {
            Earlier::Replace { producer, .. } => producer,
            Earlier::Keep => "-",
        };
        for name in &stale {
            record.remove(name);
        }
        for (name, bytes) in files {
            record.insert(
                name.clone(),
                record::Written {
                    producer: producer.to_string(),
                    hash: seal::sha256_hex(bytes),
                },
            );
        }
        if let Err(e) = record::store(&path, &record) {
            done.warnings.push(format!(
                "the record of what was written into {} could not be kept ({e}): a later plot will not remove these files",
                dir.display()
            ));
        }
    }
    drop(lock);
    done.warnings.extend(result?);
    done.removed = stale.iter().map(|n| dir.join(n)).collect();
    Ok(done)
}

/// The folder's record as the new set will update it (`None`: none is kept), and the earlier
/// outputs that go: listed for the same producer, not in the new set, unchanged, not inputs.
/// What stays of the listed ones is said in `done.kept`.
fn earlier_outputs(
    dir: &Path,
    record_path: Option<&Path>,
    new: &std::collections::BTreeSet<&str>,
    earlier: Earlier,
    done: &mut Committed,
) -> (Option<record::Record>, Vec<String>) {
    let replace = matches!(earlier, Earlier::Replace { .. });
    let Some(path) = record_path else {
        if replace {
            done.warnings.push(format!(
                "no private folder for tuckplot's state (set TUCKPLOT_STATE_DIR or HOME): outputs of earlier runs in {} are not removed",
                dir.display()
            ));
        }
        return (None, Vec::new());
    };
    // A folder our runs never wrote into gets a record only when a plot writes there.
    let mut record = match record::load(path) {
        Some(r) => r,
        None if replace => record::Record::new(),
        None => return (None, Vec::new()),
    };
    let Earlier::Replace { producer, inputs } = earlier else {
        return (Some(record), Vec::new());
    };
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    let mut stale = Vec::new();
    let listed: Vec<(String, record::Written)> = record
        .iter()
        .filter(|(n, w)| w.producer == producer && !new.contains(n.as_str()))
        .map(|(n, w)| (n.clone(), w.clone()))
        .collect();
    for (name, written) in listed {
        let file = dir.join(&name);
        if file.symlink_metadata().is_err() {
            record.remove(&name);
        } else if inputs.iter().any(|i| same(&file, i)) {
            record.remove(&name);
            done.kept
                .push(format!("kept {}: an input of this run", file.display()));
        } else if journal::regular_hash(&file).as_deref() == Some(written.hash.as_str()) {
            stale.push(name);
        } else {
            record.remove(&name);
            done.kept.push(format!(
                "kept {}: changed since an earlier {producer} wrote it",
                file.display()
            ));
        }
    }
    (Some(record), stale)
}

/// The held journal file of a folder.
struct Lock {
    file: std::fs::File,
    path: PathBuf,
}

/// Take the folder's journal, playing back one left by a killed run first (what that found and
/// did not act on is in the returned warnings). The journal is created and locked under a
/// hidden name of its own, then linked into place: it is never visible unlocked, so another run
/// cannot take a live journal for a dead one.
fn lock(dir: &Path) -> Result<(Lock, Committed), OutputError> {
    let path = dir.join(journal::FILE);
    let mut done = Committed::default();
    let busy = || OutputError::Busy {
        dir: dir.to_path_buf(),
    };
    for _ in 0..3 {
        let fresh = dir.join(unpredictable("lock"));
        // The lock's own name is ours to hide: an error names the folder, not it.
        let file = std::fs::OpenOptions::new()
            .read(true)
            .append(true)
            .create_new(true)
            .open(&fresh)
            .map_err(io(dir))?;
        if file.try_lock().is_err() {
            let _ = std::fs::remove_file(&fresh);
            return Err(busy());
        }
        step();
        let placed = std::fs::hard_link(&fresh, &path);
        match placed {
            Ok(()) => {
                let _ = std::fs::remove_file(&fresh);
                let _ = sweep_dead_locks(dir);
                return Ok((Lock { file, path }, done));
            }
            // No hard links here (FAT): the locked file is renamed into place unless a journal
            // is there already.
            Err(e) if e.kind() != std::io::ErrorKind::AlreadyExists && !path.exists() => {
                std::fs::rename(&fresh, &path).map_err(io(&path))?;
                let _ = sweep_dead_locks(dir);
                return Ok((Lock { file, path }, done));
            }
            Err(_) => {
                let _ = std::fs::remove_file(&fresh);
                done.warnings.extend(recover(dir)?);
            }
        }
    }
    Err(busy())
}

/// Remove the lock files of runs killed before their journal was in place (no journal names
/// them): those nobody holds. Called with the folder's journal held.
fn sweep_dead_locks(dir: &Path) -> bool {
    let mut swept = false;
    let Ok(entries) = std::fs::read_dir(dir) else {
        return swept;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        if !(name.starts_with(journal::PREFIX) && name.ends_with(".lock")) {
            continue;
        }
        let path = e.path();
        let regular = path.symlink_metadata().is_ok_and(|m| m.is_file());
        if regular && std::fs::File::open(&path).is_ok_and(|f| f.try_lock().is_ok()) {
            swept |= std::fs::remove_file(&path).is_ok();
        }
    }
    swept
}

/// Play back the journal a killed run of this user's left in `dir`, if any: the folder then
/// holds that run's old set (not committed) or its new set (committed), and no temporary or
/// kept file of it. A journal without the user's seal is moved aside, none of its files
/// touched. Also removes the lock file of a run killed before its journal was in place.
/// Returns what was found and not acted on. Refuses while another run holds the journal.
pub fn recover(dir: &Path) -> Result<Vec<String>, OutputError> {
    let path = dir.join(journal::FILE);
    let meta = match path.symlink_metadata() {
        Ok(m) => m,
        // No journal: at most the lock file of a run killed before it linked its journal.
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            sweep_dead_locks(dir);
            return Ok(Vec::new());
        }
        Err(e) => return Err(io(&path)(e)),
    };
    if let Some(what) = not_regular(&meta) {
        return Err(OutputError::NotARegularFile { path, what });
    }
    let file = std::fs::File::open(&path).map_err(io(&path))?;
    file.try_lock().map_err(|_| OutputError::Busy {
        dir: dir.to_path_buf(),
    })?;
    let mut text = String::new();
    // A journal is a few lines per output; a bigger one is not ours to act on.
    let read = std::io::Read::read_to_string(&mut std::io::Read::take(&file, 4 << 20), &mut text);
    let mut warnings = Vec::new();
    let parsed = match read {
        Ok(_) => journal::parse(&text, Seal::load().as_ref()),
        Err(_) => Err(journal::Foreign::NotAJournal),
    };
    match parsed {
        Ok((entries, committed)) => {
            warnings = journal::recover(dir, &entries, committed).map_err(io(dir))?;
            remove_journal(&path)?;
        }
        // Linked, then killed before a line was written: nothing was done.
        Err(_) if meta.len() == 0 => remove_journal(&path)?,
        Err(why) => {
            let aside = dir.join(unpredictable("foreign-journal"));
            std::fs::rename(&path, &aside).map_err(io(&path))?;
            let why = match why {
                journal::Foreign::NotSealed => {
                    "it does not carry your seal (a copied folder, a shared kit, or another user's)"
                }
                journal::Foreign::NotAJournal => "it is not a journal of this tuckplot",
                journal::Foreign::Malformed => "a line of it names a file that is not ours",
            };
            warnings.push(format!(
                "{} was not played back: {why}; it is kept as {} and no file it names was touched",
                path.display(),
                aside.display()
            ));
        }
    }
    sync_dir(dir)?;
    Ok(warnings)
}

fn remove_journal(path: &Path) -> Result<(), OutputError> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(io(path)(e)),
        _ => Ok(()),
    }
}

fn sync_dir(dir: &Path) -> Result<(), OutputError> {
    std::fs::File::open(dir)
        .and_then(|d| d.sync_all())
        .map_err(io(dir))
}

/// The journal's entries: a temporary name per new file, a backup name (and the hash of what it
/// keeps) per file it replaces or removes; refuses destinations that are not regular files.
fn plan_entries(
    dir: &Path,
    files: &[(String, &[u8])],
    stale: &[String],
) -> Result<Vec<Entry>, OutputError> {
    let mut entries = Vec::with_capacity(files.len() + stale.len());
    let kept = |name: &str| -> Result<Option<(String, String)>, OutputError> {
        let path = dir.join(name);
        match path.symlink_metadata() {
            Ok(m) => match not_regular(&m) {
                Some(what) => Err(OutputError::NotARegularFile { path, what }),
                None => {
                    let bytes = std::fs::read(&path).map_err(io(&path))?;
                    Ok(Some((unpredictable("bak"), seal::sha256_hex(&bytes))))
                }
            },
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(io(&path)(e)),
        }
    };
    for (name, bytes) in files {
        entries.push(Entry {
            target: name.clone(),
            temp: Some(unpredictable("tmp")),
            backup: kept(name)?,
            hash: seal::sha256_hex(bytes),
        });
    }
    for name in stale {
        if let Some(backup) = kept(name)? {
            entries.push(Entry {
                target: name.clone(),
                temp: None,
                backup: Some(backup),
                hash: String::new(),
            });
        }
    }
    Ok(entries)
}

/// Write the journal, the temporaries, then put each in place; returns what a rollback found and
/// left alone.
fn commit_locked(
    dir: &Path,
    lock: &Lock,
    files: &[(String, &[u8])],
    entries: &[Entry],
    seal: Option<&Seal>,
) -> Result<Vec<String>, OutputError> {
    let mut journal_file = &lock.file;
    let journaled = journal_file
        .write_all(journal::render(entries, seal).as_bytes())
        .and_then(|_| lock.file.sync_all());
    if let Err(e) = journaled {
        let _ = std::fs::remove_file(&lock.path);
        return Err(io(&lock.path)(e));
    }
    let placed = (|| {
        for (e, (_, bytes)) in entries.iter().zip(files) {
            let tmp = dir.join(e.temp.as_deref().unwrap_or_default());
            step();
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&tmp)
                .map_err(io(dir))?;
            write_bytes(&mut f, bytes)
                .and_then(|_| f.sync_all())
                .map_err(io(dir))?;
        }
        for e in entries {
            let target = dir.join(&e.target);
            if let Some((b, _)) = &e.backup {
                let kept = dir.join(b);
                step();
                // A hard link keeps the old file while the new one replaces it in one rename;
                // where links are not supported (FAT) the old file steps aside instead.
                if e.temp.is_none() || std::fs::hard_link(&target, &kept).is_err() {
                    step();
                    std::fs::rename(&target, &kept).map_err(io(&target))?;
                }
            }
            if let Some(t) = &e.temp {
                step();
                std::fs::rename(dir.join(t), &target).map_err(io(&target))?;
            }
        }
        sync_dir(dir)?;
        step();
        journal_file
            .write_all(journal::commit_line().as_bytes())
            .and_then(|_| lock.file.sync_all())
            .map_err(io(dir))
    })();
    let committed = placed.is_ok();
    for e in entries {
        if committed && let Some((b, _)) = &e.backup {
            step();
            let _ = std::fs::remove_file(dir.join(b));
        }
    }
    // A rollback that failed keeps its journal, so the next run finishes it.
    let undone = journal::recover(dir, entries, committed).map_err(io(dir));
    if undone.is_ok() {
        step();
        let _ = std::fs::remove_file(&lock.path);
    }
    let _ = sync_dir(dir);
    placed?;
    undone
}

#[cfg(test)]
mod tests;
