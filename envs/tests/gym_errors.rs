//! Bad input returns a typed error and never panics or changes the state: bad actions, stepping
//! before reset or after the end, unknown scenario keys (also through overrides), missing files,
//! unknown ids and parameters, a scenario that lacks what the task needs.

use std::path::PathBuf;
use swarmslam_envs::gym::{Env, EnvError, EnvOptions, TaskKind};

fn env(task: TaskKind) -> Env {
    Env::new(task, EnvOptions::default()).unwrap()
}

fn make_err(task: TaskKind, opts: EnvOptions) -> EnvError {
    match Env::new(task, opts) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

#[test]
fn bad_actions_are_rejected_without_stepping() {
    let mut e = env(TaskKind::PipelineDistrict);
    e.reset(Some(0)).unwrap();
    e.step([0.5, 0.5]).unwrap();
    let before = e.info();
    for bad in [
        [f64::NAN, 0.0],
        [0.0, f64::NEG_INFINITY],
        [1.5, 0.0],
        [0.0, -1.0001],
    ] {
        match e.step(bad) {
            Err(EnvError::InvalidAction(m)) => assert!(m.contains("component"), "{m}"),
            other => panic!("{bad:?}: {other:?}"),
        }
    }
    assert_eq!(e.info(), before, "a rejected action must not step");
    // Tolerance: float32 rounding just past 1 is accepted.
    e.step([1.0 + 1e-7, -1.0 - 1e-7]).unwrap();
}

#[test]
fn stepping_before_reset_or_after_the_end_is_an_error() {
    let mut e = env(TaskKind::TransformerTank);
    assert!(matches!(e.step([0.0, 0.0]), Err(EnvError::NotReset)));
    let mut short = Env::new(
        TaskKind::TransformerTank,
        EnvOptions {
            max_episode_steps: Some(3),
            ..EnvOptions::default()
        },
    )
    .unwrap();
    short.reset(Some(1)).unwrap();
    let outs: Vec<_> = (0..3).map(|_| short.step([0.0, 0.0]).unwrap()).collect();
    assert!(outs[2].truncated && !outs[2].terminated);
    assert!(!outs[1].truncated);
    assert!(matches!(short.step([0.0, 0.0]), Err(EnvError::NotReset)));
    let msg = EnvError::NotReset.to_string();
    assert!(msg.contains("reset()"), "{msg}");
}

#[test]
fn unknown_keys_fail_through_overrides_as_in_files() {
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("sensors.lidar.beamz", 360i64),
    );
    assert!(matches!(e, EnvError::Scenario(_)), "{e:?}");
    let m = e.to_string();
    assert!(m.contains("beamz") && m.contains("unknown"), "{m}");
    // A new top-level key, and a whole new unknown table.
    for key in ["colour", "sensors.sonar.range"] {
        let e = make_err(
            TaskKind::PipelineDistrict,
            EnvOptions::default().with_override(key, 1i64),
        );
        assert!(matches!(e, EnvError::Scenario(_)), "{key}: {e}");
    }
    // Wrong type and bad value.
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("sensors.lidar.beams", "many"),
    );
    assert!(matches!(e, EnvError::Scenario(_)), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("sensors.methane.sigma", -1.0),
    );
    assert!(e.to_string().contains("sensors.methane.sigma"), "{e}");
    // A good override takes effect.
    let e = Env::new(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("sensors.lidar.beams", 90i64),
    )
    .unwrap();
    assert_eq!(e.obs_spec().field("lidar").unwrap().shape, [90]);
}

#[test]
fn missing_files_unknown_ids_and_parameters_are_errors() {
    let e = make_err(
        TaskKind::Scenario,
        EnvOptions::default().with_scenario(PathBuf::from("/nonexistent/x.toml")),
    );
    assert!(matches!(e, EnvError::Scenario(_)), "{e:?}");
    assert!(e.to_string().contains("/nonexistent/x.toml"), "{e}");
    assert!(matches!(
        TaskKind::from_id("swarmslam/Nope-v0"),
        Err(EnvError::InvalidArgument(_))
    ));
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_estimator("fastslam9"),
    );
    assert!(e.to_string().contains("fastslam9"), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_param("visit_radius", 1.0),
    );
    assert!(e.to_string().contains("visit_radius"), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions {
            render_size: (0, 10),
            ..EnvOptions::default()
        },
    );
    assert!(matches!(e, EnvError::InvalidArgument(_)), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("estimators.4.kind", "dead_reckoning"),
    );
    assert!(e.to_string().contains("estimators.4.kind"), "{e}");
}

#[test]
fn tasks_reject_scenarios_that_lack_what_they_need() {
    let district =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/gym_pipeline_district.toml");
    let e = make_err(
        TaskKind::TransformerTank,
        EnvOptions::default().with_scenario(&district),
    );
    assert!(e.to_string().contains("inspection points"), "{e}");
    let e = make_err(
        TaskKind::LandmarkField,
        EnvOptions::default().with_scenario(&district),
    );
    assert!(e.to_string().contains("waypoints"), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default().with_override("world.leak.enabled", false),
    );
    assert!(e.to_string().contains("leak"), "{e}");
    let e = make_err(
        TaskKind::PipelineDistrict,
        EnvOptions::default()
            .with_estimator("none")
            .with_param("report_from_estimate", 1.0),
    );
    assert!(e.to_string().contains("estimator"), "{e}");
}
