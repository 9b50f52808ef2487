//! The studio's answer to a drag on a kept-alive connection, as the page asks it (run with
//! `cargo bench --bench studio`; figures go in the README, never in tests): the server bound
//! in this process, one client connection kept alive, `api/build` with the document's edit
//! moved a little each time. For the dome, the stool and an N = 48 x 200-ring design
//! (`benches/designs/big-48x200.toml`): median and largest of the requests while dragging (no
//! thickness solve; for the big design also with the wedges near the handle only, as the page
//! asks), and of the drag's last request (with it, within its work budget).
//! `benches/studio_page.mjs` measures the same drags in the browser, drawing included.

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};
use tuckplot::studio::Studio;

struct Client {
    reader: BufReader<TcpStream>,
    port: u16,
    token: String,
}

impl Client {
    /// One request on the kept-alive connection; its status and body, read whole (not parsed).
    fn ask(&mut self, method: &str, path: &str, body: &Value) -> (u16, Vec<u8>) {
        let body = if method == "GET" {
            Vec::new()
        } else {
            serde_json::to_vec(body).unwrap()
        };
        let head = format!(
            "{method} /{}/{path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nOrigin: http://127.0.0.1:{port}\r\n\
             Content-Type: application/json\r\nContent-Length: {}\r\n\r\n",
            self.token,
            body.len(),
            port = self.port
        );
        let stream = self.reader.get_mut();
        stream.write_all(head.as_bytes()).unwrap();
        stream.write_all(&body).unwrap();
        let mut line = String::new();
        self.reader.read_line(&mut line).unwrap();
        let status: u16 = line.split(' ').nth(1).unwrap().parse().unwrap();
        let mut length = 0;
        loop {
            line.clear();
            self.reader.read_line(&mut line).unwrap();
            if line == "\r\n" {
                break;
            }
            if let Some((k, v)) = line.split_once(':')
                && k.eq_ignore_ascii_case("content-length")
            {
                length = v.trim().parse().unwrap();
            }
        }
        let mut answer = vec![0; length];
        self.reader.read_exact(&mut answer).unwrap();
        (status, answer)
    }
}

fn median_and_max(mut times: Vec<Duration>) -> (Duration, Duration) {
    times.sort();
    (times[times.len() / 2], times[times.len() - 1])
}

fn bench(name: &str, text: &str, vertex: i64, drags: usize, finals: usize) {
    let dir = std::env::temp_dir().join(format!("tuckplot-bench-studio-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let design = dir.join(format!("{name}.toml"));
    std::fs::write(&design, text).unwrap();
    let studio = Studio::bind(design, 0).unwrap();
    let url = studio.url();
    let (port, token) = url
        .strip_prefix("http://127.0.0.1:")
        .and_then(|r| r.trim_end_matches('/').split_once('/'))
        .map(|(p, t)| (p.parse().unwrap(), t.to_string()))
        .unwrap();
    std::thread::spawn(move || studio.serve(&tuckplot::studio::run));
    let stream = TcpStream::connect(("127.0.0.1", port)).unwrap();
    // As a browser sends a request: at once, not held back for the head's ACK.
    stream.set_nodelay(true).unwrap();
    let mut client = Client {
        reader: BufReader::new(stream),
        port,
        token,
    };
    // The page's document of the file (api/design would also build its full view first).
    let mut doc =
        serde_json::to_value(tuckplot::studio::doc::DesignDoc::of_text(text).unwrap()).unwrap();
    if doc["edit"].as_array().is_none_or(|e| e.is_empty()) {
        doc["edit"] = json!([{ "vertex": vertex, "du_mm": 0.0 }]);
    }
    let last = doc["edit"].as_array().unwrap().len() - 1;
    let du0 = doc["edit"][last]["du_mm"].as_f64().unwrap_or(0.0);
    // Each request's time, and for api/build its view's faces, bytes, order and wedge faces.
    let mut timed = |path: &str, k: usize, near: Option<Value>| {
        doc["edit"][last]["du_mm"] = json!(du0 + 0.01 * (k % 20) as f64);
        let mut body = json!({ "doc": doc });
        if let Some(n) = near {
            body["near"] = n;
        }
        let t = Instant::now();
        let (status, answer) = client.ask("POST", path, &body);
        let took = t.elapsed();
        let reply: Value = serde_json::from_slice(&answer).unwrap_or(Value::Null);
        assert_eq!(status, 200, "{name}: {reply}");
        let view = &reply["view"];
        let count = |key: &str| view[key].as_u64().unwrap_or(0);
        let faces = view["faces"].as_array().map_or(0, Vec::len);
        let shape = (faces, answer.len(), count("order"), count("wedge_faces"));
        (took, shape)
    };
    let mut drags_of = |near: Option<Value>| {
        let runs: Vec<_> = (0..drags)
            .map(|k| timed("api/build", k, near.clone()))
            .collect();
        let shape = runs[0].1;
        let (med, max) = median_and_max(runs.into_iter().map(|r| r.0).collect());
        (med, max, shape)
    };
    let (med, max, (faces, bytes, order, per)) = drags_of(None);
    // As the page asks during a drag of a big pattern (web/studio/view3d.js, `dragNear`): the
    // wedges within DRAG_FACES / 2 faces on each side of the dragged one.
    let near = (order * per > DRAG_FACES).then(|| {
        let reach = (DRAG_FACES / per / 2).max(1);
        let (med, max, (faces, bytes, ..)) = drags_of(Some(json!({ "copy": 0, "reach": reach })));
        format!(
            "; with the {} wedges near the handle ({faces} faces, {:.2} MB a view): median {med:.2?}, at most {max:.2?}",
            2 * reach + 1,
            bytes as f64 / 1e6
        )
    });
    let done: Vec<Duration> = (0..finals)
        .map(|k| timed("api/closure", k, None).0)
        .collect();
    let (closure, _) = median_and_max(done);
    println!(
        "{name} ({faces} faces, {:.2} MB a view): api/build while dragging, kept alive: median {med:.2?}, at most {max:.2?} over {drags}{}; \
         api/closure once it settles (the thickness solve): median {closure:.2?} over {finals}",
        bytes as f64 / 1e6,
        near.unwrap_or_default()
    );
}

/// The page's `DRAG_FACES` (web/studio/view3d.js): past it, a drag's views hold fewer wedges.
const DRAG_FACES: u64 = 4000;

fn main() {
    let read = |f: &str| std::fs::read_to_string(f).expect("a bundled sample");
    bench("dome", &read("samples/dome.toml"), 4, 60, 5);
    bench("stool", &read("samples/stool.toml"), 6, 60, 5);
    bench(
        "big-48x200",
        &read("benches/designs/big-48x200.toml"),
        60,
        9,
        1,
    );
}
