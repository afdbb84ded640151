//! The inspector driven through its UI with egui_kittest (no display): load, play and step,
//! layers, parameters and re-run, timeline scrubbing, a broken scenario's message.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use std::path::{Path, PathBuf};
use swarmslam_inspector::InspectorApp;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

/// A harness around an inspector with `fixtures/small.toml` open, in a large window.
fn harness() -> Harness<'static, InspectorApp> {
    let mut app = InspectorApp::new();
    app.open_path(&fixture("small.toml"));
    assert!(app.error().is_none(), "{:?}", app.error());
    // Deterministic playback: 1/60 s per frame.
    app.set_fixed_frame_dt(Some(1.0 / 60.0));
    Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut InspectorApp| app.ui(ui), app)
}

/// True if the error banner is on screen and some text on screen contains `needle`.
fn banner_shows(h: &Harness<'_, InspectorApp>, needle: &str) -> bool {
    h.query_by_label_contains("error: ").is_some()
        && h.query_all_by_label_contains(needle).next().is_some()
}

fn time(h: &Harness<'_, InspectorApp>) -> f64 {
    h.state().session().unwrap().current().t
}

#[test]
fn step_and_play_advance_time() {
    let mut h = harness();
    assert_eq!(time(&h), 0.0);
    h.get_by_label("Step").click();
    h.run();
    assert!((time(&h) - 0.1).abs() < 1e-9, "t = {}", time(&h));
    h.get_by_label("Step").click();
    h.run();
    assert!((time(&h) - 0.2).abs() < 1e-9);
    h.get_by_label_contains("t = 0.20 s");

    // Play at ×1: 1/60 s of wall-clock per frame is one 0.1 s step every 6 frames.
    h.state_mut().playback_mut().speed = 6.0;
    h.get_by_label("Play").click();
    h.run_steps(10);
    let t = time(&h);
    assert!(t > 0.25, "playing did not advance: t = {t}");
    h.get_by_label("Pause").click();
    h.run();
    let paused = time(&h);
    h.run_steps(5);
    assert_eq!(time(&h), paused);
    // Every estimator moved with the truth and has a pose error it can report.
    let s = h.state().session().unwrap();
    let now = s.current();
    assert!(now.truth.x > 0.1, "the robot did not move: {:?}", now.truth);
    for e in &now.estimators {
        assert!(e.position_error(&now.truth) < 1.0);
    }
    // FastSLAM reports Neff and particles; the fixture's landmarks are within range.
    assert!(now.estimators[1].diagnostics.neff.is_some());
    assert_eq!(now.estimators[1].particles.len(), 30);
}

#[test]
fn toggling_a_layer_changes_the_state() {
    let mut h = harness();
    assert!(h.state().layers().particles);
    h.get_by_label("Particles").click();
    h.run();
    assert!(!h.state().layers().particles);
    assert!(h.state().layers().truth);
    h.get_by_label("True path").click();
    h.run();
    assert!(!h.state().layers().truth);
    // The legend's per-estimator toggle.
    h.get_by_label("— fastslam1").click();
    h.run();
    assert!(!h.state().layers().shows_estimator(1));
    assert!(h.state().layers().shows_estimator(0));
}

#[test]
fn changing_a_parameter_and_rerunning_restarts_with_it() {
    let mut h = harness();
    for _ in 0..3 {
        h.get_by_label("Step").click();
        h.run();
    }
    assert!(time(&h) > 0.25);
    assert!(
        h.state_mut()
            .params_mut()
            .unwrap()
            .set("estimators[1].particles", 12.0)
    );
    h.get_by_label("Re-run").click();
    h.run();
    let s = h.state().session().unwrap();
    assert_eq!(s.current().t, 0.0, "re-run starts from t = 0");
    assert_eq!(s.current().estimators[1].particles.len(), 12);
    let json = serde_json::to_value(&s.scenario().estimators()[1]).unwrap();
    assert_eq!(json["particles"], 12);

    // An invalid value is reported in the UI and the session is kept.
    h.state_mut()
        .params_mut()
        .unwrap()
        .set("sensors.landmarks.max_range", 0.0);
    h.get_by_label("Re-run").click();
    h.run();
    let e = h.state().error().unwrap().to_owned();
    assert!(e.contains("sensors.landmarks.max_range"), "{e}");
    assert!(banner_shows(&h, "sensors.landmarks.max_range"));
    assert!(h.state().session().is_some());
}

#[test]
fn scrubbing_back_shows_the_recorded_state() {
    let mut h = harness();
    for _ in 0..6 {
        h.get_by_label("Step").click();
        h.run();
    }
    let s = h.state().session().unwrap();
    let at2 = s.history()[2].clone();
    let recorded = s.history().len();
    assert_eq!(recorded, 7);
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "timeline")
        .set_value_accesskit(2.0);
    h.run();
    let s = h.state().session().unwrap();
    assert_eq!(s.cursor(), 2);
    assert_eq!(
        s.current(),
        &at2,
        "scrubbing shows exactly what was recorded"
    );
    assert!(!s.is_live());
    h.get_by_label_contains("t = 0.20 s");
    // Stepping forward from there replays the recording: no new steps are simulated.
    h.get_by_label("Step").click();
    h.run();
    let s = h.state().session().unwrap();
    assert_eq!((s.cursor(), s.history().len()), (3, recorded));
    h.get_by_label("Step back").click();
    h.run();
    assert_eq!(h.state().session().unwrap().cursor(), 2);
    // Kidnapping needs the newest step.
    assert!(
        h.state_mut()
            .session_mut()
            .unwrap()
            .kidnap_to([3.0, 3.0])
            .is_err()
    );
}

#[test]
fn a_failed_export_shows_its_error_and_the_app_keeps_working() {
    let mut h = harness();
    // An output folder that cannot be made: its parent is a regular file.
    let tmp = std::env::temp_dir().join(format!("ss-inspector-export-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let file = tmp.join("not-a-folder");
    std::fs::write(&file, b"x").unwrap();
    h.state_mut().start_export(file.join("out"));
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while h.state().error().is_none() {
        assert!(
            std::time::Instant::now() < deadline,
            "the export never finished"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
        h.run();
    }
    let e = h.state().error().unwrap().to_owned();
    assert!(e.contains("not-a-folder"), "{e}");
    assert!(banner_shows(&h, "not-a-folder"));
    // The session is untouched and still steps.
    let t = time(&h);
    h.get_by_label("Step").click();
    h.run();
    assert!(time(&h) > t);
    std::fs::remove_dir_all(&tmp).unwrap();
}

#[test]
fn a_broken_scenario_shows_its_error_and_keeps_the_session() {
    let mut h = harness();
    h.state_mut().open_path(&fixture("broken.toml"));
    h.run();
    let e = h.state().error().unwrap().to_owned();
    assert!(
        e.contains("broken.toml:11:") && e.contains("sensors.odometry.sigma_v"),
        "{e}"
    );
    assert!(banner_shows(&h, "sensors.odometry.sigma_v"));
    assert!(h.state().session().is_some());
    h.get_by_label("dismiss").click();
    h.run();
    assert!(h.state().error().is_none());
    h.state_mut().open_path(&fixture("missing.toml"));
    h.run();
    assert!(banner_shows(&h, "missing.toml"));
}

#[test]
fn kidnap_by_dragging_the_robot_moves_the_truth_only() {
    let mut h = harness();
    h.get_by_label("Step").click();
    h.run();
    let before = h.state().session().unwrap().current().clone();
    let view = *h.state().view();
    let from = view.to_screen(before.truth.position());
    let target = before.truth.position() + swarmslam_core::Point2::new(4.0, 2.0);
    let to = view.to_screen(target);
    let button = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    h.event(egui::Event::PointerMoved(from));
    h.step();
    h.event(button(from, true));
    h.step();
    for k in 1..=5 {
        h.event(egui::Event::PointerMoved(
            from + (to - from) * (k as f32 / 5.0),
        ));
        h.step();
    }
    h.event(button(to, false));
    h.run();
    let s = h.state().session().unwrap();
    assert!(s.history()[1].kidnapped, "the drag did not kidnap");
    assert!(
        (s.current().truth.position() - target).norm() < 0.5,
        "{:?}",
        s.current().truth
    );
    h.get_by_label("Step").click();
    h.run();
    let s = h.state().session().unwrap();
    let now = s.current();
    // Dead reckoning is not told: its error jumps by about the kidnap distance (√20 m).
    assert!(now.estimators[0].position_error(&now.truth) > 3.5);
}

/// A dropped file, as an integration hands it to egui.
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn a_dropped_file_is_opened() {
    let mut h = harness();
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(fixture("broken.toml"))));
    h.run();
    assert!(
        h.state()
            .error()
            .unwrap()
            .contains("sensors.odometry.sigma_v")
    );
}
