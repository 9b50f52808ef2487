//! The studio's HTTP server: one local user, on the loopback address only. Every request must
//! carry the session's random token as the first path segment, name this server in its `Host`
//! header (no DNS rebinding), and, for a write, come from this server's own page (`Origin`); a
//! request body is at most `MAX_BODY` bytes. It writes only the design file (`save`) and, through
//! the commands it runs, the usual output folders.

use super::action::Runner;
use super::api;
use super::assets;
use super::reply::Reply;
use std::io::Read;
use std::path::PathBuf;
use tiny_http::{Header, Method, Request, Response, Server};

/// The largest request body accepted, bytes (a design is a few kilobytes).
pub const MAX_BODY: usize = 1 << 20;

/// A bound studio: the server, its token and the design it edits.
pub struct Studio {
    server: Server,
    token: String,
    port: u16,
    pub(super) design: PathBuf,
}

impl Studio {
    /// Bind to `127.0.0.1:port` (`0`: a free port) for the design file `design`.
    pub fn bind(design: PathBuf, port: u16) -> std::io::Result<Studio> {
        let server = Server::http(("127.0.0.1", port)).map_err(std::io::Error::other)?;
        let port = server
            .server_addr()
            .to_ip()
            .map(|a| a.port())
            .ok_or_else(|| std::io::Error::other("not an IP socket"))?;
        Ok(Studio {
            server,
            token: token()?,
            port,
            design,
        })
    }

    /// The address to open: the page, with the token.
    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/{}/", self.port, self.token)
    }

    /// Answer requests until the process ends.
    pub fn serve(&self, run: &Runner) {
        let mut state = api::State::new(self.design.clone());
        for request in self.server.incoming_requests() {
            let reply = match self.admit(&request) {
                Err(refusal) => refusal,
                Ok(path) => {
                    let path = path.to_string();
                    self.route(request, &path, &mut state, run);
                    continue;
                }
            };
            respond(request, reply);
        }
    }

    /// The path after the token, if the request may be answered at all.
    fn admit<'r>(&self, request: &'r Request) -> Result<&'r str, Reply> {
        let header = |name: &'static str| {
            request
                .headers()
                .iter()
                .find(|h| h.field.equiv(name))
                .map(|h| h.value.as_str())
        };
        let hosts = [
            format!("127.0.0.1:{}", self.port),
            format!("localhost:{}", self.port),
        ];
        if !header("Host").is_some_and(|h| hosts.iter().any(|a| a == h)) {
            return Err(Reply::refused(
                403,
                "the Host header does not name this studio",
            ));
        }
        let origin_ok = |o: &str| hosts.iter().any(|a| o == format!("http://{a}"));
        match header("Origin") {
            Some(o) if !origin_ok(o) => {
                return Err(Reply::refused(403, "a request from another site"));
            }
            None if *request.method() != Method::Get => {
                return Err(Reply::refused(403, "a write without the page's Origin"));
            }
            _ => {}
        }
        let url = request.url();
        let path = url.split('?').next().unwrap_or("");
        let rest = path.strip_prefix('/').unwrap_or(path);
        let (token, rest) = rest.split_once('/').unwrap_or((rest, ""));
        if !same_token(token, &self.token) {
            return Err(Reply::refused(403, "no or a wrong session token"));
        }
        if request.body_length().is_some_and(|n| n > MAX_BODY) {
            return Err(Reply::refused(413, "the request body is too large"));
        }
        Ok(rest)
    }

    fn route(&self, mut request: Request, path: &str, state: &mut api::State, run: &Runner) {
        let reply = if *request.method() == Method::Get {
            match path {
                "api/design" => api::design(state),
                "api/changed" => api::changed(state),
                _ => match path.strip_prefix("out/") {
                    Some(file) => api::output_file(state, file),
                    None => assets::get(path),
                },
            }
        } else if *request.method() == Method::Post {
            match body(&mut request) {
                Err(reply) => reply,
                Ok(body) => match path {
                    "api/build" => api::build(state, &body),
                    "api/search" => api::search(state, &body),
                    "api/fold" => api::fold(state, &body),
                    "api/load" => api::load(state, &body),
                    "api/save" => api::save(state, &body),
                    "api/run" => api::run(state, &body, run),
                    _ => Reply::refused(404, "no such request"),
                },
            }
        } else {
            Reply::refused(405, "only GET and POST")
        };
        respond(request, reply);
    }
}

/// The request body, at most `MAX_BODY` bytes.
fn body(request: &mut Request) -> Result<Vec<u8>, Reply> {
    let mut bytes = Vec::new();
    request
        .as_reader()
        .take(MAX_BODY as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Reply::refused(400, &format!("reading the request: {e}")))?;
    if bytes.len() > MAX_BODY {
        return Err(Reply::refused(413, "the request body is too large"));
    }
    Ok(bytes)
}

fn respond(request: Request, reply: Reply) {
    let header = |k: &str, v: &str| Header::from_bytes(k.as_bytes(), v.as_bytes()).expect("header");
    let response = Response::from_data(reply.body)
        .with_status_code(reply.status)
        .with_header(header("Content-Type", reply.content_type))
        .with_header(header("Cache-Control", "no-store"))
        .with_header(header("X-Content-Type-Options", "nosniff"))
        .with_header(header("Referrer-Policy", "no-referrer"));
    // The client may have gone; nothing to do then.
    let _ = request.respond(response);
}

/// 128 random bits, hex.
fn token() -> std::io::Result<String> {
    let mut bytes = [0u8; 16];
    std::fs::File::open("/dev/urandom")?.read_exact(&mut bytes)?;
    Ok(bytes.iter().map(|b| format!("{b:02x}")).collect())
}

/// Token comparison in time independent of where the first difference is.
fn same_token(given: &str, ours: &str) -> bool {
    given.len() == ours.len()
        && given
            .bytes()
            .zip(ours.bytes())
            .fold(0u8, |d, (a, b)| d | (a ^ b))
            == 0
}
