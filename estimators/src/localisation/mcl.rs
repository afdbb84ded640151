//! Monte Carlo localisation (`mcl`, docs/estimators.md#mcl, D22): a particle filter against the
//! reference-scan database, weighted with the same fitness and similarity cache as the PSO.
//!
//! Sensor mount: not modelled; a non-zero `sensors.offset` is refused at build time
//! ([`crate::EstimatorError::UnsupportedSensorOffset`]) rather than run biased.

use super::{ReferenceDb, SimilarityCache};
use crate::particle::{Lineages, LogWeights, Resampler, distinct_poses, weighted_pose_moments};
use crate::{ControlNoise, Diagnostics, Estimator, EstimatorContext, EstimatorError};
use nalgebra::Matrix3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use swarmslam_core::{
    Control, MotionModel, Pose2, PoseEstimate, SensorFrame, SimRng, stream_rng, wrap_angle,
};

/// The weight floor added to the fitness: `w_i = f_M + 1e-6` (docs/estimators.md#mcl).
pub const MCL_WEIGHT_FLOOR: f64 = 1e-6;

/// How `mcl` moves its particles between scans.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MclMotion {
    /// The scenario's motion model driven by every control step's odometry, with fresh noise per
    /// particle and control step from the scenario's odometry noise (default, D22).
    #[default]
    Odometry,
    /// No odometry: at every scan each position gets `N(0, random_walk_sigma²)` per axis, and each
    /// particle's heading is taken from its nearest reference and the similarity's rotation,
    /// `θ_i = wrap(θ_k + ψ*)` (**Decision**: the only heading information without odometry).
    RandomWalk,
}

/// `kind = "mcl"` parameters (docs/estimators.md#mcl).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MclConfig {
    /// Number of particles N. Default: 100 (P3 also uses 300).
    pub n_particles: usize,
    /// Motion model. Default: `odometry`.
    pub motion: MclMotion,
    /// Random-walk σ per scan, metres (`motion = "random_walk"` only). Default: 1.0.
    pub random_walk_sigma: f64,
    /// Distance penalty σ_pen of the fitness, metres. Default: 1.0 (D23).
    pub sigma_pen: f64,
    /// Resampler, run after every scan. Default: systematic.
    pub resampler: Resampler,
    /// Augmented MCL (*Probabilistic Robotics* Table 8.3): after resampling, each particle is
    /// replaced with probability `max(0, 1 − w_fast / w_slow)` by a pose drawn like the global
    /// initialisation (uniform over X, heading uniform). Default: false (docs/estimators.md#mcl).
    pub augmented: bool,
    /// Rate of the long-term average `w_slow` of the mean weight (augmented only). Default: 0.001.
    pub alpha_slow: f64,
    /// Rate of the short-term average `w_fast` of the mean weight (augmented only). Default: 0.1.
    pub alpha_fast: f64,
}

impl Default for MclConfig {
    fn default() -> Self {
        Self {
            n_particles: 100,
            motion: MclMotion::Odometry,
            random_walk_sigma: 1.0,
            sigma_pen: 1.0,
            resampler: Resampler::Systematic,
            augmented: false,
            alpha_slow: 0.001,
            alpha_fast: 0.1,
        }
    }
}

impl MclConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the key.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        let bad = |field: &str, message: String| {
            Err(EstimatorError::InvalidParameter {
                field: field.into(),
                message,
            })
        };
        if !(1..=1_000_000).contains(&self.n_particles) {
            return bad(
                "n_particles",
                format!("must be in 1..=1000000, got {}", self.n_particles),
            );
        }
        if !(self.random_walk_sigma.is_finite() && self.random_walk_sigma >= 0.0) {
            return bad(
                "random_walk_sigma",
                format!("must be finite and ≥ 0, got {}", self.random_walk_sigma),
            );
        }
        if !(self.sigma_pen.is_finite() && self.sigma_pen > 0.0) {
            return bad(
                "sigma_pen",
                format!("must be finite and > 0, got {}", self.sigma_pen),
            );
        }
        if !(self.alpha_slow > 0.0 && self.alpha_slow < self.alpha_fast && self.alpha_fast <= 1.0) {
            return bad(
                "alpha_slow",
                format!(
                    "need 0 < alpha_slow < alpha_fast ≤ 1, got alpha_slow = {}, alpha_fast = {}",
                    self.alpha_slow, self.alpha_fast
                ),
            );
        }
        Ok(())
    }
}

/// The `ReferenceDb` and lidar layout an estimator needs, or `MissingSensor`.
pub(crate) fn require_db(ctx: &EstimatorContext) -> Result<Arc<ReferenceDb>, EstimatorError> {
    let missing = |sensor: &str| EstimatorError::MissingSensor {
        estimator: ctx.id.clone(),
        sensor: sensor.into(),
    };
    let layout = ctx
        .lidar_layout
        .as_ref()
        .ok_or_else(|| missing("sensors.lidar"))?;
    let db = ctx
        .reference_db
        .clone()
        .ok_or_else(|| missing("reference_db"))?;
    if db.layout().beams != layout.beams {
        return Err(EstimatorError::InvalidParameter {
            field: "reference_db".into(),
            message: format!(
                "the database scans have {} beams, the lidar has {}",
                db.layout().beams,
                layout.beams
            ),
        });
    }
    Ok(db)
}

/// Monte Carlo localisation with global initialisation over the search area X (docs/estimators.md#mcl).
///
/// Per control step every particle is propagated with that step's odometry and fresh noise; at a
/// scan each particle is weighted with `f_M(x_i, t) + 1e-6` (cached similarity, so the weight does
/// not depend on `θ_i`), the estimate is the weighted mean before resampling (docs/estimators.md#what-a-particle-filter-reports), and the set is
/// resampled. Scans whose length differs from the database's are ignored (no update).
#[derive(Clone, Debug)]
pub struct Mcl {
    config: MclConfig,
    db: Arc<ReferenceDb>,
    motion: MotionModel,
    noise: ControlNoise,
    particles: Vec<Pose2>,
    scratch: Vec<Pose2>,
    ancestors: Vec<usize>,
    weights: LogWeights,
    cache: SimilarityCache,
    rng: SimRng,
    estimate: PoseEstimate,
    diagnostics: Diagnostics,
    /// Augmented MCL's long- and short-term averages of the mean weight (0 before the first scan).
    w_slow: f64,
    w_fast: f64,
    /// Particles replaced by random poses at the last scan (augmented MCL).
    injected: usize,
    lineages: Lineages,
    pose_bits: Vec<[u64; 3]>,
}

impl Mcl {
    /// Builds the filter: particles uniform over X, headings uniform in [−π, π).
    ///
    /// # Errors
    /// Invalid parameters, [`EstimatorError::MissingSensor`] without a lidar or a database, or
    /// [`EstimatorError::UnsupportedSensorOffset`] for a non-zero `sensors.offset` (the
    /// reference-scan matching has no mount model: a mounted lidar would bias it).
    pub fn new(config: &MclConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        config.validate()?;
        ctx.require_zero_sensor_offset("mcl")?;
        let db = require_db(ctx)?;
        let mut rng = stream_rng(ctx.trial_seed, &ctx.id);
        let n = config.n_particles;
        let particles: Vec<Pose2> = (0..n).map(|_| global_pose(&db, &mut rng)).collect();
        let mut mcl = Self {
            config: config.clone(),
            cache: SimilarityCache::new(db.len()),
            db,
            motion: ctx.motion,
            noise: ctx.control_noise,
            scratch: particles.clone(),
            particles,
            ancestors: Vec::with_capacity(n),
            weights: LogWeights::uniform(n),
            rng,
            estimate: PoseEstimate {
                pose: Pose2::default(),
                cov: Matrix3::zeros(),
            },
            diagnostics: Diagnostics::default(),
            w_slow: 0.0,
            w_fast: 0.0,
            injected: 0,
            lineages: Lineages::new(n),
            pose_bits: Vec::with_capacity(n),
        };
        mcl.estimate_from_weights();
        mcl.record_health();
        Ok(mcl)
    }

    /// The particle poses.
    pub fn particle_poses(&self) -> &[Pose2] {
        &self.particles
    }

    /// The number of particles augmented MCL replaced by random poses at the last scan (always 0
    /// with `augmented = false`).
    pub fn injected(&self) -> usize {
        self.injected
    }

    fn propagate(&mut self, u: &Control, dt: f64) {
        let n = &self.noise;
        let sv = n.sigma_v + n.k_v * u.v.abs();
        let sw = n.sigma_w + n.k_w * u.w.abs() + n.k_wv * u.v.abs();
        for p in &mut self.particles {
            let ev: f64 = StandardNormal.sample(&mut self.rng);
            let ew: f64 = StandardNormal.sample(&mut self.rng);
            let noisy = Control {
                v: u.v + sv * ev,
                w: u.w + sw * ew,
            };
            *p = self.motion.predict(p, &noisy, dt);
        }
    }

    fn update(&mut self, scan: &[f64]) {
        self.cache.begin_step();
        let (lo, hi) = (self.db.search_lo(), self.db.search_hi());
        let inv2s2 = 0.5 / (self.config.sigma_pen * self.config.sigma_pen);
        let random_walk = self.config.motion == MclMotion::RandomWalk;
        let mut w_sum = 0.0;
        for (i, p) in self.particles.iter_mut().enumerate() {
            if random_walk {
                let s = self.config.random_walk_sigma;
                let ex: f64 = StandardNormal.sample(&mut self.rng);
                let ey: f64 = StandardNormal.sample(&mut self.rng);
                p.x = (p.x + s * ex).clamp(lo[0], hi[0]);
                p.y = (p.y + s * ey).clamp(lo[1], hi[1]);
            }
            let (k, d) = self.db.nearest(p.x, p.y);
            let sim = self.cache.get(&self.db, k, scan);
            if random_walk {
                p.theta =
                    wrap_angle(self.db.pose(k).theta + self.db.matcher().shift_angle(sim.shift));
            }
            let f = sim.m * (-d * d * inv2s2).exp();
            self.weights.log_mut()[i] = (f + MCL_WEIGHT_FLOOR).ln();
            w_sum += f + MCL_WEIGHT_FLOOR;
        }
        let neff = self.weights.normalise();
        self.estimate_from_weights();
        self.config.resampler.resample(
            self.weights.normalised(),
            &mut self.rng,
            &mut self.ancestors,
        );
        for (dst, &a) in self.scratch.iter_mut().zip(&self.ancestors) {
            *dst = self.particles[a];
        }
        std::mem::swap(&mut self.particles, &mut self.scratch);
        self.lineages.resampled(&self.ancestors);
        self.diagnostics.resamplings += 1;
        self.weights.reset_uniform();
        self.injected = 0;
        if self.config.augmented {
            self.inject(w_sum / self.particles.len() as f64);
        }
        self.diagnostics.neff = Some(neff);
        self.diagnostics.evaluations = self.cache.evaluations();
        self.record_health();
    }

    /// Distinct poses, surviving lineages and injections of the set after the scan's resampling
    /// (docs/estimators.md#particle-set-health).
    fn record_health(&mut self) {
        self.diagnostics.particle_count = Some(self.particles.len());
        self.diagnostics.distinct_poses =
            Some(distinct_poses(&self.particles, &mut self.pose_bits));
        self.diagnostics.lineages = Some(self.lineages.surviving());
        self.diagnostics.injected = self.config.augmented.then_some(self.injected);
    }

    /// Augmented MCL (*Probabilistic Robotics* Table 8.3): updates `w_slow`, `w_fast` with the mean
    /// weight `w_avg` of this scan and replaces each resampled particle with probability
    /// `max(0, 1 − w_fast / w_slow)` by a globally drawn pose.
    ///
    /// Decision (as ROS AMCL's `pf.c`): both averages start at the first scan's `w_avg` instead of
    /// 0, so the ratio is 1 from the start rather than ≈ `α_fast / α_slow` = 100 for the first
    /// hundreds of scans, which would disable injection for most of a run.
    fn inject(&mut self, w_avg: f64) {
        if self.w_slow == 0.0 {
            self.w_slow = w_avg;
            self.w_fast = w_avg;
        } else {
            self.w_slow += self.config.alpha_slow * (w_avg - self.w_slow);
            self.w_fast += self.config.alpha_fast * (w_avg - self.w_fast);
        }
        if self.w_slow <= 0.0 {
            return;
        }
        let p_inject = (1.0 - self.w_fast / self.w_slow).max(0.0);
        if p_inject <= 0.0 {
            return;
        }
        self.lineages.begin();
        for (i, p) in self.particles.iter_mut().enumerate() {
            if self.rng.random::<f64>() < p_inject {
                *p = global_pose(&self.db, &mut self.rng);
                self.injected += 1;
                self.lineages.push_new();
            } else {
                self.lineages.push_copy(i);
            }
        }
        self.lineages.finish();
    }

    /// Caches the weighted mean and covariance of the particles.
    fn estimate_from_weights(&mut self) {
        let m = weighted_pose_moments(
            self.particles.iter().map(|p| (p, None)),
            self.weights.normalised(),
        );
        self.estimate = PoseEstimate {
            pose: m.mean,
            cov: m.cov,
        };
    }
}

/// A pose of the global initialisation: uniform over the search area X, heading uniform in
/// [−π, π).
fn global_pose(db: &ReferenceDb, rng: &mut SimRng) -> Pose2 {
    let (lo, hi) = (db.search_lo(), db.search_hi());
    Pose2 {
        x: rng.random_range(lo[0]..hi[0]),
        y: rng.random_range(lo[1]..hi[1]),
        theta: wrap_angle(rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)),
    }
}

impl Estimator for Mcl {
    fn step(&mut self, frame: &SensorFrame) {
        self.diagnostics.evaluations = 0;
        self.diagnostics.neff = None;
        if self.config.motion == MclMotion::Odometry {
            self.propagate(&frame.control, frame.dt);
        }
        match &frame.lidar {
            Some(scan) if scan.ranges.len() == self.db.layout().beams => self.update(&scan.ranges),
            _ => {
                if self.config.motion == MclMotion::Odometry {
                    self.estimate_from_weights();
                }
            }
        }
        self.diagnostics.weight_collapse_events = self.weights.collapse_events();
    }

    fn pose(&self) -> PoseEstimate {
        self.estimate
    }

    fn diagnostics(&self) -> Diagnostics {
        self.diagnostics
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        out.extend(
            self.particles
                .iter()
                .copied()
                .zip(self.weights.normalised().iter().copied()),
        );
    }
}
