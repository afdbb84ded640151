//! Synthetic Bailey-style runs for the SLAM tests and benches (docs/models.md#bicycle-model, docs/models.md#landmark-detector, docs/protocols.md#p0),
//! generated here with the filter-form models and our own seeded noise (no simulator dependency).

#![allow(dead_code)]

use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{
    Control, LandmarkObservations, MotionModel, Point2, Pose2, RangeBearing, Real, SensorFrame,
    range_bearing, stream_rng, wrap_angle,
};
use swarmslam_estimators::{ControlNoise, EstimatorContext, LandmarkSensorSpec};

/// Bailey's example parameters (docs/protocols.md#p0).
#[derive(Clone, Copy, Debug)]
pub struct BaileyParams {
    pub speed: Real,
    pub wheelbase: Real,
    pub dt: Real,
    pub obs_every: usize,
    pub sigma_v: Real,
    pub sigma_g: Real,
    pub sigma_r: Real,
    pub sigma_b: Real,
    pub max_range: Real,
    pub max_g: Real,
    pub rate_g: Real,
    pub at_waypoint: Real,
    pub loops: usize,
    /// Stop after this many control steps (None: at the end of the route).
    pub max_steps: Option<usize>,
    /// Fraction of observations replaced by uniform outliers (range in [0, max_range), any bearing).
    pub outlier_fraction: Real,
    /// The true sensor mount `(l_x, l_y, l_θ)` in the vehicle frame (docs/models.md#frames-poses-and-angles); the context reports it.
    pub sensor_offset: Pose2,
}

impl Default for BaileyParams {
    fn default() -> Self {
        Self {
            speed: 3.0,
            wheelbase: 4.0,
            dt: 0.025,
            obs_every: 8,
            sigma_v: 0.3,
            sigma_g: 3f64.to_radians(),
            sigma_r: 0.1,
            sigma_b: 1f64.to_radians(),
            max_range: 30.0,
            max_g: 30f64.to_radians(),
            rate_g: 20f64.to_radians(),
            at_waypoint: 1.0,
            loops: 2,
            max_steps: None,
            outlier_fraction: 0.0,
            sensor_offset: Pose2::default(),
        }
    }
}

impl BaileyParams {
    /// Zero control and sensor noise.
    pub fn noiseless(mut self) -> Self {
        self.sigma_v = 0.0;
        self.sigma_g = 0.0;
        self.sigma_r = 0.0;
        self.sigma_b = 0.0;
        self
    }

    /// The estimator context of this run (filter Q, R = the true noise).
    pub fn context(&self, trial_seed: u64, id: &str) -> EstimatorContext {
        EstimatorContext {
            control_noise: ControlNoise {
                sigma_v: self.sigma_v,
                sigma_w: self.sigma_g,
                ..Default::default()
            },
            landmark_sensor: Some(LandmarkSensorSpec {
                max_range: self.max_range,
                fov: std::f64::consts::TAU,
                sigma_r: self.sigma_r,
                sigma_b: self.sigma_b,
            }),
            sensor_offset: self.sensor_offset,
            id: id.to_string(),
            ..EstimatorContext::new(
                Pose2::default(),
                MotionModel::Bicycle {
                    wheelbase: self.wheelbase,
                },
                self.dt,
                trial_seed,
            )
        }
    }
}

/// The docs/protocols.md#p0 loop: waypoints.
pub fn bailey_waypoints() -> Vec<Point2> {
    [
        (0.0, 0.0),
        (30.0, -5.0),
        (60.0, -10.0),
        (90.0, -5.0),
        (115.0, 10.0),
        (125.0, 35.0),
        (120.0, 60.0),
        (100.0, 80.0),
        (70.0, 90.0),
        (40.0, 88.0),
        (10.0, 80.0),
        (-15.0, 65.0),
        (-30.0, 40.0),
        (-30.0, 15.0),
        (-15.0, 3.0),
        (0.0, 0.0),
    ]
    .iter()
    .map(|&(x, y)| Point2::new(x, y))
    .collect()
}

/// The docs/protocols.md#p0 loop: 35 landmarks, 6–20 m from the path.
pub fn bailey_landmarks() -> Vec<Point2> {
    [
        (0.1, 12.1),
        (11.0, -16.2),
        (27.3, 7.6),
        (31.1, -17.4),
        (46.8, -0.6),
        (63.9, -28.1),
        (69.2, 5.7),
        (81.5, -14.3),
        (87.1, 9.8),
        (110.5, -15.2),
        (107.4, 22.0),
        (135.4, 11.8),
        (112.7, 34.3),
        (144.0, 41.7),
        (112.8, 50.6),
        (131.8, 73.1),
        (103.9, 63.6),
        (108.3, 84.7),
        (84.5, 73.8),
        (80.0, 99.1),
        (65.2, 81.6),
        (56.4, 98.6),
        (44.9, 82.1),
        (31.3, 97.4),
        (25.7, 68.0),
        (8.9, 90.5),
        (7.6, 56.5),
        (-16.9, 81.8),
        (-6.1, 50.3),
        (-35.0, 53.9),
        (-12.5, 39.8),
        (-38.5, 25.5),
        (-14.2, 18.4),
        (-30.5, -7.3),
        (-8.2, 21.4),
    ]
    .iter()
    .map(|&(x, y)| Point2::new(x, y))
    .collect()
}

/// One synthetic trial: frames for the estimator, the true pose after each step, the map.
pub struct Run {
    pub frames: Vec<SensorFrame>,
    pub truth: Vec<Pose2>,
    pub landmarks: Vec<Point2>,
    /// Ids of the landmarks observed at least once, sorted.
    pub seen: Vec<u32>,
}

/// Drives Bailey's vehicle around `waypoints` with `compute_steering`, noiseless true controls,
/// noisy measured controls and range–bearing observations every `obs_every` steps.
pub fn simulate(p: &BaileyParams, waypoints: &[Point2], landmarks: &[Point2], seed: u64) -> Run {
    let mut rng = stream_rng(seed, "world");
    let motion = MotionModel::Bicycle {
        wheelbase: p.wheelbase,
    };
    let mut x = Pose2::default();
    let (mut g, mut iwp, mut loops_left) = (0.0, 0usize, p.loops);
    let mut frames = Vec::new();
    let mut truth = Vec::new();
    let mut seen = vec![false; landmarks.len()];
    let mut step = 0usize;
    loop {
        if p.max_steps.is_some_and(|m| step >= m) {
            break;
        }
        // compute_steering
        let mut wp = waypoints[iwp];
        if (wp - x.position()).norm_squared() < p.at_waypoint * p.at_waypoint {
            iwp += 1;
            if iwp >= waypoints.len() {
                if loops_left > 1 {
                    loops_left -= 1;
                    iwp = 0;
                } else {
                    break;
                }
            }
            wp = waypoints[iwp];
        }
        let mut dg = wrap_angle((wp.y - x.y).atan2(wp.x - x.x) - x.theta - g);
        let max_d = p.rate_g * p.dt;
        dg = dg.clamp(-max_d, max_d);
        g = (g + dg).clamp(-p.max_g, p.max_g);
        let u_true = Control::new(p.speed, g);
        x = motion.predict(&x, &u_true, p.dt);
        let n1: Real = rng.sample(StandardNormal);
        let n2: Real = rng.sample(StandardNormal);
        let u_meas = Control::new(p.speed + p.sigma_v * n1, g + p.sigma_g * n2);
        let landmarks_obs = (step + 1).is_multiple_of(p.obs_every).then(|| {
            let mut obs = LandmarkObservations::default();
            for (id, m) in landmarks.iter().enumerate() {
                let z = if p.sensor_offset == Pose2::default() {
                    range_bearing::observe(&x, m)
                } else {
                    range_bearing::observe_mounted(&x, &p.sensor_offset, m)
                };
                if z.range >= p.max_range {
                    continue;
                }
                seen[id] = true;
                let zn = if p.outlier_fraction > 0.0 && rng.random::<Real>() < p.outlier_fraction {
                    RangeBearing {
                        range: rng.random::<Real>() * p.max_range,
                        bearing: wrap_angle(rng.random::<Real>() * std::f64::consts::TAU),
                    }
                } else {
                    let e1: Real = rng.sample(StandardNormal);
                    let e2: Real = rng.sample(StandardNormal);
                    RangeBearing {
                        range: z.range + p.sigma_r * e1,
                        bearing: wrap_angle(z.bearing + p.sigma_b * e2),
                    }
                };
                obs.z.push(zn);
                obs.ids.buffer_mut().push(id as u32);
            }
            obs
        });
        frames.push(SensorFrame {
            step: step as u64,
            t: (step + 1) as Real * p.dt,
            dt: p.dt,
            control: u_meas,
            landmarks: landmarks_obs,
            ..Default::default()
        });
        truth.push(x);
        step += 1;
    }
    let seen = (0..landmarks.len() as u32)
        .filter(|&i| seen[i as usize])
        .collect();
    Run {
        frames,
        truth,
        landmarks: landmarks.to_vec(),
        seen,
    }
}

/// Empties every id list, so an estimator that read ids in unknown-association mode would
/// fail loudly (D7: only `known` may read them).
pub fn strip_ids(run: &mut Run) {
    for f in &mut run.frames {
        if let Some(o) = &mut f.landmarks {
            o.ids.buffer_mut().clear();
        }
    }
}
