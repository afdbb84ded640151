//! End-to-end tests of `reproduce` and `optimize` interrupted by SIGTERM: the finished trials
//! (runs) are kept with a partial summary marked incomplete, the command exits 143 with the
//! line that resumes it, and `--resume` completes it with the outputs of an uninterrupted
//! command (timings and the command line aside); a folder holding another command's outputs,
//! or one another command is writing into, is refused.
#![cfg(unix)]

mod support;

use std::path::Path;
use std::process::Output;
use support::{
    assert_same_outputs, json_without_timings, record_times, records, run, signal, spawn, text,
    wait_for_records, words,
};

/// A shortened consistency study (one run): enough trials that a signal lands part-way.
const REPRODUCE: [&str; 8] = [
    "reproduce",
    "consistency",
    "--trials",
    "8",
    "--max-time",
    "10",
    "--quiet",
    "--out",
];

fn reproduce_args(out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args = words(&REPRODUCE);
    args.push(out.display().to_string());
    args.extend(words(extra));
    args
}

/// The lines of `REPORT.md` that differ between two runs of the same reproduction: the command
/// line, the date and the wall-clock times.
fn report_timing_or_command(line: &str) -> bool {
    ["- **Command:**", "- **Date:**", "- **Wall-clock time:**"]
        .iter()
        .any(|p| line.starts_with(p))
        || line.contains("Wall-clock time of this paper")
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Runs the resuming command `args` and checks that it succeeds with `n` records in `records`,
/// none of the kept ones written again (their trials or runs were not done again), and that
/// `summary` no longer says it is incomplete; returns its output.
fn resume_and_check(args: &[String], records: &Path, n: usize, summary: &Path) -> Output {
    let kept = record_times(records);
    let o = run(args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let after = record_times(records);
    assert_eq!(after.len(), n);
    assert!(
        kept.iter().all(|k| after.contains(k)),
        "a kept record was written again"
    );
    assert!(read_json(summary).get("complete").is_none());
    o
}

#[test]
fn sigterm_during_reproduce_keeps_the_finished_trials_and_resume_equals_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("interrupted");
    let run_dir = out.join("consistency").join("bailey-consistency");
    let mut child = spawn(&reproduce_args(&out, &["--threads", "1"]));
    wait_for_records(&mut child, &run_dir.join("records"), 2);

    // A second reproduction into the folder is locked out while the first runs.
    let o = run(&reproduce_args(&out, &["--resume"]));
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("is in use by another swarmslam run"), "{err}");

    signal(&child, "TERM");
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(
            "interrupted by SIGTERM in Consistency study during run `bailey consistency` after "
        ),
        "{err}"
    );
    assert!(
        err.trim_end().ends_with(&format!(
            "resume with: swarmslam reproduce consistency --trials 8 --max-time 10 --out {} \
             --resume",
            out.display()
        )),
        "{err}"
    );
    let summary = read_json(&run_dir.join("summary.json"));
    assert_eq!(summary["complete"], false);
    assert_eq!(summary["trials_planned"], 8);
    let done = summary["trials"].as_u64().unwrap();
    assert!((2..8).contains(&done), "{summary}");
    assert_eq!(records(&run_dir.join("records")) as u64, done);
    // Nothing claims the paper finished.
    assert!(!out.join("REPORT.md").exists());
    assert!(!out.join("consistency").join("summary.json").exists());

    resume_and_check(
        &reproduce_args(&out, &["--threads", "2", "--resume"]),
        &run_dir.join("records"),
        8,
        &run_dir.join("summary.json"),
    );

    let reference = tmp.path().join("reference");
    let o = run(&reproduce_args(&reference, &["--threads", "2"]));
    assert!(o.status.success(), "{}", text(&o.stderr));
    // REPORT.md, reproduce.json, the paper's summary.json, the run's run.json, summary.json,
    // errors.csv, report.svg and per trial at least its truth.
    assert_same_outputs(&out, &reference, 8 + 7, report_timing_or_command);

    // Another reproduction (other trial counts) is refused; the same one again is not.
    let other = [
        "reproduce",
        "consistency",
        "--trials",
        "3",
        "--max-time",
        "10",
        "--quiet",
        "--out",
    ];
    let mut args = words(&other);
    args.push(out.display().to_string());
    let o = run(&args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.starts_with("error: ") && err.contains("holds the outputs of another run (REPORT.md)"),
        "{err}"
    );
    assert!(err.contains("--force") && err.contains("--resume"), "{err}");
    args.push("--resume".to_owned());
    let err = text(&run(&args).stderr);
    assert!(
        err.contains(
            ": it holds a reproduction of consistency (trials 8; --max-time 10), not \
             consistency (trials 3;"
        ),
        "{err}"
    );
    assert_same_outputs(&out, &reference, 8 + 7, report_timing_or_command);
}

/// A comparison of two optimisers long enough (in a debug build) for a signal to land part-way.
fn optimize_args(out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args = words(&[
        "optimize",
        "--function",
        "rastrigin",
        "--algorithms",
        "pso,fa",
        "--population",
        "30",
        "--iterations",
        "300",
        "--runs",
        "60",
        "--seed",
        "5",
        "--json",
        "--out",
    ]);
    args.push(out.display().to_string());
    args.extend(words(extra));
    args
}

#[test]
fn sigterm_during_optimize_keeps_the_finished_runs_and_resume_equals_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("interrupted");
    let mut child = spawn(&optimize_args(&out, &[]));
    wait_for_records(&mut child, &out.join("records"), 5);
    signal(&child, "TERM");
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("interrupted by SIGTERM after "), "{err}");
    assert!(
        err.trim_end().ends_with(&format!(
            "resume with: swarmslam optimize --function rastrigin --dim 2 --algorithms pso,fa \
             --population 30 --iterations 300 --runs 60 --seed 5 --json --out {} --resume",
            out.display()
        )),
        "{err}"
    );
    assert!(o.stdout.is_empty(), "{}", text(&o.stdout));
    let summary = read_json(&out.join("summary.json"));
    assert_eq!(summary["complete"], false);
    let done: u64 = summary["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["runs"].as_u64().unwrap())
        .sum();
    assert!((5..120).contains(&done), "{summary}");
    assert_eq!(records(&out.join("records")) as u64, done);

    let resumed = resume_and_check(
        &optimize_args(&out, &["--resume"]),
        &out.join("records"),
        120,
        &out.join("summary.json"),
    );

    let reference = tmp.path().join("reference");
    let o = run(&optimize_args(&reference, &[]));
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_same_outputs(&out, &reference, 2, |_| false);
    // What the resumed command printed is the uninterrupted one's rows, timings aside.
    let printed = |bytes: &[u8], name: &str| {
        let path = tmp.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        json_without_timings(&path)
    };
    assert_eq!(
        printed(&resumed.stdout, "resumed.json"),
        printed(&o.stdout, "reference.json")
    );

    // Another comparison into the folder is refused, unless forced.
    let mut other = optimize_args(&out, &[]);
    let seed = other.iter().position(|w| w == "5").unwrap();
    other[seed] = "6".to_owned();
    let o = run(&other);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("holds the outputs of another run (summary.json)"),
        "{err}"
    );
    assert_same_outputs(&out, &reference, 2, |_| false);
}
