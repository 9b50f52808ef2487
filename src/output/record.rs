//! The record of an output folder (`.tuckplot-record`): every file a run of this user's wrote
//! there, with the command that wrote it and the SHA-256 of what it wrote, sealed with the
//! user's key. A later run removes an earlier output only if this record lists it and its bytes
//! are still the ones written; a record that is not this user's (copied, planted) is ignored.

use super::seal::Seal;
use std::collections::BTreeMap;

/// The record's file name in the output folder.
pub const FILE: &str = ".tuckplot-record";
const HEADER: &str = "tuckplot-record 1";
const SEAL: &str = "seal ";

/// What the record says of one file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Written {
    /// The command that wrote it (`plot`, or `-` for a command that never removes).
    pub producer: String,
    /// SHA-256 of the bytes it wrote.
    pub hash: String,
}

/// The files of a record, by name.
pub type Record = BTreeMap<String, Written>;

/// The record's text, sealed.
pub fn render(record: &Record, seal: &Seal) -> String {
    let mut s = format!("{HEADER}\n");
    for (name, w) in record {
        s.push_str(&format!("{}\t{}\t{name}\n", w.producer, w.hash));
    }
    let tag = seal.tag(s.as_bytes());
    s.push_str(&format!("{SEAL}{tag}\n"));
    s
}

/// A record read back, if it carries this user's seal and every line is one we write.
pub fn parse(text: &str, seal: &Seal) -> Option<Record> {
    let at = text.rfind(&format!("\n{SEAL}"))? + 1;
    let (body, tail) = text.split_at(at);
    let tag = tail.strip_prefix(SEAL)?.strip_suffix('\n')?;
    if !body.starts_with(&format!("{HEADER}\n")) || !seal.verify(body.as_bytes(), tag) {
        return None;
    }
    let mut record = Record::new();
    for line in body.lines().skip(1) {
        let mut f = line.splitn(3, '\t');
        let (producer, hash, name) = (f.next()?, f.next()?, f.next()?);
        if !super::journal::plain(name) || name.starts_with(super::journal::PREFIX) {
            return None;
        }
        record.insert(
            name.to_string(),
            Written {
                producer: producer.to_string(),
                hash: hash.to_string(),
            },
        );
    }
    Some(record)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_reads_back_under_its_seal_only() {
        let dir = std::env::temp_dir().join(format!("tuckplot-record-{}", std::process::id()));
        let (ours, theirs) = (
            Seal::in_dir(&dir.join("a")).unwrap(),
            Seal::in_dir(&dir.join("b")).unwrap(),
        );
        let mut record = Record::new();
        record.insert(
            "stool-front.hpgl".into(),
            Written {
                producer: "plot".into(),
                hash: "ab".repeat(32),
            },
        );
        let text = render(&record, &ours);
        assert_eq!(parse(&text, &ours), Some(record));
        assert_eq!(parse(&text, &theirs), None);
        // A stranger's line added to it: the seal no longer holds.
        let planted = text.replacen("\nseal", "\nplot\tff\tinvoice.pdf\nseal", 1);
        assert_eq!(parse(&planted, &ours), None);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
