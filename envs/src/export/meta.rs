//! `log.json`: what a reader needs besides the arrays (docs/log_format.md).

use super::{ARRAYS, LOG_FORMAT, LOG_VERSION, SCENARIO_FILE};
use crate::rounds::Round;
use crate::scenario::Scenario;
use serde_json::{Value, json};
use swarmslam_core::{MotionModel, OccupancyMap, Pose2};

/// One trial's entry in `log.json`.
pub(crate) struct TrialMeta {
    /// Trial index `m`.
    pub trial: u32,
    /// Its seed `trial_seed(seed, m)`.
    pub seed: u64,
    /// Its file name.
    pub file: String,
    /// Its MCAP file name.
    pub mcap: String,
    /// Control steps recorded.
    pub steps: usize,
    /// True if the route was complete (else the time limit ended it).
    pub route_complete: bool,
    /// True if the file holds a reference-scan database.
    pub has_reference: bool,
    /// The trial's g2o file, if the scenario has a landmark detector.
    pub g2o: Option<String>,
}

fn pose(p: Pose2) -> Value {
    json!([p.x, p.y, p.theta])
}

/// The whole `log.json` of an export of `scenario` (overrides applied) with `trials`, described by
/// trial 0's `first` round and its occupancy map, if the files hold one.
pub(crate) fn log_json(
    scenario: &Scenario,
    trials: &[TrialMeta],
    first: Option<&Round>,
    occupancy: Option<&OccupancyMap>,
) -> Value {
    let ctx = first.map(Round::recorded_context);
    let motion = ctx.map(|c| match c.motion {
        MotionModel::Bicycle { wheelbase } => json!({"kind": "bicycle", "wheelbase": wheelbase}),
        MotionModel::Unicycle => json!({"kind": "unicycle"}),
    });
    let robot = ctx.map(|c| {
        json!({
            "motion_model": motion,
            "dt_controls": c.dt_controls,
            "initial_pose": pose(c.initial_pose),
            "sensor_offset": pose(c.sensor_offset),
        })
    });
    let odometry_noise = ctx.map(|c| {
        let n = &c.control_noise;
        json!({"sigma_v": n.sigma_v, "k_v": n.k_v, "sigma_w": n.sigma_w, "k_w": n.k_w, "k_wv": n.k_wv})
    });
    let landmark_sensor = ctx.and_then(|c| c.landmark_sensor.as_ref()).map(|s| {
        json!({"max_range": s.max_range, "fov": s.fov, "sigma_r": s.sigma_r, "sigma_b": s.sigma_b})
    });
    let lidar = ctx.and_then(|c| c.lidar_layout.as_deref()).map(|l| {
        json!({
            "angle_min": l.angle_min,
            "angle_increment": l.angle_increment,
            "beams": l.beams,
            "range_min": l.range_min,
            "range_max": l.range_max,
        })
    });
    let occupancy = occupancy.map(|map| {
        let (w, h) = map.dims();
        json!({"resolution": map.resolution(), "origin": map.origin(), "width": w, "height": h})
    });
    let landmarks: Vec<Value> = first
        .map(|r| {
            r.layout()
                .landmarks
                .iter()
                .map(
                    |l| json!({"id": l.id, "x": l.position.x, "y": l.position.y, "label": l.label}),
                )
                .collect()
        })
        .unwrap_or_default();
    let trials: Vec<Value> = trials
        .iter()
        .map(|t| {
            json!({
                "trial": t.trial,
                "seed": t.seed,
                "file": t.file,
                "mcap": t.mcap,
                "steps": t.steps,
                "route_complete": t.route_complete,
                "reference_db": t.has_reference,
                "g2o": t.g2o,
            })
        })
        .collect();
    let arrays: Vec<Value> = ARRAYS
        .iter()
        .map(|a| {
            json!({
                "name": a.name,
                "dtype": a.dtype,
                "shape": a.shape,
                "unit": a.unit,
                "meaning": a.meaning,
            })
        })
        .collect();
    json!({
        "format": LOG_FORMAT,
        "version": LOG_VERSION,
        "producer": concat!("swarmslam ", env!("CARGO_PKG_VERSION")),
        "scenario_name": scenario.name(),
        "seed": scenario.seed(),
        "estimators": scenario.estimators().iter().map(|e| e.id()).collect::<Vec<_>>(),
        "robot": robot,
        "odometry_noise": odometry_noise,
        "landmark_sensor": landmark_sensor,
        "lidar": lidar,
        "occupancy": occupancy,
        "landmarks": landmarks,
        "trials": trials,
        "arrays": arrays,
        "scenario": serde_json::to_value(scenario.file()).unwrap_or(Value::Null),
        "scenario_file": SCENARIO_FILE,
    })
}
