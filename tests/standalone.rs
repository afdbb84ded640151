//! The project stands alone: no tracked file refers to a path outside the repository (a sibling
//! folder of developer notes, a machine's home or work directory), and every reference into the
//! project's own docs (`docs/<page>.md#anchor`) names a heading that exists.
//!
//! Files are the tracked ones (`git ls-files`) when git and a `.git` are there, as in CI's fresh
//! clone; otherwise the source tree without `target/`, `.venv/` and `.git/`. Binary files (a NUL
//! byte) and `Cargo.lock` are skipped.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository root (the root package's manifest directory).
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// What no tracked file may contain. Built from pieces so that this file does not match itself.
fn forbidden() -> Vec<String> {
    let md = ".md";
    vec![
        ["..", "/shared"].concat(),
        ["ALGORITHMS", md].concat(),
        ["STYLE", md].concat(),
        ["RAPIER-0.36", md].concat(),
        ["/", "work", "/"].concat(),
        ["/", "root", "/"].concat(),
        ["/", "home", "/"].concat(),
    ]
}

/// Paths of the files to check, relative to the root.
fn files() -> Vec<PathBuf> {
    let root = root();
    if root.join(".git").exists()
        && let Ok(out) = Command::new("git")
            .arg("-C")
            .arg(root)
            .args(["ls-files", "-z"])
            .output()
        && out.status.success()
    {
        return out
            .stdout
            .split(|&b| b == 0)
            .filter(|p| !p.is_empty())
            .map(|p| PathBuf::from(String::from_utf8_lossy(p).into_owned()))
            .collect();
    }
    let mut out = Vec::new();
    walk(root, Path::new(""), &mut out);
    out
}

fn walk(root: &Path, rel: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(root.join(rel)) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let path = rel.join(&name);
        match entry.file_type() {
            Ok(t) if t.is_dir() && !matches!(name.to_str(), Some("target" | ".venv" | ".git")) => {
                walk(root, &path, out);
            }
            Ok(t) if t.is_file() => out.push(path),
            _ => {}
        }
    }
}

/// The text of every checked file (tracked, present, not binary, not `Cargo.lock`).
fn texts() -> Vec<(PathBuf, String)> {
    files()
        .into_iter()
        .filter(|p| p.file_name().and_then(|n| n.to_str()) != Some("Cargo.lock"))
        .filter_map(|p| {
            let bytes = fs::read(root().join(&p)).ok()?;
            if bytes.contains(&0) {
                return None;
            }
            Some((p, String::from_utf8_lossy(&bytes).into_owned()))
        })
        .collect()
}

#[test]
fn no_tracked_file_refers_to_a_path_outside_the_repository() {
    let patterns = forbidden();
    let texts = texts();
    assert!(
        texts.iter().any(|(p, _)| p == Path::new("Cargo.toml")),
        "the file list is empty or misses Cargo.toml"
    );
    let mut hits = Vec::new();
    for (path, text) in &texts {
        for (i, line) in text.lines().enumerate() {
            for p in &patterns {
                if line.contains(p.as_str()) {
                    hits.push(format!(
                        "{}:{}: `{p}`: {}",
                        path.display(),
                        i + 1,
                        line.trim()
                    ));
                }
            }
        }
    }
    assert!(
        hits.is_empty(),
        "{} reference(s) to paths outside the repository (document it in docs/ instead):\n{}",
        hits.len(),
        hits.join("\n")
    );
}

/// GitHub's anchor of a Markdown heading: lower case, spaces to `-`, everything but letters,
/// digits, `-` and `_` dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a Markdown page: its headings' and its explicit `<a id="…">`s.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut in_code = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        let hashes = line.bytes().take_while(|&b| b == b'#').count();
        if (1..=6).contains(&hashes) && line[hashes..].starts_with(' ') {
            out.insert(anchor(&line[hashes..]));
        }
        for part in line.split("<a id=\"").skip(1) {
            if let Some(end) = part.find('"') {
                out.insert(part[..end].to_owned());
            }
        }
    }
    out
}

#[test]
fn every_reference_into_the_docs_names_an_existing_heading() {
    let pages = ["models", "estimators", "protocols", "DECISIONS"];
    let mut known = BTreeMap::new();
    for page in pages {
        let path = format!("docs/{page}.md");
        let text = fs::read_to_string(root().join(&path))
            .unwrap_or_else(|e| panic!("{path} must exist: {e}"));
        known.insert(path, anchors(&text));
    }
    let mut bad = Vec::new();
    for (path, text) in texts() {
        let dir = path.parent().unwrap_or(Path::new(""));
        for (i, line) in text.lines().enumerate() {
            for page in pages {
                let file = format!("{page}.md#");
                for (at, _) in line.match_indices(&file) {
                    // Which page the reference means: `docs/<page>.md` from anywhere, or a
                    // relative `<page>.md` / `../docs/<page>.md` from a Markdown file.
                    let before = &line[..at];
                    let target = if before.ends_with("docs/") {
                        Some(format!("docs/{page}.md"))
                    } else if path.extension().is_some_and(|e| e == "md") && before.ends_with('(') {
                        Some(dir.join(format!("{page}.md")).display().to_string())
                    } else {
                        None
                    };
                    let Some(target) = target else { continue };
                    let Some(page_anchors) = known.get(&target) else {
                        continue;
                    };
                    let name: String = line[at + file.len()..]
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '-' || *c == '_')
                        .collect();
                    if !page_anchors.contains(&name) {
                        bad.push(format!(
                            "{}:{}: {target}#{name} names no heading",
                            path.display(),
                            i + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "broken references into the docs:\n{}",
        bad.join("\n")
    );
}

#[test]
fn anchors_follow_github() {
    assert_eq!(anchor(" Bicycle model"), "bicycle-model");
    assert_eq!(anchor(" `[[estimators]]`"), "estimators");
    assert_eq!(
        anchor(" woa_fastslam, scso_fastslam, iscso_fastslam"),
        "woa_fastslam-scso_fastslam-iscso_fastslam"
    );
    assert_eq!(
        anchor(" Numerics, truth separation and timing"),
        "numerics-truth-separation-and-timing"
    );
}
