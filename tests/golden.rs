//! Golden outputs: every shipped scenario, run briefly through `swarmslam run`, must write the same
//! bytes as the run recorded in `tests/golden/<scenario>.sha256`.
//!
//! The checked files are `summary.json` (with the wall-clock `time_per_step_us` entries removed),
//! `errors.csv` and every `trial-*/*.tum`. The trial count and the time limit are cut so that the
//! whole corpus runs in seconds in a debug build; the cuts are in the `golden!` list.
//!
//! A change that is *meant* to change results (a bug fix, a new model) re-records the hashes with
//!
//! ```sh
//! SWARMSLAM_BLESS=1 cargo nextest run -p swarmslam --test golden
//! ```
//!
//! and its commit names every file whose hash changed and why. `SWARMSLAM_GOLDEN_BIN=PATH` runs
//! another build of the CLI instead of this one (to record the hashes of an older commit).

use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// `summary.json` without the wall-clock timings: every `"time_per_step_us": { … }` block is cut
/// out line by line (from its key's line to the closing brace at the key's indent), the rest is
/// kept byte for byte. A plain text rule, so that a script can record the same hashes from any
/// build.
fn summary_without_timings(text: &str) -> String {
    let mut kept = Vec::new();
    let mut skipping: Option<usize> = None;
    for line in text.split('\n') {
        let indent = line.len() - line.trim_start().len();
        if let Some(at) = skipping {
            if indent == at && line.trim_start().starts_with('}') {
                skipping = None;
            }
            continue;
        }
        if line.trim_start().starts_with("\"time_per_step_us\"") {
            if !line.trim_end().ends_with('{') {
                continue;
            }
            skipping = Some(indent);
            continue;
        }
        kept.push(line);
    }
    kept.join("\n")
}

/// Runs `scenarios/<name>.toml` with its cut limits and returns `file → sha256` of the checked
/// outputs, paths relative to the output folder.
fn golden_hashes(name: &str, trials: u32, max_time: f64) -> BTreeMap<String, String> {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("run");
    let scenario = Path::new(ROOT)
        .join("scenarios")
        .join(format!("{name}.toml"));
    let bin = std::env::var_os("SWARMSLAM_GOLDEN_BIN").map_or_else(
        || PathBuf::from(env!("CARGO_BIN_EXE_swarmslam")),
        PathBuf::from,
    );
    let o = Command::new(bin)
        .arg("run")
        .arg(&scenario)
        .args(["--trials", &trials.to_string()])
        .args(["--max-time", &max_time.to_string()])
        .arg("--out")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "swarmslam run {name} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut hashes = BTreeMap::new();
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    hashes.insert(
        "summary.json".to_owned(),
        sha256_hex(summary_without_timings(&summary).as_bytes()),
    );
    hashes.insert(
        "errors.csv".to_owned(),
        sha256_hex(&std::fs::read(out.join("errors.csv")).unwrap()),
    );
    let mut trial_dirs: Vec<PathBuf> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    trial_dirs.sort();
    for dir in trial_dirs {
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "tum"))
            .collect();
        files.sort();
        for f in files {
            let rel = f.strip_prefix(&out).unwrap().to_string_lossy().into_owned();
            hashes.insert(rel, sha256_hex(&std::fs::read(&f).unwrap()));
        }
    }
    hashes
}

fn golden_path(name: &str) -> PathBuf {
    Path::new(ROOT)
        .join("tests")
        .join("golden")
        .join(format!("{name}.sha256"))
}

fn parse_golden(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (hash, file) = l.split_once("  ").expect("`<sha256>  <file>` lines");
            (file.to_owned(), hash.to_owned())
        })
        .collect()
}

fn check(name: &str, trials: u32, max_time: f64) {
    let got = golden_hashes(name, trials, max_time);
    let path = golden_path(name);
    if std::env::var_os("SWARMSLAM_BLESS").is_some() {
        let text: String = got.iter().map(|(f, h)| format!("{h}  {f}\n")).collect();
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        return;
    }
    let want =
        parse_golden(&std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!("{}: {e}; record it with SWARMSLAM_BLESS=1", path.display())
        }));
    let mut diffs = Vec::new();
    for file in want
        .keys()
        .chain(got.keys().filter(|f| !want.contains_key(*f)))
    {
        match (want.get(file), got.get(file)) {
            (Some(w), Some(g)) if w == g => {}
            (Some(_), Some(_)) => diffs.push(format!("{file}: content changed")),
            (Some(_), None) => diffs.push(format!("{file}: no longer written")),
            (None, _) => diffs.push(format!("{file}: newly written")),
        }
    }
    assert!(
        diffs.is_empty(),
        "golden outputs of {name} differ (re-record with SWARMSLAM_BLESS=1 only if the change is \
         meant to change results, and say why in the commit):\n  {}",
        diffs.join("\n  ")
    );
}

/// One test per shipped scenario, `(name, trials, max_time in seconds)` of its golden run, and
/// [`SCENARIOS`], the names covered.
macro_rules! golden {
    ($(($name:ident, $trials:expr, $max_time:expr)),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                check(stringify!($name), $trials, $max_time);
            }
        )*
        const SCENARIOS: &[&str] = &[$(stringify!($name)),*];
    };
}

golden!(
    (amcl_building_loop, 1, 91.0),
    (amcl_building_loop_global, 1, 8.0),
    (amcl_district_kidnap, 1, 60.0),
    (amcl_pipeline_district, 1, 8.0),
    (amcl_pipeline_district_kidnap, 1, 110.0),
    (amcl_transformer_tank, 1, 8.0),
    (amcl_transformer_tank_kidnap, 1, 65.0),
    (bailey_example, 2, 120.0),
    (default, 2, 60.0),
    (district_kidnap, 2, 90.0),
    (gym_active_slam, 2, 40.0),
    (gym_active_slam_district, 2, 40.0),
    (gym_landmark_field, 2, 40.0),
    (gym_pipeline_district, 2, 40.0),
    (gym_transformer_tank, 2, 40.0),
    (pioneer_line, 2, 60.0),
    (pipeline_circular, 2, 60.0),
    (pipeline_noncircular, 2, 60.0),
    (scan_matching, 1, 2.0),
    (transformer_tank, 2, 60.0),
);

#[test]
fn every_shipped_scenario_has_a_golden_run() {
    let mut shipped: Vec<String> = std::fs::read_dir(Path::new(ROOT).join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    shipped.sort();
    assert_eq!(
        shipped, SCENARIOS,
        "golden! must list every scenarios/*.toml"
    );
}
