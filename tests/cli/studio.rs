//! `tuckplot studio`'s HTTP API, spoken to over a raw socket (so every header is the test's):
//! the view is the report `inspect --json` prints, bad designs get the command line's error,
//! foreign requests are refused, saving keeps the user's text and never leaves a partial file.

use super::util::{path, tuckplot};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};

/// A running studio on a copy of a sample.
struct Studio {
    child: Child,
    port: u16,
    token: String,
    design: PathBuf,
}

impl Drop for Studio {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start(sample: &str, env: &[(&str, &str)]) -> Studio {
    // A folder of its own: the tests run at once.
    static STARTED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = STARTED.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!(
        "tuckplot-studio-{}-{n}-{sample}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let design = dir.join(format!("{sample}.toml"));
    std::fs::copy(path(&format!("samples/{sample}.toml")), &design).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_tuckplot"))
        .args(["studio", design.to_str().unwrap(), "--no-open"])
        .envs(env.iter().copied())
        .current_dir(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the studio starts");
    let mut line = String::new();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    out.read_line(&mut line).unwrap();
    // The rest of what it prints (the commands' reports) is read away, so it never blocks.
    std::thread::spawn(move || std::io::copy(&mut out, &mut std::io::sink()));
    // "tuckplot studio: http://127.0.0.1:PORT/TOKEN/"
    let url = line
        .trim()
        .strip_prefix("tuckplot studio: http://127.0.0.1:")
        .expect(&line);
    let (port, rest) = url.split_once('/').unwrap();
    Studio {
        child,
        port: port.parse().unwrap(),
        token: rest.trim_end_matches('/').to_string(),
        design,
    }
}

impl Studio {
    /// One request with exactly these headers (plus Content-Length and Connection: close).
    fn raw(
        &self,
        method: &str,
        target: &str,
        headers: &[(&str, String)],
        body: &[u8],
    ) -> (u16, String) {
        self.try_raw(method, target, headers, body)
            .unwrap_or_else(|| panic!("no answer to {method} {target}"))
    }

    /// `raw`, `None` when no answer came (the server died).
    fn try_raw(
        &self,
        method: &str,
        target: &str,
        headers: &[(&str, String)],
        body: &[u8],
    ) -> Option<(u16, String)> {
        let mut s = TcpStream::connect(("127.0.0.1", self.port)).unwrap();
        let mut head = format!("{method} {target} HTTP/1.1\r\n");
        for (k, v) in headers {
            head.push_str(&format!("{k}: {v}\r\n"));
        }
        head.push_str(&format!(
            "Content-Length: {}\r\nConnection: close\r\n\r\n",
            body.len()
        ));
        s.write_all(head.as_bytes()).unwrap();
        // A refused body may be closed on before it is all sent.
        let _ = s.write_all(body);
        let mut out = Vec::new();
        let _ = s.read_to_end(&mut out);
        let split = out.windows(4).position(|w| w == b"\r\n\r\n")?;
        let head = String::from_utf8_lossy(&out[..split]).to_ascii_lowercase();
        let status = head.split(' ').nth(1).and_then(|c| c.parse().ok())?;
        let mut body = out[split + 4..].to_vec();
        if head.contains("transfer-encoding: chunked") {
            body = unchunked(&body);
        }
        let body = String::from_utf8_lossy(&body).to_string();
        Some((status, body))
    }

    fn host(&self) -> (&'static str, String) {
        ("Host", format!("127.0.0.1:{}", self.port))
    }

    fn origin(&self) -> (&'static str, String) {
        ("Origin", format!("http://127.0.0.1:{}", self.port))
    }

    fn get(&self, path: &str) -> (u16, Value) {
        let (status, body) = self.raw(
            "GET",
            &format!("/{}/{path}", self.token),
            &[self.host()],
            b"",
        );
        (
            status,
            serde_json::from_str(&body).unwrap_or(Value::String(body)),
        )
    }

    fn post(&self, path: &str, body: &Value) -> (u16, Value) {
        let bytes = serde_json::to_vec(body).unwrap();
        let (status, body) = self.raw(
            "POST",
            &format!("/{}/{path}", self.token),
            &[
                self.host(),
                self.origin(),
                ("Content-Type", "application/json".into()),
            ],
            &bytes,
        );
        (
            status,
            serde_json::from_str(&body).unwrap_or(Value::String(body)),
        )
    }
}

/// A chunked body's content (`SIZE\r\nDATA\r\n`... `0\r\n\r\n`).
fn unchunked(mut body: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    while let Some(line) = body.windows(2).position(|w| w == b"\r\n") {
        let size = String::from_utf8_lossy(&body[..line]).to_string();
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        let rest = &body[line + 2..];
        if n == 0 || rest.len() < n {
            break;
        }
        out.extend_from_slice(&rest[..n]);
        body = rest[n..].strip_prefix(b"\r\n").unwrap_or(&rest[n..]);
    }
    out
}

/// `inspect --json` of a file, its fold path taken out (the studio's view leaves the simulation
/// to the fold slider, which asks for it).
/// `inspect --json` of the file, less the fold path (the slider's, asked for apart).
fn inspect_json(file: &std::path::Path) -> Value {
    let run = tuckplot(["inspect".as_ref(), "--json".as_ref(), file.as_os_str()]);
    let mut report: Value = serde_json::from_str(run.ok()).unwrap();
    report.as_object_mut().unwrap().remove("fold_path");
    report
}

/// A view's report with the closure api/closure gives for the same document: what the page
/// shows once the closure is back.
fn with_closure(studio: &Studio, doc: &Value, report: &Value) -> Value {
    assert!(
        report.get("thickness").is_none(),
        "the view does not wait for the closure"
    );
    let (status, closure) = studio.post("api/closure", &json!({ "doc": doc }));
    assert_eq!(status, 200, "{closure}");
    let mut report = report.clone();
    report["thickness"] = closure["thickness"].clone();
    report
}

#[test]
fn the_view_is_the_report_of_inspect() {
    let studio = start("stool", &[]);
    let (status, design) = studio.get("api/design");
    assert_eq!(status, 200, "{design}");
    assert_eq!(
        with_closure(&studio, &design["doc"], &design["view"]["report"]),
        inspect_json(&studio.design)
    );
    assert_eq!(design["doc"]["shape"]["order"], 8);
    // The page draws with the library's crease colours and offers the command line's exports.
    assert_eq!(design["crease_colours"]["M"], "#d62728");
    assert_eq!(design["crease_colours"]["blank_edge"], "#ff7f0e");
    assert_eq!(
        design["exports"],
        json!(["fold", "svg", "cp", "obj", "stl", "svg-3d"])
    );
    // A rebuild of the same document gives the same report; the page's files are served.
    let (status, built) = studio.post("api/build", &json!({ "doc": design["doc"] }));
    assert_eq!(status, 200);
    assert_eq!(built["view"]["report"], design["view"]["report"]);
    let (status, page) = studio.get("");
    assert_eq!(status, 200);
    assert!(page.as_str().unwrap().contains("tuckplot studio"));
}

/// During a drag of a big pattern the page asks for the wedges near the handle only: the view
/// says which it holds, its report is the whole form's, and a wedge the form lacks is refused.
#[test]
fn a_drag_view_holds_the_wedges_near_its_handle() {
    let studio = start("stool", &[]);
    let (_, design) = studio.get("api/design");
    let doc = &design["doc"];
    let near = json!({ "copy": 2, "reach": 1 });
    let (status, part) = studio.post("api/build", &json!({ "doc": doc, "near": near }));
    assert_eq!(status, 200, "{part}");
    let (view, whole) = (&part["view"], &design["view"]);
    assert_eq!(view["near"], near);
    assert_eq!(whole["near"], Value::Null);
    assert_eq!(
        (view["order"].as_u64(), whole["wedge_faces"].as_u64()),
        (Some(8), Some(28))
    );
    let faces = view["faces"].as_array().unwrap();
    assert_eq!(faces.len(), 3 * 28);
    assert!(
        faces
            .iter()
            .all(|f| [1, 2, 3].contains(&f["copy"].as_u64().unwrap()))
    );
    let vertices = view["cp"].as_array().unwrap().len();
    assert!(vertices < whole["cp"].as_array().unwrap().len());
    assert!(
        faces
            .iter()
            .flat_map(|f| f["v"].as_array().unwrap())
            .all(|v| (v.as_u64().unwrap() as usize) < vertices)
    );
    assert_eq!(view["report"], whole["report"]);
    assert_eq!(view["handles"], whole["handles"]);
    let (status, reply) = studio.post(
        "api/build",
        &json!({ "doc": doc, "near": { "copy": 8, "reach": 1 } }),
    );
    assert_eq!(status, 400);
    assert!(
        reply["error"]
            .as_str()
            .unwrap()
            .contains("near.copy 8 is not a wedge of N = 8"),
        "{reply}"
    );
}

#[test]
fn a_bad_design_gets_the_command_line_error() {
    let studio = start("stool", &[]);
    let (_, design) = studio.get("api/design");
    let mut doc = design["doc"].clone();
    doc["shape"]["order"] = json!(2);
    let (status, reply) = studio.post("api/build", &json!({ "doc": doc }));
    assert_eq!(status, 422, "{reply}");
    assert_eq!(reply["problem"]["kind"], "invalid_input");
    assert_eq!(reply["problem"]["field"], "shape.order");
    // The command line on the same content says the same.
    let bad = studio.design.with_file_name("bad.toml");
    let text = std::fs::read_to_string(&studio.design)
        .unwrap()
        .replace("order = 8", "order = 2");
    std::fs::write(&bad, text).unwrap();
    let run = tuckplot(["inspect".as_ref(), bad.as_os_str()]);
    let cli = run.user_error().to_string();
    let what = "order N = 2 must be between 3 and 360";
    assert!(cli.contains(what) && reply["problem"]["message"].as_str().unwrap().contains(what));
    // The error is placed on the user's line, as the command line places it, and a fraction
    // where a whole number goes is the parser's to refuse, in its words.
    let sample = std::fs::read_to_string(&studio.design).unwrap();
    let line = sample.lines().position(|l| l == "order = 8").unwrap() + 1;
    let place = format!("stool.toml:{line}:");
    assert!(cli.contains(&format!("bad.toml:{line}:")), "{cli}");
    assert!(
        reply["problem"]["message"]
            .as_str()
            .unwrap()
            .contains(&place),
        "{reply}"
    );
    doc["shape"]["order"] = json!(2.5);
    let (status, reply) = studio.post("api/build", &json!({ "doc": doc }));
    assert_eq!(status, 422, "{reply}");
    let message = reply["problem"]["message"].as_str().unwrap();
    assert!(
        message.contains(&format!(
            "{place}9: order: invalid_field: must be a whole number, not 2.5"
        )),
        "{message}"
    );
    // A document the parser cannot read at all is refused as a bad request.
    let (status, _) = studio.post("api/build", &json!({ "doc": { "format": 1 } }));
    assert_eq!(status, 400);
}

#[test]
fn foreign_and_oversized_requests_are_refused() {
    let studio = start("stool", &[]);
    let token = &studio.token;
    let ok = studio.raw(
        "GET",
        &format!("/{token}/api/changed"),
        &[studio.host()],
        b"",
    );
    assert_eq!(ok.0, 200);
    let refusals = [
        (
            "no token",
            "GET",
            "/api/design".to_string(),
            vec![studio.host()],
        ),
        (
            "a wrong token",
            "GET",
            format!("/{}0/api/design", &token[1..]),
            vec![studio.host()],
        ),
        (
            "another Host",
            "GET",
            format!("/{token}/api/design"),
            vec![("Host", "evil.example:80".into())],
        ),
        ("no Host", "GET", format!("/{token}/api/design"), vec![]),
        (
            "another Origin",
            "GET",
            format!("/{token}/api/design"),
            vec![studio.host(), ("Origin", "http://evil.example".into())],
        ),
        (
            "a write without Origin",
            "POST",
            format!("/{token}/api/save"),
            vec![studio.host()],
        ),
    ];
    for (what, method, target, headers) in refusals {
        let (status, body) = studio.raw(method, &target, &headers, b"{}");
        assert_eq!(status, 403, "{what}: {body}");
    }
    let big = vec![b' '; 2 << 20];
    let (status, _) = studio.raw(
        "POST",
        &format!("/{token}/api/build"),
        &[studio.host(), studio.origin()],
        &big,
    );
    assert_eq!(status, 413);
    // Nothing of that wrote the design.
    let text = std::fs::read_to_string(&studio.design).unwrap();
    assert_eq!(
        text,
        std::fs::read_to_string(path("samples/stool.toml")).unwrap()
    );
}

/// Read one answer (head and `Content-Length` body) from a kept-alive connection.
fn answer(s: &mut TcpStream) -> (u16, String) {
    let mut out = Vec::new();
    let mut byte = [0u8; 1];
    while !out.ends_with(b"\r\n\r\n") {
        s.read_exact(&mut byte).unwrap();
        out.push(byte[0]);
    }
    let head = String::from_utf8_lossy(&out).to_ascii_lowercase();
    let status = head.split(' ').nth(1).unwrap().parse().unwrap();
    let length: usize = head
        .lines()
        .find_map(|l| l.strip_prefix("content-length: "))
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    let mut body = vec![0u8; length];
    s.read_exact(&mut body).unwrap();
    (status, String::from_utf8_lossy(&body).into_owned())
}

#[test]
fn a_kept_alive_connection_answers_request_after_request() {
    let studio = start("dome", &[]);
    let mut s = TcpStream::connect(("127.0.0.1", studio.port)).unwrap();
    let get = format!(
        "GET /{}/api/changed HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n\r\n",
        studio.token, studio.port
    );
    // Three in turn, then three pipelined: every one answered on the same connection.
    for _ in 0..3 {
        s.write_all(get.as_bytes()).unwrap();
        let (status, body) = answer(&mut s);
        assert_eq!(status, 200, "{body}");
        assert!(body.contains("mtime"), "{body}");
    }
    s.write_all(get.repeat(3).as_bytes()).unwrap();
    for _ in 0..3 {
        assert_eq!(answer(&mut s).0, 200);
    }
}

#[test]
fn stuck_clients_do_not_freeze_the_page() {
    // One client sends a head whose body never comes (token and Origin right); another, without
    // the token, pipelines 20 000 requests and never reads an answer. The page's requests are
    // still answered, each within a second.
    let studio = start("dome", &[]);
    let host = format!("127.0.0.1:{}", studio.port);
    let mut stuck = TcpStream::connect(("127.0.0.1", studio.port)).unwrap();
    let head = format!(
        "POST /{}/api/build HTTP/1.1\r\nHost: {host}\r\nOrigin: http://{host}\r\nContent-Length: 1000\r\n\r\n{{",
        studio.token
    );
    stuck.write_all(head.as_bytes()).unwrap();
    let pipeliner = TcpStream::connect(("127.0.0.1", studio.port)).unwrap();
    let flood = format!("GET /nope/api/design HTTP/1.1\r\nHost: {host}\r\n\r\n");
    let writer = std::thread::spawn(move || {
        let mut p = pipeliner;
        p.set_write_timeout(Some(std::time::Duration::from_secs(20)))
            .unwrap();
        for _ in 0..20_000 {
            if p.write_all(flood.as_bytes()).is_err() {
                break;
            }
        }
        p
    });
    std::thread::sleep(std::time::Duration::from_millis(300));
    for k in 0..10 {
        let t = std::time::Instant::now();
        let (status, body) = studio.get("api/changed");
        let took = t.elapsed();
        assert_eq!(status, 200, "{body}");
        assert!(
            took < std::time::Duration::from_secs(1),
            "request {k} took {took:?}"
        );
    }
    let (status, view) = studio.get("api/design");
    assert_eq!(status, 200);
    assert!(view["view"]["report"]["cp_valid"].as_bool().unwrap());
    drop(stuck);
    let _ = writer.join();
}

#[test]
fn a_linked_or_read_only_design_is_reported_when_opened() {
    let studio = start("dome", &[]);
    let (_, view) = studio.get("api/design");
    assert_eq!(view["save_problem"], Value::Null);
    let real = studio.design.with_file_name("real.toml");
    std::fs::rename(&studio.design, &real).unwrap();
    std::os::unix::fs::symlink(&real, &studio.design).unwrap();
    let (status, view) = studio.get("api/design");
    assert_eq!(status, 200);
    let why = view["save_problem"].as_str().unwrap();
    assert!(why.contains("is a symbolic link"), "{why}");
    std::fs::remove_file(&studio.design).unwrap();
    std::fs::rename(&real, &studio.design).unwrap();
    let mut perms = std::fs::metadata(&studio.design).unwrap().permissions();
    perms.set_readonly(true);
    std::fs::set_permissions(&studio.design, perms).unwrap();
    let (_, view) = studio.get("api/design");
    let why = view["save_problem"].as_str().unwrap();
    assert!(why.contains("is read-only"), "{why}");
}

#[test]
fn saving_keeps_the_text_and_the_saved_file_plots() {
    let studio = start("stool", &[]);
    let (_, design) = studio.get("api/design");
    let mut doc = design["doc"].clone();
    doc["tuck"][0]["s"] = json!([0.35, 0.7]);
    let (status, saved) = studio.post("api/save", &json!({ "doc": doc }));
    assert_eq!(status, 200, "{saved}");
    let before = std::fs::read_to_string(path("samples/stool.toml")).unwrap();
    let after = std::fs::read_to_string(&studio.design).unwrap();
    let changed: Vec<_> = before
        .lines()
        .zip(after.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert!(changed[0].1.starts_with("s = [0.35, 0.7]") && changed[0].1.contains('#'));
    let (_, built) = studio.post("api/build", &json!({ "doc": doc }));
    assert_eq!(
        inspect_json(&studio.design),
        with_closure(&studio, &doc, &built["view"]["report"])
    );
    // The fold slider's path is the one inspect reports, every state a vertex list of the mesh.
    let (status, fold) = studio.post("api/fold", &json!({ "doc": doc }));
    assert_eq!(status, 200, "{fold}");
    let run = tuckplot([
        "inspect".as_ref(),
        "--json".as_ref(),
        studio.design.as_os_str(),
    ]);
    let report: Value = serde_json::from_str(run.ok()).unwrap();
    assert_eq!(fold["report"], report["fold_path"]);
    let states = fold["states"].as_array().unwrap();
    assert_eq!(states.len(), 21);
    assert_eq!(states[20]["percent"], 100.0);
    let vertices = report["mesh"]["vertices"].as_u64().unwrap() as usize;
    assert!(
        states
            .iter()
            .all(|s| s["positions"].as_array().unwrap().len() == vertices)
    );
    let out = studio.design.with_file_name("out");
    tuckplot([
        "plot".as_ref(),
        studio.design.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ])
    .ok();
    // The buttons' commands: the guide and an export land in the usual folder, and the page
    // may fetch exactly those files.
    for (body, file) in [
        (json!({ "action": "guide" }), "stool-guide.pdf"),
        (
            json!({ "action": "export", "format": "fold" }),
            "stool.fold",
        ),
    ] {
        let (status, run) = studio.post("api/run", &body);
        assert_eq!(status, 200);
        assert_eq!(run["ok"], true, "{run}");
        assert_eq!(run["files"], json!([file]));
        let on_disk = studio.design.with_file_name("out").join("stool").join(file);
        let (status, served) = studio.raw(
            "GET",
            &format!("/{}/out/{file}", studio.token),
            &[studio.host()],
            b"",
        );
        assert_eq!(status, 200);
        let head = std::fs::read(&on_disk).unwrap()[..4].to_vec();
        assert_eq!(served.as_bytes()[..4], head[..], "{file}");
    }
    let (status, _) = studio.get("out/..%2Fstool.toml");
    assert_eq!(status, 404);
    // A document the parser refuses is not saved.
    let mut bad = doc.clone();
    bad["shape"]["phi_deg"] = json!(200.0);
    let (status, _) = studio.post("api/save", &json!({ "doc": bad }));
    assert_eq!(status, 422);
    assert_eq!(std::fs::read_to_string(&studio.design).unwrap(), after);
}

/// A save killed at every step of its commit leaves the design file as it was or as saved,
/// never a part of either.
#[test]
fn a_killed_save_never_leaves_a_partial_file() {
    let original = std::fs::read_to_string(path("samples/stool.toml")).unwrap();
    let (mut seen_new, mut killed) = (false, 0);
    for step in 1..=8 {
        let step = step.to_string();
        let studio = start("stool", &[("TUCKPLOT_TEST_KILL_AT_STEP", &step)]);
        let (_, design) = studio.get("api/design");
        let mut doc = design["doc"].clone();
        doc["tuck"][0]["s"] = json!([0.35, 0.7]);
        let answer = studio.try_raw(
            "POST",
            &format!("/{}/api/save", studio.token),
            &[studio.host(), studio.origin()],
            &serde_json::to_vec(&json!({ "doc": doc })).unwrap(),
        );
        killed += usize::from(answer.is_none());
        let text = std::fs::read_to_string(&studio.design).unwrap();
        let new = original.replace("s = [0.3, 0.7]", "s = [0.35, 0.7]");
        assert!(text == original || text == new, "step {step}: {text}");
        seen_new |= text == new;
    }
    assert!(seen_new, "no step let the save through");
    assert!(killed >= 2, "the save was killed at {killed} steps");
}
