//! The user's seal: a secret key in the user's own state folder, with which tuckplot marks the
//! files in an output folder that a later run must trust (a journal it plays back, the record of
//! the outputs it may remove). A file that came with a shared kit or archive cannot carry a
//! valid seal, so it is never acted on.
//!
//! The key lives in `$TUCKPLOT_STATE_DIR`, else `$XDG_STATE_HOME/tuckplot`, else
//! `$HOME/.local/state/tuckplot`, as `seal-key` (32 random bytes, mode 0600, owned by the user).

use hmac::{Hmac, KeyInit, Mac};
use sha2::{Digest, Sha256};
use std::io::{Read, Write};
use std::os::unix::fs::{DirBuilderExt, MetadataExt, OpenOptionsExt, PermissionsExt};
use std::path::{Path, PathBuf};

const KEY_FILE: &str = "seal-key";
const KEY_BYTES: usize = 32;

/// The user's key; `Seal::tag` marks bytes, `Seal::verify` checks a mark.
#[derive(Clone)]
pub struct Seal {
    key: [u8; KEY_BYTES],
}

impl std::fmt::Debug for Seal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Seal { .. }")
    }
}

/// SHA-256 of `bytes`, lowercase hex: how a file's content is named in journals and records.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The folder the key is kept in, from the environment (see the module's rule).
pub fn state_dir() -> Option<PathBuf> {
    let from = |var: &str| {
        std::env::var_os(var)
            .map(PathBuf::from)
            .filter(|p| p.is_absolute())
    };
    from("TUCKPLOT_STATE_DIR")
        .or_else(|| from("XDG_STATE_HOME").map(|p| p.join("tuckplot")))
        .or_else(|| from("HOME").map(|p| p.join(".local/state/tuckplot")))
}

impl Seal {
    /// The user's seal, made on first use; `None` where no private state folder can be had
    /// (then nothing in an output folder is trusted, and the callers say so).
    pub fn load() -> Option<Seal> {
        Seal::in_dir(&state_dir()?)
    }

    /// The seal kept in `dir` (made if it has none).
    pub fn in_dir(dir: &Path) -> Option<Seal> {
        std::fs::DirBuilder::new()
            .recursive(true)
            .mode(0o700)
            .create(dir)
            .ok()?;
        let path = dir.join(KEY_FILE);
        for _ in 0..2 {
            if let Some(seal) = read_key(&path) {
                return Some(seal);
            }
            match path.symlink_metadata() {
                // Keys are linked into place whole, so a short one is damage: made anew.
                Ok(m) if m.is_file() && m.uid() == euid() && m.len() != KEY_BYTES as u64 => {
                    let _ = std::fs::remove_file(&path);
                }
                // Anything else there (a link, another user's file, a key others can read) is
                // not trusted and not replaced.
                Ok(_) => return None,
                Err(_) => {}
            }
            // A new key is written under a name of its own, then linked into place: a second
            // process making one at the same time reads the winner's.
            let mut key = [0u8; KEY_BYTES];
            getrandom::fill(&mut key).ok()?;
            // Its own name per writer (threads of one process too), so no writer links another's
            // half-written key.
            let mut tag = [0u8; 8];
            getrandom::fill(&mut tag).ok()?;
            let fresh = dir.join(format!("{KEY_FILE}.{}.new", hex(&tag)));
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .mode(0o600)
                .open(&fresh)
                .ok()?;
            let _ = f
                .write_all(&key)
                .and_then(|_| f.sync_all())
                .and_then(|_| std::fs::hard_link(&fresh, &path));
            let _ = std::fs::remove_file(&fresh);
        }
        read_key(&path)
    }

    /// The mark of `bytes`: HMAC-SHA-256 under the user's key, hex.
    pub fn tag(&self, bytes: &[u8]) -> String {
        hex(&self.mac(bytes).finalize().into_bytes())
    }

    /// Whether `tag` is the mark of `bytes`.
    pub fn verify(&self, bytes: &[u8], tag: &str) -> bool {
        let Some(raw) = unhex(tag) else {
            return false;
        };
        self.mac(bytes).verify_slice(&raw).is_ok()
    }

    fn mac(&self, bytes: &[u8]) -> Hmac<Sha256> {
        let mut m = <Hmac<Sha256> as KeyInit>::new_from_slice(&self.key)
            .expect("HMAC takes a key of any length");
        m.update(bytes);
        m
    }
}

fn unhex(s: &str) -> Option<Vec<u8>> {
    if !s.len().is_multiple_of(2) || !s.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    (0..s.len())
        .step_by(2)
        .map(|k| u8::from_str_radix(&s[k..k + 2], 16).ok())
        .collect()
}

fn euid() -> u32 {
    // SAFETY: geteuid has no preconditions and cannot fail.
    unsafe { libc::geteuid() }
}

/// The key at `path` if it is one: a regular file (not a link) of the user's, private, of
/// exactly the key's length.
fn read_key(path: &Path) -> Option<Seal> {
    let meta = path.symlink_metadata().ok()?;
    let private = meta.permissions().mode() & 0o077 == 0;
    if !meta.is_file() || meta.uid() != euid() || !private || meta.len() != KEY_BYTES as u64 {
        return None;
    }
    let mut key = [0u8; KEY_BYTES];
    std::fs::File::open(path).ok()?.read_exact(&mut key).ok()?;
    Some(Seal { key })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mark_verifies_under_its_key_only() {
        let dir = std::env::temp_dir().join(format!("tuckplot-seal-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let a = Seal::in_dir(&dir.join("a")).unwrap();
        let again = Seal::in_dir(&dir.join("a")).unwrap();
        let b = Seal::in_dir(&dir.join("b")).unwrap();
        let tag = a.tag(b"journal text");
        assert_eq!(tag.len(), 64);
        assert!(again.verify(b"journal text", &tag), "the key is kept");
        assert!(!a.verify(b"journal text!", &tag));
        assert!(!b.verify(b"journal text", &tag), "another user's key");
        assert!(!a.verify(b"journal text", "zz"));
        let mode = std::fs::metadata(dir.join("a").join(KEY_FILE))
            .unwrap()
            .permissions()
            .mode();
        assert_eq!(mode & 0o777, 0o600);
        // A torn key (a kill while it was written) is replaced; a key others can read is not
        // trusted.
        std::fs::create_dir_all(dir.join("c")).unwrap();
        std::fs::write(dir.join("c").join(KEY_FILE), b"short").unwrap();
        assert!(Seal::in_dir(&dir.join("c")).is_some());
        let open = dir.join("d");
        std::fs::create_dir_all(&open).unwrap();
        std::fs::write(open.join(KEY_FILE), [7u8; KEY_BYTES]).unwrap();
        std::fs::set_permissions(open.join(KEY_FILE), std::fs::Permissions::from_mode(0o644))
            .unwrap();
        assert!(read_key(&open.join(KEY_FILE)).is_none());
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
