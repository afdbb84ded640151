//! `swarmslam replay`: a live run and a replay of its export write byte-identical trajectories
//! (and the same summary, timings aside), on shipped scenarios with different sensors; and the
//! one-line errors for a missing log or estimators the log cannot feed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

fn swarmslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swarmslam"))
        .args(args)
        // A panic would print a backtrace with this set; none may appear.
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap()
}

fn ok(args: &[&str]) -> Output {
    let o = swarmslam(args);
    assert!(
        o.status.success(),
        "`swarmslam {args:?}`: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn scenario(name: &str) -> String {
    format!("{SCENARIOS}/{name}")
}

/// Every file under `dir`, relative to it, sorted.
fn files(dir: &Path) -> Vec<PathBuf> {
    // What `run` keeps to resume from (its trial records, run.json, the lock) is no output.
    let run_state = [
        dir.join("records"),
        dir.join("run.json"),
        dir.join("run.lock"),
    ];
    let mut out = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if run_state.contains(&p) {
                continue;
            }
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).unwrap().to_owned());
            }
        }
    }
    out.sort();
    out
}

/// The summary without its machine-dependent timings.
fn summary_without_timings(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                m.remove("time_per_step_us");
                m.values_mut().for_each(strip);
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut v);
    v
}

/// Runs `name` live and exported with `args`, replays the export, and checks that the two output
/// folders hold the same files, byte-identical TUM trajectories and CSVs, and the same summary
/// (timings aside). Returns the temporary folder and the export folder.
fn live_equals_replay(name: &str, args: &[&str], tum_files: usize) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let (live, log, replayed) = (
        tmp.path().join("live"),
        tmp.path().join("log"),
        tmp.path().join("replay"),
    );
    let path = scenario(name);
    let with = |cmd: &str, out: &Path| -> Vec<String> {
        let mut v: Vec<String> = vec![cmd.into(), path.clone()];
        v.extend(args.iter().map(|a| a.to_string()));
        v.extend(["--out".into(), out.display().to_string(), "--quiet".into()]);
        v
    };
    let run = with("run", &live);
    ok(&run.iter().map(String::as_str).collect::<Vec<_>>());
    let export = with("export", &log);
    ok(&export.iter().map(String::as_str).collect::<Vec<_>>());
    let o = swarmslam(&[
        "replay",
        log.to_str().unwrap(),
        "--out",
        replayed.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Progress per trial on stderr without --quiet.
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("replayed trial 1/"), "{stderr}");

    let names = files(&live);
    assert_eq!(names, files(&replayed), "{name}: the same files");
    let tums: Vec<&PathBuf> = names
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "tum"))
        .collect();
    assert_eq!(tums.len(), tum_files, "{name}: {names:?}");
    // Every file but the two that show timings (summary.json, compared below, and report.svg).
    for p in names
        .iter()
        .filter(|p| !p.ends_with("summary.json") && !p.ends_with("report.svg"))
    {
        let (a, b) = (
            std::fs::read(live.join(p)).unwrap(),
            std::fs::read(replayed.join(p)).unwrap(),
        );
        assert!(!a.is_empty(), "{name}: {} is empty", p.display());
        assert!(
            a == b,
            "{name}: {} differs between run and replay",
            p.display()
        );
    }
    assert_eq!(
        summary_without_timings(&live),
        summary_without_timings(&replayed),
        "{name}: summaries"
    );
    (tmp, log)
}

#[test]
fn landmark_slam_replays_to_the_same_bytes() {
    // Bailey's example: dead reckoning, FastSLAM 1.0 / 2.0, PSO-FastSLAM and EKF-SLAM on the
    // landmark detector (5 estimators + truth, 2 trials).
    live_equals_replay(
        "bailey_example.toml",
        &["--trials", "2", "--max-time", "15"],
        // truth and six estimators (the smoother included) per trial
        2 * 7,
    );
}

#[test]
fn lidar_localisation_with_map_reference_scans_and_a_kidnap_replays_to_the_same_bytes() {
    // amcl on the occupancy map, mcl on the training round's reference scans, and a kidnap at
    // 90 s: the reference database comes from the log, the map from the stored scenario.
    let (tmp, log) = live_equals_replay(
        "amcl_building_loop.toml",
        &["--trials", "1", "--max-time", "92"],
        5,
    );
    // The log's own estimators replaced by another file's (a valid scenario of its own: the
    // shipped file with its [[estimators]] swapped for one mcl entry).
    let other = tmp.path().join("other.toml");
    let text = std::fs::read_to_string(scenario("amcl_building_loop.toml")).unwrap();
    let physical = &text[..text.find("[[estimators]]").unwrap()];
    std::fs::write(
        &other,
        format!("{physical}[[estimators]]\nid = \"only_mcl\"\nkind = \"mcl\"\n"),
    )
    .unwrap();
    let out = tmp.path().join("other_out");
    ok(&[
        "replay",
        log.to_str().unwrap(),
        "--scenario",
        other.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(out.join("trial-000/only_mcl.tum").is_file());
    assert!(!out.join("trial-000/amcl.tum").exists());
}

#[test]
fn lidar_slam_replays_to_the_same_bytes() {
    // Grid scan-matching SLAM on the lidar alone (scripted route).
    live_equals_replay(
        "scan_matching.toml",
        &["--trials", "1", "--max-time", "2"],
        4,
    );
}

fn assert_one_line_error(o: &Output, expected: &str) {
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(
        stderr.contains(expected),
        "expected {expected:?} in {stderr:?}"
    );
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{stderr}"
    );
}

#[test]
fn a_missing_or_foreign_log_is_a_one_line_error() {
    let tmp = tempfile::tempdir().unwrap();
    let missing = tmp.path().join("nothing");
    let o = swarmslam(&["replay", missing.to_str().unwrap(), "--quiet"]);
    assert_one_line_error(&o, "log.json");
    std::fs::write(
        tmp.path().join("log.json"),
        r#"{"format": "swarmslam-log", "version": 1}"#,
    )
    .unwrap();
    let o = swarmslam(&["replay", tmp.path().to_str().unwrap(), "--quiet"]);
    assert_one_line_error(&o, "log version 1");
}

#[test]
fn estimators_the_log_cannot_feed_are_one_line_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let log = tmp.path().join("log");
    // A landmark-only log: no scans, no reference database.
    ok(&[
        "export",
        &scenario("bailey_example.toml"),
        "--trials",
        "1",
        "--max-time",
        "2",
        "--out",
        log.to_str().unwrap(),
        "--quiet",
    ]);
    let o = swarmslam(&[
        "replay",
        "--quiet",
        log.to_str().unwrap(),
        "--scenario",
        &scenario("amcl_building_loop.toml"),
        "--out",
        tmp.path().join("out").to_str().unwrap(),
    ]);
    assert_one_line_error(&o, "lidar");
    // A lidar log exported without a localiser that needs reference scans.
    let lidar_log = tmp.path().join("lidar_log");
    ok(&[
        "export",
        &scenario("scan_matching.toml"),
        "--trials",
        "1",
        "--max-time",
        "2",
        "--out",
        lidar_log.to_str().unwrap(),
        "--quiet",
    ]);
    let o = swarmslam(&[
        "replay",
        "--quiet",
        lidar_log.to_str().unwrap(),
        "--scenario",
        &scenario("district_kidnap.toml"),
        "--out",
        tmp.path().join("out2").to_str().unwrap(),
    ]);
    assert_one_line_error(&o, "reference-scan database");
    assert!(!tmp.path().join("out2").exists());
}
