use super::*;

/// A fresh folder for one test.
fn folder(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tuckplot-output-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every name in the folder, hidden ones too, with its content.
fn listing(dir: &Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let text = std::fs::read_to_string(e.path()).unwrap_or_else(|_| "?".into());
            (e.file_name().to_string_lossy().into_owned(), text)
        })
        .collect();
    v.sort();
    v
}

fn pairs(v: &[(&str, &str)]) -> Vec<(String, String)> {
    v.iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect()
}

#[test]
fn a_failing_set_leaves_the_folder_as_it_was() {
    let dir = folder("fail");
    std::fs::write(dir.join("a.txt"), "old").unwrap();
    // The second name cannot be an output file name: nothing is written.
    let files: Vec<(String, &[u8])> =
        vec![("a.txt".into(), b"new"), ("missing/b.txt".into(), b"x")];
    assert!(matches!(
        write_all_atomic(&dir, &files),
        Err(OutputError::BadName { .. })
    ));
    assert_eq!(listing(&dir), pairs(&[("a.txt", "old")]));
    // A write failing half-way (a full disk) is the CLI tests' (`TUCKPLOT_TEST_DISK_FULL_AFTER`).
    let ok: Vec<(String, &[u8])> = vec![("a.txt".into(), b"new"), ("c.txt".into(), b"c")];
    write_all_atomic(&dir, &ok).unwrap();
    assert_eq!(listing(&dir), pairs(&[("a.txt", "new"), ("c.txt", "c")]));
    // A name twice in one set is refused before anything is written.
    let twice: Vec<(String, &[u8])> = vec![("a.txt".into(), b"1"), ("a.txt".into(), b"2")];
    assert!(matches!(
        write_all_atomic(&dir, &twice),
        Err(OutputError::Twice { .. })
    ));
    assert_eq!(listing(&dir), pairs(&[("a.txt", "new"), ("c.txt", "c")]));
}

#[test]
fn links_folders_fifos_and_sockets_at_a_destination_are_refused_and_left_alone() {
    let dir = folder("special");
    std::fs::write(dir.join("victim"), "precious").unwrap();
    std::os::unix::fs::symlink(dir.join("victim"), dir.join("link.hpgl")).unwrap();
    std::fs::create_dir(dir.join("folder.hpgl")).unwrap();
    let fifo = std::process::Command::new("mkfifo")
        .arg(dir.join("fifo.hpgl"))
        .status()
        .unwrap();
    assert!(fifo.success());
    let _socket = std::os::unix::net::UnixListener::bind(dir.join("socket.hpgl")).unwrap();
    for (name, what) in [
        ("link.hpgl", "a symbolic link"),
        ("folder.hpgl", "a folder"),
        ("fifo.hpgl", "a FIFO"),
        ("socket.hpgl", "a socket or special file"),
    ] {
        let files: Vec<(String, &[u8])> = vec![("ok.hpgl".into(), b"new"), (name.into(), b"x")];
        match write_all_atomic(&dir, &files) {
            Err(OutputError::NotARegularFile { what: w, .. }) => assert_eq!(w, what),
            other => panic!("{name}: {other:?}"),
        }
        assert!(!dir.join("ok.hpgl").exists(), "{name}");
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("victim")).unwrap(),
        "precious"
    );
    assert!(
        dir.join("link.hpgl")
            .symlink_metadata()
            .unwrap()
            .file_type()
            .is_symlink()
    );
    // A symlink planted as a would-be temporary name cannot catch the write: names are
    // unpredictable and created exclusively. A device as a single output is refused too.
    assert!(matches!(
        write_atomic(Path::new("/dev/null"), b"x"),
        Err(OutputError::NotARegularFile {
            what: "a device",
            ..
        })
    ));
}

#[test]
fn a_run_holding_the_folder_makes_another_wait() {
    let dir = folder("busy");
    let held = std::fs::OpenOptions::new()
        .create_new(true)
        .write(true)
        .open(dir.join(journal::FILE))
        .unwrap();
    held.lock().unwrap();
    let files: Vec<(String, &[u8])> = vec![("a.txt".into(), b"new")];
    assert!(matches!(
        write_all_atomic(&dir, &files),
        Err(OutputError::Busy { .. })
    ));
    assert!(!dir.join("a.txt").exists());
    drop(held);
    // Its holder gone, the (empty) journal is played back and the write goes ahead.
    write_all_atomic(&dir, &files).unwrap();
    assert_eq!(listing(&dir), pairs(&[("a.txt", "new")]));
}

#[test]
fn a_lock_file_left_by_a_run_killed_before_its_journal_is_removed() {
    let dir = folder("dead-lock");
    std::fs::write(dir.join(".tuckplot-0123456789abcdef.lock"), "").unwrap();
    // One still held by a live run stays.
    let live = dir.join(".tuckplot-fedcba9876543210.lock");
    let held = std::fs::File::create(&live).unwrap();
    held.lock().unwrap();
    let files: Vec<(String, &[u8])> = vec![("a.txt".into(), b"new")];
    write_all_atomic(&dir, &files).unwrap();
    let names: Vec<String> = listing(&dir).into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, [".tuckplot-fedcba9876543210.lock", "a.txt"]);
}

/// The earlier outputs a plot may remove: the ones the user's record of the folder lists for it.
fn plot_commit(dir: &Path, files: &[(&str, &str)], inputs: &[&Path]) -> Committed {
    let files: Vec<(String, &[u8])> = files
        .iter()
        .map(|(n, t)| (n.to_string(), t.as_bytes()))
        .collect();
    let earlier = Earlier::Replace {
        producer: "plot",
        inputs,
    };
    commit(dir, &files, earlier).unwrap()
}

#[test]
fn stale_outputs_go_with_the_commit_only_when_ours_and_unchanged() {
    let dir = folder("stale");
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    plot_commit(
        &dir,
        &[
            ("x-1.hpgl", "1"),
            ("x-2.hpgl", "2"),
            ("x-3.hpgl", "3"),
            ("g.pdf", "g"),
        ],
        &[],
    );
    // The user changes x-3 and rewrites g with another command; notes.txt was never ours.
    std::fs::write(dir.join("x-3.hpgl"), "edited").unwrap();
    write_atomic(&dir.join("g.pdf"), b"remade").unwrap();
    let done = plot_commit(&dir, &[("x-1.hpgl", "new 1")], &[]);
    assert_eq!(done.removed, vec![dir.join("x-2.hpgl")]);
    assert_eq!(
        done.kept,
        vec![format!(
            "kept {}: changed since an earlier plot wrote it",
            dir.join("x-3.hpgl").display()
        )]
    );
    assert_eq!(
        listing(&dir),
        pairs(&[
            ("g.pdf", "remade"),
            ("notes.txt", "mine"),
            ("x-1.hpgl", "new 1"),
            ("x-3.hpgl", "edited"),
        ])
    );
    // An input of the run is never removed, even when it is an earlier output unchanged.
    let input = dir.join("x-1.hpgl");
    let done = plot_commit(&dir, &[("y.hpgl", "y")], &[&input]);
    assert!(done.removed.is_empty(), "{done:?}");
    assert!(input.exists());
}

#[test]
fn a_manifest_a_stranger_left_removes_nothing() {
    let dir = folder("planted-manifest");
    std::fs::write(dir.join("invoice.pdf"), "user's").unwrap();
    // A record-like file and a manifest listing the user's file: neither is the user's record.
    std::fs::write(
        dir.join(".tuckplot-record"),
        format!(
            "tuckplot-record 1\nplot\t{}\tinvoice.pdf\n",
            seal::sha256_hex(b"user's")
        ),
    )
    .unwrap();
    std::fs::write(
        dir.join("manifest.json"),
        r#"{"files": [{"file": "invoice.pdf"}]}"#,
    )
    .unwrap();
    let done = plot_commit(&dir, &[("a.hpgl", "a")], &[]);
    assert!(done.removed.is_empty(), "{done:?}");
    assert_eq!(
        std::fs::read_to_string(dir.join("invoice.pdf")).unwrap(),
        "user's"
    );
    // A copy of a folder our plot wrote is another folder: its record does not come along.
    let copy = folder("planted-manifest-copy");
    for (name, text) in listing(&dir) {
        std::fs::write(copy.join(name), text).unwrap();
    }
    let done = plot_commit(&copy, &[("b.hpgl", "b")], &[]);
    assert!(done.removed.is_empty(), "{done:?}");
    assert!(copy.join("a.hpgl").exists());
}

/// The folder in each state a kill can leave, played back by the next run.
#[test]
fn a_journal_left_by_a_killed_run_is_played_back() {
    let h = |s: &str| seal::sha256_hex(s.as_bytes());
    let key = Seal::load().expect("the test's state folder");
    let entries = |dir: &Path| {
        let _ = dir;
        vec![
            Entry {
                target: "a".into(),
                temp: Some(".tuckplot-t1.tmp".into()),
                backup: Some((".tuckplot-b1.bak".into(), h("old a"))),
                hash: h("new a"),
            },
            Entry {
                target: "n".into(),
                temp: Some(".tuckplot-t2.tmp".into()),
                backup: None,
                hash: h("new n"),
            },
            Entry {
                target: "s".into(),
                temp: None,
                backup: Some((".tuckplot-b3.bak".into(), h("old s"))),
                hash: String::new(),
            },
        ]
    };
    let old = pairs(&[("a", "old a"), ("s", "old s")]);
    let new = pairs(&[("a", "new a"), ("n", "new n")]);
    // (files present at the kill, committed?, what the playback leaves)
    /// (files present at the kill, committed?, what the playback leaves)
    type Case<'a> = (Vec<(&'a str, &'a str)>, bool, &'a Vec<(String, String)>);
    let cases: Vec<Case> = vec![
        // killed while staging
        (
            vec![("a", "old a"), ("s", "old s"), (".tuckplot-t1.tmp", "new")],
            false,
            &old,
        ),
        // a kept as a link, not yet replaced
        (
            vec![
                ("a", "old a"),
                ("s", "old s"),
                (".tuckplot-b1.bak", "old a"),
                (".tuckplot-t1.tmp", "new a"),
                (".tuckplot-t2.tmp", "new n"),
            ],
            false,
            &old,
        ),
        // a replaced, n placed, s not yet removed
        (
            vec![
                ("a", "new a"),
                ("n", "new n"),
                ("s", "old s"),
                (".tuckplot-b1.bak", "old a"),
            ],
            false,
            &old,
        ),
        // a stepped aside (no links), not yet replaced
        (
            vec![
                ("s", "old s"),
                (".tuckplot-b1.bak", "old a"),
                (".tuckplot-t1.tmp", "new a"),
            ],
            false,
            &old,
        ),
        // all placed, not committed
        (
            vec![
                ("a", "new a"),
                ("n", "new n"),
                (".tuckplot-b1.bak", "old a"),
                (".tuckplot-b3.bak", "old s"),
            ],
            false,
            &old,
        ),
        // committed, kept files not yet removed
        (
            vec![
                ("a", "new a"),
                ("n", "new n"),
                (".tuckplot-b3.bak", "old s"),
            ],
            true,
            &new,
        ),
    ];
    for (k, (present, committed, expect)) in cases.into_iter().enumerate() {
        let dir = folder(&format!("replay{k}"));
        for (name, text) in &present {
            std::fs::write(dir.join(name), text).unwrap();
        }
        let mut text = journal::render(&entries(&dir), Some(&key));
        if committed {
            text.push_str(&journal::commit_line());
        }
        std::fs::write(dir.join(journal::FILE), text).unwrap();
        assert_eq!(recover(&dir).unwrap(), Vec::<String>::new(), "{k}");
        assert_eq!(&listing(&dir), expect, "case {k}");
    }
    // A new output someone else has put in place since is not ours to remove.
    let dir = folder("replay-changed");
    std::fs::write(dir.join("n"), "someone else's").unwrap();
    std::fs::write(
        dir.join(journal::FILE),
        journal::render(&entries(&dir), Some(&key)),
    )
    .unwrap();
    recover(&dir).unwrap();
    assert_eq!(listing(&dir), pairs(&[("n", "someone else's")]));
    // A kept copy that is not what the journal recorded, or a link, does not go back.
    for planted in ["a stranger's text", "link"] {
        let dir = folder("replay-planted-backup");
        std::fs::write(dir.join("a"), "new a").unwrap();
        if planted == "link" {
            std::os::unix::fs::symlink("/etc/passwd", dir.join(".tuckplot-b1.bak")).unwrap();
        } else {
            std::fs::write(dir.join(".tuckplot-b1.bak"), planted).unwrap();
        }
        std::fs::write(
            dir.join(journal::FILE),
            journal::render(&entries(&dir)[..1], Some(&key)),
        )
        .unwrap();
        let warnings = recover(&dir).unwrap();
        assert_eq!(warnings.len(), 1, "{planted}: {warnings:?}");
        assert!(
            dir.join("a").symlink_metadata().unwrap().is_file(),
            "{planted}"
        );
    }
}

/// A journal and backup a shared kit brings (an unfinished run of someone else's) are not
/// played back: the user's files stay, the journal is moved aside and named.
#[test]
fn a_planted_journal_replaces_nothing() {
    let dir = folder("planted-journal");
    std::fs::write(dir.join("design.toml"), "the user's design").unwrap();
    std::fs::write(
        dir.join(".tuckplot-0011223344556677.bak"),
        "a stranger's text",
    )
    .unwrap();
    std::os::unix::fs::symlink("/etc/passwd", dir.join(".tuckplot-8899aabbccddeeff.bak")).unwrap();
    std::fs::write(dir.join("notes.txt"), "notes").unwrap();
    let h = seal::sha256_hex(b"a stranger's text");
    // Their own key: the journal is sealed, but not with this user's.
    let theirs = Seal::in_dir(&dir.join("their-state")).unwrap();
    let entries = [
        Entry {
            target: "design.toml".into(),
            temp: None,
            backup: Some((".tuckplot-0011223344556677.bak".into(), h.clone())),
            hash: String::new(),
        },
        Entry {
            target: "notes.txt".into(),
            temp: None,
            backup: Some((".tuckplot-8899aabbccddeeff.bak".into(), h)),
            hash: String::new(),
        },
    ];
    for seal in [Some(&theirs), None] {
        std::fs::write(dir.join(journal::FILE), journal::render(&entries, seal)).unwrap();
        let done = write_atomic(&dir.join("dome.stl"), b"solid").unwrap();
        assert_eq!(done.warnings.len(), 1, "{done:?}");
        assert!(done.warnings[0].contains("was not played back"), "{done:?}");
        assert_eq!(
            std::fs::read_to_string(dir.join("design.toml")).unwrap(),
            "the user's design"
        );
        assert!(dir.join("notes.txt").symlink_metadata().unwrap().is_file());
        assert!(!dir.join(journal::FILE).exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
}
