//! The dynamic PSO location tracker (`dpso_tracker`, docs/estimators.md#dpso_tracker, D23): one PSO
//! iteration per scan with random-perturbation velocities, quantum individuals, self-adaptive
//! `v0` and a recovery / restore state machine.
//!
//! Sensor mount: not modelled; a non-zero `sensors.offset` is refused at build time
//! ([`crate::EstimatorError::UnsupportedSensorOffset`]) rather than run biased.

use super::mcl::require_db;
use super::{DpsoConfig, ReferenceDb, SimilarityCache};
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use nalgebra::Matrix3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use std::sync::Arc;
use swarmslam_core::{Pose2, PoseEstimate, SensorFrame, SimRng, stream_rng, wrap_angle};

/// The mode of the recovery state machine (docs/estimators.md#dpso_tracker step 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackerMode {
    /// Nominal parameters, self-adaptive v0.
    Normal,
    /// Parameters move towards the recovery limits (wider, more quantum, less attraction).
    Recovery,
    /// Parameters move back towards their nominal values.
    Restoring,
}

/// The `dpso_tracker` estimator: searches position only; the heading comes from the best
/// individual's reference and the similarity's rotation, `θ̂ = wrap(θ_k + ψ*)`.
///
/// **Decisions** beyond docs/estimators.md#dpso_tracker: before the first scan the estimate is the centre of X with heading
/// 0; between scans the last estimate is held (the tracker uses no odometry); the reported
/// covariance is the sample covariance of the non-quantum individuals' positions (θ variance 0,
/// as the heading is not a swarm dimension). Scans whose length differs from the database's are
/// ignored.
#[derive(Clone, Debug)]
pub struct DpsoTracker {
    config: DpsoConfig,
    db: Arc<ReferenceDb>,
    x: Vec<[f64; 2]>,
    v: Vec<[f64; 2]>,
    delta: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    v0: f64,
    v0_adapt: f64,
    q_r: f64,
    phi2: f64,
    n_q: usize,
    n_h: usize,
    v_sw: f64,
    centre: [f64; 2],
    mode: TrackerMode,
    bad_count: u32,
    good_count: u32,
    m_bad: f64,
    cache: SimilarityCache,
    rng: SimRng,
    estimate: PoseEstimate,
    best_m: f64,
    diagnostics: Diagnostics,
}

impl DpsoTracker {
    /// Builds the tracker with global initialisation: `x_i ~ U(X)`,
    /// `v_{i,d} ~ U(−v0 δ_d, v0 δ_d)`.
    ///
    /// # Errors
    /// Invalid parameters, [`EstimatorError::MissingSensor`] without a lidar or a database, or
    /// [`EstimatorError::UnsupportedSensorOffset`] for a non-zero `sensors.offset` (the
    /// reference-scan matching has no mount model: a mounted lidar would bias it).
    pub fn new(config: &DpsoConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        config.validate()?;
        ctx.require_zero_sensor_offset("dpso_tracker")?;
        let db = require_db(ctx)?;
        let mut rng = stream_rng(ctx.trial_seed, &ctx.id);
        let (lo, hi, delta) = (db.search_lo(), db.search_hi(), db.axis_ranges());
        let mean_delta = 0.5 * (delta[0] + delta[1]);
        let v0 = config
            .v0_init
            .unwrap_or(2.0 * config.v_nom * config.dt_scan / mean_delta);
        let n = config.n_individuals;
        let x: Vec<[f64; 2]> = (0..n)
            .map(|_| {
                [
                    rng.random_range(lo[0]..hi[0]),
                    rng.random_range(lo[1]..hi[1]),
                ]
            })
            .collect();
        let v: Vec<[f64; 2]> = (0..n)
            .map(|_| {
                [
                    rng.random_range(-1.0..=1.0) * v0 * delta[0],
                    rng.random_range(-1.0..=1.0) * v0 * delta[1],
                ]
            })
            .collect();
        let m_bad = config.m_bad.unwrap_or(db.m_bad());
        let mut t = Self {
            n_q: (config.quantum_frac * n as f64).round() as usize,
            n_h: (config.fast_frac * n as f64).round() as usize,
            q_r: config.quantum_frac,
            phi2: config.phi2,
            cache: SimilarityCache::new(db.len()),
            config: config.clone(),
            db,
            x,
            v,
            delta,
            lo,
            hi,
            v0,
            v0_adapt: v0,
            v_sw: 0.5 * v0,
            centre: [0.0; 2],
            mode: TrackerMode::Normal,
            bad_count: 0,
            good_count: 0,
            m_bad,
            rng,
            estimate: PoseEstimate {
                pose: Pose2 {
                    x: 0.5 * (lo[0] + hi[0]),
                    y: 0.5 * (lo[1] + hi[1]),
                    theta: 0.0,
                },
                cov: Matrix3::zeros(),
            },
            best_m: 0.0,
            diagnostics: Diagnostics::default(),
        };
        t.centre = t.non_quantum_centre();
        t.estimate.cov = t.spread();
        Ok(t)
    }

    /// The recovery state machine's mode.
    pub fn mode(&self) -> TrackerMode {
        self.mode
    }

    /// Current `v0` (fraction of the axis range per iteration).
    pub fn v0(&self) -> f64 {
        self.v0
    }

    /// The bad-match threshold in use.
    pub fn m_bad(&self) -> f64 {
        self.m_bad
    }

    /// The best individual's similarity `m_g` at the last scan.
    pub fn best_similarity(&self) -> f64 {
        self.best_m
    }

    /// The robot-speed estimate `v̄_sw · mean(δ) / dt_scan`, m/s.
    pub fn speed_estimate(&self) -> f64 {
        self.v_sw * 0.5 * (self.delta[0] + self.delta[1]) / self.config.dt_scan
    }

    /// The individuals' positions, metres.
    pub fn positions(&self) -> &[[f64; 2]] {
        &self.x
    }

    fn n(&self) -> usize {
        self.x.len()
    }

    fn is_quantum(&self, i: usize) -> bool {
        i < self.n_q
    }

    fn non_quantum_centre(&self) -> [f64; 2] {
        let mut c = [0.0; 2];
        let mut k = 0.0;
        for i in self.n_q.min(self.n())..self.n() {
            c[0] += self.x[i][0];
            c[1] += self.x[i][1];
            k += 1.0;
        }
        if k > 0.0 {
            [c[0] / k, c[1] / k]
        } else {
            self.centre
        }
    }

    fn spread(&self) -> Matrix3<f64> {
        let c = self.non_quantum_centre();
        let mut cov = Matrix3::zeros();
        let mut k = 0.0;
        for i in self.n_q.min(self.n())..self.n() {
            let (dx, dy) = (self.x[i][0] - c[0], self.x[i][1] - c[1]);
            cov[(0, 0)] += dx * dx;
            cov[(0, 1)] += dx * dy;
            cov[(1, 1)] += dy * dy;
            k += 1.0;
        }
        if k > 0.0 {
            cov /= k;
        }
        cov[(1, 0)] = cov[(0, 1)];
        cov
    }

    fn set_quantum_count(&mut self) {
        let n = self.n();
        let new = ((self.q_r * n as f64).round() as usize).min(n.saturating_sub(self.n_h));
        let (a, b) = (new.min(self.n_q), new.max(self.n_q));
        for v in &mut self.v[a..b] {
            *v = [0.0; 2];
        }
        self.n_q = new;
    }

    // The axis loops index several per-axis arrays (x, v, δ, bounds, p^n) at once.
    #[allow(clippy::needless_range_loop)]
    fn iterate(&mut self, scan: &[f64]) {
        self.cache.begin_step();
        // 1–2: evaluate and take the iteration best (ties → lowest index).
        let inv2s2 = 0.5 / (self.config.sigma_pen * self.config.sigma_pen);
        let mut best = (0usize, f64::NEG_INFINITY, 0usize, 0.0, 0i32);
        for (i, xi) in self.x.iter().enumerate() {
            let (k, d) = self.db.nearest(xi[0], xi[1]);
            let sim = self.cache.get(&self.db, k, scan);
            let f = sim.m * (-d * d * inv2s2).exp();
            if f > best.1 {
                best = (i, f, k, sim.m, sim.shift);
            }
        }
        let (g, _, kg, mg, shift) = best;
        let pn = self.x[g];
        let theta = wrap_angle(self.db.pose(kg).theta + self.db.matcher().shift_angle(shift));
        self.best_m = mg;
        // 3: recovery state machine.
        if self.config.recovery {
            self.recovery_step(mg);
        }
        // 4: move.
        let (omega, phi0, phi2) = (self.config.omega, self.config.phi0, self.phi2);
        let n = self.n();
        let fast_from = n - self.n_h.min(n);
        let sigma_q = self.config.quantum_sigma;
        for i in 0..n {
            if self.is_quantum(i) {
                for d in 0..2 {
                    let e: f64 = StandardNormal.sample(&mut self.rng);
                    self.x[i][d] =
                        (pn[d] + self.delta[d] * sigma_q * e).clamp(self.lo[d], self.hi[d]);
                }
                self.v[i] = [0.0; 2];
                continue;
            }
            let c = if i >= fast_from {
                self.config.fast_factor
            } else {
                1.0
            };
            for d in 0..2 {
                let r0: f64 = self.rng.random_range(-1.0..=1.0);
                let r2: f64 = self.rng.random::<f64>();
                let lim = c * self.delta[d] * self.v0;
                let mut vd = omega * self.v[i][d]
                    + phi0 * r0 * self.delta[d] * self.v0
                    + phi2 * r2 * (pn[d] - self.x[i][d]);
                vd = vd.clamp(-lim, lim);
                let xd = self.x[i][d] + vd;
                if xd < self.lo[d] || xd > self.hi[d] {
                    self.x[i][d] = xd.clamp(self.lo[d], self.hi[d]);
                    vd = 0.0;
                } else {
                    self.x[i][d] = xd;
                }
                self.v[i][d] = vd;
            }
        }
        // 5: self-adaptive speed.
        let c = self.non_quantum_centre();
        let dx = (c[0] - self.centre[0]) / self.delta[0];
        let dy = (c[1] - self.centre[1]) / self.delta[1];
        self.centre = c;
        let lambda = self.config.vsw_ema;
        self.v_sw = (1.0 - lambda) * self.v_sw + lambda * dx.hypot(dy);
        if self.config.adaptive_v0 {
            self.v0_adapt = (2.0 * self.v_sw).clamp(self.config.v0_min, self.config.v0_max);
        }
        if self.mode == TrackerMode::Normal {
            self.v0 = self.v0_adapt;
        }
        self.estimate = PoseEstimate {
            pose: Pose2 {
                x: pn[0],
                y: pn[1],
                theta,
            },
            cov: self.spread(),
        };
        self.diagnostics.evaluations = self.cache.evaluations();
    }

    fn recovery_step(&mut self, mg: f64) {
        let m_good = self.config.m_good_factor * self.m_bad;
        self.bad_count = if mg < self.m_bad {
            self.bad_count + 1
        } else {
            0
        };
        self.good_count = if mg >= m_good { self.good_count + 1 } else { 0 };
        let c = self.config.clone();
        let near = |a: f64, nominal: f64| (a - nominal).abs() <= 0.01 * nominal.abs();
        self.mode = match self.mode {
            TrackerMode::Normal if self.bad_count >= c.n_bad => TrackerMode::Recovery,
            TrackerMode::Recovery if self.good_count >= c.n_good => TrackerMode::Restoring,
            TrackerMode::Restoring if self.bad_count >= c.n_bad => TrackerMode::Recovery,
            TrackerMode::Restoring
                if near(self.v0, self.v0_adapt)
                    && near(self.q_r, c.quantum_frac)
                    && near(self.phi2, c.phi2) =>
            {
                TrackerMode::Normal
            }
            m => m,
        };
        let k = c.kappa;
        let (v0_t, q_t, p_t) = match self.mode {
            TrackerMode::Normal => return,
            TrackerMode::Recovery => (c.v0_lim, c.q_r_lim, c.phi2_lim),
            TrackerMode::Restoring => (self.v0_adapt, c.quantum_frac, c.phi2),
        };
        self.v0 += k * (v0_t - self.v0);
        self.q_r += k * (q_t - self.q_r);
        self.phi2 += k * (p_t - self.phi2);
        self.set_quantum_count();
        if self.mode == TrackerMode::Restoring
            && near(self.v0, self.v0_adapt)
            && near(self.q_r, c.quantum_frac)
            && near(self.phi2, c.phi2)
        {
            // Snap exactly back to nominal on the transition to normal at the next step.
            self.q_r = c.quantum_frac;
            self.phi2 = c.phi2;
            self.set_quantum_count();
        }
    }
}

impl Estimator for DpsoTracker {
    fn step(&mut self, frame: &SensorFrame) {
        self.diagnostics.evaluations = 0;
        if let Some(scan) = &frame.lidar
            && scan.ranges.len() == self.db.layout().beams
        {
            self.iterate(&scan.ranges);
        }
    }

    fn pose(&self) -> PoseEstimate {
        self.estimate
    }

    fn diagnostics(&self) -> Diagnostics {
        self.diagnostics
    }

    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        let w = 1.0 / self.n() as f64;
        let th = self.estimate.pose.theta;
        out.extend(self.x.iter().map(|p| {
            (
                Pose2 {
                    x: p[0],
                    y: p[1],
                    theta: th,
                },
                w,
            )
        }));
    }
}
