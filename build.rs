//! The studio page's third-party code: three.js, pinned by `web/package-lock.json`, installed by
//! npm into the build's own folder (never into the source tree) and embedded in the binary with
//! its licence, so the studio works offline. Where npm is missing or cannot fetch, the build
//! still succeeds: the studio then says that its 3D view is unavailable and why, and every other
//! command is unchanged.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The files the page loads, from the installed package.
const FILES: [(&str, &str); 4] = [
    ("three.module.js", "build/three.module.js"),
    ("three.core.js", "build/three.core.js"),
    ("OrbitControls.js", "examples/jsm/controls/OrbitControls.js"),
    ("three-LICENSE.txt", "LICENSE"),
];

fn main() {
    println!("cargo:rerun-if-changed=web/package.json");
    println!("cargo:rerun-if-changed=web/package-lock.json");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let dir = out.join("web");
    let why = match install(&dir) {
        Ok(()) => {
            let package = dir.join("node_modules/three");
            for (name, from) in FILES {
                std::fs::copy(package.join(from), out.join(name)).expect("copy a three.js file");
            }
            String::new()
        }
        Err(why) => {
            println!("cargo:warning=the studio's 3D view is left out: {why}");
            for (name, _) in FILES {
                std::fs::write(out.join(name), "").expect("write a placeholder");
            }
            why
        }
    };
    std::fs::write(out.join("three-unavailable.txt"), why).expect("write the reason");
}

/// `npm ci` of the pinned lockfile into `dir`, unless that version is there already.
fn install(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    for f in ["package.json", "package-lock.json"] {
        std::fs::copy(Path::new("web").join(f), dir.join(f))
            .map_err(|e| format!("web/{f}: {e}"))?;
    }
    let lock = std::fs::read_to_string(dir.join("package-lock.json")).map_err(|e| e.to_string())?;
    let installed =
        std::fs::read_to_string(dir.join("node_modules/three/package.json")).unwrap_or_default();
    if !installed.is_empty() && version_of(&installed) == locked_version(&lock) {
        return Ok(());
    }
    let status = Command::new("npm")
        .args([
            "ci",
            "--ignore-scripts",
            "--no-audit",
            "--no-fund",
            "--silent",
        ])
        .current_dir(dir)
        .status()
        .map_err(|e| format!("npm cannot be run ({e}); install Node.js and npm, then rebuild"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "npm ci failed ({status}); rebuild once npm can reach its registry"
        ))
    }
}

/// The `"version"` of a package.json.
fn version_of(package: &str) -> Option<String> {
    let at = package.find("\"version\"")?;
    let rest = &package[at + 9..];
    let start = rest.find('"')? + 1;
    let end = start + rest[start..].find('"')?;
    Some(rest[start..end].to_string())
}

/// The version of three the lockfile pins.
fn locked_version(lock: &str) -> Option<String> {
    let at = lock.find("\"node_modules/three\"")?;
    version_of(&lock[at..])
}
