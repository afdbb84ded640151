//! The export against the live trial it records: same frames, bit for bit, and the same bytes
//! twice.

use super::*;
use crate::TrialSetup;
use crate::foxglove::read_back::{self, assert_close};
use std::io::Read;
use swarmslam_core::Pose2;

/// The `.npy` member `name` of an archive: its header text and its data bytes.
fn member(path: &Path, name: &str) -> (String, Vec<u8>) {
    let file = std::fs::File::open(path).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut bytes = Vec::new();
    zip.by_name(&format!("{name}.npy"))
        .unwrap()
        .read_to_end(&mut bytes)
        .unwrap();
    let len = usize::from(u16::from_le_bytes([bytes[8], bytes[9]]));
    let header = String::from_utf8(bytes[10..10 + len].to_vec()).unwrap();
    (header, bytes[10 + len..].to_vec())
}

fn f64s(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

fn scenario() -> Scenario {
    let text = swarmslam_testkit::bicycle_field(
        "export_test",
        3,
        "[sensors.landmarks]\nmax_range = 30.0\n[[estimators]]\nkind = \"dead_reckoning\"",
    );
    Scenario::from_str(&text, "export_test.toml").unwrap()
}

#[test]
fn the_log_holds_the_frames_the_live_trial_steps_on() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    let summary = export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    assert_eq!(
        summary.files.len(),
        2 + 2 * 3,
        "log.json, scenario.toml, two archives, two MCAP logs and two g2o graphs"
    );

    let mut live = TrialSetup::for_trial(&s, 1).unwrap();
    let (mut t, mut v, mut truth, mut ranges, mut obs_steps) =
        (vec![], vec![], vec![], vec![], vec![]);
    let mut step = 0u64;
    while !live.sim.is_done() {
        live.sim.step(None);
        let f = live.sim.frame();
        t.push(f.t);
        v.extend([f.control.v, f.control.w]);
        let p = live.sim.truth();
        truth.extend([p.x, p.y, p.theta]);
        if let Some(o) = &f.landmarks {
            obs_steps.push(step);
            ranges.extend(o.z.iter().map(|z| z.range));
        }
        step += 1;
    }
    let file = tmp.path().join(trial_file_name(1));
    // The archive holds exactly the described arrays, in order (no reference scans or map here).
    let zip = zip::ZipArchive::new(std::fs::File::open(&file).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    let described: Vec<String> = ARRAYS
        .iter()
        .map(|a| format!("{}.npy", a.name))
        .filter(|n| !n.starts_with("reference_") && n != "occupancy.npy")
        .collect();
    assert_eq!(names, described);
    let (header, data) = member(&file, "t");
    assert!(
        header.contains(&format!("'shape': ({},)", t.len())),
        "{header}"
    );
    assert_eq!(f64s(&data), t);
    assert_eq!(f64s(&member(&file, "control").1), v);
    assert_eq!(f64s(&member(&file, "truth").1), truth);
    assert_eq!(f64s(&member(&file, "landmark_range").1), ranges);
    assert!(!ranges.is_empty(), "the detector saw landmarks");
    let frames: Vec<u64> = member(&file, "landmark_frames")
        .1
        .chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(frames, obs_steps);

    let log: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("log.json")).unwrap())
            .unwrap();
    assert_eq!(log["format"], LOG_FORMAT);
    assert_eq!(log["version"], LOG_VERSION);
    assert_eq!(log["trials"][1]["steps"], t.len());
    assert_eq!(log["trials"][1]["seed"], trial_seed(3, 1));
    assert_eq!(log["robot"]["motion_model"]["kind"], "bicycle");
    assert_eq!(log["landmarks"].as_array().unwrap().len(), 3);
    assert_eq!(log["arrays"].as_array().unwrap().len(), ARRAYS.len());
    assert!(log["lidar"].is_null() && log["occupancy"].is_null());
    assert_eq!(log["scenario_file"], SCENARIO_FILE);
}

#[test]
fn the_same_seed_writes_the_same_bytes() {
    let s = scenario();
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let one = RunOptions {
        threads: Some(1),
        ..RunOptions::default()
    };
    export_scenario(&s, &one, a.path()).unwrap();
    export_scenario(&s, &RunOptions::default(), b.path()).unwrap();
    for name in [
        "log.json",
        SCENARIO_FILE,
        "trial-000.npz",
        "trial-001.npz",
        "trial-001.g2o",
        "trial-000.mcap",
        "trial-001.mcap",
    ] {
        let (x, y) = (
            std::fs::read(a.path().join(name)).unwrap(),
            std::fs::read(b.path().join(name)).unwrap(),
        );
        assert!(x == y, "{name} differs between one thread and the pool");
    }
}

#[test]
fn bad_options_are_errors_before_anything_is_written() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("never");
    let e = export_scenario(
        &s,
        &RunOptions {
            trials: Some(0),
            ..RunOptions::default()
        },
        &dir,
    )
    .unwrap_err();
    assert!(e.to_string().contains("trials"), "{e}");
    assert!(!dir.exists());
}

#[test]
fn every_array_is_documented() {
    let doc = include_str!("../../../docs/log_format.md");
    for a in ARRAYS {
        assert!(
            doc.contains(&format!("| `{}` | {} | {} |", a.name, a.dtype, a.shape)),
            "docs/log_format.md lacks the row of `{}` ({} {})",
            a.name,
            a.dtype,
            a.shape
        );
    }
    // The version, the stored scenario and what a replay reads are documented too.
    assert!(doc.contains(&format!("`\"version\": {LOG_VERSION}`")));
    assert!(doc.contains(&format!("| `scenario_file` | – | `\"{SCENARIO_FILE}\"`")));
    assert!(doc.contains("## Replay"));
}

#[test]
fn the_g2o_graph_chains_the_odometry_and_holds_every_true_observation() {
    let s = scenario();
    let tmp = tempfile::tempdir().unwrap();
    export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    let text = std::fs::read_to_string(tmp.path().join(g2o_file_name(0))).unwrap();
    let round = Round::record(&s.sim_config(), trial_seed(3, 0)).unwrap();
    let obs_steps: Vec<usize> = (0..round.frames().len())
        .filter(|&i| round.frames()[i].landmarks.is_some())
        .collect();
    let observations: usize = obs_steps
        .iter()
        .map(|&i| round.frames()[i].landmarks.as_ref().unwrap().z.len())
        .sum();
    let nums = |l: &str| -> Vec<f64> { l.split(' ').skip(1).map(|x| x.parse().unwrap()).collect() };
    let lines: Vec<&str> = text.lines().collect();
    let vertices: Vec<Vec<f64>> = lines
        .iter()
        .filter(|l| l.starts_with("VERTEX_SE2 "))
        .map(|l| nums(l))
        .collect();
    let odometry: Vec<Vec<f64>> = lines
        .iter()
        .filter(|l| l.starts_with("EDGE_SE2 "))
        .map(|l| nums(l))
        .collect();
    let landmark_edges: Vec<Vec<f64>> = lines
        .iter()
        .filter(|l| l.starts_with("EDGE_SE2_XY "))
        .map(|l| nums(l))
        .collect();
    assert_eq!(vertices.len(), obs_steps.len() + 1);
    assert_eq!(odometry.len(), obs_steps.len());
    assert_eq!(
        landmark_edges.len(),
        observations,
        "no clutter in this world"
    );
    assert!(lines.contains(&"FIX 0"));
    // Composing the odometry edges from the start gives the pose vertices.
    let mut pose = Pose2::default();
    for (e, v) in odometry.iter().zip(&vertices[1..]) {
        pose = pose.compose(&Pose2::new(e[2], e[3], e[4]));
        assert!((pose.x - v[1]).abs() < 1e-9 && (pose.y - v[2]).abs() < 1e-9);
        // Information: positive diagonal, and a positive-definite 2x2 leading block.
        let i = &e[5..11];
        assert!(
            i[0] > 0.0 && i[3] > 0.0 && i[5] > 0.0 && i[0] * i[3] > i[1] * i[1],
            "{i:?}"
        );
    }
    // A landmark edge's measurement is the observation in the robot frame (no mount here).
    let frame = &round.frames()[obs_steps[0]];
    let z = &frame.landmarks.as_ref().unwrap().z[0];
    let e = &landmark_edges[0];
    assert_eq!(e[0], 1.0);
    assert!((e[2] - z.range * z.bearing.cos()).abs() < 1e-12);
    assert!((e[3] - z.range * z.bearing.sin()).abs() < 1e-12);
}

#[test]
fn no_graph_without_a_landmark_detector() {
    let text = swarmslam_testkit::bicycle_field(
        "export_no_detector",
        3,
        "[[estimators]]\nkind = \"dead_reckoning\"",
    );
    let s = Scenario::from_str(&text, "export_no_detector.toml").unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let summary = export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    assert_eq!(
        summary.files.len(),
        6,
        "log.json, scenario.toml, two archives, two MCAP logs"
    );
    assert!(!tmp.path().join(g2o_file_name(0)).exists());
}

#[test]
fn the_mcap_log_holds_the_trial_as_foxglove_messages() {
    let text = swarmslam_testkit::bicycle_field(
        "export_mcap",
        5,
        "[sensors.landmarks]\nmax_range = 30.0\n\
         [sensors.lidar]\npreset = \"generic360\"\nbeams = 36\nfov_deg = 360.0\nrange_max = 6.0\n\
         [[estimators]]\nkind = \"dead_reckoning\"",
    );
    let s = Scenario::from_str(&text, "export_mcap.toml").unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let summary = export_scenario(&s, &RunOptions::default(), tmp.path()).unwrap();
    assert!(summary.files.contains(&tmp.path().join(mcap_file_name(0))));
    let log: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("log.json")).unwrap())
            .unwrap();
    assert_eq!(log["trials"][1]["mcap"], mcap_file_name(1));

    let round = Round::record(&s.sim_config(), trial_seed(5, 1)).unwrap();
    let frames = round.frames();
    let topics = read_back::topics(&std::fs::read(tmp.path().join(mcap_file_name(1))).unwrap());
    let names: Vec<&str> = topics.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "/landmarks/observations",
            "/landmarks/truth",
            "/lidar/scan",
            "/odometry/tf",
            "/truth/tf"
        ],
        "no methane sensor, no methane topic"
    );
    let count = |t: &str| topics[t].len();
    assert_eq!(count("/truth/tf"), frames.len());
    assert_eq!(count("/odometry/tf"), frames.len());
    assert_eq!(count("/lidar/scan"), round.scans().len());
    assert!(!round.scans().is_empty());
    let observation_steps: Vec<usize> = (0..frames.len())
        .filter(|&i| frames[i].landmarks.is_some())
        .collect();
    assert_eq!(count("/landmarks/observations"), observation_steps.len());
    assert_eq!(count("/landmarks/truth"), 1);

    // The truth at step 10, at the step's simulated time.
    let (schema, ns, tf) = &topics["/truth/tf"][10];
    assert_eq!(schema, "foxglove.FrameTransform");
    assert_eq!(*ns, (frames[10].t * 1e9).round() as u64);
    let truth = round.truth()[10];
    assert_close(&tf["translation"]["x"], truth.x);
    assert_close(&tf["translation"]["y"], truth.y);
    assert_eq!(
        (
            tf["parent_frame_id"].as_str(),
            tf["child_frame_id"].as_str()
        ),
        (Some("world"), Some("base"))
    );
    // Odometry: dead reckoning from the start pose told to the estimators.
    use swarmslam_estimators::Estimator;
    let mut dr = swarmslam_estimators::DeadReckoning::new(round.recorded_context());
    for f in &frames[..=10] {
        dr.step(f);
    }
    let odometry = &topics["/odometry/tf"][10].2;
    assert_close(&odometry["translation"]["x"], dr.pose().pose.x);
    assert_eq!(odometry["child_frame_id"], ODOMETRY_FRAME);
    // The first scan: its ranges, with no return written as 0.
    let (schema, ns, scan) = &topics["/lidar/scan"][0];
    let first = round.scans()[0];
    assert_eq!(schema, "foxglove.LaserScan");
    assert_eq!(*ns, (frames[first].t * 1e9).round() as u64);
    let ranges: Vec<f64> = frames[first].lidar.as_ref().unwrap().ranges.clone();
    let written = scan["ranges"].as_array().unwrap();
    assert_eq!(written.len(), 36);
    for (w, r) in written.iter().zip(&ranges) {
        assert_close(w, if r.is_finite() { *r } else { 0.0 });
    }
    assert_eq!(scan["frame_id"], "base");
    // Three true landmarks, labelled by id.
    let truth_update = &topics["/landmarks/truth"][0].2;
    let entity = &truth_update["entities"][0];
    assert_eq!(entity["spheres"].as_array().unwrap().len(), 3);
    assert_eq!(entity["spheres"][1]["pose"]["position"]["x"], 8.0);
    assert_eq!(entity["texts"][2]["text"], "2");
    // An observation set: one sphere per observation, in the robot frame.
    let k = observation_steps[0];
    let obs = frames[k].landmarks.as_ref().unwrap();
    let update = &topics["/landmarks/observations"][0].2["entities"][0];
    assert_eq!(update["spheres"].as_array().unwrap().len(), obs.z.len());
    if let Some(z) = obs.z.first() {
        assert_close(
            &update["spheres"][0]["pose"]["position"]["x"],
            z.range * z.bearing.cos(),
        );
    }
}
