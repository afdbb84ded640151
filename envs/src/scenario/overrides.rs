//! Dotted-key overrides written into a scenario's TOML text before it is parsed.
//!
//! Writing the value into the document (rather than into the parsed structs) means an override
//! goes through exactly the checks a file does: an unknown key is rejected by the schema's
//! `deny_unknown_fields`, a wrong type by serde, a bad value by validation.

use super::error::ScenarioError;
use std::path::Path;
use toml_edit::{ArrayOfTables, DocumentMut, InlineTable, Item, Table, TableLike, Value};

/// One override: a dotted key path such as `sensors.lidar.beams` and the value written there.
pub type Override = (String, Value);

/// One step of a key path: a table key or an array index.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Splits `a.b[3].c` or `a.b.3.c` into segments. All-digit parts are array indices; the error
/// says why the key is malformed.
fn parse_key(key: &str) -> Result<Vec<Segment>, String> {
    let bad = |why: &str| why.to_owned();
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() && rest.is_empty() {
            return Err(bad("empty key segment"));
        }
        if !name.is_empty() {
            if name.bytes().all(|b| b.is_ascii_digit()) {
                out.push(Segment::Index(
                    name.parse().map_err(|_| bad("index too large"))?,
                ));
            } else {
                out.push(Segment::Key(name.to_owned()));
            }
        }
        while !rest.is_empty() {
            let close = rest.find(']').ok_or_else(|| bad("unclosed `[`"))?;
            let index = rest[1..close]
                .parse()
                .map_err(|_| bad("`[...]` must hold an array index"))?;
            out.push(Segment::Index(index));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(bad("unexpected text after `]`"));
            }
        }
    }
    if out.is_empty() {
        return Err(bad("empty key"));
    }
    Ok(out)
}

/// A position in the document while walking a key path.
enum Cursor<'a> {
    /// A `[table]` (`inline = false`) or an inline table `{ ... }` (`inline = true`).
    Table(&'a mut dyn TableLike, bool),
    /// A `[[array of tables]]`.
    Tables(&'a mut ArrayOfTables),
    /// Any other value (arrays included).
    Value(&'a mut Value),
}

impl Cursor<'_> {
    fn kind(&self) -> &'static str {
        match self {
            Cursor::Table(..) => "table",
            Cursor::Tables(_) => "array of tables",
            Cursor::Value(v) => v.type_name(),
        }
    }
}

fn of_item(item: &mut Item) -> Result<Cursor<'_>, String> {
    match item {
        Item::Table(t) => Ok(Cursor::Table(t, false)),
        Item::ArrayOfTables(a) => Ok(Cursor::Tables(a)),
        Item::Value(v) => Ok(of_value(v)),
        Item::None => Err("empty item".to_owned()),
    }
}

fn of_value(v: &mut Value) -> Cursor<'_> {
    match v {
        Value::InlineTable(t) => Cursor::Table(t, true),
        other => Cursor::Value(other),
    }
}

/// Returns the TOML `text` with every `(key, value)` of `overrides` written into it, in order
/// (comments and layout kept), for [`super::Scenario::from_str`] to parse and check; `origin` is
/// the file the text was read from, named in errors.
///
/// Keys are dotted paths; array elements are addressed by index, `estimators.0.particles` or
/// `estimators[0].particles`. Missing tables on the way are created.
///
/// Text that is not valid TOML is returned unchanged, so the scenario loader reports the syntax
/// error with its position.
///
/// # Errors
/// [`ScenarioError::Override`] for a malformed key, an index past the end of an array, or a
/// key path that runs through a plain value (`robot.kind.x`). Unknown keys are *not* detected
/// here: they are written, and the schema rejects them when the text is parsed.
pub fn apply_overrides(
    text: &str,
    overrides: &[Override],
    origin: &Path,
) -> Result<String, ScenarioError> {
    if overrides.is_empty() {
        return Ok(text.to_owned());
    }
    let Ok(mut doc) = text.parse::<DocumentMut>() else {
        return Ok(text.to_owned());
    };
    for (key, value) in overrides {
        parse_key(key)
            .and_then(|path| set(doc.as_table_mut(), &path, value.clone()))
            .map_err(|message| ScenarioError::Override {
                file: origin.to_owned(),
                key: key.clone(),
                message,
            })?;
    }
    Ok(doc.to_string())
}

fn set(root: &mut Table, path: &[Segment], value: Value) -> Result<(), String> {
    let (last, parents) = path.split_last().ok_or("empty key")?;
    let mut cursor = Cursor::Table(root, false);
    for seg in parents {
        cursor = descend(cursor, seg)?;
    }
    match (cursor, last) {
        (Cursor::Table(t, _), Segment::Key(k)) => {
            t.insert(k, Item::Value(value));
            Ok(())
        }
        (Cursor::Value(Value::Array(a)), Segment::Index(i)) => {
            if *i >= a.len() {
                return Err(format!("index {i} past the end of an array of {}", a.len()));
            }
            a.replace(*i, value);
            Ok(())
        }
        (c, Segment::Key(k)) => Err(format!("`{k}`'s parent is a {}, not a table", c.kind())),
        (c, Segment::Index(i)) => Err(format!("[{i}] applied to a {}", c.kind())),
    }
}

/// One step down the path, creating missing tables on the way.
fn descend<'a>(cursor: Cursor<'a>, seg: &Segment) -> Result<Cursor<'a>, String> {
    match (cursor, seg) {
        (Cursor::Table(t, inline), Segment::Key(k)) => {
            if !t.contains_key(k) {
                let fresh = if inline {
                    Item::Value(Value::InlineTable(InlineTable::new()))
                } else {
                    let mut table = Table::new();
                    table.set_implicit(true);
                    Item::Table(table)
                };
                t.insert(k, fresh);
            }
            of_item(t.get_mut(k).ok_or("key vanished")?)
        }
        (Cursor::Tables(a), Segment::Index(i)) => {
            let len = a.len();
            a.get_mut(*i)
                .map(|t| Cursor::Table(t, false))
                .ok_or_else(|| format!("index {i} past the end of an array of {len} tables"))
        }
        (Cursor::Value(Value::Array(a)), Segment::Index(i)) => {
            let len = a.len();
            a.get_mut(*i)
                .map(of_value)
                .ok_or_else(|| format!("index {i} past the end of an array of {len}"))
        }
        (c, Segment::Key(k)) => Err(format!("`{k}`'s parent is a {}, not a table", c.kind())),
        (c, Segment::Index(i)) => Err(format!("[{i}] applied to a {}", c.kind())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"schema_version = 1
# a comment that must survive
[sensors.lidar]
beams = 360 # trailing comment

[route]
kind = "waypoints"
points = [[1.0, 2.0], [3.0, 4.0]]
controller = { k_w = 2.0 }

[[estimators]]
kind = "dead_reckoning"
"#;

    fn with(overrides: &[(&str, Value)]) -> Result<toml::Table, ScenarioError> {
        let o: Vec<_> = overrides
            .iter()
            .map(|(k, v)| ((*k).to_owned(), v.clone()))
            .collect();
        let text = apply_overrides(TEXT, &o, Path::new("t.toml"))?;
        Ok(text.parse::<toml::Table>().expect("valid TOML"))
    }

    #[test]
    fn keys_parse_with_dots_and_brackets() {
        let k = |s: &str| Segment::Key(s.to_owned());
        assert_eq!(
            parse_key("estimators.0.particles").unwrap(),
            [k("estimators"), Segment::Index(0), k("particles")]
        );
        assert_eq!(
            parse_key("route.points[1][0]").unwrap(),
            [
                k("route"),
                k("points"),
                Segment::Index(1),
                Segment::Index(0)
            ]
        );
        for bad in ["", "a..b", "a[x]", "a[1", "a[1]b"] {
            assert!(parse_key(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn values_are_replaced_added_and_nested_tables_created() {
        let t = with(&[
            ("sensors.lidar.beams", Value::from(90i64)),
            ("sensors.methane.sigma", Value::from(0.2)),
            ("route.points[1][0]", Value::from(9.5)),
            ("route.controller.w_max", Value::from(0.5)),
            ("estimators.0.id", Value::from("dr")),
            ("seed", Value::from(7i64)),
        ])
        .unwrap();
        assert_eq!(t["sensors"]["lidar"]["beams"].as_integer(), Some(90));
        assert_eq!(t["sensors"]["methane"]["sigma"].as_float(), Some(0.2));
        assert_eq!(t["route"]["points"][1][0].as_float(), Some(9.5));
        assert_eq!(t["route"]["controller"]["w_max"].as_float(), Some(0.5));
        assert_eq!(t["route"]["controller"]["k_w"].as_float(), Some(2.0));
        assert_eq!(t["estimators"][0]["id"].as_str(), Some("dr"));
        assert_eq!(t["seed"].as_integer(), Some(7));
        let seed = [("seed".to_owned(), Value::from(7i64))];
        let text = apply_overrides(TEXT, &seed, Path::new("t.toml")).unwrap();
        assert!(text.contains("# a comment that must survive"), "{text}");
    }

    #[test]
    fn paths_through_values_or_past_the_end_are_errors() {
        for (key, why) in [
            ("route.kind.x", "not a table"),
            ("estimators.3.id", "past the end"),
            ("route.points[5]", "past the end"),
            ("schema_version[0]", "applied to a integer"),
        ] {
            let e = with(&[(key, Value::from(1i64))]).unwrap_err().to_string();
            assert!(
                e.starts_with(&format!("t.toml: override `{key}`: ")) && e.contains(why),
                "{key}: {e}"
            );
        }
    }
}
