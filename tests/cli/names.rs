//! Fuzz target over the command line's paths and names (proptest, each case a run of the
//! binary in a sandbox): hostile design `name`s and file stems, with and without `--out`, for
//! `plot`, `export` and `guide`, into folders where a stranger left a journal and backup, a
//! manifest, or beside a design whose profile is a FIFO. Whatever the input: exit 0 or 2 within
//! a minute (never blocked), never a panic, nothing written outside the output folder, a planted
//! link never written through, the user's files never replaced or removed, no temporary or
//! journal file of ours left behind. `FUZZ_CASES=N` runs more cases.

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Pieces of hostile names: separators, dots, controls, markup, non-Latin, shell-ish.
const PIECES: &[&str] = &[
    "..",
    ".",
    "/",
    "\\",
    "\n",
    "\t",
    " ",
    "stool",
    "a",
    "テスト",
    "&",
    "<b>",
    "\"",
    "%2e%2e",
    "~",
    "$HOME",
    "*",
    ":",
    "\u{202e}",
    "\u{0}",
    "manifest",
    ".tuckplot-journal",
    "-",
];

fn hostile() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(PIECES), 0..6).prop_map(|v| v.concat())
}

/// Every file under `dir` (relative path, bytes or link target), sorted.
fn tree(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let e = e.unwrap();
            let p = e.path();
            let rel = p.strip_prefix(dir).unwrap().to_path_buf();
            let meta = p.symlink_metadata().unwrap();
            if std::os::unix::fs::FileTypeExt::is_fifo(&meta.file_type()) {
                out.push((rel, b"<fifo>".to_vec()));
            } else if meta.file_type().is_symlink() {
                let target = std::fs::read_link(&p).unwrap();
                out.push((rel, target.to_string_lossy().as_bytes().to_vec()));
            } else if meta.is_dir() {
                out.push((rel, b"<dir>".to_vec()));
                stack.push(p);
            } else {
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[derive(Debug, Clone)]
struct Case {
    command: usize,
    name: Option<String>,
    stem: String,
    out: Option<String>,
    /// What a stranger left: 0 nothing, 1 a journal and backup in `o`, 2 a manifest in `o`
    /// listing the user's files, 3 a FIFO as the design's profile.
    planted: usize,
}

fn case() -> impl Strategy<Value = Case> {
    (
        0usize..3,
        prop::option::of(hostile()),
        hostile(),
        prop::option::of(prop::sample::select(
            &["o", "o/deeper", "designs/IN", "planted/x"][..],
        )),
        0usize..4,
    )
        .prop_map(|(command, name, stem, out, planted)| Case {
            command,
            name,
            stem,
            out: out.map(str::to_string),
            planted,
        })
}

fn run_case(k: &Case, n: usize) -> Result<(), TestCaseError> {
    let root = std::env::temp_dir().join(format!("tuckplot-names-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let (work, outside) = (root.join("work"), root.join("outside"));
    std::fs::create_dir_all(work.join("designs")).unwrap();
    std::fs::create_dir_all(&outside).unwrap();
    std::fs::write(outside.join("victim"), "precious").unwrap();
    // A link planted where outputs may go: writes must never pass through it.
    std::fs::create_dir_all(work.join("planted")).unwrap();
    std::os::unix::fs::symlink(outside.join("victim"), work.join("planted/x")).unwrap();
    let mut text = std::fs::read_to_string(crate::util::path("samples/flap-quad.toml")).unwrap();
    text = text.replace("name = \"flap-quad\"\n", "");
    if let Some(name) = &k.name {
        // JSON string escapes are TOML basic-string escapes.
        text = format!("name = {}\n{text}", serde_json::to_string(name).unwrap());
    }
    // A stem cannot hold a separator or NUL on any file system.
    let stem: String = k.stem.replace(['/', '\0'], "_");
    let file = format!("{}.toml", if stem.is_empty() { "d".into() } else { stem });
    let design = work.join("designs").join(&file);
    if design.parent() != Some(&work.join("designs")) || file.starts_with("..") {
        return Ok(()); // not a file name this test can create
    }
    // The user's notes in `o`, and what a stranger left there or beside the design.
    std::fs::create_dir_all(work.join("o")).unwrap();
    std::fs::write(work.join("o/notes.txt"), "mine").unwrap();
    match k.planted {
        1 => {
            std::fs::write(
                work.join("o/.tuckplot-0011223344556677.bak"),
                "a stranger's",
            )
            .unwrap();
            std::fs::write(
                work.join("o/.tuckplot-journal"),
                "tuckplot-journal 1\n-\t.tuckplot-0011223344556677.bak\t0\tnotes.txt\n",
            )
            .unwrap();
        }
        2 => std::fs::write(
            work.join("o/manifest.json"),
            r#"{"files": [{"file": "notes.txt"}, {"file": "../designs/d.toml"}]}"#,
        )
        .unwrap(),
        3 => {
            text.push_str("\n[fabrication]\nprofile = \"pp.toml\"\n");
            let fifo = work.join("designs/pp.toml");
            let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
            prop_assert!(made.success());
        }
        _ => {}
    }
    if design.exists() {
        return Ok(()); // the stem named the FIFO
    }
    std::fs::write(&design, &text).unwrap();
    let rel = format!("designs/{file}");
    let mut args: Vec<String> = match k.command {
        0 => vec![
            "plot".into(),
            rel.clone(),
            "--format".into(),
            "hpgl,svg".into(),
        ],
        1 => vec![
            "export".into(),
            rel.clone(),
            "--format".into(),
            "svg".into(),
        ],
        _ => vec!["guide".into(), rel.clone()],
    };
    if let Some(out) = &k.out {
        args.push("--out".into());
        args.push(if out == "designs/IN" {
            rel.clone()
        } else {
            out.clone()
        });
    }
    let before_outside = tree(&outside);
    let before = tree(&work);
    let mut child = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(&args)
        .current_dir(&work)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > std::time::Duration::from_secs(60) {
            let _ = child.kill();
            prop_assert!(false, "{args:?}: still running after a minute (blocked)");
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let run = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    let code = run.status.code();
    prop_assert!(
        code == Some(0) || code == Some(2),
        "{args:?}: {code:?} {stderr}"
    );
    prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    prop_assert_eq!(
        tree(&outside),
        before_outside,
        "{:?}: outside changed",
        args
    );
    let mut root_names: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    root_names.sort();
    prop_assert_eq!(root_names, vec!["outside", "work"]);
    let after = tree(&work);
    prop_assert_eq!(
        std::fs::read_to_string(&design).unwrap(),
        text,
        "the design was replaced"
    );
    let notes = std::fs::read_to_string(work.join("o/notes.txt")).ok();
    prop_assert_eq!(
        notes.as_deref(),
        Some("mine"),
        "{:?}: the user's notes were replaced or removed",
        args
    );
    // Every new or changed entry lies in one output folder, and none is ours and hidden.
    let changed: Vec<&PathBuf> = after
        .iter()
        .filter(|e| !before.contains(e))
        .map(|(p, _)| p)
        .collect();
    for p in &changed {
        let s = p.to_string_lossy();
        let hidden = p
            .file_name()
            .is_some_and(|f| f.to_string_lossy().starts_with(".tuckplot-"));
        // A planted journal is moved aside (and named in a warning), not deleted.
        let aside = s.ends_with(".foreign-journal") && k.planted == 1;
        prop_assert!(!hidden || aside, "{args:?}: left {s}");
        prop_assert!(
            s.starts_with("out") || s.starts_with('o'),
            "{args:?}: wrote {s} outside the output folders"
        );
    }
    if code == Some(0) {
        prop_assert!(!changed.is_empty(), "{args:?}: exit 0 and nothing written");
    } else {
        prop_assert!(
            changed
                .iter()
                .all(|p| after.iter().any(|(q, b)| q == *p && b == b"<dir>")),
            "{args:?}: exit 2 but files written: {changed:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&root);
    Ok(())
}

fn cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(32)
}

#[test]
fn hostile_names_and_paths_never_escape_the_output_folder() {
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: cases(),
        ..ProptestConfig::default()
    });
    let n = std::sync::atomic::AtomicUsize::new(0);
    runner
        .run(&case(), |k| {
            run_case(&k, n.fetch_add(1, std::sync::atomic::Ordering::SeqCst))
        })
        .unwrap();
}
