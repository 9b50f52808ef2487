//! Writing output files safely: never a partial file in place of a good one.
//!
//! Testing hook: with `TUCKPLOT_TEST_DISK_FULL_AFTER=N` in the environment, writes fail with
//! "No space left on device" (ENOSPC) once this process has written N bytes of output, as a
//! full disk would (the bytes up to N are written first, so a partial temporary file exists
//! and must be cleaned up). The integration tests use it to show a failing run leaves the
//! output folder as it was.

use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Bytes of output written by this process (for the disk-full testing hook).
static WRITTEN: AtomicU64 = AtomicU64::new(0);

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

/// Write `bytes` to `path` through a temporary file in the same folder, renamed into place only
/// when complete; on failure the temporary file is removed and `path` is left as it was.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other("the output path names no file"))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        write_bytes(&mut f, bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Write a set of files into `dir` as one step: every file goes to a temporary file first, and
/// only when all are complete are they renamed into place (files they replace step aside as
/// backups until the whole set is in place). If any write or rename fails, every temporary file
/// is removed, the backups are put back, and the folder keeps exactly the files it had.
pub fn write_all_atomic(dir: &Path, files: &[(String, &[u8])]) -> std::io::Result<()> {
    write_all_atomic_with(dir, files, |from, to| std::fs::rename(from, to))
}

/// [`write_all_atomic`] with the rename step given (the tests make it fail half-way).
fn write_all_atomic_with(
    dir: &Path,
    files: &[(String, &[u8])],
    mut rename: impl FnMut(&Path, &Path) -> std::io::Result<()>,
) -> std::io::Result<()> {
    if let Some((name, _)) = files.iter().find(|(name, _)| dir.join(name).is_dir()) {
        return Err(std::io::Error::other(format!(
            "{} is a folder, not a file",
            dir.join(name).display()
        )));
    }
    let mut temps: Vec<(std::path::PathBuf, std::path::PathBuf)> = Vec::with_capacity(files.len());
    let staged = (|| {
        for (name, bytes) in files {
            let target = dir.join(name);
            let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
            temps.push((tmp.clone(), target));
            let mut f = std::fs::File::create(&tmp)?;
            write_bytes(&mut f, bytes)?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        for (tmp, _) in &temps {
            let _ = std::fs::remove_file(tmp);
        }
        return Err(e);
    }
    // Put the set in place: existing files step aside as backups first, so that a rename
    // failing half-way can be rolled back and the folder keeps exactly the files it had.
    let mut moved: Vec<(&std::path::PathBuf, Option<std::path::PathBuf>)> = Vec::new();
    let mut placed = || -> std::io::Result<()> {
        for (tmp, target) in &temps {
            let backup = if target.exists() {
                let name = target.file_name().unwrap_or_default().to_string_lossy();
                let b = dir.join(format!(".{name}.bak-{}", std::process::id()));
                rename(target, &b)?;
                Some(b)
            } else {
                None
            };
            moved.push((target, backup));
            rename(tmp, target)?;
        }
        Ok(())
    };
    if let Err(e) = placed() {
        for (target, backup) in moved.iter().rev() {
            match backup {
                Some(b) => {
                    let _ = std::fs::rename(b, target);
                }
                None => {
                    let _ = std::fs::remove_file(target);
                }
            }
        }
        for (tmp, _) in &temps {
            let _ = std::fs::remove_file(tmp);
        }
        return Err(e);
    }
    for (_, backup) in &moved {
        if let Some(b) = backup {
            let _ = std::fs::remove_file(b);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failing_set_leaves_the_folder_as_it_was() {
        let dir = std::env::temp_dir().join(format!("tuckplot-atomic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("a.txt"), "old").unwrap();
        // The second name is a folder path that cannot be created: the set fails.
        let files: Vec<(String, &[u8])> =
            vec![("a.txt".into(), b"new"), ("missing/b.txt".into(), b"x")];
        assert!(write_all_atomic(&dir, &files).is_err());
        assert_eq!(std::fs::read_to_string(dir.join("a.txt")).unwrap(), "old");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "no temporary file left: {names:?}");
        let ok: Vec<(String, &[u8])> = vec![("a.txt".into(), b"new"), ("c.txt".into(), b"c")];
        write_all_atomic(&dir, &ok).unwrap();
        assert_eq!(std::fs::read_to_string(dir.join("a.txt")).unwrap(), "new");
        assert_eq!(std::fs::read_to_string(dir.join("c.txt")).unwrap(), "c");
    }

    #[test]
    fn a_rename_failing_half_way_is_rolled_back() {
        let dir = std::env::temp_dir().join(format!("tuckplot-rollback-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("a.txt"), "old a").unwrap();
        std::fs::write(dir.join("b.txt"), "old b").unwrap();
        let files: Vec<(String, &[u8])> = vec![
            ("a.txt".into(), b"new a"),
            ("b.txt".into(), b"new b"),
            ("c.txt".into(), b"new c"),
        ];
        // Renames: a aside, a in, b aside, b in, c in. Fail each one in turn.
        for fail_at in 0..5 {
            let mut calls = 0;
            let r = write_all_atomic_with(&dir, &files, |from, to| {
                calls += 1;
                if calls == fail_at + 1 {
                    Err(std::io::Error::other("injected"))
                } else {
                    std::fs::rename(from, to)
                }
            });
            assert!(r.is_err(), "{fail_at}");
            let mut names: Vec<String> = std::fs::read_dir(&dir)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            names.sort();
            assert_eq!(names, ["a.txt", "b.txt"], "{fail_at}");
            assert_eq!(std::fs::read_to_string(dir.join("a.txt")).unwrap(), "old a");
            assert_eq!(std::fs::read_to_string(dir.join("b.txt")).unwrap(), "old b");
        }
        // A target that is a folder is refused before anything is written.
        std::fs::create_dir(dir.join("d")).unwrap();
        let files: Vec<(String, &[u8])> = vec![("a.txt".into(), b"x"), ("d".into(), b"y")];
        assert!(write_all_atomic(&dir, &files).is_err());
        assert_eq!(std::fs::read_to_string(dir.join("a.txt")).unwrap(), "old a");
    }
}
