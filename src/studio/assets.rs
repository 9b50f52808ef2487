//! The page's files, embedded in the binary: our own (`web/studio/`) and three.js with its
//! licence (installed by `build.rs`). Nothing is fetched when the studio runs.

use super::reply::Reply;

/// Why the 3D view is missing (empty when three.js was built in).
pub const THREE_UNAVAILABLE: &str =
    include_str!(concat!(env!("OUT_DIR"), "/three-unavailable.txt"));

/// Every file the page may ask for, by path under the token.
const FILES: [(&str, &[u8]); 10] = [
    ("", include_bytes!("../../web/studio/index.html")),
    ("index.html", include_bytes!("../../web/studio/index.html")),
    ("app.js", include_bytes!("../../web/studio/app.js")),
    ("view3d.js", include_bytes!("../../web/studio/view3d.js")),
    ("cp.js", include_bytes!("../../web/studio/cp.js")),
    ("style.css", include_bytes!("../../web/studio/style.css")),
    (
        "three.module.js",
        include_bytes!(concat!(env!("OUT_DIR"), "/three.module.js")),
    ),
    (
        "three.core.js",
        include_bytes!(concat!(env!("OUT_DIR"), "/three.core.js")),
    ),
    (
        "OrbitControls.js",
        include_bytes!(concat!(env!("OUT_DIR"), "/OrbitControls.js")),
    ),
    (
        "three-LICENSE.txt",
        include_bytes!(concat!(env!("OUT_DIR"), "/three-LICENSE.txt")),
    ),
];

/// A page file, or 404.
pub fn get(path: &str) -> Reply {
    if path == "status.json" {
        return Reply::json(
            200,
            &serde_json::json!({ "three_unavailable": THREE_UNAVAILABLE }),
        );
    }
    match FILES.iter().find(|(p, _)| *p == path) {
        Some((name, bytes)) => Reply {
            status: 200,
            content_type: content_type(if name.is_empty() { "index.html" } else { name }),
            body: bytes.to_vec(),
        },
        None => Reply::refused(404, "no such page file"),
    }
}

/// The content type of a file name.
pub fn content_type(name: &str) -> &'static str {
    match name.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "json" | "fold" => "application/json",
        "svg" => "image/svg+xml",
        "pdf" => "application/pdf",
        "txt" | "cp" | "obj" | "hpgl" | "dxf" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}
