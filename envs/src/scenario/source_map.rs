//! Where each key path of a scenario file sits in its source text.
//!
//! Built from a `toml_edit` parse (which keeps byte spans), it answers two questions: "at which
//! line and column is `sensors.lidar.sigma0`?" (for validation errors found after parsing) and
//! "which key path covers byte offset 312?" (for serde errors, which carry only a span).
//! Key paths are written `a.b[3].c`: tables joined by dots, array elements by `[index]`.

use std::ops::Range;
use toml_edit::{Document, Item, Table, Value};

/// One key or array element of the document with the spans of its key and value.
#[derive(Clone, Debug)]
struct Entry {
    path: String,
    /// Span of the key (absent for array elements and the elements of an array of tables).
    key: Option<Range<usize>>,
    /// Span of the value, or of the header of a `[table]` / `[[array of tables]]` element.
    value: Option<Range<usize>>,
    /// `Some(text)` when the value is a string.
    string: Option<String>,
    /// Whether the value is a float that is NaN or infinite (TOML accepts `nan` and `inf`).
    non_finite: bool,
}

/// The spans of every key path of one scenario source.
#[derive(Clone, Debug)]
pub struct SourceMap {
    text: String,
    entries: Vec<Entry>,
}

impl SourceMap {
    /// Parses `text` and indexes its key paths.
    ///
    /// # Errors
    /// The TOML syntax error, with its span when the parser reports one.
    pub fn parse(text: &str) -> Result<Self, toml_edit::TomlError> {
        let doc = Document::parse(text)?;
        let mut entries = Vec::new();
        walk_table(doc.as_table(), "", &mut entries);
        Ok(Self {
            text: text.to_owned(),
            entries,
        })
    }

    /// A map of `text` that knows no key paths (for text that is not valid TOML): it still turns
    /// byte offsets into lines and columns.
    pub fn unindexed(text: &str) -> Self {
        Self {
            text: text.to_owned(),
            entries: Vec::new(),
        }
    }

    /// The 1-based `(line, column)` of `path`, pointing at its value (or at its key, or at the
    /// header of its table). If `path` is not written in the source (a default value), the nearest
    /// written parent is used; `None` if no parent is written either.
    pub fn locate(&self, path: &str) -> Option<(usize, usize)> {
        let mut p = path;
        loop {
            if let Some(e) = self.entries.iter().find(|e| e.path == p) {
                let span = e.value.clone().or_else(|| e.key.clone())?;
                return Some(self.line_column(span.start));
            }
            p = parent(p)?;
        }
    }

    /// The 1-based `(line, column)` of the key of `path` (falling back as [`Self::locate`]).
    pub fn locate_key(&self, path: &str) -> Option<(usize, usize)> {
        match self.entries.iter().find(|e| e.path == path) {
            Some(Entry { key: Some(k), .. }) => Some(self.line_column(k.start)),
            _ => self.locate(path),
        }
    }

    /// The innermost key path whose key, value or table header covers `offset`.
    pub fn path_at(&self, offset: usize) -> Option<&str> {
        let covers = |r: &Range<usize>| r.start <= offset && (offset < r.end || r.is_empty());
        self.entries
            .iter()
            .flat_map(|e| {
                [&e.key, &e.value]
                    .into_iter()
                    .flatten()
                    .map(move |r| (e, r))
            })
            .filter(|(_, r)| covers(r))
            .min_by_key(|(e, r)| (r.len(), usize::MAX - e.path.len()))
            .map(|(e, _)| e.path.as_str())
    }

    /// The byte span of the value written at exactly `path`, if any.
    pub fn value_span(&self, path: &str) -> Option<Range<usize>> {
        self.entries.iter().find(|e| e.path == path)?.value.clone()
    }

    /// The first key path (in document order) holding a NaN or infinite float.
    pub fn first_non_finite(&self) -> Option<&str> {
        self.entries
            .iter()
            .find(|e| e.non_finite)
            .map(|e| e.path.as_str())
    }

    /// Whether `path` is written in the source.
    pub fn contains(&self, path: &str) -> bool {
        self.entries.iter().any(|e| e.path == path)
    }

    /// The key path of key `key` inside table `path` (at any depth). When several nested tables
    /// hold such a key, the one whose sibling keys are all in `expected` (the keys serde expected
    /// there) is chosen. Used for errors serde reports at an enclosing table's header.
    pub fn descendant_key(&self, path: &str, key: &str, expected: &[&str]) -> Option<&str> {
        let candidates: Vec<&Entry> = self
            .descendants(path)
            .filter(|e| {
                e.key.is_some() && parent(&e.path).is_some_and(|p| join_key(p, key) == e.path)
            })
            .collect();
        let fits = |c: &&&Entry| {
            let table = parent(&c.path);
            self.entries
                .iter()
                .filter(|e| e.key.is_some() && parent(&e.path) == table && e.path != c.path)
                .all(|e| {
                    expected
                        .iter()
                        .any(|x| join_key(table.unwrap_or(""), x) == e.path)
                })
        };
        candidates
            .iter()
            .find(fits)
            .or(candidates.first())
            .map(|e| e.path.as_str())
    }

    /// The key path inside table `path` (at any depth) whose value is the string `value` (e.g. the
    /// `kind` or `shape` key holding an unknown variant name).
    pub fn descendant_with_string(&self, path: &str, value: &str) -> Option<&str> {
        self.descendants(path)
            .find(|e| e.string.as_deref() == Some(value))
            .map(|e| e.path.as_str())
    }

    /// The key path inside table `path` (at any depth) whose value is written as `raw` (for
    /// locating the value of an `invalid type` error reported at a table header). Strings are
    /// compared by content, other values by their source text; `None` unless exactly one matches.
    pub fn descendant_with_raw(&self, path: &str, raw: &str) -> Option<&str> {
        let wanted_string = raw.strip_prefix('"').and_then(|r| r.strip_suffix('"'));
        let mut found = self.descendants(path).filter(|e| {
            e.key.is_some()
                && match (wanted_string, &e.string) {
                    (Some(w), Some(s)) => w == s,
                    (None, None) => e
                        .value
                        .as_ref()
                        .is_some_and(|v| self.text[v.clone()].trim() == raw),
                    _ => false,
                }
        });
        let first = found.next()?;
        found.next().is_none().then_some(first.path.as_str())
    }

    fn descendants<'a>(&'a self, path: &str) -> impl Iterator<Item = &'a Entry> + 'a {
        let path = path.to_owned();
        self.entries.iter().filter(move |e| {
            path.is_empty()
                || (e.path.len() > path.len()
                    && e.path.starts_with(&path)
                    && matches!(e.path.as_bytes()[path.len()], b'.' | b'['))
        })
    }

    /// 1-based `(line, column)` of byte `offset`; the column counts characters.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = floor_char_boundary(&self.text, offset.min(self.text.len()));
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        (line, column)
    }

    /// Every key path in the source, in document order (parents before children).
    pub fn paths(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|e| e.path.as_str())
    }

    /// The key paths that end in a key written in the source (not array elements), in document
    /// order.
    pub fn key_paths(&self) -> impl Iterator<Item = &str> {
        self.entries
            .iter()
            .filter(|e| e.key.is_some())
            .map(|e| e.path.as_str())
    }
}

/// Joins a child key onto a key path, quoting keys that are not bare TOML keys.
pub fn join_key(prefix: &str, key: &str) -> String {
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    let key = if bare {
        key.to_owned()
    } else {
        format!("{key:?}")
    };
    if prefix.is_empty() {
        key
    } else {
        format!("{prefix}.{key}")
    }
}

/// The parent of a key path: `a.b[3].c` → `a.b[3]` → `a.b` → `a` → `None`.
pub fn parent(path: &str) -> Option<&str> {
    if path.is_empty() {
        return None;
    }
    if path.ends_with(']')
        && let Some(i) = path.rfind('[')
    {
        return Some(&path[..i]);
    }
    // The last dot outside quotes ends the parent.
    let mut in_quotes = false;
    let mut last_dot = None;
    let mut escaped = false;
    for (i, c) in path.char_indices() {
        match c {
            '\\' if in_quotes && !escaped => {
                escaped = true;
                continue;
            }
            '"' if !escaped => in_quotes = !in_quotes,
            '.' if !in_quotes => last_dot = Some(i),
            _ => {}
        }
        escaped = false;
    }
    Some(last_dot.map_or("", |i| &path[..i]))
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn walk_table(table: &Table, prefix: &str, out: &mut Vec<Entry>) {
    for (name, item) in table.iter() {
        let path = join_key(prefix, name);
        let key = table.key(name).and_then(toml_edit::Key::span);
        walk_item(item, path, key, out);
    }
}

fn walk_item(item: &Item, path: String, key: Option<Range<usize>>, out: &mut Vec<Entry>) {
    match item {
        Item::None => {}
        Item::Value(v) => walk_value(v, path, key, out),
        Item::Table(t) => {
            out.push(Entry {
                path: path.clone(),
                key,
                value: t.span(),
                string: None,
                non_finite: false,
            });
            walk_table(t, &path, out);
        }
        Item::ArrayOfTables(a) => {
            out.push(Entry {
                path: path.clone(),
                key,
                value: a.span(),
                string: None,
                non_finite: false,
            });
            for (i, t) in a.iter().enumerate() {
                let element = format!("{path}[{i}]");
                out.push(Entry {
                    path: element.clone(),
                    key: None,
                    value: t.span(),
                    string: None,
                    non_finite: false,
                });
                walk_table(t, &element, out);
            }
        }
    }
}

fn walk_value(value: &Value, path: String, key: Option<Range<usize>>, out: &mut Vec<Entry>) {
    out.push(Entry {
        path: path.clone(),
        key,
        value: value.span(),
        string: value.as_str().map(str::to_owned),
        non_finite: value.as_float().is_some_and(|x| !x.is_finite()),
    });
    match value {
        Value::Array(a) => {
            for (i, v) in a.iter().enumerate() {
                walk_value(v, format!("{path}[{i}]"), None, out);
            }
        }
        Value::InlineTable(t) => {
            for (name, v) in t.iter() {
                let child = join_key(&path, name);
                let key = t.key(name).and_then(toml_edit::Key::span);
                walk_value(v, child, key, out);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "schema_version = 1\n\
                        [sensors.lidar]\n\
                        sigma0 = -0.1\n\
                        [[estimators]]\n\
                        kind = \"dead_reckoning\"\n\
                        [[estimators]]\n\
                        kind = \"x\"\n\
                        particles = 0\n\
                        [route]\n\
                        points = [[0.0, 1.0], [2.0, { a = 3 }]]\n";

    #[test]
    fn paths_are_located_at_their_values_with_parent_fallback() {
        let m = SourceMap::parse(TEXT).unwrap();
        assert_eq!(m.locate("sensors.lidar.sigma0"), Some((3, 10)));
        assert_eq!(m.locate_key("sensors.lidar.sigma0"), Some((3, 1)));
        assert_eq!(m.locate("estimators[1].particles"), Some((8, 13)));
        assert_eq!(m.locate("estimators[1].smoothing"), Some((6, 1)));
        assert_eq!(m.locate("sensors.lidar.dt"), Some((2, 1)));
        assert_eq!(m.locate("route.points[1]"), Some((10, 23)));
        assert_eq!(m.locate("route.points[1][1].a"), Some((10, 35)));
        assert_eq!(m.locate("world.kind"), None);
    }

    #[test]
    fn offsets_map_back_to_the_innermost_path() {
        let m = SourceMap::parse(TEXT).unwrap();
        let at = |needle: &str| m.path_at(TEXT.find(needle).unwrap());
        assert_eq!(at("-0.1"), Some("sensors.lidar.sigma0"));
        assert_eq!(at("particles"), Some("estimators[1].particles"));
        assert_eq!(at("2.0"), Some("route.points[1][0]"));
        assert_eq!(at("[route]"), Some("route"));
        assert_eq!(
            m.descendant_with_string("estimators[1]", "x"),
            Some("estimators[1].kind")
        );
        assert_eq!(m.descendant_key("", "a", &[]), Some("route.points[1][1].a"));
    }

    #[test]
    fn nested_keys_are_told_apart_by_their_siblings() {
        let m =
            SourceMap::parse("[w]\nkind = \"k\"\nx = 1\n[w.oil]\ndensity = 1\nx = 2\n").unwrap();
        assert_eq!(
            m.descendant_key("w", "x", &["density", "viscosity"]),
            Some("w.oil.x")
        );
        assert_eq!(m.descendant_key("w", "x", &["kind", "length"]), Some("w.x"));
        assert_eq!(m.descendant_key("w", "y", &[]), None);
    }

    #[test]
    fn parents_and_quoted_keys() {
        assert_eq!(parent("a.b[3].c"), Some("a.b[3]"));
        assert_eq!(parent("a.b[3]"), Some("a.b"));
        assert_eq!(parent("a"), Some(""));
        assert_eq!(parent(""), None);
        assert_eq!(join_key("a", "x.y"), "a.\"x.y\"");
        assert_eq!(parent("a.\"x.y\""), Some("a"));
    }
}
