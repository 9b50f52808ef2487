//! The library's layers import one way (docs/architecture.md): a module may use only the
//! modules of the layers before its own. Read from the sources: every `crate::name` outside
//! comments and test code.

use std::collections::BTreeSet;
use std::path::Path;

/// The layers, lowest first: a module imports only modules of the layers before its own.
const LAYERS: &[&[&str]] = &[
    &[
        "tolerance",
        "shown",
        "name",
        "input",
        "spatial",
        "parallel",
        "seeded",
    ],
    &["output"],
    &["geometry"],
    &["tuck"],
    &["crease"],
    &["design"],
    &["model"],
    &["job", "profile"],
    &["mechanics"],
    &["stage"],
    &["write"],
    &["interchange", "report"],
    &["preview"],
    &["plot"],
    &["strong"],
    &["render", "chart", "png"],
    &["testcut", "guide", "fit"],
    &["command"],
    &["studio"],
];

/// What the crate root re-exports, by the module that defines it.
const ROOT_NAMES: &[(&str, &str)] = &[
    ("Design", "design"),
    ("DesignError", "design"),
    ("Model", "model"),
    ("ModelOptions", "model"),
    ("BuildError", "model"),
    ("BuildPlace", "model"),
    ("Warning", "model"),
    ("build", "model"),
    ("Report", "report"),
    ("Tolerances", "tolerance"),
];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

/// The source without comments and without its test code (a `#[cfg(test)]` item runs to the
/// end of the file in this tree; `tests.rs` files are test code).
fn code_of(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

fn imports(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let word = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (at, _) in code.match_indices("crate::") {
        let rest = &code[at + 7..];
        // `crate::{a::B, c}`: the first name of each top-level item of the braces.
        let names: Vec<String> = match rest.strip_prefix('{') {
            Some(inner) => {
                let (mut depth, mut items, mut start) = (0, Vec::new(), 0);
                for (k, c) in inner.char_indices() {
                    match c {
                        '{' => depth += 1,
                        '}' if depth == 0 => {
                            items.push(word(&inner[start..k]));
                            break;
                        }
                        '}' => depth -= 1,
                        ',' if depth == 0 => {
                            items.push(word(&inner[start..k]));
                            start = k + 1;
                        }
                        _ => {}
                    }
                }
                items
            }
            None => vec![word(rest)],
        };
        for name in names.into_iter().filter(|n| !n.is_empty() && n != "self") {
            let module = ROOT_NAMES
                .iter()
                .find(|(n, _)| *n == name)
                .map_or(name.clone(), |(_, m)| m.to_string());
            out.insert(module);
        }
    }
    out
}

fn sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn no_module_imports_a_layer_above_its_own() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    files.sort();
    let mut wrong = Vec::new();
    let mut seen = BTreeSet::new();
    for file in files {
        let rel = file.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if ["main", "cli", "lib", "test_support"].contains(&top.as_str())
            || rel.file_name().is_some_and(|n| n == "tests.rs")
        {
            continue;
        }
        let own = layer_of(&top).unwrap_or_else(|| panic!("{top} is in no layer"));
        seen.insert(top.clone());
        for module in imports(&code_of(&std::fs::read_to_string(&file).unwrap())) {
            if module == top {
                continue;
            }
            match layer_of(&module) {
                Some(l) if l < own => {}
                Some(_) => wrong.push(format!("{}: uses crate::{module}", rel.display())),
                None => wrong.push(format!(
                    "{}: uses crate::{module}, in no layer",
                    rel.display()
                )),
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports up or across a layer:\n{}",
        wrong.join("\n")
    );
    // Every layer's module exists (a renamed module is renamed here too).
    for module in LAYERS.iter().flat_map(|l| l.iter()) {
        assert!(seen.contains(*module), "no module {module}");
    }
}

#[test]
fn the_reader_skips_comments_and_tests() {
    let code =
        code_of("use crate::geometry::X; // crate::studio\n#[cfg(test)]\nuse crate::command;");
    assert_eq!(imports(&code), BTreeSet::from(["geometry".to_string()]));
    assert_eq!(
        imports("crate::build(x)"),
        BTreeSet::from(["model".to_string()])
    );
    let braces = imports("use crate::{Design, job::{Job, Path}, tuck};");
    let want = ["design", "job", "tuck"].map(String::from);
    assert_eq!(braces, BTreeSet::from(want));
}

/// The files of one module (a folder of `src/`) that a file's code names as `super::file`.
fn sibling_imports(code: &str, siblings: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (at, _) in code.match_indices("super::") {
        let rest = &code[at + 7..];
        let names: Vec<&str> = match rest.strip_prefix('{') {
            Some(inner) => inner
                .split('}')
                .next()
                .unwrap_or("")
                .split(',')
                .map(|s| s.trim().split("::").next().unwrap_or(""))
                .collect(),
            None => vec![
                rest.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .next()
                    .unwrap_or(""),
            ],
        };
        out.extend(
            names
                .into_iter()
                .filter(|n| siblings.contains(*n))
                .map(String::from),
        );
    }
    out
}

#[test]
fn the_files_of_a_module_import_each_other_without_a_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut dirs = vec![src.clone()];
    let mut cycles = Vec::new();
    while let Some(dir) = dirs.pop() {
        let mut files = BTreeSet::new();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path.clone());
                // A sub-folder is a sibling by its name (its mod.rs is its face).
                files.insert(path.file_name().unwrap().to_string_lossy().into_owned());
            } else if let Some(stem) = path
                .file_stem()
                .filter(|_| path.extension().is_some_and(|e| e == "rs"))
            {
                files.insert(stem.to_string_lossy().into_owned());
            }
        }
        // mod.rs (and lib.rs) declare the module and re-export its files: not an edge.
        files.remove("mod");
        files.remove("tests");
        if dir == src {
            continue;
        }
        let mut edges: Vec<(String, String)> = Vec::new();
        for file in &files {
            let path = dir.join(format!("{file}.rs"));
            let Ok(text) = std::fs::read_to_string(&path) else {
                continue;
            };
            for to in sibling_imports(&code_of(&text), &files) {
                if &to != file {
                    edges.push((file.clone(), to));
                }
            }
        }
        // Kahn's algorithm: what is left after removing every file nothing imports is a cycle.
        let mut left: BTreeSet<String> = files.clone();
        loop {
            let free: Vec<String> = left
                .iter()
                .filter(|f| !edges.iter().any(|(a, b)| a == *f && left.contains(b)))
                .cloned()
                .collect();
            if free.is_empty() {
                break;
            }
            for f in free {
                left.remove(&f);
            }
        }
        if !left.is_empty() {
            let rel = dir.strip_prefix(&src).unwrap().display().to_string();
            cycles.push(format!("{rel}: {left:?}"));
        }
    }
    assert!(
        cycles.is_empty(),
        "files importing each other round a cycle:\n{}",
        cycles.join("\n")
    );
}
