//! Writing output files: every command's one path onto the disk. A set of files lands whole or
//! not at all, through a journal in the output folder (see [`journal`] and the README's
//! "Writing files"):
//!
//! 1. the folder is locked (its journal file, created exclusively and held with `flock`); a
//!    journal left by a killed run is played back first (rolled back, or finished if committed);
//! 2. destinations that are not regular files (symlinks, folders, FIFOs, devices) are refused;
//! 3. the journal is written and synced, then each new file is created exclusively (`O_EXCL`)
//!    under an unpredictable hidden name, written and synced;
//! 4. each file it replaces is kept as a hard link (renamed aside where links are not
//!    supported), then the new file is renamed over it, so every output is at each instant
//!    either its old or its new content;
//! 5. the journal is marked committed, the kept files are removed and the journal goes.
//!
//! Testing hooks: `TUCKPLOT_TEST_DISK_FULL_AFTER=N` makes writes fail with ENOSPC once this
//! process has written N bytes (after writing up to N, so a partial temporary exists);
//! `TUCKPLOT_TEST_KILL_AT_STEP=K` aborts the process (no cleanup runs, as with SIGKILL) just
//! before the K-th step that changes the folder from the journal's link into place on
//! (1-based).

pub mod journal;

use journal::Entry;
use std::hash::{BuildHasher, Hasher};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Why a set of files could not be written (the folder is then as it was).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{path} is {what}, not a regular file: refusing to write over it")]
    NotARegularFile { path: PathBuf, what: &'static str },
    #[error(
        "another tuckplot run is writing into {dir} (it holds {dir}/{}); try again when it is done",
        journal::FILE
    )]
    Busy { dir: PathBuf },
    #[error("{name:?} cannot be an output file name")]
    BadName { name: String },
    #[error("{name} is twice in one set of outputs")]
    Twice { name: String },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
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

/// Write `bytes` to `path`: a set of one file in its folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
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
    commit(dir, &[(name, bytes)], |_| Vec::new())
}

/// Write a set of files into `dir` as one step (see the module's rule).
pub fn write_all_atomic(dir: &Path, files: &[(String, &[u8])]) -> Result<(), OutputError> {
    commit(dir, files, |_| Vec::new())
}

/// Write `files` into `dir` and remove the outputs of an earlier run that this one does not make
/// again, as one step: afterwards the folder holds the old set or the new one, never a mix.
/// `earlier` names those outputs; it reads the folder once it is locked and played back (names
/// the new set also has are kept).
pub fn commit(
    dir: &Path,
    files: &[(String, &[u8])],
    earlier: impl FnOnce(&Path) -> Vec<String>,
) -> Result<(), OutputError> {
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
    let lock = lock(dir)?;
    let stale: Vec<String> = earlier(dir)
        .into_iter()
        .filter(|n| journal::plain(n) && !n.starts_with(journal::PREFIX) && n != journal::FILE)
        .filter(|n| !seen.contains(n.as_str()))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    // Until the journal is complete nothing else is written: a failure there leaves no trace.
    let entries = match plan_entries(dir, files, &stale) {
        Ok(entries) => entries,
        Err(e) => {
            let _ = std::fs::remove_file(&lock.path);
            return Err(e);
        }
    };
    let result = commit_locked(dir, &lock, files, &entries);
    drop(lock);
    result
}

/// The held journal file of a folder.
struct Lock {
    file: std::fs::File,
    path: PathBuf,
}

/// Take the folder's journal, playing back one left by a killed run first. The journal is
/// created and locked under a hidden name of its own, then linked into place: it is never
/// visible unlocked, so another run cannot take a live journal for a dead one.
fn lock(dir: &Path) -> Result<Lock, OutputError> {
    let path = dir.join(journal::FILE);
    for _ in 0..3 {
        let fresh = dir.join(unpredictable("lock"));
        let file = std::fs::OpenOptions::new()
            .read(true)
            .append(true)
            .create_new(true)
            .open(&fresh)
            .map_err(io(&fresh))?;
        if file.try_lock().is_err() {
            let _ = std::fs::remove_file(&fresh);
            return Err(OutputError::Busy {
                dir: dir.to_path_buf(),
            });
        }
        step();
        let placed = std::fs::hard_link(&fresh, &path);
        match placed {
            Ok(()) => {
                let _ = std::fs::remove_file(&fresh);
                let _ = sweep_dead_locks(dir);
                return Ok(Lock { file, path });
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let _ = std::fs::remove_file(&fresh);
                recover(dir)?;
            }
            // No hard links here (FAT): the locked file is renamed into place unless a journal
            // is there already.
            Err(_) if !path.exists() => {
                std::fs::rename(&fresh, &path).map_err(io(&path))?;
                let _ = sweep_dead_locks(dir);
                return Ok(Lock { file, path });
            }
            Err(_) => {
                let _ = std::fs::remove_file(&fresh);
                recover(dir)?;
            }
        }
    }
    Err(OutputError::Busy {
        dir: dir.to_path_buf(),
    })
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

/// Play back the journal a killed run left in `dir`, if any: the folder then holds that run's
/// old set (not committed) or its new set (committed), and no temporary or kept file of it.
/// Also removes the lock file of a run killed before its journal was in place. Returns whether
/// there was anything to play back or remove. Refuses while another run holds the journal.
pub fn recover(dir: &Path) -> Result<bool, OutputError> {
    let path = dir.join(journal::FILE);
    let meta = match path.symlink_metadata() {
        Ok(m) => m,
        // No journal: at most the lock file of a run killed before it linked its journal.
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(sweep_dead_locks(dir)),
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
    std::io::Read::read_to_string(&mut std::io::Read::take(&file, 4 << 20), &mut text)
        .map_err(io(&path))?;
    let (entries, committed) = journal::parse(&text);
    journal::recover(dir, &entries, committed).map_err(io(dir))?;
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io(&path)(e)),
        _ => {}
    }
    sync_dir(dir)?;
    Ok(true)
}

fn sync_dir(dir: &Path) -> Result<(), OutputError> {
    std::fs::File::open(dir)
        .and_then(|d| d.sync_all())
        .map_err(io(dir))
}

/// The journal's entries: a temporary name per new file, a backup name per file it replaces or
/// removes; refuses destinations that are not regular files.
fn plan_entries(
    dir: &Path,
    files: &[(String, &[u8])],
    stale: &[String],
) -> Result<Vec<Entry>, OutputError> {
    let mut entries = Vec::with_capacity(files.len() + stale.len());
    let present = |name: &str| -> Result<bool, OutputError> {
        let path = dir.join(name);
        match path.symlink_metadata() {
            Ok(m) => match not_regular(&m) {
                Some(what) => Err(OutputError::NotARegularFile { path, what }),
                None => Ok(true),
            },
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
            Err(e) => Err(io(&path)(e)),
        }
    };
    for (name, bytes) in files {
        entries.push(Entry {
            target: name.clone(),
            temp: Some(unpredictable("tmp")),
            backup: present(name)?.then(|| unpredictable("bak")),
            hash: journal::fnv1a(bytes),
        });
    }
    for name in stale {
        if present(name)? {
            entries.push(Entry {
                target: name.clone(),
                temp: None,
                backup: Some(unpredictable("bak")),
                hash: 0,
            });
        }
    }
    Ok(entries)
}

fn commit_locked(
    dir: &Path,
    lock: &Lock,
    files: &[(String, &[u8])],
    entries: &[Entry],
) -> Result<(), OutputError> {
    let mut journal_file = &lock.file;
    let journaled = journal_file
        .write_all(journal::render(entries).as_bytes())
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
                .map_err(io(&tmp))?;
            write_bytes(&mut f, bytes)
                .and_then(|_| f.sync_all())
                .map_err(io(&tmp))?;
        }
        for e in entries {
            let target = dir.join(&e.target);
            if let Some(b) = &e.backup {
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
            .map_err(io(&lock.path))
    })();
    let committed = placed.is_ok();
    for e in entries {
        if committed && let Some(b) = &e.backup {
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
    placed.and(undone)
}

#[cfg(test)]
mod tests;
