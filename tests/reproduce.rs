//! `swarmslam reproduce`: every paper's protocol, shortened (one or two trials, trials cut by
//! `--max-time`), writes a REPORT.md with each paper's section, numeric tables with our values,
//! explicit verdicts and no NaN, plus each paper's summary.json; bad input is one error line with
//! exit code 2 and nothing written.

use std::path::Path;
use std::process::{Command, Output};

fn swarmslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swarmslam"))
        .args(args)
        .output()
        .expect("the swarmslam binary runs")
}

fn reproduce(paper: &str, extra: &[&str], out: &Path) -> String {
    let out_s = out.to_str().unwrap();
    let mut args = vec!["reproduce", paper, "--out", out_s, "--quiet"];
    args.extend_from_slice(extra);
    let o = swarmslam(&args);
    assert!(
        o.status.success(),
        "reproduce {paper} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::read_to_string(out.join("REPORT.md")).unwrap()
}

/// The rows of the Markdown tables of `md` (lines starting with `|`, separators excluded).
fn table_rows(md: &str) -> Vec<&str> {
    md.lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("| ---"))
        .collect()
}

fn check_common(md: &str, paper: &str) {
    assert!(md.contains("**Command:** `swarmslam reproduce"), "{md}");
    assert!(md.contains(&format!("## {} — ", paper.to_uppercase())));
    assert!(!md.contains("NaN") && !md.contains("inf "), "NaN in\n{md}");
    assert!(md.contains("**Reduced run:**") || md.contains("**Shortened run:**"));
    // A verdict table with at least one explicit outcome.
    assert!(md.contains("| expectation | shown? | why we think so |"));
    assert!(
        ["**yes**", "**no**", "**partly**"]
            .iter()
            .any(|w| md.contains(w)),
        "no explicit outcome in\n{md}"
    );
    let numeric = table_rows(md)
        .iter()
        .filter(|r| r.split('|').any(|c| c.trim().parse::<f64>().is_ok()))
        .count();
    assert!(numeric >= 3, "too few numeric rows in\n{md}");
}

fn summary(out: &Path, paper: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(out.join(paper).join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn p0_with_two_trials_reports_accuracy_runtime_and_verdicts() {
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce("p0", &["--trials", "2", "--max-time", "60"], dir.path());
    check_common(&md, "p0");
    for needle in [
        "### Accuracy and consistency",
        "### Runtime (P0 Table II)",
        "| fastslam1 | PF SLAM |",
        "| pso_fastslam | PSO-FastSLAM |",
        "Minimum acceptable result",
        "### The swarm step's options against the papers' reading (ablation)",
        "| pso_fastslam.box |",
        "| pso_fastslam.laplace |",
        "median of trial medians",
    ] {
        assert!(md.contains(needle), "{needle} missing in\n{md}");
    }
    let s = summary(dir.path(), "p0");
    assert_eq!(s["paper"], "p0");
    let run = &s["runs"][0];
    assert_eq!(run["trials"], 2);
    for id in ["fastslam1", "fastslam2", "pso_fastslam"] {
        let p = &run["summary"]["estimators"][id]["position_rmse_m"]["pooled"];
        assert!(
            p.as_f64().is_some_and(|v| v.is_finite() && v >= 0.0),
            "{id}: {p}"
        );
    }
    // Each run also gets the runner's own outputs.
    assert!(dir.path().join("p0/bailey-n-100/summary.json").is_file());
}

#[test]
fn p1_and_p2_shortened_have_their_tables() {
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce("p1", &["--trials", "1", "--max-time", "15"], dir.path());
    check_common(&md, "p1");
    for needle in [
        "Circular route, N = 20 (P1 Table 1)",
        "Non-circular route, N = 10, 50, 100 (P1 Table 2)",
        "| iscso_fastslam | ISCSO-FastSLAM |",
        "0.2088",
        "Key landmarks",
        "| scso_fastslam.prior |",
        "| iscso_fastslam.laplace |",
    ] {
        assert!(md.contains(needle), "{needle} missing in\n{md}");
    }
    assert_eq!(
        summary(dir.path(), "p1")["runs"].as_array().unwrap().len(),
        4
    );
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce("p2", &["--trials", "1", "--max-time", "40"], dir.path());
    check_common(&md, "p2");
    assert!(md.contains("| simple_fastslam |"), "{md}");
    assert!(
        md.contains("| Ancestry: the surviving lineages shrink")
            && md.contains("median surviving lineages at the end"),
        "ancestry is measured from the particle-set health: {md}"
    );
}

#[test]
fn p3_and_p4_shortened_have_their_tables() {
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce(
        "p3",
        &["--trials", "1", "--max-time", "40", "--start-stride", "20"],
        dir.path(),
    );
    check_common(&md, "p3");
    for needle in [
        "| pso80 |",
        "| pf300 |",
        "| amcl_local |",
        "| S vs C |",
        "φ0 sweep",
        "Kidnapping (P3 §6.1)",
        "3.95",
        "--start-stride",
    ] {
        assert!(md.contains(needle), "{needle} missing in\n{md}");
    }
    let p3 = summary(dir.path(), "p3");
    assert_eq!(p3["extra"]["start_stride"], 20);
    assert_eq!(
        p3["extra"]["rounds_per_condition"], 2,
        "a pair needs two rounds"
    );
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce("p4", &["--trials", "1", "--max-time", "0.5"], dir.path());
    check_common(&md, "p4");
    for needle in [
        "Optimiser benchmarks (P4 Table I)",
        "| sphere | pso |",
        "| michalewicz | fa |",
        "Grid scan-matching SLAM",
        "time/run [s]",
        "The objective at the optimum and at the truth (case T)",
        "f(z*) < f(z_true)",
    ] {
        assert!(md.contains(needle), "{needle} missing in\n{md}");
    }
    let log = std::fs::read_to_string(dir.path().join("p4/objective_log.csv")).unwrap();
    assert!(log.starts_with("optimizer,agents,iterations,trial,scan,f_best,f_true,"));
    assert!(
        log.lines().count() > 6,
        "one row per matched scan and setting:\n{log}"
    );
    let rows = &summary(dir.path(), "p4")["extra"]["benchmarks"];
    assert_eq!(rows.as_array().unwrap().len(), 8);
}

#[test]
fn bad_input_is_one_error_line_with_exit_code_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    for args in [
        vec!["reproduce", "p9"],
        vec!["reproduce", "p0", "--trials", "0"],
        vec!["reproduce", "p0", "--trials", "p7=2"],
        vec!["reproduce", "p0", "--scenarios", "/nonexistent/dir"],
        vec!["reproduce"],
    ] {
        let mut a = args.clone();
        a.extend_from_slice(&["--out", out.to_str().unwrap(), "--quiet"]);
        let o = swarmslam(&a);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote output");
    }
    let o = swarmslam(&["reproduce", "p5", "--quiet"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("unknown paper `p5`") && err.contains("p0, p1"),
        "{err}"
    );
}

#[test]
fn the_consistency_study_shortened_has_its_table_and_verdicts() {
    let dir = tempfile::tempdir().unwrap();
    let md = reproduce(
        "consistency",
        &["--trials", "2", "--max-time", "20"],
        dir.path(),
    );
    assert!(md.contains("## Consistency study — "), "{md}");
    assert!(!md.contains("NaN"), "NaN in\n{md}");
    assert!(md.contains("**Reduced run:**"), "{md}");
    for needle in [
        "| ekf_slam |",
        "| fastslam1_n10 |",
        "| fastslam2_n1000 |",
        "leaves the band for good at",
        "More particles delay the departure from the band",
    ] {
        assert!(md.contains(needle), "{needle} missing in\n{md}");
    }
    let s = summary(dir.path(), "consistency");
    let est = &s["runs"][0]["summary"]["estimators"];
    assert_eq!(s["runs"][0]["trials"], 2);
    // Every FastSLAM entry reports its particle set's health; EKF-SLAM has none.
    assert!(est["fastslam1_n100"]["particle_health"]["final_lineages"].is_array());
    assert!(est["ekf_slam"].get("particle_health").is_none());
}
