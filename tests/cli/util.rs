//! A small helper to run the `tuckplot` binary from tests (after ripgrep's `tests/util.rs`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A path relative to the repository root.
pub fn path(rel: &str) -> PathBuf {
    root().join(rel)
}

/// The result of one run of the binary.
pub struct Run {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

impl Run {
    fn from(out: Output) -> Run {
        Run {
            code: out.status.code(),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }

    /// Assert success and return stdout.
    pub fn ok(&self) -> &str {
        assert_eq!(
            self.code,
            Some(0),
            "expected success\nstdout:\n{}\nstderr:\n{}",
            self.stdout,
            self.stderr
        );
        &self.stdout
    }

    /// Assert a user error (exit code 2, no panic) and return stderr.
    pub fn user_error(&self) -> &str {
        assert_eq!(
            self.code,
            Some(2),
            "expected exit code 2\nstdout:\n{}\nstderr:\n{}",
            self.stdout,
            self.stderr
        );
        assert!(
            !self.stderr.contains("panicked"),
            "the binary panicked:\n{}",
            self.stderr
        );
        assert!(
            self.stdout.is_empty(),
            "a failing run printed a result:\n{}",
            self.stdout
        );
        &self.stderr
    }
}

/// Run `tuckplot` with `args` from the repository root.
pub fn tuckplot<I, S>(args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let out = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the tuckplot binary runs");
    Run::from(out)
}

/// `tuckplot inspect FILE [extra..]`.
pub fn inspect(file: &Path, extra: &[&str]) -> Run {
    let mut args: Vec<std::ffi::OsString> = vec!["inspect".into(), file.into()];
    args.extend(extra.iter().map(|s| s.into()));
    tuckplot(args)
}

/// Every `*.toml` in a folder of the repository, sorted.
pub fn tomls(dir: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(path(dir))
        .expect("folder exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// Run `tuckplot` with `args` and extra environment variables.
pub fn tuckplot_env(args: &[&str], env: &[(&str, &str)]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(args)
        .envs(env.iter().copied())
        .current_dir(root())
        .output()
        .expect("the tuckplot binary runs");
    Run::from(out)
}

/// Run `tuckplot` as an unprivileged user (`nobody`, through `setpriv`) when the tests run as
/// root, for whom permissions do not apply; as the current user otherwise.
pub fn tuckplot_unprivileged(args: &[&str]) -> Run {
    let uid = Command::new("id").arg("-u").output().expect("id runs");
    let root_user = String::from_utf8_lossy(&uid.stdout).trim() == "0";
    let out = if root_user {
        Command::new("setpriv")
            .args(["--reuid=65534", "--regid=65534", "--clear-groups"])
            .arg(env!("CARGO_BIN_EXE_tuckplot"))
            .args(args)
            .current_dir(root())
            .output()
            .expect("setpriv (util-linux) runs the binary as nobody")
    } else {
        Command::new(env!("CARGO_BIN_EXE_tuckplot"))
            .args(args)
            .current_dir(root())
            .output()
            .expect("the tuckplot binary runs")
    };
    Run::from(out)
}

/// Every entry of a folder (hidden ones included) with its bytes, sorted by name.
pub fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("folder exists")
        .map(|e| {
            let e = e.expect("entry");
            let bytes = std::fs::read(e.path()).unwrap_or_default();
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

/// A fresh folder for one test, `tag` naming it.
pub fn sandbox(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tuckplot-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A path as an argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The manifest of a plot folder.
pub fn manifest_of(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

/// A fresh folder for one test's outputs, named after `tag` and the process.
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tuckplot-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The steps of a manifest's run order (`front`, `back`, `cut`, ...), in order.
pub fn run_steps(manifest: &serde_json::Value) -> Vec<&str> {
    manifest["run_order"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["step"].as_str().unwrap())
        .collect()
}

/// The file names a manifest lists, in order.
pub fn listed_files(manifest: &serde_json::Value) -> Vec<&str> {
    manifest["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["file"].as_str().unwrap())
        .collect()
}
