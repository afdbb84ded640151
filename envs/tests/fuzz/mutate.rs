//! Structure-aware mutations of scenario files: a key deleted, a line duplicated, a value
//! retyped, replaced by an extreme number or nested deep, the file truncated, invalid UTF-8 or
//! random bytes spliced in, or the whole file replaced by random bytes.

use proptest::prelude::*;
use toml_edit::{Array, DocumentMut, InlineTable, Item, Value};

/// A number a user (or a typo) might put anywhere.
pub fn extreme_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(1e300),
        Just(1e-300),
        Just(5e-324),
        Just(0.0),
        Just(-0.0),
        Just(-1.0),
        Just(1e9),
        Just(-1e9),
        -10.0..10.0f64,
        any::<f64>(),
    ]
}

/// An integer a user might put anywhere.
pub fn extreme_integer() -> impl Strategy<Value = i64> {
    prop_oneof![
        Just(i64::MAX),
        Just(i64::MIN),
        Just(0i64),
        Just(-1i64),
        Just(u32::MAX as i64 + 1),
        Just(1 << 40),
        -5..100_000i64,
    ]
}

/// A TOML value of any type, extreme numbers preferred.
pub fn any_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        4 => extreme_number().prop_map(Value::from),
        3 => extreme_integer().prop_map(Value::from),
        1 => any::<bool>().prop_map(Value::from),
        1 => "[a-z_ ]{0,12}".prop_map(|s| Value::from(s.as_str())),
        1 => Just("1979-05-27T07:32:00Z".parse::<Value>().unwrap()),
    ];
    leaf.prop_recursive(3, 12, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(|v| {
                let mut a = Array::new();
                for x in v {
                    a.push(x);
                }
                Value::Array(a)
            }),
            prop::collection::vec(("[a-z_]{1,8}", inner), 0..3).prop_map(|kv| {
                let mut t = InlineTable::new();
                for (k, v) in kv {
                    t.insert(&k, v);
                }
                Value::InlineTable(t)
            }),
        ]
    })
}

/// One mutation; indices are taken modulo what the file has.
#[derive(Clone, Debug)]
pub enum Mutation {
    /// Remove the key (or array element) at path `n` of the document.
    Delete(usize),
    /// Replace the value at path `n` by another value (of any type).
    Replace(usize, Value),
    /// Wrap the value at path `n` in `depth` arrays (or inline tables).
    Nest(usize, usize, bool),
    /// Repeat line `n` (a duplicated key or table header).
    DuplicateLine(usize),
    /// Cut the file at byte `n`.
    Truncate(usize),
    /// Insert bytes at byte `n` (often invalid UTF-8).
    Splice(usize, Vec<u8>),
    /// Replace the whole file by these bytes.
    Random(Vec<u8>),
}

/// A mutation.
pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => any::<usize>().prop_map(Mutation::Delete),
        6 => (any::<usize>(), any_value()).prop_map(|(n, v)| Mutation::Replace(n, v)),
        1 => (any::<usize>(), prop_oneof![1..40usize, Just(200), Just(5_000)], any::<bool>())
            .prop_map(|(n, d, t)| Mutation::Nest(n, d, t)),
        2 => any::<usize>().prop_map(Mutation::DuplicateLine),
        1 => any::<usize>().prop_map(Mutation::Truncate),
        1 => (any::<usize>(), prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(n, b)| Mutation::Splice(n, b)),
        1 => prop::collection::vec(any::<u8>(), 0..200).prop_map(Mutation::Random),
    ]
}

/// One step of a path into a document.
#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every path to a value, a table or an array of tables in `doc`, in document order.
fn paths(doc: &DocumentMut) -> Vec<Vec<Step>> {
    fn item(i: &Item, at: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
        match i {
            Item::Table(t) => {
                for (k, v) in t.iter() {
                    at.push(Step::Key(k.to_owned()));
                    out.push(at.clone());
                    item(v, at, out);
                    at.pop();
                }
            }
            Item::ArrayOfTables(a) => {
                for (n, t) in a.iter().enumerate() {
                    at.push(Step::Index(n));
                    out.push(at.clone());
                    for (k, v) in t.iter() {
                        at.push(Step::Key(k.to_owned()));
                        out.push(at.clone());
                        item(v, at, out);
                        at.pop();
                    }
                    at.pop();
                }
            }
            Item::Value(v) => value(v, at, out),
            Item::None => {}
        }
    }
    fn value(v: &Value, at: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
        match v {
            Value::Array(a) => {
                for (n, x) in a.iter().enumerate() {
                    at.push(Step::Index(n));
                    out.push(at.clone());
                    value(x, at, out);
                    at.pop();
                }
            }
            Value::InlineTable(t) => {
                for (k, x) in t.iter() {
                    at.push(Step::Key(k.to_owned()));
                    out.push(at.clone());
                    value(x, at, out);
                    at.pop();
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    item(doc.as_item(), &mut Vec::new(), &mut out);
    out
}

/// What a mutation does to the value at a path.
enum Edit {
    Remove,
    Set(Value),
    Nest(usize, bool),
}

/// `v` wrapped `depth` times in arrays (`tables`: in inline tables `{ x = … }`).
fn nested(v: Value, depth: usize, tables: bool) -> Value {
    let mut v = v;
    for _ in 0..depth {
        v = if tables {
            let mut t = InlineTable::new();
            t.insert("x", v);
            Value::InlineTable(t)
        } else {
            let mut a = Array::new();
            a.push(v);
            Value::Array(a)
        };
    }
    v
}

/// Applies `edit` at `path` below `item`.
fn edit_item(item: &mut Item, path: &[Step], edit: Edit) {
    let Some((first, rest)) = path.split_first() else {
        return;
    };
    let last = rest.is_empty();
    match (item, first) {
        (Item::Table(t), Step::Key(k)) => {
            if last {
                match edit {
                    Edit::Remove => {
                        t.remove(k);
                    }
                    Edit::Set(v) => {
                        t.insert(k, Item::Value(v));
                    }
                    Edit::Nest(d, tables) => {
                        let old = t.get(k).and_then(Item::as_value).cloned();
                        t.insert(k, Item::Value(nested(old.unwrap_or(0.into()), d, tables)));
                    }
                }
            } else if let Some(i) = t.get_mut(k) {
                edit_item(i, rest, edit);
            }
        }
        (Item::ArrayOfTables(a), Step::Index(n)) => {
            if last {
                if matches!(edit, Edit::Remove) && *n < a.len() {
                    a.remove(*n);
                }
            } else if let Some(t) = a.get_mut(*n) {
                let Some((Step::Key(k), rest)) = rest.split_first() else {
                    return;
                };
                if rest.is_empty() {
                    let mut one = Item::Table(t.clone());
                    edit_item(&mut one, &[Step::Key(k.clone())], edit);
                    if let Item::Table(changed) = one {
                        *t = changed;
                    }
                } else if let Some(i) = t.get_mut(k) {
                    edit_item(i, rest, edit);
                }
            }
        }
        (Item::Value(v), _) => edit_value(v, path, edit),
        _ => {}
    }
}

/// Applies `edit` at `path` below the value `v`.
fn edit_value(v: &mut Value, path: &[Step], edit: Edit) {
    let Some((first, rest)) = path.split_first() else {
        return;
    };
    let child = match (v, first) {
        (Value::Array(a), Step::Index(n)) if *n < a.len() => {
            if rest.is_empty() {
                match edit {
                    Edit::Remove => {
                        a.remove(*n);
                    }
                    Edit::Set(x) => {
                        a.replace(*n, x);
                    }
                    Edit::Nest(d, t) => {
                        let old = a.get(*n).cloned().unwrap_or(0.into());
                        a.replace(*n, nested(old, d, t));
                    }
                }
                return;
            }
            a.get_mut(*n)
        }
        (Value::InlineTable(t), Step::Key(k)) => {
            if rest.is_empty() {
                match edit {
                    Edit::Remove => {
                        t.remove(k);
                    }
                    Edit::Set(x) => {
                        t.insert(k, x);
                    }
                    Edit::Nest(d, tables) => {
                        let old = t.get(k).cloned().unwrap_or(0.into());
                        t.insert(k, nested(old, d, tables));
                    }
                }
                return;
            }
            t.get_mut(k)
        }
        _ => None,
    };
    if let Some(c) = child {
        edit_value(c, rest, edit);
    }
}

/// `text` with `mutations` applied in order, as bytes.
pub fn apply(text: &str, mutations: &[Mutation]) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    for m in mutations {
        let structural = matches!(
            m,
            Mutation::Delete(_) | Mutation::Replace(..) | Mutation::Nest(..)
        );
        if structural {
            // Structure only while the file is still TOML; else the byte mutations go on.
            let Some(mut doc) = std::str::from_utf8(&bytes)
                .ok()
                .and_then(|t| t.parse::<DocumentMut>().ok())
            else {
                continue;
            };
            let all = paths(&doc);
            if all.is_empty() {
                continue;
            }
            let (n, edit) = match m {
                Mutation::Delete(n) => (*n, Edit::Remove),
                Mutation::Replace(n, v) => (*n, Edit::Set(v.clone())),
                Mutation::Nest(n, d, t) => (*n, Edit::Nest(*d, *t)),
                _ => unreachable!("structural mutations only"),
            };
            edit_item(doc.as_item_mut(), &all[n % all.len()], edit);
            bytes = doc.to_string().into_bytes();
            continue;
        }
        match m {
            Mutation::DuplicateLine(n) => {
                let lines: Vec<&[u8]> = bytes.split(|&b| b == b'\n').collect();
                let k = n % lines.len().max(1);
                let mut out = Vec::with_capacity(bytes.len() + 80);
                for (i, l) in lines.iter().enumerate() {
                    out.extend_from_slice(l);
                    out.push(b'\n');
                    if i == k {
                        out.extend_from_slice(l);
                        out.push(b'\n');
                    }
                }
                bytes = out;
            }
            Mutation::Truncate(n) => bytes.truncate(n % (bytes.len() + 1)),
            Mutation::Splice(n, b) => {
                let at = n % (bytes.len() + 1);
                bytes.splice(at..at, b.iter().copied());
            }
            Mutation::Random(b) => bytes.clone_from(b),
            _ => {}
        }
    }
    bytes
}

/// Every key path of `text` in the override syntax (`estimators[0].particles`).
pub fn override_keys(text: &str) -> Vec<String> {
    let Ok(doc) = text.parse::<DocumentMut>() else {
        return Vec::new();
    };
    paths(&doc)
        .into_iter()
        .map(|p| {
            let mut key = String::new();
            for s in p {
                match s {
                    Step::Key(k) => {
                        if !key.is_empty() {
                            key.push('.');
                        }
                        key.push_str(&k);
                    }
                    Step::Index(n) => key.push_str(&format!("[{n}]")),
                }
            }
            key
        })
        .collect()
}
