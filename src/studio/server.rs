//! The studio's HTTP server: one local user, on the loopback address only. Every request must
//! carry the session's random token as the first path segment, name this server in its `Host`
//! header (no DNS rebinding), and, for a write, come from this server's own page (`Origin`); a
//! request body is at most `MAX_BODY` bytes. It writes only the design file (`save`) and, through
//! the commands it runs, the usual output folders.
//!
//! Each connection has a thread of its own (at most `MAX_CONNECTIONS`), answers without delay
//! (TCP_NODELAY) and is closed when a request stalls or its answer is not read within the
//! timeouts, so no client, with or without the token, holds up the page's requests.

use super::action::Runner;
use super::api;
use super::assets;
use super::reply::Reply;
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The largest request body accepted, bytes (a design is a few kilobytes).
pub const MAX_BODY: usize = 1 << 20;

/// The largest request head (request line and headers), bytes.
pub const MAX_HEAD: usize = 16 << 10;

/// Connections served at once; one more is closed as soon as it is accepted.
pub const MAX_CONNECTIONS: usize = 64;

/// A kept-alive connection with no new request for this long is closed.
pub const IDLE: Duration = Duration::from_secs(30);

/// Once a request has begun, all of it (head and body) must arrive within this time.
pub const REQUEST_DEADLINE: Duration = Duration::from_secs(2);

/// An answer the client does not take within this time closes its connection.
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(2);

/// A bound studio: the listener, its token and the design it edits.
pub struct Studio {
    listener: TcpListener,
    token: String,
    port: u16,
    pub(super) design: PathBuf,
}

/// One request as read from a connection.
struct Incoming {
    method: String,
    target: String,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
    /// Whether the connection stays open after the answer.
    keep_alive: bool,
}

impl Incoming {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }
}

/// Why a connection stops: it closed or stalled (nothing to answer), or its request is refused
/// with this answer (then it is closed).
enum Stop {
    Quiet,
    Refuse(Reply),
}

impl Studio {
    /// Bind to `127.0.0.1:port` (`0`: a free port) for the design file `design`.
    pub fn bind(design: PathBuf, port: u16) -> std::io::Result<Studio> {
        let listener = TcpListener::bind(("127.0.0.1", port))?;
        let port = listener.local_addr()?.port();
        Ok(Studio {
            listener,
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
        let state = api::State::new(self.design.clone());
        let open = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for stream in self.listener.incoming() {
                let Ok(stream) = stream else { continue };
                if open.fetch_add(1, Ordering::SeqCst) >= MAX_CONNECTIONS {
                    open.fetch_sub(1, Ordering::SeqCst);
                    continue;
                }
                let (state, open) = (&state, &open);
                scope.spawn(move || {
                    self.connection(stream, state, run);
                    open.fetch_sub(1, Ordering::SeqCst);
                });
            }
        });
    }

    /// Answer the requests of one connection in turn until it closes, stalls or is refused.
    fn connection(&self, mut stream: TcpStream, state: &api::State, run: &Runner) {
        if stream.set_nodelay(true).is_err()
            || stream.set_write_timeout(Some(WRITE_TIMEOUT)).is_err()
        {
            return;
        }
        let mut buffer = Vec::new();
        loop {
            let incoming = match read_request(&mut stream, &mut buffer) {
                Ok(r) => r,
                Err(Stop::Quiet) => return,
                Err(Stop::Refuse(reply)) => {
                    if write_reply(&mut stream, &reply, false).is_ok() {
                        linger(&mut stream);
                    }
                    return;
                }
            };
            let reply = match self.admit(&incoming) {
                Err(refusal) => refusal,
                Ok(path) => self.route(&incoming, path, state, run),
            };
            if write_reply(&mut stream, &reply, incoming.keep_alive).is_err()
                || !incoming.keep_alive
            {
                return;
            }
        }
    }

    /// The path after the token, if the request may be answered at all.
    fn admit<'r>(&self, request: &'r Incoming) -> Result<&'r str, Reply> {
        let hosts = [
            format!("127.0.0.1:{}", self.port),
            format!("localhost:{}", self.port),
        ];
        if !request
            .header("Host")
            .is_some_and(|h| hosts.iter().any(|a| a == h))
        {
            return Err(Reply::refused(
                403,
                "the Host header does not name this studio",
            ));
        }
        let origin_ok = |o: &str| hosts.iter().any(|a| o == format!("http://{a}"));
        match request.header("Origin") {
            Some(o) if !origin_ok(o) => {
                return Err(Reply::refused(403, "a request from another site"));
            }
            None if request.method != "GET" => {
                return Err(Reply::refused(403, "a write without the page's Origin"));
            }
            _ => {}
        }
        let path = request.target.split('?').next().unwrap_or("");
        let rest = path.strip_prefix('/').unwrap_or(path);
        let (token, rest) = rest.split_once('/').unwrap_or((rest, ""));
        if !same_token(token, &self.token) {
            return Err(Reply::refused(403, "no or a wrong session token"));
        }
        Ok(rest)
    }

    fn route(&self, request: &Incoming, path: &str, state: &api::State, run: &Runner) -> Reply {
        let body = &request.body;
        match request.method.as_str() {
            "GET" => match path {
                "api/design" => api::design(state),
                "api/changed" => api::changed(state),
                _ => match path.strip_prefix("out/") {
                    Some(file) => api::output_file(state, &percent_decoded(file)),
                    None => assets::get(path),
                },
            },
            "POST" => match path {
                "api/build" => api::build(state, body),
                "api/closure" => api::closure(state, body),
                "api/search" => api::search(state, body),
                "api/fold" => api::fold(state, body),
                "api/load" => api::load(state, body),
                "api/save" => api::save(state, body),
                "api/run" => api::run(state, body, run),
                _ => Reply::refused(404, "no such request"),
            },
            _ => Reply::refused(405, "only GET and POST"),
        }
    }
}

/// Read one request from `stream`; `buffer` holds what was read past the previous one (a
/// pipelined request). Waits up to [`IDLE`] for it to begin, then [`REQUEST_DEADLINE`] for all.
fn read_request(stream: &mut TcpStream, buffer: &mut Vec<u8>) -> Result<Incoming, Stop> {
    let mut deadline = (!buffer.is_empty()).then(|| Instant::now() + REQUEST_DEADLINE);
    let mut chunk = [0u8; 8192];
    let head_end = loop {
        if let Some(end) = buffer.windows(4).position(|w| w == b"\r\n\r\n") {
            break end + 4;
        }
        if buffer.len() > MAX_HEAD {
            return Err(Stop::Refuse(Reply::refused(
                431,
                "the request head is too large",
            )));
        }
        let n = read_some(stream, &mut chunk, deadline)?;
        buffer.extend_from_slice(&chunk[..n]);
        deadline.get_or_insert_with(|| Instant::now() + REQUEST_DEADLINE);
    };
    let mut headers = [httparse::EMPTY_HEADER; 64];
    let mut parsed = httparse::Request::new(&mut headers);
    let bad = |why: &str| Stop::Refuse(Reply::refused(400, why));
    match parsed.parse(&buffer[..head_end]) {
        Ok(httparse::Status::Complete(_)) => {}
        _ => return Err(bad("a malformed request")),
    }
    let method = parsed.method.unwrap_or("").to_string();
    let target = parsed.path.unwrap_or("").to_string();
    let version = parsed.version.unwrap_or(0);
    let headers: Vec<(String, String)> = parsed
        .headers
        .iter()
        .map(|h| {
            (
                h.name.to_string(),
                String::from_utf8_lossy(h.value).trim().to_string(),
            )
        })
        .collect();
    let find = |name: &str| {
        headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    };
    if find("Transfer-Encoding").is_some() {
        return Err(Stop::Refuse(Reply::refused(
            501,
            "a chunked body (send Content-Length)",
        )));
    }
    let length = match find("Content-Length") {
        None => 0,
        Some(v) => v
            .parse::<usize>()
            .map_err(|_| bad("a bad Content-Length"))?,
    };
    if length > MAX_BODY {
        return Err(Stop::Refuse(Reply::refused(
            413,
            "the request body is too large",
        )));
    }
    let connection = find("Connection").unwrap_or("").to_ascii_lowercase();
    let keep_alive = if version == 0 {
        connection.contains("keep-alive")
    } else {
        !connection.contains("close")
    };
    buffer.drain(..head_end);
    while buffer.len() < length {
        let n = read_some(stream, &mut chunk, deadline)?;
        buffer.extend_from_slice(&chunk[..n]);
    }
    let body = buffer.drain(..length).collect();
    Ok(Incoming {
        method,
        target,
        headers,
        body,
        keep_alive,
    })
}

/// Read what has arrived: waits up to [`IDLE`] before a request begins, and until `deadline`
/// once it has. End of stream, an error or a stall stops the connection.
fn read_some(
    stream: &mut TcpStream,
    chunk: &mut [u8],
    deadline: Option<Instant>,
) -> Result<usize, Stop> {
    let wait = match deadline {
        None => IDLE,
        Some(d) => d
            .checked_duration_since(Instant::now())
            .filter(|w| !w.is_zero())
            .ok_or(Stop::Quiet)?,
    };
    stream
        .set_read_timeout(Some(wait))
        .map_err(|_| Stop::Quiet)?;
    match stream.read(chunk) {
        Ok(0) | Err(_) => Err(Stop::Quiet),
        Ok(n) => Ok(n),
    }
}

/// After a refusal: stop writing and read away what the client is still sending (for up to a
/// second), so closing does not reset the connection before the client has read the answer.
fn linger(stream: &mut TcpStream) {
    let _ = stream.shutdown(std::net::Shutdown::Write);
    let until = Instant::now() + Duration::from_secs(1);
    let mut chunk = [0u8; 8192];
    let mut left = 2 * MAX_BODY;
    while left > 0 {
        match read_some(stream, &mut chunk, Some(until)) {
            Ok(n) => left = left.saturating_sub(n),
            Err(_) => return,
        }
    }
}

fn write_reply(stream: &mut TcpStream, reply: &Reply, keep_alive: bool) -> std::io::Result<()> {
    let head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nReferrer-Policy: no-referrer\r\nX-Frame-Options: DENY\r\nConnection: {}\r\n\r\n",
        reply.status,
        reason(reply.status),
        reply.content_type,
        reply.body.len(),
        if keep_alive { "keep-alive" } else { "close" }
    );
    let mut bytes = head.into_bytes();
    bytes.extend_from_slice(&reply.body);
    stream.write_all(&bytes)?;
    stream.flush()
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        413 => "Payload Too Large",
        422 => "Unprocessable Entity",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        501 => "Not Implemented",
        _ => "",
    }
}

/// A path segment with its `%XX` escapes decoded (a file name with spaces or `&`); an escape
/// that is not valid UTF-8 is kept as written.
fn percent_decoded(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[k] == b'%'
            && k + 2 < bytes.len()
            && let (Some(h), Some(l)) = (hex(bytes[k + 1]), hex(bytes[k + 2]))
        {
            out.push((h * 16 + l) as u8);
            k += 3;
            continue;
        }
        out.push(bytes[k]);
        k += 1;
    }
    String::from_utf8(out).unwrap_or_else(|_| s.to_string())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_in_a_file_name_are_decoded() {
        assert_eq!(percent_decoded("a%20b%26c.svg"), "a b&c.svg");
        assert_eq!(percent_decoded("plain.svg"), "plain.svg");
        assert_eq!(percent_decoded("100%"), "100%");
        assert_eq!(percent_decoded("%e2%82%ac"), "\u{20ac}");
        assert_eq!(percent_decoded("%ff"), "%ff");
    }
}
