//! End-to-end tests of `swarmslam run / validate / list / export`: the files a run or an export
//! writes, their agreement with the summary, and the one-line errors with exit code 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use swarmslam_envs::output::parse_tum;

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/tiny_field.toml");
const IDS: [&str; 2] = ["dead_reckoning", "fastslam1"];

fn swarmslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swarmslam"))
        .args(args)
        .output()
        .unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).unwrap()
}

/// `swarmslam COMMAND` (`run` or `export`) of the fixture with two trials into a fresh folder,
/// which must succeed: the temporary folder, the output folder and the output.
fn fixture_into(command: &str) -> (tempfile::TempDir, PathBuf, Output) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join(command);
    let o = swarmslam(&[
        command,
        FIXTURE,
        "--trials",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    (tmp, out, o)
}

/// Runs the fixture with two trials into a fresh folder and returns it with the parsed summary.
fn run_fixture() -> (tempfile::TempDir, PathBuf, serde_json::Value) {
    let (tmp, out, o) = fixture_into("run");
    let stdout = text(&o.stdout);
    for id in IDS {
        assert!(
            stdout.lines().any(|l| l.starts_with(id)),
            "no row for {id}:\n{stdout}"
        );
    }
    assert!(
        stdout.contains(&format!("to {}", out.display())),
        "{stdout}"
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    (tmp, out, serde_json::from_str(&summary).unwrap())
}

fn position_rmse(
    truth: &[(f64, swarmslam_core::Pose2)],
    est: &[(f64, swarmslam_core::Pose2)],
) -> f64 {
    assert_eq!(truth.len(), est.len());
    let sq: f64 = truth
        .iter()
        .zip(est)
        .map(|((ta, a), (tb, b))| {
            assert_eq!(ta, tb, "stamps differ");
            a.distance(b).powi(2)
        })
        .sum();
    (sq / truth.len() as f64).sqrt()
}

#[test]
fn a_run_writes_files_that_reproduce_the_summary() {
    let (_tmp, out, summary) = run_fixture();
    assert_eq!(summary["scenario"], "tiny_field");
    assert_eq!(summary["seed"], 11);
    assert_eq!(summary["trials"], 2);

    // TUM pairs: what `evo_ape tum truth.tum <id>.tum` computes (translation, no alignment).
    let mut eval_steps = 0;
    for trial in 0..2 {
        let dir = out.join(format!("trial-00{trial}"));
        let truth = parse_tum(&std::fs::read_to_string(dir.join("truth.tum")).unwrap()).unwrap();
        assert!(truth.len() > 10, "{} evaluation steps", truth.len());
        eval_steps += truth.len();
        for id in IDS {
            let est = parse_tum(&std::fs::read_to_string(dir.join(format!("{id}.tum"))).unwrap())
                .unwrap();
            let expected = summary["estimators"][id]["position_rmse_m"]["per_trial"][trial]
                .as_f64()
                .unwrap();
            let got = position_rmse(&truth, &est);
            assert!(
                (got - expected).abs() < 1e-6,
                "{id} trial {trial}: {got} vs {expected}"
            );
        }
    }

    // errors.csv: one row per trial, evaluation step and estimator; its pooled RMSE matches.
    let csv = std::fs::read_to_string(out.join("errors.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), eval_steps * IDS.len());
    for id in IDS {
        let e: Vec<f64> = rows
            .iter()
            .filter(|r| r[2] == id)
            .map(|r| r[3].parse().unwrap())
            .collect();
        let pooled = (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt();
        let expected = summary["estimators"][id]["position_rmse_m"]["pooled"]
            .as_f64()
            .unwrap();
        assert!(
            (pooled - expected).abs() < 1e-6,
            "{id}: {pooled} vs {expected}"
        );
    }

    // FastSLAM with known association returns a map; dead reckoning does not.
    assert!(summary["estimators"]["fastslam1"]["landmark_rmse_m"]["pooled"].is_number());
    assert!(
        summary["estimators"]["dead_reckoning"]
            .get("landmark_rmse_m")
            .is_none()
    );
    let t = &summary["estimators"]["fastslam1"]["time_per_step_us"];
    assert!(t["pooled"].as_f64().unwrap() > 0.0);
    assert_eq!(t["per_trial"].as_array().unwrap().len(), 2);
}

#[test]
fn landmark_files_reproduce_the_map_metrics_of_the_summary() {
    let (_tmp, out, summary) = run_fixture();
    let f = &summary["estimators"]["fastslam1"];
    let counts = &f["map_counts"];
    let mut pooled_sq = (0.0, 0usize);
    for trial in 0..2 {
        let dir = out.join(format!("trial-00{trial}"));
        assert!(!dir.join("dead_reckoning_landmarks.csv").exists());
        let csv = std::fs::read_to_string(dir.join("fastslam1_landmarks.csv")).unwrap();
        let rows: Vec<Vec<&str>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        assert!(!rows.is_empty());
        let matched: Vec<f64> = rows
            .iter()
            .filter(|r| !r[6].is_empty())
            .map(|r| r[9].parse().unwrap())
            .collect();
        // Known association: every estimate carries the id of the landmark it is paired with.
        for r in rows.iter().filter(|r| !r[6].is_empty()) {
            assert_eq!(r[0], r[6], "{r:?}");
        }
        let spurious = rows.len() - matched.len();
        assert_eq!(
            counts["matched"]["per_trial"][trial].as_f64().unwrap(),
            matched.len() as f64
        );
        assert_eq!(
            counts["spurious"]["per_trial"][trial].as_f64().unwrap(),
            spurious as f64
        );
        let sq: f64 = matched.iter().map(|e| e * e).sum();
        let rmse = (sq / matched.len() as f64).sqrt();
        let expected = f["landmark_rmse_m"]["per_trial"][trial].as_f64().unwrap();
        assert!((rmse - expected).abs() < 1e-6, "{rmse} vs {expected}");
        pooled_sq = (pooled_sq.0 + sq, pooled_sq.1 + matched.len());
        // A covariance is symmetric positive definite: positive diagonal, |cov_xy| < sqrt(xx·yy).
        for r in &rows {
            let (xx, xy, yy): (f64, f64, f64) = (
                r[3].parse().unwrap(),
                r[4].parse().unwrap(),
                r[5].parse().unwrap(),
            );
            assert!(xx > 0.0 && yy > 0.0 && xy * xy < xx * yy, "{r:?}");
        }
    }
    let pooled = (pooled_sq.0 / pooled_sq.1 as f64).sqrt();
    let expected = f["landmark_rmse_m"]["pooled"].as_f64().unwrap();
    assert!((pooled - expected).abs() < 1e-6, "{pooled} vs {expected}");
    // Both estimators report a covariance, so both have a NEES; neither counts evaluations and
    // the fixture has no kidnap.
    for id in IDS {
        let e = &summary["estimators"][id];
        let n = &e["nees"];
        assert_eq!(n["dof"], 3, "{id}");
        let fractions: f64 = ["inside", "above", "below"]
            .iter()
            .map(|k| n[k].as_f64().unwrap())
            .sum();
        assert!((fractions - 1.0).abs() < 1e-9, "{id}: {n}");
        assert!(e.get("evals_per_step").is_none() && e.get("recovery_s").is_none());
    }
    assert!(
        summary["estimators"]["dead_reckoning"]
            .get("map_counts")
            .is_none()
    );
}

#[test]
fn the_report_is_an_svg_with_a_path_per_estimator() {
    let (_tmp, out, _) = run_fixture();
    let svg = std::fs::read_to_string(out.join("report.svg")).unwrap();
    assert!(svg.len() > 1000);
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<svg").count(), 1);
    for (i, id) in IDS.iter().enumerate() {
        let stroke = format!(
            "stroke=\"{}\"",
            swarmslam_envs::output::hex(swarmslam_envs::output::colour(
                swarmslam_sim::debug_draw::DrawRole::Estimate(i),
            ))
        );
        let long_paths = svg
            .split("<polyline")
            .skip(1)
            .filter(|p| {
                let tag = p.split('>').next().unwrap();
                tag.contains(&stroke) && tag.matches(',').count() > 10
            })
            .count();
        // The map path, the error curve and, for fastslam1 (which reports a covariance), its
        // ANEES curve.
        let expected = if *id == "fastslam1" { 3 } else { 2 };
        assert!(long_paths >= expected, "{id}: {long_paths} long polylines");
        assert!(
            svg.contains(&format!(">\n{id}\n</text>")),
            "no legend entry for {id}"
        );
    }
    assert!(
        svg.contains("pose NEES averaged over 2 trials"),
        "the consistency panel is drawn"
    );
}

fn assert_one_line_error(o: &Output, starts: &str) {
    assert_eq!(o.status.code(), Some(2), "stdout: {}", text(&o.stdout));
    let err = text(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with(&format!("error: {starts}")), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn errors_are_one_line_with_exit_code_2_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("never");
    let out_s = out.to_str().unwrap();
    assert_one_line_error(
        &swarmslam(&["run", "no/such.toml", "--out", out_s]),
        "cannot read",
    );
    assert_one_line_error(
        &swarmslam(&["run", FIXTURE, "--threads", "0", "--out", out_s]),
        "threads",
    );
    assert_one_line_error(
        &swarmslam(&["run", FIXTURE, "--max-time", "-1", "--out", out_s]),
        "max_time",
    );
    assert_one_line_error(
        &swarmslam(&["run", FIXTURE, "--trials", "0", "--out", out_s]),
        "trials",
    );
    assert_one_line_error(
        &swarmslam(&["run", FIXTURE, "--bogus"]),
        "unexpected argument",
    );
    assert_one_line_error(&swarmslam(&["frobnicate"]), "unrecognized subcommand");
    assert!(!out.exists(), "an error left files in {}", out.display());

    let bad = tmp.path().join("bad.toml");
    let fixture = std::fs::read_to_string(FIXTURE).unwrap();
    std::fs::write(&bad, fixture.replace("sigma_r = 0.1", "sigma_r = -0.1")).unwrap();
    let o = swarmslam(&["validate", bad.to_str().unwrap()]);
    assert_one_line_error(&o, &bad.display().to_string());
    assert!(
        text(&o.stderr).contains("sensors.landmarks.sigma_r"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn validate_and_list_print_what_they_checked() {
    let o = swarmslam(&["validate", FIXTURE]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(
        text(&o.stdout),
        format!("ok: {FIXTURE} (3 trials, dead_reckoning, fastslam1)\n")
    );
    let o = swarmslam(&["list"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let listing = text(&o.stdout);
    for name in [
        "landmark_field",
        "bicycle",
        "lidar",
        "dead_reckoning",
        "fastslam1",
    ] {
        assert!(
            listing.lines().any(|l| l.trim_start().starts_with(name)),
            "{name} missing:\n{listing}"
        );
    }
}

#[test]
fn the_default_scenario_path_points_into_the_source_tree() {
    // `cargo run` without arguments runs scenarios/default.toml of this tree.
    let default = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/default.toml");
    if default.is_file() {
        let o = swarmslam(&["validate", default.to_str().unwrap()]);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
}

#[test]
fn export_writes_the_log_and_one_archive_per_trial() {
    let (_tmp, out, o) = fixture_into("export");
    assert!(
        text(&o.stdout).starts_with("wrote 8 files to "),
        "{}",
        text(&o.stdout)
    );
    assert!(
        o.stderr.is_empty(),
        "--quiet prints nothing: {}",
        text(&o.stderr)
    );
    let log: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("log.json")).unwrap()).unwrap();
    assert_eq!(log["format"], "swarmslam-log");
    assert_eq!(log["trials"].as_array().unwrap().len(), 2);
    for m in 0..2 {
        let file = out.join(format!("trial-{m:03}.npz"));
        let bytes = std::fs::read(&file).unwrap();
        assert_eq!(
            &bytes[..4],
            b"PK\x03\x04",
            "{} is a zip archive",
            file.display()
        );
    }
    for m in 0..2 {
        assert_is_mcap(&out.join(format!("trial-{m:03}.mcap")));
    }
    let graph = std::fs::read_to_string(out.join("trial-000.g2o")).unwrap();
    assert!(graph.starts_with("VERTEX_SE2 0 ") && graph.contains("\nFIX 0\n"));
    assert!(graph.contains("\nEDGE_SE2 0 1 ") && graph.contains("\nEDGE_SE2_XY "));
    assert!(
        !std::fs::read_dir(&out).unwrap().any(|e| e
            .unwrap()
            .path()
            .extension()
            .is_some_and(|x| x == "tmp")),
        "no temporary file is left"
    );
}

/// The MCAP magic opens and closes the file.
fn assert_is_mcap(file: &Path) {
    let bytes = std::fs::read(file).unwrap();
    let magic = b"\x89MCAP0\r\n";
    assert!(
        bytes.starts_with(magic) && bytes.ends_with(magic),
        "{} is an MCAP file",
        file.display()
    );
}

#[test]
fn run_with_mcap_writes_one_file_per_trial_and_the_same_results() {
    let (tmp, plain, _) = fixture_into("run");
    let out = tmp.path().join("with_mcap");
    let o = swarmslam(&[
        "run",
        FIXTURE,
        "--trials",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--mcap",
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains(", trial-*/run.mcap)"),
        "{}",
        text(&o.stdout)
    );
    for m in 0..2 {
        assert_is_mcap(&out.join(format!("trial-{m:03}/run.mcap")));
    }
    assert!(!plain.join("trial-000/run.mcap").exists());
    // Keeping every trial's control track changes no result (summary.json differs only in its
    // timings, so the results are compared through the error table and a trajectory).
    for file in ["errors.csv", "trial-001/fastslam1.tum"] {
        assert_eq!(
            std::fs::read(plain.join(file)).unwrap(),
            std::fs::read(out.join(file)).unwrap(),
            "{file}"
        );
    }
}

#[test]
fn export_errors_are_one_line() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("x");
    let o = swarmslam(&[
        "export",
        FIXTURE,
        "--trials",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(
        err.starts_with("error: trials:") && err.lines().count() == 1,
        "{err}"
    );
    assert!(!Path::new(&out).exists());

    let file = tmp.path().join("a_file");
    std::fs::write(&file, "not a folder").unwrap();
    let o = swarmslam(&[
        "export",
        FIXTURE,
        "--out",
        file.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(
        err.contains("cannot write") && err.lines().count() == 1,
        "{err}"
    );

    let o = swarmslam(&[
        "export",
        "no/such/scenario.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(text(&o.stderr).lines().count(), 1, "{}", text(&o.stderr));
}
