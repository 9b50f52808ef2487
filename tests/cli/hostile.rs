//! A stranger's files (issue 26): planted journals and manifests, FIFOs and devices as inputs,
//! profiles named by a design outside its folder, searches and drawings past their budgets,
//! standard error and output that fail. Each case runs the binary in a folder of its own.

use super::util::{path, s, sandbox, tuckplot};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Run the binary with a deadline: a run that blocks (on a FIFO) is killed and fails the test
/// instead of hanging it. Returns (exit code, stdout, stderr).
fn within(args: &[&str], limit: Duration) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(args)
        .current_dir(super::util::root())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            let out = child.wait_with_output().unwrap();
            return (
                out.status.code(),
                String::from_utf8_lossy(&out.stdout).into_owned(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            );
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{args:?} still running after {limit:?}: it blocked");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn mkfifo(p: &Path) {
    assert!(Command::new("mkfifo").arg(p).status().unwrap().success());
}

#[test]
fn a_planted_journal_and_backup_replace_no_file() {
    let dir = sandbox("hostile-journal");
    std::fs::write(dir.join("dome.toml"), "the user's design").unwrap();
    std::fs::write(dir.join("notes.txt"), "notes").unwrap();
    std::fs::write(
        dir.join(".tuckplot-0011223344556677.bak"),
        "a stranger's text",
    )
    .unwrap();
    std::os::unix::fs::symlink("/etc/passwd", dir.join(".tuckplot-8899aabbccddeeff.bak")).unwrap();
    // The journal of version 1 as a kit would carry it, and the same lines in today's format
    // without a seal: neither is played back.
    for journal in [
        "tuckplot-journal 1\n-\t.tuckplot-0011223344556677.bak\t0\tdome.toml\n-\t.tuckplot-8899aabbccddeeff.bak\t0\tnotes.txt\n".to_string(),
        format!(
            "tuckplot-journal 2\n-\t.tuckplot-0011223344556677.bak\t{h}\t-\tdome.toml\n-\t.tuckplot-8899aabbccddeeff.bak\t{h}\t-\tnotes.txt\nseal {}\n",
            "0".repeat(64),
            h = "a".repeat(64)
        ),
    ] {
        std::fs::write(dir.join(".tuckplot-journal"), journal).unwrap();
        let out = dir.join("dome.stl");
        let (code, stdout, stderr) = within(
            &["export", "samples/dome.toml", "--format", "stl", "--out", s(&out)],
            Duration::from_secs(60),
        );
        assert_eq!(code, Some(0), "{stderr}");
        assert!(stdout.contains("wrote"), "{stdout}");
        assert!(stderr.contains("was not played back"), "{stderr}");
        assert_eq!(
            std::fs::read_to_string(dir.join("dome.toml")).unwrap(),
            "the user's design"
        );
        assert!(dir.join("notes.txt").symlink_metadata().unwrap().is_file());
        assert!(!dir.join(".tuckplot-journal").exists());
    }
}

#[test]
fn plot_removes_only_its_own_unchanged_outputs_and_says_so() {
    let dir = sandbox("hostile-stale");
    let out = dir.join("out");
    let o = s(&out);
    tuckplot(["plot", "samples/dome.toml", "--guide", "--out", o]).ok();
    // The user remakes the guide on letter paper: the next plain plot keeps it.
    tuckplot([
        "guide",
        "samples/dome.toml",
        "--paper",
        "letter",
        "--out",
        &format!("{o}/dome-guide.pdf"),
    ])
    .ok();
    let letter = std::fs::read(out.join("dome-guide.pdf")).unwrap();
    let run = tuckplot(["plot", "samples/dome.toml", "--format", "hpgl", "--out", o]);
    let stdout = run.ok();
    assert_eq!(std::fs::read(out.join("dome-guide.pdf")).unwrap(), letter);
    // The DXF and PDF jobs of the first plot go, each named.
    for stem in ["dome-front", "dome-back", "dome-cut"] {
        for ext in ["dxf", "pdf"] {
            let f = out.join(format!("{stem}.{ext}"));
            assert!(!f.exists(), "{f:?}");
            assert!(
                stdout.contains(&format!("removed {}", f.display())),
                "{stdout}"
            );
        }
    }
    assert!(!stdout.contains("dome-guide.pdf"), "{stdout}");
    // A manifest someone else left lists the user's invoice and a design ending in .svg.
    let kit = dir.join("kit");
    std::fs::create_dir_all(&kit).unwrap();
    std::fs::write(kit.join("invoice.pdf"), "the user's invoice").unwrap();
    std::fs::copy(path("samples/dome.toml"), kit.join("dome-front.svg")).unwrap();
    std::fs::write(
        kit.join("manifest.json"),
        r#"{"files": [{"file": "invoice.pdf"}, {"file": "dome-front.svg"}]}"#,
    )
    .unwrap();
    tuckplot([
        "plot",
        "samples/dome.toml",
        "--format",
        "hpgl",
        "--out",
        s(&kit),
    ])
    .ok();
    assert!(kit.join("invoice.pdf").exists() && kit.join("dome-front.svg").exists());
    // The design itself, saved over an earlier plot's `dome-front.svg` and plotted from there:
    // an input (and changed since), it stays.
    let own = dir.join("own");
    tuckplot([
        "plot",
        "samples/dome.toml",
        "--format",
        "svg",
        "--out",
        s(&own),
    ])
    .ok();
    let design = own.join("dome-front.svg");
    std::fs::copy(path("samples/dome.toml"), &design).unwrap();
    let run = tuckplot(["plot", s(&design), "--format", "hpgl", "--out", s(&own)]);
    run.ok();
    assert_eq!(
        std::fs::read_to_string(&design).unwrap(),
        std::fs::read_to_string(path("samples/dome.toml")).unwrap()
    );
    assert!(run.stderr.contains("kept"), "{}", run.stderr);
    assert!(!own.join("dome-back.svg").exists());
}

#[test]
fn fifos_devices_and_proc_are_refused_without_blocking() {
    let dir = sandbox("hostile-fifo");
    let fifo = dir.join("design.toml");
    mkfifo(&fifo);
    let limit = Duration::from_secs(60);
    for args in [
        vec!["inspect", s(&fifo)],
        vec!["plot", s(&fifo), "--out", s(&dir)],
        vec!["profiles", "show", s(&fifo)],
        vec!["testcut", "--device", s(&fifo), "--out", s(&dir)],
        vec!["inspect", "/proc/self/status"],
        vec![
            "plot",
            "samples/dome.toml",
            "--profile",
            "/dev/zero",
            "--out",
            s(&dir),
        ],
    ] {
        let (code, _, stderr) = within(&args, limit);
        assert_eq!(code, Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains("not a regular file"), "{args:?}: {stderr}");
    }
    // A design naming a FIFO beside it as its profile.
    let kit = sandbox("hostile-fifo-kit");
    mkfifo(&kit.join("pp.toml"));
    let mut design = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    design.push_str("\n[fabrication]\nprofile = \"pp.toml\"\n");
    std::fs::write(kit.join("d.toml"), design.clone()).unwrap();
    let (code, _, stderr) = within(
        &["plot", s(&kit.join("d.toml")), "--out", s(&kit.join("o"))],
        limit,
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("a FIFO"), "{stderr}");
    // ... or a symbolic link beside it (to any file of the reader's).
    let linked = sandbox("hostile-link-kit");
    std::os::unix::fs::symlink("/etc/passwd", linked.join("pp.toml")).unwrap();
    std::fs::write(linked.join("d.toml"), design).unwrap();
    let (code, _, stderr) = within(
        &[
            "plot",
            s(&linked.join("d.toml")),
            "--out",
            s(&linked.join("o")),
        ],
        limit,
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("is a symbolic link"), "{stderr}");
    assert!(!linked.join("o").exists());
}

#[test]
fn a_full_or_closed_standard_error_stops_nothing() {
    let dir = sandbox("hostile-stderr");
    // The stool on 300 mm sheets has notes for stderr; /dev/full fails every write.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args([
            "plot",
            "samples/stool.toml",
            "--sheet",
            "300x300",
            "--out",
            s(&dir),
        ])
        .current_dir(super::util::root())
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(dir.join("manifest.json").exists());
    // The report of inspect to a closed standard output went nowhere: an error (exit 1).
    let closed = Command::new("sh")
        .args(["-c", "exec \"$0\" inspect samples/dome.toml >&-"])
        .arg(env!("CARGO_BIN_EXE_tuckplot"))
        .current_dir(super::util::root())
        .output()
        .unwrap();
    assert_eq!(closed.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&closed.stderr).contains("standard output"));
    // /dev/null opened read-write (as Python's DEVNULL and Rust's Stdio::null do) is not closed.
    let null = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["inspect", "samples/dome.toml"])
        .current_dir(super::util::root())
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert_eq!(null.code(), Some(0));
    // A closed pipe (`| head`) is not an error.
    let piped = Command::new("sh")
        .args(["-c", "\"$0\" inspect --json --segments samples/stool.toml | head -c 10 >/dev/null; exit ${PIPESTATUS:-0}"])
        .arg(env!("CARGO_BIN_EXE_tuckplot"))
        .current_dir(super::util::root())
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&piped.stderr).contains("panicked"));
}

#[test]
fn svg_3d_has_the_guides_budget() {
    let dir = sandbox("hostile-svg3d");
    // N = 360 with 20 rings: 431 bytes, 21 600 creases.
    let radii: Vec<String> = (0..20)
        .map(|k| {
            format!(
                "{:.1}",
                40.0 + 4.0 * k as f64 - if k % 2 == 1 { 1.6 } else { 0.0 }
            )
        })
        .collect();
    let design = dir.join("dense.toml");
    std::fs::write(
        &design,
        format!(
            "format = 1\nname = \"dense\"\n[shape]\norder = 360\nphi_deg = 125.0\nradii_mm = [{}]\n",
            radii.join(", ")
        ),
    )
    .unwrap();
    let out = dir.join("dense.3d.svg");
    let err = tuckplot(["export", s(&design), "--format", "svg-3d", "--out", s(&out)])
        .user_error()
        .to_string();
    assert!(
        err.contains("dense.toml")
            && err.contains("too_many_segments")
            && err.contains("over the limit of 20000"),
        "{err}"
    );
    assert!(!out.exists());
    // The same design's other formats are not budgeted this way.
    tuckplot([
        "export",
        s(&design),
        "--format",
        "obj",
        "--out",
        s(&dir.join("dense.obj")),
    ])
    .ok();
}

#[test]
fn limits_agree_across_commands() {
    let dir = sandbox("hostile-limits");
    // fit takes plot's margin minimum.
    let err = tuckplot([
        "fit",
        "--family",
        "dome",
        "--order",
        "8",
        "--size",
        "200x100",
        "--margin-mm",
        "0",
        "--out",
        s(&dir.join("f.toml")),
    ])
    .user_error()
    .to_string();
    assert!(err.contains("--margin-mm 0: at least 8 mm"), "{err}");
    // ... and the device's range: a sheet the default device cannot take is refused by both
    // (plot where it writes HPGL; an SVG for a hobby cutter's software is not bound by it).
    let err = tuckplot([
        "plot",
        "samples/dome.toml",
        "--sheet",
        "1000x1000",
        "--out",
        s(&dir.join("big")),
    ])
    .user_error()
    .to_string();
    assert!(
        err.contains("sheet_outside_device") && err.contains("610 x 2000 mm"),
        "{err}"
    );
    tuckplot([
        "plot",
        "samples/dome.toml",
        "--sheet",
        "1000x1000",
        "--format",
        "svg",
        "--out",
        s(&dir.join("big-svg")),
    ])
    .ok();
    // fit uses the part of a 700 mm sheet the default device reaches (610 mm), and the design it
    // writes plots as written.
    let fitted = dir.join("f.toml");
    let run = tuckplot([
        "fit",
        "--family",
        "dome",
        "--order",
        "8",
        "--size",
        "250x120",
        "--sheet",
        "700x700",
        "--out",
        s(&fitted),
    ]);
    run.ok();
    assert!(
        run.stderr.contains("the design uses a 610 x 700 mm sheet"),
        "{}",
        run.stderr
    );
    assert!(
        std::fs::read_to_string(&fitted)
            .unwrap()
            .contains("sheet_mm = [610.0, 700.0]")
    );
    tuckplot(["plot", s(&fitted), "--out", s(&dir.join("fitted"))]).ok();
    // fit refuses an output it cannot write before its search (nothing printed).
    std::fs::create_dir_all(dir.join("taken.toml")).unwrap();
    let run = tuckplot([
        "fit",
        "--family",
        "dome",
        "--order",
        "8",
        "--size",
        "200x100",
        "--out",
        s(&dir.join("taken.toml")),
    ]);
    let err = run.user_error().to_string();
    assert!(
        err.contains("output file") && err.contains("taken.toml") && err.contains("is a folder"),
        "{err}"
    );
    // A speed the device rounds is said; one it cannot send is refused (the bad corpus).
    let profile = std::fs::read_to_string(path("profiles/paper-160gsm.toml"))
        .unwrap()
        .replace("name = \"paper-160gsm\"", "name = \"odd-speed\"")
        .replacen("speed_mm_s = 100.0", "speed_mm_s = 15.0", 1);
    std::fs::write(dir.join("odd.toml"), profile).unwrap();
    let run = tuckplot([
        "plot",
        "samples/dome.toml",
        "--profile",
        s(&dir.join("odd.toml")),
        "--format",
        "hpgl",
        "--out",
        s(&dir.join("o")),
    ]);
    run.ok();
    assert!(
        run.stderr
            .contains("the mountain speed of 15 mm/s is sent as VS2 (20 mm/s)"),
        "{}",
        run.stderr
    );
    // The guide's smallest paper is one its cover fits; smaller is refused, naming the size.
    let err = tuckplot([
        "guide",
        "samples/stool.toml",
        "--paper",
        "100x140",
        "--out",
        s(&dir.join("g.pdf")),
    ])
    .user_error()
    .to_string();
    assert!(
        err.contains("paper_too_small") && err.contains("at least 175 x"),
        "{err}"
    );
    // Standard output takes one file (export, guide), never a folder.
    let obj = tuckplot([
        "export",
        "samples/dome.toml",
        "--format",
        "obj",
        "--out",
        "-",
    ]);
    assert!(obj.ok().starts_with("# tuckplot folded preview: dome"));
    let err = tuckplot(["plot", "samples/dome.toml", "--out", "-"])
        .user_error()
        .to_string();
    assert!(err.contains("--out -"), "{err}");
    assert!(!path("-").exists());
}

#[test]
fn messages_do_not_echo_unbounded_input() {
    let dir = sandbox("hostile-echo");
    let long = "x".repeat(2 << 20);
    let design = std::fs::read_to_string(path("samples/dome.toml"))
        .unwrap()
        .replace("name = \"dome\"", &format!("name = \"{long}\""));
    std::fs::write(dir.join("long.toml"), design).unwrap();
    let err = tuckplot(["inspect", s(&dir.join("long.toml"))])
        .user_error()
        .to_string();
    assert!(err.len() < 1000, "{} bytes", err.len());
    assert!(
        err.contains("(2097152 bytes)"),
        "{}",
        &err[..err.len().min(300)]
    );
    // A number too large to write out is written short.
    let profile = std::fs::read_to_string(path("profiles/paper-160gsm.toml"))
        .unwrap()
        .replace("name = \"paper-160gsm\"", "name = \"huge-force\"")
        .replacen("force_g = ", "force_g = 1e308 # ", 1);
    std::fs::write(dir.join("huge.toml"), profile).unwrap();
    let err = tuckplot(["profiles", "show", s(&dir.join("huge.toml"))])
        .user_error()
        .to_string();
    assert!(err.contains("force_g = 1e308 must be in"), "{err}");
}

#[test]
fn short_outlines_that_lose_their_tabs_are_said() {
    let dir = sandbox("hostile-tabs");
    let run = tuckplot([
        "plot",
        "samples/dome.toml",
        "--tabs",
        "64",
        "--format",
        "hpgl",
        "--out",
        s(&dir),
    ]);
    run.ok();
    // The dome's outline takes 64 tabs of 0.8 mm (it is longer than 102.4 mm): no warning.
    assert!(!run.stderr.contains("too short for"), "{}", run.stderr);
    let small = std::fs::read_to_string(path("samples/dome.toml"))
        .unwrap()
        .replace(
            "radii_mm = [40.0, 36.0, 81.8, 61.4, 121.6, 105.9, 142.6, 130.0, 179.5]",
            "radii_mm = [4.0, 3.6, 8.18, 6.14]",
        )
        .replace("branch = [1, 1, 1, 1, 1, -1, 1, -1]", "branch = [1, 1, 1]");
    std::fs::write(dir.join("small.toml"), small).unwrap();
    let run = tuckplot([
        "plot",
        s(&dir.join("small.toml")),
        "--tabs",
        "64",
        "--format",
        "hpgl",
        "--out",
        s(&dir.join("o")),
    ]);
    run.ok();
    assert!(
        run.stderr.contains("too short for 64 tabs of"),
        "{}",
        run.stderr
    );
}
