//! User mistakes: every bad design, profile and argument exits 2 with a message naming the
//! file, the field and the problem, and writes nothing.

use super::util::{inspect, manifest_of, path, temp_dir, tomls, tuckplot};

/// (file in tests/bad, substrings the message must contain).
const BAD: &[(&str, &[&str])] = &[
    ("malformed.toml", &["malformed.toml:6", "toml_syntax"]),
    (
        "profile-absolute.toml",
        &[
            "profile-absolute.toml:10",
            "fabrication.profile",
            "\"/etc/shadow\"",
            "a relative path without `..`",
        ],
    ),
    (
        "profile-dotdot.toml",
        &[
            "profile-dotdot.toml:10",
            "fabrication.profile",
            "without `..`",
        ],
    ),
    (
        "profile-dev-stdin.toml",
        &[
            "profile-dev-stdin.toml:10",
            "fabrication.profile",
            "\"/dev/stdin\"",
        ],
    ),
    (
        "design-name-300-bytes.toml",
        &[
            "design-name-300-bytes.toml:3",
            "longer than 200 bytes in UTF-8",
        ],
    ),
    (
        "design-name-dotdot.toml",
        &["design-name-dotdot.toml:3", "name \"..\" starts with a dot"],
    ),
    (
        "free-angle-1e308.toml",
        &[
            "free-angle-1e308.toml:7",
            "shape.free_angles_deg.3",
            "must be in [-360, 360]",
        ],
    ),
    ("unknown-key.toml", &["unknown-key.toml:6", "radius_mm"]),
    (
        "unknown-table-key.toml",
        &["unknown-table-key.toml:9", "du"],
    ),
    (
        "format-2.toml",
        &["format-2.toml:2", "unsupported_format", "format = 2"],
    ),
    ("format-missing.toml", &["unsupported_format", "format = 1"]),
    (
        "order-2.toml",
        &["order-2.toml:4", "shape.order", "invalid_input"],
    ),
    (
        "phi-0.toml",
        &["phi-0.toml:4", "shape.phi_deg", "invalid_input"],
    ),
    ("phi-180.toml", &["phi-180.toml:4", "shape.phi_deg"]),
    ("phi-nan.toml", &["shape.phi_deg", "finite"]),
    (
        "radius-negative.toml",
        &["radius-negative.toml:5", "rho_2", "positive"],
    ),
    (
        "radius-not-increasing.toml",
        &["radius-not-increasing.toml:6", "rho_3", "rho_1"],
    ),
    ("radius-nan.toml", &["rho_2", "finite"]),
    ("radius-inf.toml", &["rho_3", "finite"]),
    ("one-radius.toml", &["shape.radii_mm", "between 2"]),
    (
        "edit-vertex-1.toml",
        &[
            "edit-vertex-1.toml:8",
            "edit[1].vertex",
            "invalid_edit",
            "P_2..P_4",
        ],
    ),
    (
        "edit-vertex-n-plus-1.toml",
        &["edit-vertex-n-plus-1.toml:8", "invalid_edit", "vertex 5"],
    ),
    (
        "edit-bad-mode.toml",
        &[
            "edit-bad-mode.toml:9",
            "edit[1].mode",
            "invalid_edit",
            "stretch",
            "propagate",
        ],
    ),
    ("radius-huge.toml", &["rho_2", "exceeds"]),
    ("radius-tiny.toml", &["rho_1", "largest radius"]),
    ("branch-length.toml", &["shape.branch", "n - 1 = 2"]),
    ("branch-value.toml", &["shape.branch[1]", "+1 or -1"]),
    (
        "underdetermined.toml",
        &["underdetermined_step", "P3", "free_angles_deg.3"],
    ),
    ("behind-axis.toml", &["behind_axis", "P3"]),
    (
        "propagation-no-solution.toml",
        &[
            "propagation_no_solution",
            "P7",
            "circles_disjoint",
            "edit[1] (vertex 5)",
        ],
    ),
    ("flat-centre-wrong-rho2.toml", &["rho_2", "54.1196"]),
    (
        "wrong-type.toml",
        &["wrong-type.toml:3", ": order:", "string"],
    ),
    ("missing-shape.toml", &["shape"]),
    ("tuck-bad-s.toml", &["tuck[1].s[1]", "invalid_tuck"]),
    ("tuck-bad-region-id.toml", &["tuck[1].region", "Q:2-6"]),
    ("sheet-zero.toml", &["fabrication.sheet_mm[0]"]),
    (
        "tuck-overlap.toml",
        &[
            "tuck-overlap.toml:12",
            "tuck[1] (region B:3-7)",
            "not_a_closed_blank_polygon",
            "overlap",
        ],
    ),
    (
        "tuck-open.toml",
        &["not_a_closed_blank_polygon", "open_blank"],
    ),
    (
        "tuck-crossing.toml",
        &["not_a_closed_blank_polygon", "B:3-end"],
    ),
    ("tuck-no-region.toml", &["invalid_tuck", "no blank region"]),
    (
        "tuck-wrong-region.toml",
        &["invalid_tuck", "R:4-8", "R:2-6 (blank)"],
    ),
    (
        "tuck-no-solution.toml",
        &["trilateration_no_solution", "t1 of region R:2-6", "z^2 = -"],
    ),
    ("tuck-s-zero.toml", &["invalid_tuck", "zero area"]),
    ("tuck-s-count.toml", &["invalid_tuck", "m = 1"]),
    (
        "tuck-search-none.toml",
        &["search_no_solution", "38 entries tried", "mixed 4"],
    ),
    ("tuck-twice.toml", &["tuck[2]", "already tucked by tuck[1]"]),
    ("tuck-bad-root.toml", &["tuck[1].roots[0]", "+1 or -1"]),
    (
        "edit-midpoint-with-du.toml",
        &["edit[1].to", "invalid_edit", "du_mm"],
    ),
    // Hardening corpus (issue 7): sizes, types, non-finite and out-of-range values.
    (
        "radii-empty.toml",
        &["radii-empty.toml:5", "shape.radii_mm", "0 radii"],
    ),
    (
        "phi-negative.toml",
        &["phi-negative.toml:4", "shape.phi_deg", "-30"],
    ),
    ("phi-200.toml", &["phi-200.toml:4", "shape.phi_deg", "200"]),
    (
        "phi-just-above-180.toml",
        &["phi-just-above-180.toml:4", "shape.phi_deg", "180.000001"],
    ),
    (
        "phi-inf.toml",
        &["phi-inf.toml:4", "shape.phi_deg", "not a finite number"],
    ),
    (
        "phi-1e308.toml",
        &["phi-1e308.toml:4", "shape.phi_deg", "phi = 1e308 deg"],
    ),
    ("order-3.toml", &["order-3.toml:5", "behind_axis", "P2"]),
    (
        "order-100000.toml",
        &[
            "order-100000.toml:3",
            "shape.order",
            "100000",
            "between 3 and 360",
        ],
    ),
    (
        "order-negative.toml",
        &["order-negative.toml:3", "shape.order", "-8"],
    ),
    ("order-float.toml", &["order-float.toml:3", "order", "8.5"]),
    (
        "radius-1e308.toml",
        &["radius-1e308.toml:5", "rho_4", "1e308"],
    ),
    (
        "radius-zero.toml",
        &["radius-zero.toml:5", "rho_1", "must be positive"],
    ),
    (
        "radius-string.toml",
        &["radius-string.toml:5", "radii_mm", "string"],
    ),
    (
        "edit-vertex-0.toml",
        &[
            "edit-vertex-0.toml:7",
            "edit[1].vertex",
            "vertex 0 cannot move",
        ],
    ),
    (
        "edit-du-nan.toml",
        &["edit-du-nan.toml:8", "edit[1].du_mm", "NaN"],
    ),
    (
        "tuck-s-above-one.toml",
        &["tuck-s-above-one.toml:8", "tuck[1].s[1]", "1.2"],
    ),
    (
        "tuck-s-negative.toml",
        &["tuck-s-negative.toml:8", "tuck[1].s[0]", "-0.1"],
    ),
    (
        "tuck-root-zero.toml",
        &["tuck-root-zero.toml:9", "tuck[1].roots[0]", "got 0"],
    ),
    (
        "tuck-s-nan.toml",
        &["tuck-s-nan.toml:8", "tuck[1].s[0]", "NaN"],
    ),
    (
        "sheet-10km.toml",
        &["sheet-10km.toml:7", "fabrication.sheet_mm[0]", "10000000"],
    ),
    (
        "sheet-negative.toml",
        &["sheet-negative.toml:7", "fabrication.sheet_mm[0]", "-500"],
    ),
    ("empty-file.toml", &["unsupported_format", "format = 1"]),
    (
        "shape-not-table.toml",
        &["shape-not-table.toml:2", "shape", "integer"],
    ),
    (
        "phi-denormal.toml",
        &[
            "phi-denormal.toml:7:11",
            "shape.phi_deg",
            "phi = 5e-324 deg",
        ],
    ),
    (
        "shape-array-of-tables.toml",
        &[
            "shape-array-of-tables.toml:3:1",
            "`shape` must be one table `[shape]`, not array",
        ],
    ),
    (
        "edit-not-tables.toml",
        &[
            "edit-not-tables.toml:3",
            "`edit` must be tables `[[edit]]`, not integer",
        ],
    ),
    (
        "duplicate-key.toml",
        &["duplicate-key.toml:5", "phi_deg", "duplicate key"],
    ),
    (
        "binary-garbage.toml",
        &["cannot read the design file", "UTF-8"],
    ),
    (
        "design-too-large.toml",
        &[
            "design-too-large.toml:7",
            "design_too_large",
            "N x n = 720000",
        ],
    ),
];

#[test]
fn bad_inputs_exit_2_with_a_message_naming_the_problem() {
    for (file, needles) in BAD {
        let p = path(&format!("tests/bad/{file}"));
        for extra in [&[][..], &["--json"][..]] {
            let run = inspect(&p, extra);
            let err = run.user_error();
            assert!(
                err.contains(file),
                "{file}: message does not name the file:\n{err}"
            );
            for n in *needles {
                assert!(err.contains(n), "{file}: message lacks `{n}`:\n{err}");
            }
        }
    }
}

#[test]
fn every_bad_file_is_in_the_table() {
    // A file added to tests/bad without an entry above would go untested.
    for p in tomls("tests/bad") {
        let name = p.file_name().unwrap().to_str().unwrap();
        assert!(
            BAD.iter().any(|(f, _)| *f == name) || BAD_PROFILES.iter().any(|(f, _, _)| *f == name),
            "tests/bad/{name} has no expectation"
        );
    }
}

#[test]
fn missing_file_and_bad_arguments() {
    let run = inspect(&path("samples/no-such-file.toml"), &[]);
    assert!(run.user_error().contains("no-such-file.toml"));
    let run = tuckplot(["inspect"]);
    assert_eq!(run.code, Some(2));
    let run = tuckplot(["--help"]);
    assert!(run.ok().contains("inspect"));
}

/// (file in tests/bad, which option it is given to, substrings of the message).
const BAD_PROFILES: &[(&str, &str, &[&str])] = &[
    (
        "profile-negative-force.toml",
        "--profile",
        &["profile-negative-force.toml:10:1", "mountain.force_g = -20"],
    ),
    (
        "profile-zero-speed.toml",
        "--profile",
        &[
            "profile-zero-speed.toml:",
            "mountain.speed_mm_s = 0 must be in [1, 2000]",
        ],
    ),
    (
        "radii-collapsed.toml",
        "",
        &[
            "radii-collapsed.toml",
            "collapsed_geometry",
            "shorter than the resolution of generic-hpgl (0.025 mm)",
        ],
    ),
    (
        "too-many-segments.toml",
        "",
        &[
            "too-many-segments.toml",
            "too_many_segments",
            "31680 segments",
            "limit of 20000",
        ],
    ),
    (
        "no-seam-placement.toml",
        "",
        &[
            "no-seam-placement.toml",
            "no_seam_placement",
            "pieces C1 and C2 10 mm of glue lap",
            "(the most: 0.0 mm)",
        ],
    ),
    (
        "too-many-dashes.toml",
        "--profile",
        &[
            "samples/stool.toml",
            "too_many_strokes",
            "86777 strokes",
            "1 sheet(s)",
            "limit of 20000",
        ],
    ),
    (
        "profile-unknown-key.toml",
        "--profile",
        &["profile-unknown-key.toml:10", "pressure"],
    ),
    (
        "device-small-range.toml",
        "--device",
        &[
            "sheet_outside_device",
            "a sheet of 500 x 500 mm does not fit device small (300 x 300 mm)",
        ],
    ),
    (
        "profile-nan-force.toml",
        "--profile",
        &["mountain.force_g = NaN"],
    ),
    (
        "profile-zero-thickness.toml",
        "--profile",
        &["thickness_mm = 0"],
    ),
    (
        "profile-bad-enum.toml",
        "--profile",
        &["profile-bad-enum.toml:5", "both"],
    ),
    (
        "profile-truncated.toml",
        "--profile",
        &["profile-truncated.toml:8", "missing field `tool`"],
    ),
    (
        "device-zero-units.toml",
        "--device",
        &["device-zero-units.toml:4:1", "units_per_mm = 0"],
    ),
    (
        "device-units-collapse.toml",
        "--device",
        &[
            "device-units-collapse.toml:4:1",
            "units_per_mm = 1e-9 must be in [1, 1000]",
        ],
    ),
    (
        "profile-name-escape.toml",
        "--profile",
        &["name \"/../../x\" holds a control character or a path separator"],
    ),
    (
        "profile-force-below-1g.toml",
        "--profile",
        &["mountain force of 0.3 g is below what device generic-hpgl can send"],
    ),
    (
        "device-park-off.toml",
        "--device",
        &[
            "device-park-off.toml:16:1",
            "park_mm = [900, 10] lies outside the device range 610 x 2000 mm",
        ],
    ),
    (
        "device-max-level-0.toml",
        "--device",
        &[
            "device-max-level-0.toml:9:1",
            "max_force_level must be at least 1",
        ],
    ),
    (
        "device-negative-travel.toml",
        "--device",
        &[
            "device-negative-travel.toml:11:1",
            "travel_speed_mm_s = -300 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "device-denormal-travel.toml",
        "--device",
        &[
            "device-denormal-travel.toml:11:1",
            "travel_speed_mm_s = 5e-324 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "profile-denormal-speed.toml",
        "--profile",
        &[
            "profile-denormal-speed.toml:11:1",
            "mountain.speed_mm_s = 5e-324 must be in [1, 2000] mm/s",
        ],
    ),
    (
        "profile-slow-speed.toml",
        "--profile",
        &[
            "speed_out_of_range",
            "the mountain speed of 5 mm/s is below what device generic-hpgl can send (VS1 = 10 mm/s",
        ],
    ),
    (
        "profile-builtin-name.toml",
        "--profile",
        &[
            "profile-builtin-name.toml:3:1",
            "name \"polypropylene-0.75mm\" is a built-in profile's",
        ],
    ),
    // Not a profile: a design that builds (inspect exits 0) but must not be plotted.
    (
        "tuck-penetrating.toml",
        "",
        &["penetrating_fin", "region R:2-6 is mixed", "1 crossing"],
    ),
];

#[test]
fn plot_errors_exit_2_and_write_nothing() {
    for (file, option, needles) in BAD_PROFILES {
        let out = temp_dir("bad-profile");
        let p = format!("tests/bad/{file}");
        let run = if option.is_empty() {
            tuckplot(["plot", &p, "--out", out.to_str().unwrap()])
        } else {
            tuckplot([
                "plot",
                "samples/stool.toml",
                option,
                &p,
                "--out",
                out.to_str().unwrap(),
            ])
        };
        let err = run.user_error();
        for n in *needles {
            assert!(err.contains(n), "{file}: lacks `{n}`: {err}");
        }
        assert_eq!(
            std::fs::read_dir(&out).unwrap().count(),
            0,
            "{file}: files were written"
        );
    }
    let out = temp_dir("bad-misc");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "plot",
                "samples/stool.toml",
                "--profile",
                "balsa",
                "--out",
                o,
            ],
            "unknown profile `balsa`",
        ),
        (
            &[
                "plot",
                "samples/stool.toml",
                "--device",
                "plotter9000",
                "--out",
                o,
            ],
            "unknown device `plotter9000`",
        ),
        (
            &["plot", "samples/stool.toml", "--sheet", "20x20", "--out", o],
            "too small",
        ),
        (
            &["plot", "samples/stool.toml", "--sheet", "0x500", "--out", o],
            "--sheet 0x500",
        ),
        (
            &["plot", "samples/quad-blank-even.toml", "--out", o],
            "untucked_blank",
        ),
        (
            &["plot", "samples/invalid-overlap.toml", "--out", o],
            "invalid_crease_pattern",
        ),
    ];
    for (args, needle) in cases {
        let run = tuckplot(*args);
        assert!(
            run.user_error().contains(needle),
            "{args:?}: {}",
            run.stderr
        );
    }
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
    // An output folder that cannot be created (a file is in the way).
    let blocker = out.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let target = blocker.join("sub");
    let run = tuckplot([
        "plot",
        "samples/stool.toml",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(run.user_error().contains("cannot create the output folder"));
}

#[test]
fn a_million_radii_is_refused_quickly_by_count() {
    // Generated here (8 MB) rather than kept in tests/bad.
    let dir = temp_dir("huge-array");
    let p = dir.join("million-radii.toml");
    let radii: Vec<String> = (1..=1_000_000).map(|i| format!("{}.0", 40 + i)).collect();
    std::fs::write(
        &p,
        format!(
            "format = 1\n[shape]\norder = 8\nphi_deg = 125.0\nradii_mm = [{}]\n",
            radii.join(", ")
        ),
    )
    .unwrap();
    let err = inspect(&p, &[]).user_error().to_string();
    assert!(err.contains("million-radii.toml:5"), "{err}");
    assert!(
        err.contains("1000000 radii given; a design needs between 2 and 2000"),
        "{err}"
    );
}

#[test]
fn a_profile_named_in_the_design_is_found_beside_it() {
    let dir = temp_dir("beside");
    let profile = std::fs::read_to_string(path("profiles/paper-160gsm.toml"))
        .unwrap()
        .replace("name = \"paper-160gsm\"", "name = \"my-paper\"");
    std::fs::write(dir.join("my-paper.toml"), profile).unwrap();
    let mut design = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    design.push_str("\n[fabrication]\nprofile = \"my-paper.toml\"\n");
    let file = dir.join("d.toml");
    std::fs::write(&file, design).unwrap();
    let out = dir.join("out");
    // The binary runs in the repository root, not beside the design.
    tuckplot([
        "plot",
        file.to_str().unwrap(),
        "--format",
        "hpgl",
        "--out",
        out.to_str().unwrap(),
    ])
    .ok();
    assert_eq!(manifest_of(&out)["profile"], "my-paper");
}

#[test]
fn input_files_are_read_only_up_to_their_limits() {
    // A device that never ends is not a regular file; a design file over 16 MiB is refused
    // before validation, naming the file and the limit.
    let err = tuckplot(["plot", "samples/dome.toml", "--profile", "/dev/zero"])
        .user_error()
        .to_string();
    assert!(
        err.contains("/dev/zero") && err.contains("it is a device, not a regular file"),
        "{err}"
    );
    let dir = temp_dir("huge-design");
    let p = dir.join("huge.toml");
    let mut text = std::fs::read_to_string(path("samples/dome.toml")).unwrap();
    text.push_str(&format!("# {}\n", "x".repeat(17 << 20)));
    std::fs::write(&p, text).unwrap();
    let err = inspect(&p, &[]).user_error().to_string();
    assert!(
        err.contains("huge.toml") && err.contains("over the limit of 16777216 bytes"),
        "{err}"
    );
}

#[test]
fn a_design_with_too_many_edit_tables_is_refused_at_the_first_of_them() {
    let dir = temp_dir("many-edits");
    let design = dir.join("edits.toml");
    let head = std::fs::read_to_string(path("samples/flap-quad.toml")).unwrap();
    let head = head.split("[[edit]]").next().unwrap().to_string();
    let text = head + &"[[edit]]\nvertex = 4\ndu_mm = -0.0001\n".repeat(10_001);
    std::fs::write(&design, text).unwrap();
    let err = inspect(&design, &[]).user_error().to_string();
    assert!(
        err.contains("edits.toml:21:1") && err.contains("10001 [[edit]] tables; at most 10000"),
        "{err}"
    );
}
