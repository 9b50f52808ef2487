//! Writing output files safely: never a partial file in place of a good one.

use std::io::Write;
use std::path::Path;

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
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Write a set of files into `dir` as one step: every file goes to a temporary file first, and
/// only when all are complete are they renamed into place. If any write fails, every temporary
/// file is removed and the folder keeps the files it had.
pub fn write_all_atomic(dir: &Path, files: &[(String, &[u8])]) -> std::io::Result<()> {
    let mut temps: Vec<(std::path::PathBuf, std::path::PathBuf)> = Vec::with_capacity(files.len());
    let staged = (|| {
        for (name, bytes) in files {
            let target = dir.join(name);
            let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
            temps.push((tmp.clone(), target));
            let mut f = std::fs::File::create(&tmp)?;
            f.write_all(bytes)?;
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
    for (tmp, target) in &temps {
        std::fs::rename(tmp, target)?;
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
}
