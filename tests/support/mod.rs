//! What the end-to-end tests of interrupted commands share: starting `swarmslam`, signalling it,
//! waiting for its records, and comparing output folders with the timings taken out.
#![allow(dead_code)] // Each test crate uses its own part of it.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The keys of a JSON output that hold wall-clock timings: what differs between two runs of the
/// same seeds.
const TIMING_KEYS: [&str; 4] = ["time_per_step_us", "wall_s", "mean_time_s", "std_time_s"];

/// Starts `swarmslam ARGS…` with its output captured.
pub fn spawn(args: &[String]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_swarmslam"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Runs `swarmslam ARGS…` to its end.
pub fn run(args: &[String]) -> Output {
    spawn(args).wait_with_output().unwrap()
}

/// `args` as owned words.
pub fn words(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| (*s).to_owned()).collect()
}

/// Bytes of a process's output as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Sends the signal `name` (`TERM`, `INT`) to `child`.
pub fn signal(child: &Child, name: &str) {
    let status = Command::new("kill")
        .args([format!("-{name}"), child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success(), "kill -{name} failed");
}

/// The `*.cbor` records in `folder` (0 if it does not exist yet).
pub fn records(folder: &Path) -> usize {
    std::fs::read_dir(folder).map_or(0, |d| {
        d.filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "cbor"))
        })
        .count()
    })
}

/// The `*.cbor` records in `folder` with their modification times, sorted by name: a record
/// kept by a resumed command keeps its time (its trial or run was not done again).
pub fn record_times(folder: &Path) -> Vec<(PathBuf, std::time::SystemTime)> {
    let mut times: Vec<_> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "cbor"))
        .map(|p| {
            let modified = std::fs::metadata(&p).unwrap().modified().unwrap();
            (p, modified)
        })
        .collect();
    times.sort();
    times
}

/// Waits until `folder` holds at least `n` records, while `child` runs.
pub fn wait_for_records(child: &mut Child, folder: &Path, n: usize) {
    let start = Instant::now();
    while records(folder) < n {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the command ended before {n} records"
        );
        assert!(start.elapsed() < Duration::from_secs(120), "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Every file under `dir` (relative paths, sorted), without the stored records (any `records`
/// folder) and the locks (`run.lock`).
pub fn output_files(dir: &Path) -> Vec<PathBuf> {
    fn walk(root: &Path, dir: &Path, files: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let path = e.unwrap().path();
            let name = path.file_name().unwrap();
            if path.is_dir() {
                if name != "records" {
                    walk(root, &path, files);
                }
            } else if name != "run.lock" {
                files.push(path.strip_prefix(root).unwrap().to_owned());
            }
        }
    }
    let mut files = Vec::new();
    walk(dir, dir, &mut files);
    files.sort();
    files
}

/// The JSON file `path` with every timing ([`TIMING_KEYS`]) removed, at any depth.
pub fn json_without_timings(path: &Path) -> serde_json::Value {
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(map) => {
                for key in TIMING_KEYS {
                    map.remove(key);
                }
                map.values_mut().for_each(strip);
            }
            serde_json::Value::Array(items) => items.iter_mut().for_each(strip),
            _ => {}
        }
    }
    let text = std::fs::read_to_string(path).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    strip(&mut v);
    v
}

/// Asserts `a` and `b` hold the same outputs, at least `min_files` of them: the same files,
/// equal byte for byte, but for the timings of the JSON files and the lines `masked` says are
/// timings or the command line.
pub fn assert_same_outputs(a: &Path, b: &Path, min_files: usize, masked: impl Fn(&str) -> bool) {
    let files = output_files(a);
    assert_eq!(files, output_files(b));
    assert!(files.len() >= min_files, "{files:?}");
    for f in &files {
        let (pa, pb) = (a.join(f), b.join(f));
        if f.extension().is_some_and(|e| e == "json") {
            assert_eq!(
                json_without_timings(&pa),
                json_without_timings(&pb),
                "{} differs",
                f.display()
            );
        } else {
            let (ba, bb) = (std::fs::read(&pa).unwrap(), std::fs::read(&pb).unwrap());
            let kept = |bytes: &[u8]| -> Option<Vec<String>> {
                let lines = std::str::from_utf8(bytes).ok()?.split_inclusive('\n');
                Some(lines.filter(|l| !masked(l)).map(str::to_owned).collect())
            };
            assert!(
                ba == bb || kept(&ba).is_some_and(|ka| Some(ka) == kept(&bb)),
                "{} differs",
                f.display()
            );
        }
    }
}
