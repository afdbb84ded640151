//! The exteroceptive sensors a simulation carries, their schedules, RNG streams and reused buffers.

use super::Schedule;
use crate::World;
use crate::config::{SensorsConfig, TruthMode};
use crate::sensor::{LandmarkDetector, Lidar, LidarSpec, MeanderingPlume, MethaneSensor};
use rapier2d::prelude::RigidBodyHandle;
use std::sync::Arc;
use swarmslam_core::{
    LandmarkObservations, LidarScan, Point2, Pose2, ScanLayout, SensorFrame, SimRng, TrueIds,
    stream_rng,
};

/// A lidar with its schedule and buffers.
struct LidarUnit {
    lidar: Lidar,
    schedule: Schedule,
    /// True ranges of the current scan.
    truth: Vec<f64>,
    /// The scan not currently in the frame (kept for its allocation).
    spare: Option<LidarScan>,
    rng: SimRng,
}

/// Landmark detector, lidar and methane sensor (each optional), filled into a [`SensorFrame`] on
/// their due steps. Each has its own RNG stream `(trial_seed, "world/<sensor>")`, so adding or
/// removing one sensor leaves the others' noise unchanged. After the first scan nothing allocates.
pub(crate) struct SensorSuite {
    landmarks: Option<(LandmarkDetector, Schedule, SimRng)>,
    spare_landmarks: Option<LandmarkObservations>,
    lidar: Option<LidarUnit>,
    methane: Option<(MethaneSensor, Schedule, SimRng)>,
}

impl SensorSuite {
    /// Builds a validated `[sensors]` (odometry excluded) for control step `dt`. Landmark
    /// occlusion defaults to on with physics truth and off with kinematic truth (Bailey's rule).
    pub fn new(
        cfg: &SensorsConfig,
        truth: TruthMode,
        world: &World,
        dt: f64,
        trial_seed: u64,
    ) -> Self {
        let landmarks = match &cfg.landmarks {
            Some(c) => {
                let occlusion = c.occlusion.unwrap_or(truth == TruthMode::Physics);
                Some((
                    LandmarkDetector::new(c, occlusion),
                    Schedule::from_period(c.dt, dt),
                    stream_rng(trial_seed, "world/landmarks"),
                ))
            }
            None => None,
        };
        let lidar = match &cfg.lidar {
            Some(c) => {
                let spec = LidarSpec::from_config(c, dt);
                let schedule = Schedule::from_period(spec.dt, dt);
                let lidar = Lidar::new(spec, world);
                let beams = lidar.beams();
                Some(LidarUnit {
                    truth: vec![f64::INFINITY; beams],
                    spare: Some(LidarScan {
                        layout: lidar.layout(),
                        ranges: Vec::with_capacity(beams),
                    }),
                    lidar,
                    schedule,
                    rng: stream_rng(trial_seed, "world/lidar"),
                })
            }
            None => None,
        };
        let methane = cfg.methane.as_ref().map(|c| {
            (
                MethaneSensor::new(c),
                Schedule::from_period(c.dt, dt),
                stream_rng(trial_seed, "world/methane"),
            )
        });
        // Room for every landmark plus a generous number of false detections, so the buffers
        // rarely grow after construction.
        let clutter = cfg
            .landmarks
            .as_ref()
            .map_or(0.0, |c| (4.0 * c.false_rate).ceil() + 8.0) as usize;
        let capacity = world.layout.landmarks.len() + clutter;
        Self {
            landmarks,
            spare_landmarks: Some(LandmarkObservations {
                z: Vec::with_capacity(capacity),
                ids: TrueIds::new(Vec::with_capacity(capacity)),
            }),
            lidar,
            methane,
        }
    }

    /// `(max_range, fov_rad, sigma_r, sigma_b_rad)` of the landmark detector.
    pub fn landmark_spec(&self) -> Option<(f64, f64, f64, f64)> {
        self.landmarks.as_ref().map(|(d, _, _)| d.spec())
    }

    /// The lidar's beam layout.
    pub fn lidar_layout(&self) -> Option<Arc<ScanLayout>> {
        self.lidar.as_ref().map(|l| l.lidar.layout())
    }

    /// Fills the measurements of control step `k` (0-based) into `frame` from sensor pose `pose`:
    /// each sensor due at `k` puts its reading in, the others leave `None`. `exclude` is the
    /// robot's own body (not seen by its lidar, hiding no landmark); `meander` the world's
    /// plume now, if it meanders ([`gas_concentration`]).
    pub fn fill(
        &mut self,
        frame: &mut SensorFrame,
        world: &World,
        meander: Option<&MeanderingPlume>,
        pose: &Pose2,
        exclude: Option<RigidBodyHandle>,
        k: u64,
    ) {
        if let Some(obs) = frame.landmarks.take() {
            self.spare_landmarks = Some(obs);
        }
        if let Some((det, schedule, rng)) = &mut self.landmarks
            && schedule.is_due(k)
        {
            let mut obs = self.spare_landmarks.take().unwrap_or_default();
            det.observe(world, pose, exclude, rng, &mut obs);
            frame.landmarks = Some(obs);
        }

        if let Some(unit) = &mut self.lidar {
            if let Some(scan) = frame.lidar.take() {
                unit.spare = Some(scan);
            }
            if unit.schedule.is_due(k) {
                unit.lidar
                    .cast_sweep(world, pose, exclude, unit.truth.as_mut_slice());
                let mut scan = unit.spare.take().unwrap_or_else(|| LidarScan {
                    layout: unit.lidar.layout(),
                    ranges: Vec::with_capacity(unit.truth.len()),
                });
                unit.lidar
                    .measure(&unit.truth, &mut unit.rng, &mut scan.ranges);
                frame.lidar = Some(scan);
            }
        }

        frame.methane = match &mut self.methane {
            Some((sensor, schedule, rng)) if schedule.is_due(k) => {
                Some(sensor.read(gas_concentration(world, meander, pose.position()), rng))
            }
            _ => None,
        };
    }
}

/// The true gas concentration at `p`, mg/m³: the meandering plume's now if the world's plume
/// meanders, else the steady plume's, else 0.
pub(crate) fn gas_concentration(
    world: &World,
    meander: Option<&MeanderingPlume>,
    p: Point2,
) -> f64 {
    match meander {
        Some(m) => m.concentration(p),
        None => world
            .layout
            .plume
            .as_ref()
            .map_or(0.0, |pl| pl.concentration(p)),
    }
}
