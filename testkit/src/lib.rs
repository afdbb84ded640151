//! # swarmslam_testkit — scenario texts for the tests
//!
//! The small TOML scenarios that the unit tests of `swarmslam_envs`, the CLI tests in `tests/`
//! and the inspector tests build on, and the one way they edit them. Only text (and a counting
//! allocator): the crate
//! depends on nothing in the workspace (a dev-dependency of `swarmslam_envs` that depended on
//! `swarmslam_envs` would hand its unit tests a second, incompatible copy of the crate), so each
//! test parses the text with the loader it is testing.
//!
//! - [`PIPELINE_DISTRICT`] and [`pipeline_district_two_estimators`]: a valid scenario laid out
//!   one key per line, for tests that break one value and check the reported `line:column`.
//! - [`bicycle_field`]: a short kinematic-truth run of the bicycle through a landmark field,
//!   for tests of the runner and its metrics.
//! - [`replace_once`]: an edit that fails loudly when its anchor is missing or ambiguous.
//! - [`alloc`]: the counting global allocator of the "allocates nothing" tests (not text, but
//!   like the rest it depends on no workspace crate).

pub mod alloc;

/// A small valid scenario: the quadruped in the `pipeline_district` world walking two waypoints,
/// a 90-beam lidar and dead reckoning. One key per line, so the tests that break it can name
/// positions: `trials` is on line 2, `[robot]` `kind` on line 14, `[route]` `points` on line
/// 18, the lidar's `sigma0` and `beams` on lines 21 and 22, the estimator's `kind` on line 25.
///
/// ```
/// use swarmslam_testkit::PIPELINE_DISTRICT;
/// let line = |n: usize| PIPELINE_DISTRICT.lines().nth(n - 1).unwrap();
/// assert_eq!(line(2), "trials = 2");
/// assert_eq!(line(14), "kind = \"quadruped\"");
/// assert_eq!(line(18), "points = [[2.5, 2.5], [17.5, 2.5]]");
/// assert_eq!(line(22), "beams = 90");
/// assert_eq!(line(25), "kind = \"dead_reckoning\"");
/// ```
pub const PIPELINE_DISTRICT: &str = r#"schema_version = 1
trials = 2

[timing]
dt_controls = 0.1

[start]
position = [2.5, 2.5]

[world]
kind = "pipeline_district"

[robot]
kind = "quadruped"

[route]
kind = "waypoints"
points = [[2.5, 2.5], [17.5, 2.5]]

[sensors.lidar]
sigma0 = 0.01
beams = 90

[[estimators]]
kind = "dead_reckoning"
"#;

/// [`PIPELINE_DISTRICT`] with a landmark sensor (`[sensors.landmarks]` with `sigma_r = 0.5` on
/// line 25) and a second estimator, FastSLAM 1.0 with 20 particles (`kind` on line 31,
/// `particles` on line 32); lines 1–23 are those of [`PIPELINE_DISTRICT`].
///
/// ```
/// let text = swarmslam_testkit::pipeline_district_two_estimators();
/// let line = |n: usize| text.lines().nth(n - 1).unwrap();
/// assert_eq!(line(25), "sigma_r = 0.5");
/// assert_eq!(line(28), "kind = \"dead_reckoning\"");
/// assert_eq!(line(31), "kind = \"fastslam1\"");
/// assert_eq!(line(32), "particles = 20");
/// ```
pub fn pipeline_district_two_estimators() -> String {
    let with_sensor = replace_once(
        PIPELINE_DISTRICT,
        "[[estimators]]",
        "[sensors.landmarks]\nsigma_r = 0.5\n\n[[estimators]]",
    );
    with_sensor + "\n[[estimators]]\nkind = \"fastslam1\"\nparticles = 20\n"
}

/// A kinematic-truth bicycle driving 4 s (20 Hz control, 2 trials) from the origin towards
/// `(30, 0)` through a landmark field with two landmarks near its path and one far away, with
/// `name` and `seed` set and `extra` (sensor tables, `[[estimators]]` entries) appended.
///
/// ```
/// let text = swarmslam_testkit::bicycle_field("t", 5, "[[estimators]]\nkind = \"dead_reckoning\"");
/// assert!(text.contains("seed = 5") && text.ends_with("kind = \"dead_reckoning\"\n"));
/// ```
pub fn bicycle_field(name: &str, seed: u64, extra: &str) -> String {
    format!(
        r#"schema_version = 1
name = "{name}"
seed = {seed}
trials = 2
truth = "kinematic"
[timing]
dt_controls = 0.05
max_time = 4.0
[robot]
kind = "bicycle"
[world]
kind = "landmark_field"
landmarks = [[4.0, 3.0], [8.0, -3.0], [40.0, 30.0]]
[route]
kind = "waypoints"
points = [[30.0, 0.0]]
{extra}
"#
    )
}

/// `text` with its one occurrence of `anchor` replaced by `with`.
///
/// # Panics
/// If `anchor` occurs in `text` not exactly once: an edit that silently did nothing (or more
/// than meant) would let a test pass for the wrong reason.
///
/// ```
/// use swarmslam_testkit::{PIPELINE_DISTRICT, replace_once};
/// let broken = replace_once(PIPELINE_DISTRICT, "beams = 90", "beams = 9.5");
/// assert!(broken.contains("beams = 9.5"));
/// ```
pub fn replace_once(text: &str, anchor: &str, with: &str) -> String {
    let count = text.matches(anchor).count();
    assert_eq!(
        count, 1,
        "`{anchor}` occurs {count} times in the scenario text"
    );
    text.replacen(anchor, with, 1)
}
