//! The scenario corpus: every `scenarios/*.toml` loads and validates, rejects an unknown key in
//! any of its tables with a message naming that key, and builds and runs in the simulator.

use std::path::{Path, PathBuf};
use swarmslam_envs::scenario::{Scenario, ScenarioError};
use toml_edit::{DocumentMut, Item, Value};

const INJECTED: &str = "unknown_key_xyz";

fn scenario_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("scenarios/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 8,
        "expected the shipped scenarios, found {files:?}"
    );
    files
}

#[test]
fn every_scenario_file_loads_and_validates() {
    for path in scenario_files() {
        let s = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let stem = path.file_stem().unwrap().to_string_lossy();
        assert_eq!(
            s.name(),
            stem,
            "{}: name should default to (or equal) the file stem",
            path.display()
        );
        assert!(s.trials() >= 1);
        assert!(
            !s.file().description.is_empty(),
            "{}: needs a description",
            path.display()
        );
        let cfg = s.sim_config();
        assert_eq!(cfg.timing, s.file().timing);
    }
}

#[test]
fn the_shipped_scenarios_carry_their_table_values() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let bailey = Scenario::load(dir.join("bailey_example.toml")).unwrap();
    assert_eq!(bailey.trials(), 50);
    assert_eq!(bailey.file().timing.dt_controls, 0.025);
    let lm = bailey.file().sensors.landmarks.as_ref().unwrap();
    // Observations every 0.2 s = 8 control steps (docs/models.md#bicycle-model).
    assert_eq!((lm.dt / bailey.file().timing.dt_controls).round(), 8.0);
    // The data file, resolved against the scenario's folder, is read into the inline lists.
    match &bailey.file().world {
        swarmslam_sim::config::WorldConfig::LandmarkField(f) => {
            assert_eq!((f.landmarks.len(), &f.landmarks_file), (35, &None));
        }
        other => panic!("unexpected world {other:?}"),
    }
    for d in bailey.data_files() {
        assert!(
            d.path.is_absolute() && d.path.exists(),
            "{}",
            d.path.display()
        );
    }
    assert_eq!(bailey.data_files().len(), 2);
}

/// One step of a key path: a table key or an array index.
#[derive(Clone, Debug)]
enum Seg {
    Key(String),
    Index(usize),
}

/// The key path as the loader prints it: `a.b[3].c`.
fn display(path: &[Seg]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            Seg::Key(k) if s.is_empty() => s.push_str(k),
            Seg::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Seg::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// Every table of the document (the root, `[tables]`, array-of-tables elements and inline
/// tables, also inside arrays), by key path.
fn tables(item: &Item, path: &mut Vec<Seg>, out: &mut Vec<Vec<Seg>>) {
    match item {
        Item::Table(t) => {
            out.push(path.clone());
            for (k, child) in t.iter() {
                path.push(Seg::Key(k.to_owned()));
                tables(child, path, out);
                path.pop();
            }
        }
        Item::ArrayOfTables(a) => {
            for (i, t) in a.iter().enumerate() {
                path.push(Seg::Index(i));
                tables(&Item::Table(t.clone()), path, out);
                path.pop();
            }
        }
        Item::Value(Value::InlineTable(t)) => {
            out.push(path.clone());
            for (k, v) in t.iter() {
                path.push(Seg::Key(k.to_owned()));
                tables(&Item::Value(v.clone()), path, out);
                path.pop();
            }
        }
        Item::Value(Value::Array(a)) => {
            for (i, v) in a.iter().enumerate() {
                path.push(Seg::Index(i));
                tables(&Item::Value(v.clone()), path, out);
                path.pop();
            }
        }
        Item::Value(_) | Item::None => {}
    }
}

/// Inserts `INJECTED = 1` into the table at `path`.
fn inject(doc: &mut DocumentMut, path: &[Seg]) {
    let mut item = doc.as_item_mut();
    for seg in path {
        item = match seg {
            Seg::Key(k) => &mut item[k.as_str()],
            Seg::Index(i) => &mut item[*i],
        };
    }
    item[INJECTED] = toml_edit::value(1);
}

#[test]
fn an_unknown_key_in_any_table_of_any_file_is_rejected_by_name() {
    for path in scenario_files() {
        let text = std::fs::read_to_string(&path).unwrap();
        let doc: DocumentMut = text.parse().unwrap();
        let mut all = Vec::new();
        tables(doc.as_item(), &mut Vec::new(), &mut all);
        assert!(
            all.len() > 3,
            "{}: only {} tables",
            path.display(),
            all.len()
        );
        for segs in all {
            let table = display(&segs);
            let mut bad = doc.clone();
            inject(&mut bad, &segs);
            let e = Scenario::from_str(&bad.to_string(), &path).expect_err(&format!(
                "{}: `{INJECTED}` in `{table}` was accepted",
                path.display()
            ));
            let msg = e.to_string();
            assert!(
                matches!(e, ScenarioError::Parse { .. })
                    && msg.contains(&format!("unknown field `{INJECTED}`")),
                "{}: `{table}`: {msg}",
                path.display()
            );
            let expected = if table.is_empty() {
                INJECTED.to_owned()
            } else {
                format!("{table}.{INJECTED}")
            };
            assert_eq!(
                e.field(),
                Some(expected.as_str()),
                "{}: {msg}",
                path.display()
            );
            assert!(e.position().is_some(), "{msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
    }
}

/// Builds trial 0 of every scenario and runs it for 2 s of simulated time: the clock advances by
/// `dt_controls`, the robot moves (but no faster than its speed limit) without hitting anything,
/// and every configured sensor reports on schedule with plausible values.
#[test]
fn every_scenario_builds_and_runs_two_seconds() {
    use swarmslam_sim::config::RouteConfig;
    use swarmslam_sim::{LidarSpec, Simulation, StepStatus};
    const SECONDS: f64 = 2.0;
    for path in scenario_files() {
        let name = path.display().to_string();
        let s = Scenario::load(&path).unwrap();
        let cfg = s.sim_config();
        let mut sim = Simulation::new(&cfg, swarmslam_core::trial_seed(s.seed(), 0))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let dt = cfg.timing.dt_controls;
        let steps = (SECONDS / dt).round() as u64;
        let start = sim.truth();
        let (mut scans, mut observations, mut samples, mut collisions) = (0, 0, 0, 0);
        for k in 0..steps {
            let status = sim.step(None);
            assert_eq!(status, StepStatus::Running, "{name}: ended after {k} steps");
            let f = sim.frame();
            assert!(
                (f.t - (k + 1) as f64 * dt).abs() < 1e-9,
                "{name}: t = {}",
                f.t
            );
            let t = sim.truth();
            assert!(
                t.x.is_finite() && t.y.is_finite() && t.theta.is_finite(),
                "{name}: {t:?}"
            );
            collisions += sim.collisions_this_step();
            if let Some(scan) = &f.lidar {
                scans += 1;
                assert_eq!(scan.ranges.len(), scan.layout.beams, "{name}");
                assert!(
                    scan.ranges.iter().any(|r| r.is_finite()),
                    "{name}: a scan without any return"
                );
            }
            if let Some(obs) = &f.landmarks {
                observations += 1;
                let max_range = cfg.sensors.landmarks.as_ref().unwrap().max_range;
                assert!(
                    obs.z
                        .iter()
                        .all(|z| z.range >= 0.0 && z.range < max_range * 1.5),
                    "{name}"
                );
            }
            if let Some(c) = f.methane {
                samples += 1;
                assert!(c.is_finite() && c >= 0.0, "{name}: methane {c}");
            }
        }
        assert!(
            (sim.time() - SECONDS).abs() < 1e-9,
            "{name}: time {}",
            sim.time()
        );
        assert_eq!(
            collisions, 0,
            "{name}: the robot hit something in the first {SECONDS} s"
        );
        let moved = (sim.truth().position() - start.position()).norm();
        let (v_max, _) = sim.command_limits();
        if !matches!(cfg.route, RouteConfig::External) {
            assert!(moved > 0.05, "{name}: moved only {moved} m in {SECONDS} s");
        }
        assert!(
            moved <= 1.5 * v_max * SECONDS,
            "{name}: moved {moved} m, v_max {v_max} m/s"
        );
        let expect =
            |period: Option<f64>| period.map_or(0, |p| (SECONDS / p + 1e-9).floor() as u64);
        let lidar = cfg
            .sensors
            .lidar
            .as_ref()
            .map(|l| LidarSpec::from_config(l, dt).dt);
        assert_eq!(scans, expect(lidar), "{name}: lidar scans");
        let lm = cfg.sensors.landmarks.as_ref().map(|l| l.dt);
        assert_eq!(
            observations,
            expect(lm),
            "{name}: landmark observation steps"
        );
        let ch4 = cfg.sensors.methane.as_ref().map(|m| m.dt);
        assert_eq!(samples, expect(ch4), "{name}: methane samples");
    }
}
