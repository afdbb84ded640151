//! Bad input through the CLI: `swarmslam validate FILE` and `swarmslam run FILE --out DIR` on
//! broken scenarios. Each must print one clear line on stderr (`error: file:line:col: field:
//! message`), exit with code 2, never panic, and write nothing to the output folder.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::LazyLock;

/// A valid scenario that each case breaks in one place; line numbers refer to it.
static BASE: LazyLock<String> = LazyLock::new(swarmslam_testkit::pipeline_district_two_estimators);

fn swarmslam(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swarmslam"))
        .args(args)
        // A panic would print a backtrace with this set; none may appear.
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the binary runs")
}

/// Runs `validate` and `run --out` on `file`; both must fail with exit code 2 and a one-line
/// stderr message that starts with `error: ` followed by `expected_start`, and `run` must leave
/// the output folder absent or empty.
fn assert_rejected(file: &Path, expected_start: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let commands: [Vec<&std::ffi::OsStr>; 2] = [
        vec!["validate".as_ref(), file.as_os_str()],
        vec![
            "run".as_ref(),
            file.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
        ],
    ];
    for args in commands {
        let o = swarmslam(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        let what = format!("`swarmslam {args:?}`: stderr {stderr:?}");
        assert_eq!(o.status.code(), Some(2), "{what}");
        assert!(
            !stderr.contains("panicked") && !stderr.contains("backtrace"),
            "{what}"
        );
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        assert_eq!(lines.len(), 1, "{what}: expected exactly one line");
        let expected = format!("error: {expected_start}");
        assert!(
            lines[0].starts_with(&expected),
            "{what}: expected it to start with {expected:?}"
        );
        assert!(
            o.stdout.is_empty(),
            "{what}: stdout {:?}",
            String::from_utf8_lossy(&o.stdout)
        );
        let written = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
        assert_eq!(
            written,
            0,
            "{what}: {} entries written to {}",
            written,
            out.display()
        );
    }
}

/// Writes `text` to a fresh `bad.toml` and asserts the rejection, with `{file}` in
/// `expected_start` standing for the file's path.
fn case(text: &str, expected_start: &str) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, text).unwrap();
    assert_rejected(
        &file,
        &expected_start.replace("{file}", &file.display().to_string()),
    );
}

fn base_with(from: &str, to: &str) -> String {
    swarmslam_testkit::replace_once(&BASE, from, to)
}

#[test]
fn the_base_scenario_validates() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ok.toml");
    std::fs::write(&file, &*BASE).unwrap();
    let o = swarmslam(&["validate".as_ref(), file.as_os_str()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_missing_file() {
    let dir = tempfile::tempdir().unwrap();
    let file: PathBuf = dir.path().join("absent.toml");
    let expected = format!("cannot read {}: No such file or directory", file.display());
    assert_rejected(&file, &expected);
}

#[test]
fn a_toml_syntax_error() {
    case(
        &base_with("trials = 2", "trials = "),
        "{file}:2:10: TOML syntax error: ",
    );
    case(&base_with("[timing]", "[timing"), "{file}:4:");
}

#[test]
fn an_unknown_or_misspelt_key() {
    case(
        &base_with("kind = \"quadruped\"", "kind = \"quadruped\"\nsped = 0.5"),
        "{file}:15:1: robot.sped: unknown field `sped`",
    );
    case(
        &base_with("beams = 90", "beamz = 90"),
        "{file}:22:1: sensors.lidar.beamz: unknown field `beamz`",
    );
    case(
        &base_with("particles = 20", "particle = 20"),
        "{file}:32:1: estimators[1].particle: unknown field `particle`",
    );
    case(
        &base_with("\"fastslam1\"", "\"fastslam\""),
        "{file}:31:8: estimators[1].kind: unknown variant `fastslam`",
    );
}

#[test]
fn a_wrong_type() {
    case(
        &base_with("trials = 2", "trials = \"2\""),
        "{file}:2:10: trials: invalid type: string \"2\"",
    );
    case(
        &base_with("sigma0 = 0.01", "sigma0 = \"small\""),
        "{file}:21:10: sensors.lidar.sigma0: invalid type",
    );
}

#[test]
fn a_nan() {
    case(
        &base_with("sigma0 = 0.01", "sigma0 = nan"),
        "{file}:21:10: sensors.lidar.sigma0: must be a finite number, got nan",
    );
}

#[test]
fn a_negative_sigma() {
    case(
        &base_with("sigma_r = 0.5", "sigma_r = -0.5"),
        "{file}:25:11: sensors.landmarks.sigma_r: must be ≥ 0, got -0.5",
    );
}

#[test]
fn zero_particles() {
    case(
        &base_with("particles = 20", "particles = 0"),
        "{file}:32:13: estimators[1].particles: must be at least 1",
    );
}

#[test]
fn a_waypoint_outside_the_world() {
    case(
        &base_with("[17.5, 2.5]]", "[25.0, 2.5]]"),
        "{file}:18:23: route.points[1]: (25, 2.5) is outside the world",
    );
}

#[test]
fn a_start_inside_a_wall() {
    case(
        &base_with("position = [2.5, 2.5]", "position = [6.25, 6.25]"),
        "{file}:8:12: start.position: (6.25, 6.25) is inside the building",
    );
    case(
        &base_with("position = [2.5, 2.5]", "position = [0.0, 2.5]"),
        "{file}:8:12: start.position: (0, 2.5) is inside the perimeter fence",
    );
}

#[test]
fn an_absurd_size() {
    case(
        &base_with("trials = 2", "trials = 1000000000"),
        "{file}:2:10: trials: must be between 1 and 100000, got 1000000000",
    );
    case(
        &base_with("beams = 90", "beams = 1000000000"),
        "{file}:22:9: sensors.lidar.beams: must be between 1 and 100000, got 1000000000",
    );
    case(
        &base_with("particles = 20", "particles = 1000000000"),
        "{file}:32:13: estimators[1].particles: 1000000000 particles exceed",
    );
    case(
        &base_with("dt_controls = 0.1", "dt_controls = 0.1\nmax_time = 1e12"),
        "{file}:6:12: timing.max_time: ",
    );
}
