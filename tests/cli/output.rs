//! Writing outputs safely: a full disk, a read-only folder, a killed run, links and FIFOs,
//! stale jobs, outputs that would be inputs, a closed standard output.

use super::util::{
    manifest_of, path, snapshot, temp_dir, tuckplot, tuckplot_env, tuckplot_unprivileged,
};

#[test]
fn a_full_disk_leaves_the_output_folder_as_it_was() {
    let out = temp_dir("disk-full");
    let o = out.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--out", o]).ok();
    let before = snapshot(&out);
    assert!(before.len() > 5);
    // A different run (other device) would replace every file; the disk fills after 0 bytes,
    // inside the first file, and well into the set.
    for limit in ["0", "1000", "200000"] {
        let run = tuckplot_env(
            &[
                "plot",
                "samples/stool.toml",
                "--device",
                "roland-style",
                "--out",
                o,
            ],
            &[("TUCKPLOT_TEST_DISK_FULL_AFTER", limit)],
        );
        let err = run.user_error();
        assert!(err.contains("No space left on device"), "{limit}: {err}");
        assert!(snapshot(&out) == before, "{limit}: the folder changed");
    }
    // Single-file writers (export, inspect --obj) too.
    let fold = out.join("stool.fold");
    let f = fold.to_str().unwrap();
    tuckplot([
        "export",
        "samples/stool.toml",
        "--format",
        "fold",
        "--out",
        f,
    ])
    .ok();
    let before = snapshot(&out);
    for args in [
        &[
            "export",
            "samples/flap-quad.toml",
            "--format",
            "fold",
            "--out",
            f,
        ][..],
        &["inspect", "samples/flap-quad.toml", "--obj", f][..],
    ] {
        let run = tuckplot_env(args, &[("TUCKPLOT_TEST_DISK_FULL_AFTER", "100")]);
        assert_ne!(run.code, Some(0), "{args:?}");
        assert!(
            run.stderr.contains("No space left on device"),
            "{}",
            run.stderr
        );
        assert!(!run.stderr.contains("panicked"));
        assert!(snapshot(&out) == before, "{args:?}: the folder changed");
    }
    // Without the fault the same run replaces the files.
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--device",
        "roland-style",
        "--out",
        o,
    ])
    .ok();
    assert!(snapshot(&out) != before);
}

#[test]
fn a_read_only_folder_is_left_as_it_was() {
    use std::os::unix::fs::PermissionsExt;
    let out = temp_dir("read-only");
    let o = out.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--out", o]).ok();
    let before = snapshot(&out);
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o555)).unwrap();
    let plot = tuckplot_unprivileged(&["plot", "samples/flap-quad.toml", "--out", o]);
    let export = tuckplot_unprivileged(&[
        "export",
        "samples/flap-quad.toml",
        "--format",
        "svg",
        "--out",
        &format!("{o}/stool-front.hpgl"),
    ]);
    let after = snapshot(&out);
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert!(
        plot.user_error().contains("Permission denied"),
        "{}",
        plot.stderr
    );
    assert!(
        export.user_error().contains("Permission denied"),
        "{}",
        export.stderr
    );
    assert!(after == before, "the read-only folder changed");
}

/// Plot the stool in `formats` into `out` (the run must succeed).
fn plot_stool(formats: &str, out: &str) {
    tuckplot([
        "plot",
        "samples/stool.toml",
        "--format",
        formats,
        "--out",
        out,
    ])
    .ok();
}

/// Put a folder back to the old plot, written by a run of ours (so its record lists it, as a
/// plot a user made would), and check it is the snapshot.
fn restore(dir: &std::path::Path, snap: &[(String, Vec<u8>)]) {
    let _ = std::fs::remove_dir_all(dir);
    plot_stool("hpgl,svg", dir.to_str().unwrap());
    assert!(
        snapshot(dir) == snap,
        "the old plot is made again byte for byte"
    );
}

#[test]
fn a_run_killed_at_any_step_leaves_the_old_set_or_the_new() {
    // Old: the stool as HPGL + SVG for the generic device. New: HPGL + PDF for another device,
    // so files are replaced (HPGL, manifest), added (PDF) and removed (SVG) in one commit.
    let old_dir = temp_dir("killed-old");
    let new_dir = temp_dir("killed-new");
    let out = temp_dir("killed");
    let o = out.to_str().unwrap();
    plot_stool("hpgl,svg", old_dir.to_str().unwrap());
    let new_args = [
        "plot",
        "samples/stool.toml",
        "--device",
        "roland-style",
        "--format",
        "hpgl,pdf",
        "--out",
    ];
    let mut args: Vec<&str> = new_args.to_vec();
    args.push(new_dir.to_str().unwrap());
    tuckplot_env(&args, &[]).ok();
    let old = snapshot(&old_dir);
    let new = snapshot(&new_dir);
    assert!(
        old.iter().any(|(n, _)| n.ends_with(".svg"))
            && new.iter().any(|(n, _)| n.ends_with(".pdf"))
    );
    let mut args: Vec<&str> = new_args.to_vec();
    args.push(o);
    let (mut olds, mut news) = (0, 0);
    for k in 1.. {
        restore(&out, &old);
        let kill_at = k.to_string();
        let run = tuckplot_env(&args, &[("TUCKPLOT_TEST_KILL_AT_STEP", &kill_at)]);
        if run.code == Some(0) {
            assert!(snapshot(&out) == new, "step {k}: a run that was not killed");
            assert!(k > 10, "only {k} steps");
            break;
        }
        assert_eq!(run.code, None, "step {k}: {}", run.stderr);
        // At every instant each output holds its old or its new content (or is not there
        // when only one of the sets has it).
        let now = snapshot(&out);
        for (name, bytes) in now.iter().filter(|(n, _)| !n.starts_with('.')) {
            let in_old = old.iter().find(|(n, _)| n == name).map(|(_, b)| b);
            let in_new = new.iter().find(|(n, _)| n == name).map(|(_, b)| b);
            assert!(
                in_old == Some(bytes) || in_new == Some(bytes),
                "step {k}: {name} is neither"
            );
        }
        for (name, _) in old.iter().filter(|(n, _)| new.iter().any(|(m, _)| m == n)) {
            assert!(
                now.iter().any(|(n, _)| n == name),
                "step {k}: {name} missing"
            );
        }
        // The next run plays the journal back: exactly the old set or the new one.
        let left = now
            .iter()
            .any(|(n, _)| n == ".tuckplot-journal" || n.ends_with(".lock"));
        assert!(left, "step {k}: no journal");
        // The killed run was this user's: its journal is played back, nothing left alone.
        assert_eq!(
            tuckplot::output::recover(&out).unwrap(),
            Vec::<String>::new(),
            "step {k}"
        );
        let after = snapshot(&out);
        if after == old {
            assert_eq!(news, 0, "step {k}: old again after new");
            olds += 1;
        } else {
            assert!(
                after == new,
                "step {k}: a mix: {:?}",
                after.iter().map(|(n, _)| n).collect::<Vec<_>>()
            );
            news += 1;
        }
        // And a plain run after a kill ends with the new set and no leftovers.
        if k % 7 == 3 {
            restore(&out, &old);
            let run = tuckplot_env(&args, &[("TUCKPLOT_TEST_KILL_AT_STEP", &kill_at)]);
            assert_eq!(run.code, None);
            tuckplot_env(&args, &[]).ok();
            let got = snapshot(&out);
            let names = |s: &[(String, Vec<u8>)]| {
                s.iter()
                    .map(|(n, b)| format!("{n}:{}", b.len()))
                    .collect::<Vec<_>>()
            };
            assert!(
                got == new,
                "step {k}: the run after a kill: {:?} vs {:?}",
                names(&got),
                names(&new)
            );
        }
    }
    assert!(olds > 5 && news > 0, "{olds} old, {news} new");
}

#[test]
fn outputs_never_go_through_links_fifos_or_devices() {
    let dir = temp_dir("special-out");
    let d = dir.to_str().unwrap();
    tuckplot(["plot", "samples/stool.toml", "--format", "hpgl", "--out", d]).ok();
    // A planted link where a job goes: refused, and the file it points at is untouched.
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    let job = dir.join("stool-front.hpgl");
    std::fs::remove_file(&job).unwrap();
    std::os::unix::fs::symlink(&victim, &job).unwrap();
    let err = tuckplot(["plot", "samples/stool.toml", "--format", "hpgl", "--out", d])
        .user_error()
        .to_string();
    assert!(err.contains("stool-front.hpgl is a symbolic link"), "{err}");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert!(job.symlink_metadata().unwrap().file_type().is_symlink());
    // --out onto a FIFO or a device, and onto a link, for the single-file commands.
    let fifo = dir.join("pipe.fold");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let link = dir.join("link.svg");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    for (args, what) in [
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "fold",
                "--out",
                fifo.to_str().unwrap(),
            ],
            "a FIFO",
        ),
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "svg",
                "--out",
                link.to_str().unwrap(),
            ],
            "a symbolic link",
        ),
        (
            vec![
                "export",
                "samples/stool.toml",
                "--format",
                "fold",
                "--out",
                "/dev/null",
            ],
            "a device",
        ),
        (
            vec![
                "guide",
                "samples/stool.toml",
                "--out",
                link.to_str().unwrap(),
            ],
            "a symbolic link",
        ),
        (
            vec![
                "inspect",
                "samples/stool.toml",
                "--obj",
                fifo.to_str().unwrap(),
            ],
            "a FIFO",
        ),
    ] {
        let err = tuckplot_env(&args, &[]).user_error().to_string();
        assert!(
            err.contains(&format!("is {what}, not a regular file")),
            "{args:?}: {err}"
        );
    }
    assert!(fifo.symlink_metadata().unwrap().file_type().is_fifo());
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    use std::os::unix::fs::FileTypeExt;
}

#[test]
fn a_new_plot_removes_the_jobs_of_the_last_one_it_does_not_make_again() {
    let dir = temp_dir("stale-jobs");
    let d = dir.to_str().unwrap();
    plot_stool("hpgl,svg", d);
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    plot_stool("hpgl", d);
    let names: Vec<String> = snapshot(&dir).into_iter().map(|(n, _)| n).collect();
    assert!(!names.iter().any(|n| n.ends_with(".svg")), "{names:?}");
    assert!(
        names.contains(&"notes.txt".to_string()),
        "a file not listed stays: {names:?}"
    );
    let listed: Vec<String> = manifest_of(&dir)["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["file"].as_str().unwrap().to_string())
        .collect();
    let mut on_disk: Vec<String> = names
        .into_iter()
        .filter(|n| n != "manifest.json" && n != "notes.txt")
        .collect();
    on_disk.sort();
    let mut listed_sorted = listed.clone();
    listed_sorted.sort();
    assert_eq!(on_disk, listed_sorted);
}

#[test]
fn a_plot_whose_output_would_be_an_input_is_refused() {
    // A design file called manifest.json, plotted into its own folder.
    let dir = temp_dir("out-is-input");
    let design = dir.join("manifest.json");
    std::fs::copy(path("samples/stool.toml"), &design).unwrap();
    let before = std::fs::read(&design).unwrap();
    let err = tuckplot([
        "plot",
        design.to_str().unwrap(),
        "--format",
        "hpgl",
        "--out",
        dir.to_str().unwrap(),
    ])
    .user_error()
    .to_string();
    assert!(err.contains("that is an input file"), "{err}");
    assert_eq!(std::fs::read(&design).unwrap(), before);
}

#[test]
fn an_unwritable_standard_output_is_exit_1_and_a_closed_pipe_is_not_an_error() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["inspect", "samples/stool.toml"])
        .current_dir(path(""))
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("writing to standard output"), "{err}");
    // A reader that stops early (`| head -1`).
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["inspect", "samples/stool.toml", "--json", "--segments"])
        .current_dir(path(""))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    assert_eq!(child.wait().unwrap().code(), Some(0));
}
