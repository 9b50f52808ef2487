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

/// A field the file takes as a whole number, as the page sent it: a fraction is kept, so the
/// design parser refuses it in its own words, at its line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Whole {
    /// A whole number.
    Int(i64),
    /// Anything else the page sent.
    Float(f64),
}

/// `[shape]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeDoc {
    /// `order`: N.
    pub order: Whole,
    /// `phi_deg`.
    pub phi_deg: f64,
    /// `radii_mm`.
    pub radii_mm: Vec<f64>,
    /// `branch`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub branch: Option<Vec<Whole>>,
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
    pub vertex: Whole,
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
    pub roots: Option<Vec<Whole>>,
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
/// is written anew, keys and tables the document no longer has are removed, new ones added
/// where they belong (a new `[[edit]]` after the other edits, or where the edits go); everything
/// else, comments and layout included, is kept as it was.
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
    for (i, (key, item)) in new.iter().enumerate() {
        match (old.get_mut(key), item) {
            (Some(Item::Table(o)), Item::Table(n)) => merge_table(o, n),
            (Some(Item::ArrayOfTables(o)), Item::ArrayOfTables(n)) => {
                while o.len() > n.len() {
                    o.remove(o.len() - 1);
                }
                for (i, t) in n.iter().enumerate() {
                    match o.get_mut(i) {
                        Some(ot) => merge_table(ot, t),
                        // Unplaced, it is written after the table before it: the last of o.
                        None => {
                            let mut t = t.clone();
                            unplace(&mut t);
                            o.push(t);
                        }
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
                // A new table goes after the tables of the keys before it in the document.
                let after = new
                    .iter()
                    .take(i)
                    .filter_map(|(k, _)| old.get(k))
                    .filter_map(last_position)
                    .max();
                let mut item = item.clone();
                let tables: Vec<&mut Table> = match &mut item {
                    Item::Table(t) => vec![t],
                    Item::ArrayOfTables(a) => a.iter_mut().collect(),
                    _ => Vec::new(),
                };
                for (j, t) in tables.into_iter().enumerate() {
                    unplace(t);
                    if j == 0 {
                        t.set_position(after);
                    }
                }
                old.insert(key, item);
            }
        }
    }
}

/// `t` and the tables in it unplaced: each is then written after the table visited before it.
fn unplace(t: &mut Table) {
    t.set_position(None);
    for (_, item) in t.iter_mut() {
        match item {
            Item::Table(t) => unplace(t),
            Item::ArrayOfTables(a) => a.iter_mut().for_each(unplace),
            _ => {}
        }
    }
}

/// The largest position of a table in `item`, nested ones included (none for a value).
fn last_position(item: &Item) -> Option<isize> {
    fn of_table(t: &Table) -> Option<isize> {
        t.iter()
            .filter_map(|(_, i)| last_position(i))
            .chain(t.position())
            .max()
    }
    match item {
        Item::Table(t) => of_table(t),
        Item::ArrayOfTables(a) => a.iter().filter_map(of_table).max(),
        _ => None,
    }
}

/// `new` in place of `old` when their content differs, with `old`'s comments and spacing; an
/// array keeps each element's comments and line.
fn set_value(old: &mut toml_edit::Value, new: toml_edit::Value) {
    if same_value(old, &new) {
        return;
    }
    if let (toml_edit::Value::Array(o), toml_edit::Value::Array(n)) = (&mut *old, &new) {
        merge_array(o, n);
        return;
    }
    let decor = old.decor().clone();
    *old = new;
    *old.decor_mut() = decor;
}

/// `old`'s elements become `new`'s, element by element. In a multi-line array the comment
/// after an element is in the next element's prefix (or the array's trailing text), so a
/// removed last element leaves its prefix as the trailing text.
fn merge_array(old: &mut toml_edit::Array, new: &toml_edit::Array) {
    let prefix_of = |v: &toml_edit::Value| -> String {
        v.decor()
            .prefix()
            .and_then(|p| p.as_str())
            .unwrap_or(" ")
            .to_string()
    };
    while old.len() > new.len() {
        let removed = old.remove(old.len() - 1);
        let prefix = prefix_of(&removed);
        if let Some(k) = prefix.rfind('\n') {
            // Its comment line, then the indentation `]` had.
            let trailing = old.trailing().as_str().unwrap_or("").to_string();
            let before_bracket = trailing.rfind('\n').map_or("", |j| &trailing[j + 1..]);
            old.set_trailing(format!("{}{before_bracket}", &prefix[..=k]));
        }
    }
    for (i, v) in new.iter().enumerate() {
        match old.get_mut(i) {
            Some(o) => set_value(o, v.clone()),
            None => {
                // On the line after the last element, indented as it is (the text before `]`,
                // the last element's comment, moves before it), or after a space.
                let indent = old
                    .iter()
                    .last()
                    .map(prefix_of)
                    .map(|p| match p.rfind('\n') {
                        Some(k) => p[k + 1..].to_string(),
                        None => String::new(),
                    });
                let trailing = old.trailing().as_str().unwrap_or("").to_string();
                let prefix = match (indent, trailing.rfind('\n')) {
                    (Some(indent), Some(k)) => {
                        old.set_trailing(format!("\n{}", &trailing[k + 1..]));
                        format!("{}{indent}", &trailing[..=k])
                    }
                    (Some(_), None) => " ".to_string(),
                    (None, _) => String::new(),
                };
                old.push_formatted(v.clone().decorated(prefix, ""));
            }
        }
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
        assert_eq!(doc.shape.order, Whole::Int(8));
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
            vertex: Whole::Int(5),
            du_mm: Some(1.5),
            dv_mm: None,
            mode: Some("freeze".into()),
            to: None,
        });
        let back = DesignDoc::of_text(&updated_text(&text, &doc)).unwrap();
        assert_eq!(back, doc);
    }

    /// The text's tables in order, by their header lines.
    fn headers(text: &str) -> Vec<&str> {
        text.lines().filter(|l| l.starts_with('[')).collect()
    }

    /// Edits added with none left go where edits go (after `[shape]`, before the tucks), and
    /// another one after the last edit.
    #[test]
    fn new_tables_go_with_their_kind() {
        let mut doc = DesignDoc::of_text(STOOL).unwrap();
        let edits = doc.edit.clone();
        doc.edit.clear();
        let none = updated_text(STOOL, &doc);
        doc.edit = edits;
        let again = updated_text(&none, &doc);
        assert_eq!(DesignDoc::of_text(&again).unwrap(), doc);
        let order = [
            "[shape]",
            "[[edit]]",
            "[[edit]]",
            "[[tuck]]",
            "[fabrication]",
        ];
        assert_eq!(headers(&again), order);
        doc.edit.push(doc.edit[0].clone());
        let three = updated_text(STOOL, &doc);
        assert_eq!(DesignDoc::of_text(&three).unwrap(), doc);
        let order = [
            "[shape]",
            "[[edit]]",
            "[[edit]]",
            "[[edit]]",
            "[[tuck]]",
            "[fabrication]",
        ];
        assert_eq!(headers(&three), order);
        // The file's own text before the tucks is untouched.
        let head = &STOOL[..STOOL.find("[[tuck]]").unwrap()];
        assert!(three.starts_with(head.trim_end()), "{three}");
        // With a nested table in [shape], a new edit goes after it.
        let nested = "format = 1\n[shape]\norder = 8\nphi_deg = 90\nradii_mm = [40, 50, 60]\n\n\
                      [shape.free_angles_deg]\n3 = 120.0\n\n[[tuck]]\nregion = \"R:2-6\"\n";
        let mut doc = DesignDoc::of_text(nested).unwrap();
        doc.edit.push(EditDoc {
            vertex: Whole::Int(2),
            du_mm: Some(1.0),
            dv_mm: None,
            mode: None,
            to: None,
        });
        let text = updated_text(nested, &doc);
        assert_eq!(
            headers(&text),
            ["[shape]", "[shape.free_angles_deg]", "[[edit]]", "[[tuck]]"]
        );
    }

    const COMMENTED: &str = "format = 1\n[shape]\norder = 8\nphi_deg = 90\nradii_mm = [\n    40.0, # the centre\n    50.0, # the rim\n    60.0, # the foot\n]\n";

    /// A multi-line array keeps each element on its line with its comment when one changes,
    /// grows or shrinks.
    #[test]
    fn multi_line_arrays_keep_their_comments() {
        let mut doc = DesignDoc::of_text(COMMENTED).unwrap();
        doc.shape.radii_mm[1] = 52.5;
        let text = updated_text(COMMENTED, &doc);
        assert_eq!(
            text,
            COMMENTED.replace("50.0, # the rim", "52.5, # the rim")
        );
        doc.shape.radii_mm.push(70.0);
        let text = updated_text(COMMENTED, &doc);
        assert_eq!(DesignDoc::of_text(&text).unwrap(), doc);
        assert!(
            text.contains("    52.5, # the rim\n    60.0, # the foot\n    70.0,\n]"),
            "{text}"
        );
        doc.shape.radii_mm.truncate(2);
        let text = updated_text(COMMENTED, &doc);
        assert_eq!(DesignDoc::of_text(&text).unwrap(), doc);
        assert!(
            text.contains("    40.0, # the centre\n    52.5, # the rim\n]"),
            "{text}"
        );
        // A one-line array stays on one line.
        let short = "format = 1\n[shape]\norder = 8\nphi_deg = 90\nradii_mm = [40, 50, 60] # mm\n";
        let mut doc = DesignDoc::of_text(short).unwrap();
        doc.shape.radii_mm.pop();
        assert!(updated_text(short, &doc).contains("radii_mm = [40, 50] # mm"));
        doc.shape.radii_mm.extend([60.0, 70.0]);
        assert!(updated_text(short, &doc).contains("radii_mm = [40, 50, 60, 70.0] # mm"));
    }

    /// The page's fraction where the file takes a whole number reaches the design parser.
    #[test]
    fn a_fraction_for_a_whole_number_is_the_parser_s_to_refuse() {
        let mut doc = DesignDoc::of_text(STOOL).unwrap();
        doc.shape.order = Whole::Float(2.5);
        let text = updated_text(STOOL, &doc);
        let e = crate::design::parse(std::path::Path::new("stool.toml"), &text).unwrap_err();
        assert_eq!(e.field, "order");
        assert!(e.message.contains("must be a whole number, not 2.5"), "{e}");
        let line = STOOL.lines().position(|l| l == "order = 8").unwrap() + 1;
        assert_eq!(e.line, Some(line));
    }
}
