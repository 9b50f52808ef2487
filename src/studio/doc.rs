//! The design as the studio page edits it: the design file's tables as plain JSON, turned back
//! into design-file text for the same validation as the command line (`design::parse`), and
//! saved into the user's file with their comments and layout kept where the content did not
//! change.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use toml_edit::{DocumentMut, Item, Table};

/// A design file's content (`shared/design/design-file.md`), every field as the file has it.
/// Unknown keys are refused, as the file's own parser does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignDoc {
    /// `format`: the file format's version (1).
    pub format: i64,
    /// `name`: the design's name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// `[shape]`.
    pub shape: ShapeDoc,
    /// The `[[edit]]` tables.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub edit: Vec<EditDoc>,
    /// The `[[tuck]]` tables.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tuck: Vec<TuckDoc>,
    /// `[fabrication]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fabrication: Option<FabricationDoc>,
}

/// `[shape]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeDoc {
    /// `order`: N.
    pub order: i64,
    /// `phi_deg`.
    pub phi_deg: f64,
    /// `radii_mm`.
    pub radii_mm: Vec<f64>,
    /// `branch`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub branch: Option<Vec<i64>>,
    /// `free_angles_deg`, by vertex.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_angles_deg: Option<BTreeMap<String, f64>>,
    /// `outside`: `front` or `back`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outside: Option<String>,
    /// `flat_centre`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flat_centre: Option<bool>,
}

/// One `[[edit]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditDoc {
    /// `vertex`: i of `P_i`.
    pub vertex: i64,
    /// `du_mm`: radial move.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub du_mm: Option<f64>,
    /// `dv_mm`: move along z.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dv_mm: Option<f64>,
    /// `mode`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<String>,
    /// `to`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<String>,
}

/// One `[[tuck]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuckDoc {
    /// `region`: the blank region's id.
    pub region: String,
    /// `s`: t-point parameters.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub s: Option<Vec<f64>>,
    /// `roots`: +1 or -1 per t-point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roots: Option<Vec<i64>>,
    /// `t_mode`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub t_mode: Option<String>,
    /// `search`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<bool>,
    /// `prefer`: `tuck` or `flap`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prefer: Option<String>,
}

/// `[fabrication]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FabricationDoc {
    /// `profile`: the material profile.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<String>,
    /// `sheet_mm`: the stock sheet.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sheet_mm: Option<Vec<f64>>,
}

impl DesignDoc {
    /// The document of a design file's text, for the page (`None`: the text is not a design
    /// file of this form; the page then shows the parser's message).
    pub fn of_text(text: &str) -> Option<DesignDoc> {
        toml::from_str(text).ok()
    }

    /// The design-file text of the document.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a design document is plain TOML")
    }
}

/// `original` (a design file's text) with the content of `doc`: every key whose value changed
/// is written anew, keys and tables the document no longer has are removed, new ones appended;
/// everything else, comments and layout included, is kept as it was.
pub fn updated_text(original: &str, doc: &DesignDoc) -> String {
    let new: DocumentMut = doc.to_toml().parse().expect("our own TOML parses");
    let Ok(mut old) = original.parse::<DocumentMut>() else {
        return new.to_string();
    };
    merge_table(old.as_table_mut(), new.as_table());
    old.to_string()
}

/// Make `old` hold what `new` holds, keeping what did not change.
fn merge_table(old: &mut Table, new: &Table) {
    let gone: Vec<String> = old
        .iter()
        .filter(|(k, _)| !new.contains_key(k))
        .map(|(k, _)| k.to_string())
        .collect();
    for k in gone {
        old.remove(&k);
    }
    for (key, item) in new.iter() {
        match (old.get_mut(key), item) {
            (Some(Item::Table(o)), Item::Table(n)) => merge_table(o, n),
            (Some(Item::ArrayOfTables(o)), Item::ArrayOfTables(n)) => {
                while o.len() > n.len() {
                    o.remove(o.len() - 1);
                }
                for (i, t) in n.iter().enumerate() {
                    match o.get_mut(i) {
                        Some(ot) => merge_table(ot, t),
                        None => o.push(t.clone()),
                    }
                }
            }
            (Some(Item::Value(o)), Item::Value(n)) => set_value(o, n.clone()),
            // The user wrote an inline table where ours is a table: keep theirs inline.
            (Some(Item::Value(o)), Item::Table(n)) => set_value(
                o,
                toml_edit::Value::InlineTable(n.clone().into_inline_table()),
            ),
            (_, item) => {
                old.insert(key, item.clone());
            }
        }
    }
}

/// `new` in place of `old` when their content differs, with `old`'s comments and spacing.
fn set_value(old: &mut toml_edit::Value, new: toml_edit::Value) {
    if !same_value(old, &new) {
        let decor = old.decor().clone();
        *old = new;
        *old.decor_mut() = decor;
    }
}

/// Whether two TOML values are the same content (`6.70` and `6.7` are, and so are `90` and
/// `90.0`: the design file takes an integer wherever it takes a number).
fn same_value(a: &toml_edit::Value, b: &toml_edit::Value) -> bool {
    let plain = |v: &toml_edit::Value| -> Option<toml::Value> {
        let text = format!("x = {}", v.clone().decorated("", ""));
        let t: toml::Table = toml::from_str(&text).ok()?;
        t.get("x").cloned()
    };
    matches!((plain(a), plain(b)), (Some(x), Some(y)) if same_content(&x, &y))
}

fn same_content(a: &toml::Value, b: &toml::Value) -> bool {
    use toml::Value::{Array, Float, Integer, Table};
    match (a, b) {
        (Integer(x), Float(y)) | (Float(y), Integer(x)) => *x as f64 == *y,
        (Array(x), Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_content(p, q))
        }
        (Table(x), Table(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.get(k).is_some_and(|w| same_content(v, w)))
        }
        _ => a == b,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const STOOL: &str = include_str!("../../samples/stool.toml");

    #[test]
    fn a_design_round_trips_through_the_document() {
        let doc = DesignDoc::of_text(STOOL).unwrap();
        assert_eq!(doc.shape.order, 8);
        let again = DesignDoc::of_text(&doc.to_toml()).unwrap();
        assert_eq!(doc, again);
    }

    #[test]
    fn an_unchanged_document_leaves_the_file_as_it_was() {
        let doc = DesignDoc::of_text(STOOL).unwrap();
        assert_eq!(updated_text(STOOL, &doc), STOOL);
    }

    /// A changed value is written anew with its trailing comment kept; the other lines,
    /// comments and blank lines stay byte for byte.
    #[test]
    fn a_change_rewrites_only_its_value() {
        let mut doc = DesignDoc::of_text(STOOL).unwrap();
        doc.tuck[0].s = Some(vec![0.25, 0.7]);
        let text = updated_text(STOOL, &doc);
        assert_eq!(DesignDoc::of_text(&text).unwrap(), doc);
        let changed: Vec<(&str, &str)> = STOOL
            .lines()
            .zip(text.lines())
            .filter(|(a, b)| a != b)
            .collect();
        assert_eq!(changed.len(), 1, "{changed:?}");
        assert!(
            changed[0].1.starts_with("s = [0.25, 0.7]"),
            "{}",
            changed[0].1
        );
        assert!(changed[0].1.contains("# t-points at 30 % and 70 % of p2p8"));
        assert_eq!(STOOL.lines().count(), text.lines().count());
    }

    #[test]
    fn integers_written_for_numbers_stay_as_written() {
        let text =
            "format = 1\n[shape]\norder = 8\nphi_deg = 90 # upright\nradii_mm = [40, 80.5]\n";
        let doc = DesignDoc::of_text(text).unwrap();
        assert_eq!(doc.shape.phi_deg, 90.0);
        assert_eq!(updated_text(text, &doc), text);
    }

    #[test]
    fn added_and_removed_tables_follow_the_document() {
        let mut doc = DesignDoc::of_text(STOOL).unwrap();
        let edits = doc.edit.len();
        doc.edit.pop();
        doc.tuck.clear();
        let text = updated_text(STOOL, &doc);
        let back = DesignDoc::of_text(&text).unwrap();
        assert_eq!(back.edit.len(), edits - 1);
        assert!(back.tuck.is_empty() && !text.contains("[[tuck]]"));
        doc.edit.push(EditDoc {
            vertex: 5,
            du_mm: Some(1.5),
            dv_mm: None,
            mode: Some("freeze".into()),
            to: None,
        });
        let back = DesignDoc::of_text(&updated_text(&text, &doc)).unwrap();
        assert_eq!(back, doc);
    }
}
