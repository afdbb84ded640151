//! Loader tests: each kind of bad input gives one message with the file, line:column and key path.

use super::{Scenario, ScenarioError};
use swarmslam_sim::config::{RouteConfig, WorldConfig};
use swarmslam_testkit::replace_once;

/// A small valid scenario; line numbers below refer to it.
const BASE: &str = swarmslam_testkit::PIPELINE_DISTRICT;

fn load(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_str(text, "scenarios/t.toml")
}

fn message(text: &str) -> String {
    let e = load(text).expect_err("should be rejected");
    let m = e.to_string();
    assert!(!m.contains('\n'), "not one line: {m}");
    m
}

#[test]
fn the_base_scenario_is_valid_and_named_after_its_file() {
    let s = load(BASE).unwrap();
    assert_eq!(s.name(), "t");
    assert_eq!(s.trials(), 2);
    assert_eq!(s.sim_config().sensors.lidar.unwrap().beams, Some(90));
}

#[test]
fn syntax_errors_give_line_and_column() {
    let m = message(&replace_once(BASE, "trials = 2", "trials = "));
    assert!(
        m.starts_with("scenarios/t.toml:2:10: TOML syntax error: "),
        "{m}"
    );
}

#[test]
fn unknown_keys_are_named_and_located_even_inside_tagged_tables() {
    let m = message(&replace_once(
        BASE,
        "kind = \"quadruped\"",
        "kind = \"quadruped\"\nsped = 0.5",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:15:1: robot.sped: unknown field `sped`, expected one of"),
        "{m}"
    );
    let m = message(&replace_once(BASE, "beams = 90", "beamz = 90"));
    assert!(
        m.starts_with("scenarios/t.toml:22:1: sensors.lidar.beamz: unknown field `beamz`"),
        "{m}"
    );
    let m = message(&replace_once(BASE, "trials = 2", "trails = 2"));
    assert!(
        m.starts_with("scenarios/t.toml:2:1: trails: unknown field `trails`"),
        "{m}"
    );
    let m = message(&format!("{BASE}particles = 10\n"));
    assert!(
        m.starts_with("scenarios/t.toml:26:1: estimators[0].particles: unknown field `particles`"),
        "{m}"
    );
    let m = message(&replace_once(
        BASE,
        "kind = \"waypoints\"",
        "kind = \"external\"\nspeed = 1.0",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:18:1: route.speed: unknown field `speed`"),
        "{m}"
    );
}

#[test]
fn unknown_variants_point_at_the_kind() {
    let m = message(&replace_once(
        BASE,
        "\"dead_reckoning\"",
        "\"dead_reckonin\"",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:25:8: estimators[0].kind: unknown variant `dead_reckonin`"),
        "{m}"
    );
    let m = message(&replace_once(BASE, "\"quadruped\"", "\"quadrupd\""));
    assert!(
        m.starts_with("scenarios/t.toml:14:8: robot.kind: unknown variant `quadrupd`"),
        "{m}"
    );
}

#[test]
fn wrong_types_name_the_value() {
    let m = message(&replace_once(BASE, "trials = 2", "trials = \"2\""));
    assert_eq!(
        m,
        "scenarios/t.toml:2:10: trials: invalid type: string \"2\", expected u32"
    );
    // Inside an internally tagged table serde reports the header; the value is found by its text.
    let m = message(&replace_once(
        BASE,
        "kind = \"quadruped\"",
        "kind = \"quadruped\"\nspeed = \"fast\"",
    ));
    assert_eq!(
        m,
        "scenarios/t.toml:15:9: robot.speed: invalid type: string \"fast\", expected f64"
    );
    let m = message(&replace_once(
        BASE,
        "kind = \"quadruped\"",
        "kind = \"quadruped\"\nmass = true",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:15:8: robot.mass: invalid type: boolean `true`"),
        "{m}"
    );
    let m = message(&replace_once(BASE, "beams = 90", "beams = 9.5"));
    assert!(
        m.starts_with("scenarios/t.toml:22:9: sensors.lidar.beams: invalid type"),
        "{m}"
    );
}

#[test]
fn non_finite_numbers_anywhere_are_rejected_by_field() {
    let m = message(&replace_once(BASE, "sigma0 = 0.01", "sigma0 = nan"));
    assert_eq!(
        m,
        "scenarios/t.toml:21:10: sensors.lidar.sigma0: must be a finite number, got nan"
    );
    let m = message(&replace_once(BASE, "[17.5, 2.5]]", "[17.5, -inf]]"));
    assert_eq!(
        m,
        "scenarios/t.toml:18:30: route.points[1][1]: must be a finite number, got -inf"
    );
}

#[test]
fn out_of_range_values_are_located_at_their_value() {
    let m = message(&replace_once(BASE, "sigma0 = 0.01", "sigma0 = -0.1"));
    assert_eq!(
        m,
        "scenarios/t.toml:21:10: sensors.lidar.sigma0: must be ≥ 0, got -0.1"
    );
    let m = message(&replace_once(BASE, "trials = 2", "trials = 1000000000"));
    assert_eq!(
        m,
        "scenarios/t.toml:2:10: trials: must be between 1 and 100000, got 1000000000"
    );
    let m = message(&replace_once(BASE, "beams = 90", "beams = 1000000000"));
    assert_eq!(
        m,
        "scenarios/t.toml:22:9: sensors.lidar.beams: must be between 1 and 100000, got 1000000000"
    );
}

#[test]
fn bad_plume_parameters_are_located_at_their_value() {
    let plume = |body: &str| {
        replace_once(
            BASE,
            "kind = \"pipeline_district\"\n",
            &format!("kind = \"pipeline_district\"\n[world.leak.plume]\n{body}\n"),
        )
    };
    let ok = load(&plume("model = \"meandering\"\ndirection_tau = 4.0")).unwrap();
    let WorldConfig::PipelineDistrict(d) = &ok.file().world else {
        panic!("not a district");
    };
    assert_eq!(
        d.leak.plume,
        swarmslam_sim::config::PlumeModel::Meandering(swarmslam_sim::config::MeanderConfig {
            direction_sigma_deg: 10.0,
            direction_tau: 4.0,
        })
    );
    for (body, want) in [
        (
            "model = \"meandering\"\ndirection_sigma_deg = -5.0",
            "scenarios/t.toml:14:23: world.leak.plume.direction_sigma_deg: must be ≥ 0, got -5",
        ),
        (
            "model = \"meandering\"\ndirection_sigma_deg = inf",
            "scenarios/t.toml:14:23: world.leak.plume.direction_sigma_deg: must be a finite \
             number, got inf",
        ),
        (
            "model = \"meandering\"\ndirection_tau = 0.0",
            "scenarios/t.toml:14:17: world.leak.plume.direction_tau: must be > 0, got 0",
        ),
    ] {
        assert_eq!(message(&plume(body)), want, "{body}");
    }
    let m = message(&plume("model = \"meandering\"\ntau = 1.0"));
    assert!(
        m.starts_with("scenarios/t.toml:14:1: world.leak.plume.tau: unknown field `tau`"),
        "{m}"
    );
    // Serde ignores the rest of a unit variant's table; the loader does not.
    let m = message(&plume("model = \"steady\"\ndirection_tau = 1.0"));
    assert!(
        m.starts_with("scenarios/t.toml:14:1: world.leak.plume.direction_tau: "),
        "{m}"
    );
    assert!(load(&plume("model = \"steady\"")).is_ok());
    let m = message(&plume("model = \"puff\""));
    assert!(
        m.starts_with("scenarios/t.toml:13:9: world.leak.plume.model: unknown variant `puff`"),
        "{m}"
    );
}

#[test]
fn defaults_that_clash_are_located_at_the_enclosing_table() {
    // The lidar's default period (0.1 s) is not a multiple of a 0.3 s control step.
    let m = message(&replace_once(
        BASE,
        "dt_controls = 0.1",
        "dt_controls = 0.3\nphysics_hz = 10.0",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:21:1: sensors.lidar.dt: "),
        "{m}"
    );
}

#[test]
fn placement_errors_name_the_point() {
    let m = message(&replace_once(BASE, "[17.5, 2.5]]", "[25.0, 2.5]]"));
    assert!(
        m.starts_with("scenarios/t.toml:18:23: route.points[1]: (25, 2.5) is outside the world"),
        "{m}"
    );
    let m = message(&replace_once(
        BASE,
        "position = [2.5, 2.5]",
        "position = [6.25, 6.25]",
    ));
    assert_eq!(
        m,
        "scenarios/t.toml:8:12: start.position: (6.25, 6.25) is inside the building"
    );
    // On the perimeter fence's line.
    let m = message(&replace_once(
        BASE,
        "position = [2.5, 2.5]",
        "position = [0.2, 2.5]",
    ));
    assert_eq!(
        m,
        "scenarios/t.toml:8:12: start.position: the robot's body at (0.2, 2.5), heading 0.0°, \
         reaches 0.100 m into the perimeter fence"
    );
    // The whole body counts, not the reference point: the bicycle's is its front axle, and at
    // the base start, facing +x, its body reaches back through the fence at x = 0.
    let bicycle = replace_once(BASE, "kind = \"quadruped\"", "kind = \"bicycle\"");
    let m = message(&bicycle);
    assert!(
        m.starts_with(
            "scenarios/t.toml:8:12: start.position: the robot's body at (2.5, 2.5), heading 0.0°, \
             reaches "
        ) && m.ends_with(" m into the perimeter fence"),
        "{m}"
    );
    // Turned to face −x, the same start is clear.
    let turned = replace_once(
        &bicycle,
        "position = [2.5, 2.5]",
        "position = [2.5, 2.5]\nheading_deg = 180.0",
    );
    assert!(load(&turned).is_ok(), "{:?}", load(&turned).err());
}

#[test]
fn estimator_entries_are_checked_by_index() {
    let two = format!("{BASE}\n[[estimators]]\nkind = \"dead_reckoning\"\n");
    let m = message(&two);
    assert!(m.starts_with("scenarios/t.toml:28:8: estimators[1].kind: estimator id \"dead_reckoning\" is used twice"), "{m}");
    let m = message(&format!(
        "{BASE}\n[[estimators]]\nkind = \"fastslam1\"\nparticles = 0\n"
    ));
    assert_eq!(
        m,
        "scenarios/t.toml:29:13: estimators[1].particles: must be at least 1"
    );
    let m = message(&format!(
        "{BASE}\n[[estimators]]\nkind = \"fastslam1\"\nparticles = 1000000000\n"
    ));
    assert!(
        m.starts_with(
            "scenarios/t.toml:29:13: estimators[1].particles: 1000000000 particles exceed"
        ),
        "{m}"
    );
}

#[test]
fn schema_version_is_checked_first() {
    let m = message(&replace_once(
        BASE,
        "schema_version = 1",
        "schema_version = 2",
    ));
    assert_eq!(
        m,
        "scenarios/t.toml:1:18: schema_version: this build reads version 1, got 2"
    );
    let m = message(&replace_once(BASE, "schema_version = 1", ""));
    assert!(
        m.starts_with("scenarios/t.toml: schema_version: missing"),
        "{m}"
    );
}

#[test]
fn missing_files_and_data_files_are_reported() {
    let e = Scenario::load("/nonexistent/x.toml").unwrap_err();
    assert_eq!(
        e.to_string(),
        "cannot read /nonexistent/x.toml: No such file or directory"
    );
    let field = replace_once(
        BASE,
        "kind = \"pipeline_district\"",
        "kind = \"landmark_field\"\nlandmarks_file = \"nope.toml\"",
    );
    let m = message(&field);
    assert!(
        m.starts_with("scenarios/t.toml:12:18: world.landmarks_file: data file "),
        "{m}"
    );
    assert!(
        m.ends_with("scenarios/nope.toml: No such file or directory"),
        "{m}"
    );
}

#[test]
fn names_must_be_usable_as_folder_names() {
    let m = Scenario::from_str(BASE, "scenarios/my run.toml")
        .unwrap_err()
        .to_string();
    assert_eq!(
        m,
        "scenarios/my run.toml: name: \"my run\" (the file stem; set `name` to choose another) is \
         not usable as a folder name: use letters, digits, `_`, `-` and `.` (not first)"
    );
    let m = message(&replace_once(
        BASE,
        "trials = 2",
        "trials = 2\nname = \"../x\"",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:3:8: name: \"../x\" is not usable"),
        "{m}"
    );
    let s = Scenario::from_str(
        &replace_once(BASE, "trials = 2", "name = \"other\""),
        "t.toml",
    )
    .unwrap();
    assert_eq!(
        (s.name(), s.file().name.as_deref()),
        ("other", Some("other"))
    );
    assert_eq!(load(BASE).unwrap().file().name.as_deref(), Some("t"));
}

#[test]
fn the_reserved_estimator_id_truth_is_rejected_where_it_is_written() {
    let m = message(&BASE.replace(
        "kind = \"dead_reckoning\"",
        "kind = \"dead_reckoning\"\nid = \"truth\"",
    ));
    assert!(
        m.starts_with("scenarios/t.toml:26:6: estimators[0].id: the id \"truth\" is reserved"),
        "{m}"
    );
}

#[test]
fn overrides_are_written_into_the_text_and_checked_like_the_file() {
    use toml_edit::Value;
    let over = |k: &str, v: Value| vec![(k.to_owned(), v)];
    let s = Scenario::from_str_with(BASE, "scenarios/t.toml", &over("trials", 5.into())).unwrap();
    assert_eq!(s.trials(), 5);
    // A bad value is located in the edited text, like one written in the file.
    let e = Scenario::from_str_with(BASE, "scenarios/t.toml", &over("trials", 0.into()))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("scenarios/t.toml:2:10: trials: must be between 1 and"),
        "{e}"
    );
    let e = Scenario::from_str_with(BASE, "scenarios/t.toml", &over("robot.kind.x", 1.into()))
        .unwrap_err();
    assert!(matches!(e, ScenarioError::Override { .. }), "{e}");
    assert_eq!(e.field(), Some("robot.kind.x"));
    assert!(
        e.to_string()
            .starts_with("scenarios/t.toml: override `robot.kind.x`: "),
        "{e}"
    );
}

#[test]
fn data_files_are_read_once_at_load_into_the_inline_lists() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("points.toml"),
        "landmarks = [[3.0, 4.0]]\nwaypoints = [[10.0, 2.5], [12.0, 3.0]]\n",
    )
    .unwrap();
    let text = BASE
        .replace(
            "kind = \"pipeline_district\"",
            "kind = \"landmark_field\"\nlandmarks = [[1.0, 1.0]]\nlandmarks_file = \"points.toml\"",
        )
        .replace(
            "points = [[2.5, 2.5], [17.5, 2.5]]",
            "points = [[2.5, 2.5]]\nfile = \"points.toml\"",
        );
    let path = dir.path().join("s.toml");
    std::fs::write(&path, &text).unwrap();
    let s = Scenario::load(&path).unwrap();
    let file = s.file();
    let WorldConfig::LandmarkField(f) = &file.world else {
        panic!("{:?}", file.world)
    };
    assert_eq!(f.landmarks, [[1.0, 1.0], [3.0, 4.0]]);
    assert_eq!(f.landmarks_file, None);
    let RouteConfig::Waypoints { points, file, .. } = &file.route else {
        panic!("{:?}", file.route)
    };
    assert_eq!(points, &[[2.5, 2.5], [10.0, 2.5], [12.0, 3.0]]);
    assert_eq!(file, &None);
    let fields: Vec<_> = s
        .data_files()
        .iter()
        .map(|d| (d.field, d.first, d.count))
        .collect();
    assert_eq!(
        fields,
        [("world.landmarks_file", 1, 1), ("route.file", 1, 2)]
    );
    assert!(s.data_files()[0].path.is_absolute());
    // Without the data file, the loaded scenario still validates and builds: it is self-contained.
    std::fs::remove_file(dir.path().join("points.toml")).unwrap();
    let again = Scenario::from_file(s.file().clone(), s.path()).unwrap();
    assert_eq!(again.sim_config(), s.sim_config());
    swarmslam_sim::Simulation::new(&s.sim_config(), 0).unwrap();
}

#[test]
fn a_waypoint_of_the_data_file_outside_the_world_names_the_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("w.toml"),
        "waypoints = [[10.0, 2.5], [30.0, 2.5]]\n",
    )
    .unwrap();
    let text = BASE.replace(
        "points = [[2.5, 2.5], [17.5, 2.5]]",
        "points = [[2.5, 2.5]]\nfile = \"w.toml\"",
    );
    let path = dir.path().join("s.toml");
    std::fs::write(&path, &text).unwrap();
    let m = Scenario::load(&path).unwrap_err().to_string();
    assert!(
        m.contains(":19:8: route.file: waypoint 1 of the file: (30, 2.5) is outside the world"),
        "{m}"
    );
}

#[test]
fn a_lidar_estimator_without_a_lidar_is_a_located_error() {
    let no_lidar = replace_once(BASE, "[sensors.lidar]\nsigma0 = 0.01\nbeams = 90\n", "");
    for kind in ["amcl", "mcl", "dpso_tracker", "simple_fastslam"] {
        let text = replace_once(
            &no_lidar,
            "kind = \"dead_reckoning\"",
            &format!("kind = \"{kind}\""),
        );
        let m = Scenario::from_str(&text, "scenarios/t.toml")
            .unwrap_err()
            .to_string();
        assert!(
            m.starts_with("scenarios/t.toml:")
                && m.contains(&format!(
                    "estimators[0].kind: `{kind}` works on lidar scans, and the scenario has no [sensors.lidar]"
                )),
            "{m}"
        );
    }
}

#[test]
fn a_tanks_inspection_points_are_placed_like_the_start() {
    let tank = include_str!("../../../scenarios/gym_transformer_tank.toml");
    let moved = replace_once(
        tank,
        "kind = \"transformer_tank\"\n",
        "kind = \"transformer_tank\"\ninspection_points = [[0.6, 2.0], [2.0, 1.25]]\n",
    );
    let m = message(&moved);
    assert!(
        m.contains("world.inspection_points[1]: (2, 1.25) is inside the winding"),
        "{m}"
    );
    let fine = replace_once(&moved, "[2.0, 1.25]]", "[3.4, 2.0]]");
    assert!(load(&fine).is_ok(), "{:?}", load(&fine).err());
}
