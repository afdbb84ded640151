//! End-to-end tests of a run that is interrupted, killed or pointed at a used folder:
//! SIGTERM / SIGINT keep the finished trials and `--resume` completes the run with the outputs of
//! an uninterrupted one; `kill -9` at random moments never leaves a truncated output; a folder
//! holding another run's outputs, or another run's lock, is refused.
#![cfg(unix)]

mod support;

use std::path::{Path, PathBuf};
use std::process::{Child, Output};
use std::time::Duration;
use support::{output_files, signal, text};
use swarmslam_envs::output::parse_tum;

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/tiny_field.toml");
/// Trials of the interrupted runs: enough that a signal lands part-way.
const TRIALS: &str = "40";

/// `run FIXTURE --quiet --out OUT EXTRA…`, with `--trials TRIALS` unless `extra` sets them.
fn run_args(out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args = support::words(&["run", FIXTURE, "--quiet", "--out"]);
    args.push(out.display().to_string());
    if !extra.contains(&"--trials") {
        args.extend(["--trials".to_owned(), TRIALS.to_owned()]);
    }
    args.extend(extra.iter().map(|s| (*s).to_owned()));
    args
}

fn spawn(out: &Path, extra: &[&str]) -> Child {
    support::spawn(&run_args(out, extra))
}

fn run(out: &Path, extra: &[&str]) -> Output {
    spawn(out, extra).wait_with_output().unwrap()
}

/// The trial records stored so far.
fn records(out: &Path) -> usize {
    support::records(&out.join("records"))
}

/// Waits until the run into `out` has stored at least `n` trial records.
fn wait_for_records(child: &mut Child, out: &Path, n: usize) {
    support::wait_for_records(child, &out.join("records"), n);
}

/// Asserts `a` and `b` hold the same outputs: the same files, equal byte for byte, but for
/// `summary.json`'s timings.
fn assert_same_outputs(a: &Path, b: &Path) {
    let min_files = 3 * TRIALS.parse::<usize>().unwrap() + 1;
    support::assert_same_outputs(a, b, min_files, |_| false);
}

/// The uninterrupted run of `trials` every test compares with (on two threads: the outputs do
/// not depend on the thread count or the order trials finish in).
fn reference(tmp: &Path, trials: &str) -> PathBuf {
    let out = tmp.join("reference");
    let o = run(&out, &["--threads", "2", "--trials", trials]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    out
}

/// Starts a serial run into `out`, sends it `name` once it has stored `after` records, and
/// returns its exit status and its one line on stderr.
fn interrupt(out: &Path, name: &str, after: usize) -> (Option<i32>, String) {
    let mut child = spawn(out, &["--threads", "1"]);
    wait_for_records(&mut child, out, after);
    signal(&child, name);
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    (o.status.code(), err)
}

#[test]
fn sigterm_keeps_the_finished_trials_and_resume_equals_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("interrupted");
    let (code, err) = interrupt(&out, "TERM", 3);
    assert_eq!(code, Some(143), "{err}");
    assert!(err.starts_with("interrupted by SIGTERM after "), "{err}");
    assert!(
        err.trim_end()
            .ends_with(&format!("--out {} --resume", out.display())),
        "{err}"
    );

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["complete"], false);
    assert_eq!(summary["trials_planned"], 40);
    let done = summary["trials"].as_u64().unwrap();
    assert!((3..40).contains(&done), "{summary}");
    assert_eq!(
        summary["trials_done"].as_array().unwrap().len() as u64,
        done
    );
    assert_eq!(records(&out) as u64, done);

    // Resume on three threads (a different count again).
    let o = run(&out, &["--threads", "3", "--resume"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(records(&out), 40);
    assert!(
        !std::fs::read_to_string(out.join("summary.json"))
            .unwrap()
            .contains("complete")
    );
    assert_same_outputs(&out, &reference(tmp.path(), TRIALS));
}

#[test]
fn sigint_exits_130_with_the_resume_line() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("interrupted");
    let (code, err) = interrupt(&out, "INT", 1);
    assert_eq!(code, Some(130), "{err}");
    assert!(err.starts_with("interrupted by SIGINT after "), "{err}");
    assert!(err.contains("resume with: swarmslam run "), "{err}");
    assert!(err.contains("--trials 40 --out "), "{err}");
}

/// A file under `dir` that is not whole: the reason, or `None` if every output file is.
fn truncated_file(dir: &Path) -> Option<String> {
    for rel in output_files(dir) {
        let path = dir.join(&rel);
        let name = rel.display().to_string();
        let Ok(content) = std::fs::read_to_string(&path) else {
            continue; // Removed since listed, or binary (run.mcap is not written here).
        };
        let ext = rel.extension().and_then(|e| e.to_str()).unwrap_or("");
        let whole = match ext {
            "json" => {
                content.ends_with("}\n")
                    && serde_json::from_str::<serde_json::Value>(&content).is_ok()
            }
            "tum" => content.ends_with('\n') && parse_tum(&content).is_some(),
            "csv" => {
                let mut lines = content.lines();
                let columns = lines.next().map_or(0, |h| h.split(',').count());
                content.ends_with('\n')
                    && columns > 1
                    && lines.all(|l| l.split(',').count() == columns)
            }
            "svg" => content.trim_end().ends_with("</svg>"),
            _ => true,
        };
        if !whole {
            return Some(format!("{name}: {} bytes", content.len()));
        }
    }
    None
}

#[test]
fn kill_9_at_random_moments_never_leaves_a_truncated_output() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("killed");
    // Fixed pseudo-random delays (splitmix64 from a fixed seed) up to about the length of the
    // whole run (a 40-trial debug run takes 0.5 to 1 s): the kills land in start-up, in trials
    // and, once the records are stored, in the writing of the outputs.
    let mut state: u64 = 0x5eed_0014;
    let mut next_delay = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        Duration::from_micros((z ^ (z >> 31)) % 700_000)
    };
    let mut kills = 0;
    let forty = ["--threads", "2", "--resume"];
    // A run that finished before its kill leaves a complete folder, whose resume only rewrites
    // the outputs in a few milliseconds; the next run then starts afresh (`--force`), so that
    // every round has trials to kill, whatever the machine's load.
    let fresh = ["--threads", "2", "--force"];
    let mut complete = false;
    for _ in 0..48 {
        if kills >= 8 {
            break;
        }
        let mut child = spawn(&out, if complete { &fresh } else { &forty });
        std::thread::sleep(next_delay());
        complete = child.try_wait().unwrap().is_some();
        if !complete {
            child.kill().unwrap(); // SIGKILL
            kills += 1;
        }
        let o = child.wait_with_output().unwrap();
        assert!(!text(&o.stderr).contains("panicked"), "{}", text(&o.stderr));
        if let Some(bad) = truncated_file(&out) {
            panic!("after kill {kills}: {bad}");
        }
    }
    assert!(kills >= 8, "only {kills} runs were killed");
    let o = run(&out, &forty);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_same_outputs(&out, &reference(tmp.path(), TRIALS));
}

#[test]
fn a_folder_with_another_runs_outputs_is_refused_unless_forced_or_resumed() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("used");
    let two = ["--trials", "2"];
    let o = run(&out, &two);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let before = std::fs::read(out.join("errors.csv")).unwrap();

    // The same run again (a bare `swarmslam` twice) is no other run: it rewrites the same outputs.
    let o = run(&out, &two);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(out.join("errors.csv")).unwrap(), before);

    let o = run(&out, &["--trials", "2", "--seed", "4"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: "), "{err}");
    assert!(
        err.contains("holds the outputs of another run (summary.json)"),
        "{err}"
    );
    assert!(err.contains("--force") && err.contains("--resume"), "{err}");
    assert_eq!(std::fs::read(out.join("errors.csv")).unwrap(), before);

    let o = run(&out, &["--trials", "2", "--seed", "4", "--resume"]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("cannot resume the run in"), "{err}");
    assert!(
        err.contains("with seed 11, not 'tiny_field' with seed 4"),
        "{err}"
    );

    // Resuming the complete run rewrites the same outputs without running a trial.
    let o = run(&out, &["--trials", "2", "--resume"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(out.join("errors.csv")).unwrap(), before);

    let o = run(&out, &["--trials", "1", "--seed", "4", "--force"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"seed\": 4"), "{summary}");
    assert!(
        !out.join("trial-001").exists(),
        "--force left the old trial 1"
    );
    assert_eq!(records(&out), 1);
}

#[test]
fn a_second_run_into_the_same_folder_refuses_while_the_first_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("shared");
    let mut first = spawn(&out, &["--threads", "1"]);
    wait_for_records(&mut first, &out, 1);
    for flags in [&[][..], &["--force"], &["--resume"]] {
        let o = run(&out, flags);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flags:?}: {err}");
        assert!(err.contains("is in use by another swarmslam run"), "{err}");
    }
    let o = first.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(records(&out), 40);
}
