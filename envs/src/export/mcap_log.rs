//! [`write_mcap`]: one recorded trial as `trial-NNN.mcap`, the measurement log for Foxglove
//! (docs/log_format.md#mcap). It holds the frames the `.npz` holds, as messages:
//!
//! | topic | schema | when |
//! |---|---|---|
//! | `/truth/tf` | `foxglove.FrameTransform` `world` → `base` | every control step: the true pose |
//! | `/odometry/tf` | `foxglove.FrameTransform` `world` → `base_odom` | every control step: dead reckoning |
//! | `/lidar/scan` | `foxglove.LaserScan` in `base`, posed at the mount | every scan |
//! | `/landmarks/truth` | `foxglove.SceneUpdate` in `world` | once, at t = 0 |
//! | `/landmarks/observations` | `foxglove.SceneUpdate` in `base` | every landmark observation step |
//! | `/methane` | `swarmslam.MethaneSample` | every methane sample |
//!
//! Topics whose sensor the scenario lacks are left out.

use crate::foxglove::messages::{
    Marker, MarkerStyle, ScanGeometry, frame_transform, laser_scan, methane_sample, nanos,
    scene_update,
};
use crate::foxglove::{
    BASE_FRAME, McapLog, Schema, TRUTH_TOPIC, WORLD_FRAME, write_true_landmarks,
};
use crate::rounds::Round;
use std::io::{self, Seek, Write};
use swarmslam_core::range_bearing::inverse_mounted;
use swarmslam_core::{Pose2, TrueIds};
use swarmslam_estimators::{DeadReckoning, Estimator};

/// The dead-reckoned body frame (world → base_odom is the odometry pose).
pub const ODOMETRY_FRAME: &str = "base_odom";
/// How the observed landmark positions are drawn.
const OBSERVED: MarkerStyle = MarkerStyle {
    diameter: 0.2,
    rgb: [230, 120, 20],
};

/// Writes the frames and truth of `round` as an MCAP file into `out`.
///
/// # Errors
/// An I/O error of `out`.
pub(crate) fn write_mcap<W: Write + Seek>(out: W, round: &Round) -> io::Result<W> {
    let ctx = round.recorded_context();
    let frames = round.frames();
    let mut log = McapLog::new(out)?;
    let truth_tf = log.topic(TRUTH_TOPIC, Schema::FrameTransform)?;
    let odometry_tf = log.topic("/odometry/tf", Schema::FrameTransform)?;
    let scans = match ctx.lidar_layout.as_deref() {
        Some(l) => Some((
            log.topic("/lidar/scan", Schema::LaserScan)?,
            ScanGeometry {
                angle_min: l.angle_min,
                angle_increment: l.angle_increment,
            },
        )),
        None => None,
    };
    let landmarks = &round.layout().landmarks;
    if !landmarks.is_empty() {
        write_true_landmarks(&mut log, landmarks.iter().map(|l| (l.id, l.position)))?;
    }
    let observations = if ctx.landmark_sensor.is_some() {
        Some(log.topic("/landmarks/observations", Schema::SceneUpdate)?)
    } else {
        None
    };
    let methane = if frames.iter().any(|f| f.methane.is_some()) {
        Some(log.topic("/methane", Schema::MethaneSample)?)
    } else {
        None
    };

    let mut odometry = DeadReckoning::new(ctx);
    for (f, truth) in frames.iter().zip(round.truth()) {
        let ns = nanos(f.t);
        log.write(
            truth_tf,
            ns,
            &frame_transform(ns, WORLD_FRAME, BASE_FRAME, truth),
        )?;
        odometry.step(f);
        let dead_reckoned = odometry.pose().pose;
        log.write(
            odometry_tf,
            ns,
            &frame_transform(ns, WORLD_FRAME, ODOMETRY_FRAME, &dead_reckoned),
        )?;
        if let (Some((topic, geometry)), Some(scan)) = (scans, &f.lidar) {
            let message = laser_scan(ns, BASE_FRAME, &ctx.sensor_offset, geometry, &scan.ranges);
            log.write(topic, ns, &message)?;
        }
        if let (Some(topic), Some(obs)) = (observations, &f.landmarks) {
            let markers: Vec<Marker> = obs
                .z
                .iter()
                .zip(obs.ids.for_known_association())
                .map(|(z, &id)| Marker {
                    at: inverse_mounted(&Pose2::default(), &ctx.sensor_offset, z).0,
                    id: (id != TrueIds::CLUTTER).then_some(u64::from(id)),
                })
                .collect();
            let update = scene_update(ns, BASE_FRAME, "observations", OBSERVED, &markers);
            log.write(topic, ns, &update)?;
        }
        if let (Some(topic), Some(c)) = (methane, f.methane) {
            log.write(topic, ns, &methane_sample(ns, c))?;
        }
    }
    log.finish()
}
