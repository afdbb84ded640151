//! The scenario picker's list: `*.toml` files of a scenarios folder, sorted by name.

use std::path::{Path, PathBuf};

/// The scenarios folder of this source tree (used when neither the opened scenario's folder nor
/// `./scenarios` exists).
pub const BUILT_IN_SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios");

/// The `*.toml` files directly in `dir`, sorted; empty if it cannot be read.
pub fn list_scenarios(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut v: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// The folder to list: `./scenarios` if it exists, else the source tree's.
pub fn default_scenarios_dir() -> PathBuf {
    let local = Path::new("scenarios");
    if local.is_dir() {
        local.to_owned()
    } else {
        PathBuf::from(BUILT_IN_SCENARIOS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_only_toml_files_sorted() {
        let dir = tempfile::tempdir().unwrap();
        for f in ["b.toml", "a.toml", "notes.md"] {
            std::fs::write(dir.path().join(f), "").unwrap();
        }
        std::fs::create_dir(dir.path().join("c.toml")).unwrap();
        let names: Vec<String> = list_scenarios(dir.path())
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["a.toml", "b.toml"]);
        assert!(list_scenarios(&dir.path().join("missing")).is_empty());
    }
}
