//! EKF-SLAM (`ekf_slam`, docs/estimators.md#ekf-slam; Bailey's `ekfslam_sim`; *Probabilistic Robotics*
//! Table 10.1): the joint Gaussian over the pose and every landmark.
//!
//! State `μ = (x, y, θ, m_1x, m_1y, …, m_Kx, m_Ky)` with covariance `P` ((3 + 2K)²), anchored at
//! the shared initial pose with `P = 0`. Prediction is O(K); each observation update is O(K²)
//! (the Joseph form is evaluated through the two non-zero column blocks of `H`, never as a dense
//! `(I − K H) P (I − K H)ᵀ` product). Association is `known` (by id) or `two_gate` (Bailey's
//! `data_associate`: nearest neighbour in `D²`, associate below `gate_reject`, new landmark above
//! `gate_augment`, discard in between), decided for a whole scan against the pre-update state.
//! Updates are applied sequentially in observation order, then new landmarks are appended.
//!
//! Sensor mount: the observation model is `h(x ⊕ l, m)` with `l = EstimatorContext::sensor_offset`
//! ([`SensorMount`]); `H_x` and the augmentation Jacobian `G_x^g` include the mount's lever arm, and
//! the association search radius is centred on the sensor. A zero offset is the plain model,
//! bit for bit.
//!
//! Storage: `P` lives in a square buffer with a capacity that doubles when a landmark no longer
//! fits, so steady-state steps allocate nothing.

use super::association::KnownIds;
use super::config::{DataAssociation, EkfSlamConfig};
use super::gaussian::Chol2;
use super::noise::FilterNoise;
use super::sensor_mount::SensorMount;
use crate::{Estimator, EstimatorContext, EstimatorError};
use nalgebra::{Matrix2, Matrix2x3, Matrix3, Vector2};
use swarmslam_core::{
    LandmarkEstimate, MotionModel, Point2, Pose2, PoseEstimate, RangeBearing, Real, SensorFrame,
    TrueIds, range_bearing, wrap_angle,
};

/// What one observation does in EKF-SLAM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Assoc {
    Update(usize),
    Augment,
    Ignore,
}

/// The EKF-SLAM estimator. Build it with [`EkfSlam::new`] or through [`crate::EstimatorConfig`]
/// with `kind = "ekf_slam"`.
pub struct EkfSlam {
    motion: MotionModel,
    noise: FilterNoise,
    /// The landmark sensor's mount (`EstimatorContext::sensor_offset`).
    mount: SensorMount,
    da: DataAssociation,
    gate_reject: Real,
    gate_augment: Real,
    search_radius: Real,
    /// The state vector, length `n = 3 + 2K`.
    mu: Vec<Real>,
    /// `P`, row-major with row stride `cap`.
    p: Vec<Real>,
    cap: usize,
    ids: Vec<Option<u32>>,
    known: KnownIds,
    slots: Vec<Option<usize>>,
    assoc: Vec<Assoc>,
    pht: Vec<[Real; 2]>,
    gain: Vec<[Real; 2]>,
}

impl EkfSlam {
    /// Builds the filter for one trial.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] for an invalid `cfg`;
    /// [`EstimatorError::MissingSensor`] if the scenario has no landmark sensor.
    pub fn new(cfg: &EkfSlamConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        cfg.validate()?;
        let noise = FilterNoise::resolve(ctx, &cfg.noise_overrides(), &ctx.id)?;
        let max_range = ctx.landmark_sensor.map_or(0.0, |s| s.max_range);
        let x0 = ctx.initial_pose;
        let cap = 3 + 2 * 16;
        Ok(Self {
            motion: ctx.motion,
            noise,
            mount: SensorMount::from_context(ctx),
            da: cfg.da,
            gate_reject: cfg.gate_reject,
            gate_augment: cfg.gate_augment,
            search_radius: max_range + cfg.range_margin,
            mu: vec![x0.x, x0.y, x0.theta],
            p: vec![0.0; cap * cap],
            cap,
            ids: Vec::new(),
            known: KnownIds::default(),
            slots: Vec::new(),
            assoc: Vec::new(),
            pht: Vec::new(),
            gain: Vec::new(),
        })
    }

    fn n(&self) -> usize {
        self.mu.len()
    }

    fn pose2(&self) -> Pose2 {
        Pose2 {
            x: self.mu[0],
            y: self.mu[1],
            theta: self.mu[2],
        }
    }

    fn pget(&self, i: usize, j: usize) -> Real {
        self.p[i * self.cap + j]
    }

    fn pset(&mut self, i: usize, j: usize, v: Real) {
        let c = self.cap;
        self.p[i * c + j] = v;
    }

    fn landmark(&self, j: usize) -> Point2 {
        Point2::new(self.mu[3 + 2 * j], self.mu[4 + 2 * j])
    }

    /// Prediction: `P_xx ← G_x P_xx G_xᵀ + G_u Q_e G_uᵀ`, `P_xm ← G_x P_xm`.
    fn predict(&mut self, u: &swarmslam_core::Control, dt: Real) {
        let pose = self.pose2();
        let gx = self.motion.jacobian_state(&pose, u, dt);
        let gu = self.motion.jacobian_control(&pose, u, dt);
        let q = self.noise.q(u);
        let n = self.n();
        let mut pxx = Matrix3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                pxx[(i, j)] = self.pget(i, j);
            }
        }
        let pxx = gx * pxx * gx.transpose() + gu * q * gu.transpose();
        for i in 0..3 {
            for j in 0..3 {
                self.pset(i, j, 0.5 * (pxx[(i, j)] + pxx[(j, i)]));
            }
        }
        for c in 3..n {
            let col = [self.pget(0, c), self.pget(1, c), self.pget(2, c)];
            for i in 0..3 {
                let v = gx[(i, 0)] * col[0] + gx[(i, 1)] * col[1] + gx[(i, 2)] * col[2];
                self.pset(i, c, v);
                self.pset(c, i, v);
            }
        }
        let next = self.motion.predict(&pose, u, dt);
        self.mu[0] = next.x;
        self.mu[1] = next.y;
        self.mu[2] = next.theta;
    }

    /// The 2×2 innovation covariance `H P Hᵀ + R_e` of landmark `j`, from the 5×5 block of `P`.
    fn innovation_cov(&self, j: usize, hx: &Matrix2x3<Real>, hm: &Matrix2<Real>) -> Matrix2<Real> {
        let idx = [0, 1, 2, 3 + 2 * j, 4 + 2 * j];
        let h = |r: usize, c: usize| if c < 3 { hx[(r, c)] } else { hm[(r, c - 3)] };
        let mut s = *self.noise.r();
        for r in 0..2 {
            for c in 0..2 {
                let mut acc = 0.0;
                for (a, &ia) in idx.iter().enumerate() {
                    for (b, &ib) in idx.iter().enumerate() {
                        acc += h(r, a) * self.pget(ia, ib) * h(c, b);
                    }
                }
                s[(r, c)] += acc;
            }
        }
        0.5 * (s + s.transpose())
    }

    /// Bailey's two-gate nearest-neighbour association of one scan.
    fn associate_gated(&mut self, zs: &[RangeBearing]) {
        let pose = self.pose2();
        let sensor = self.mount.sensor_pose(&pose);
        let k_lm = (self.n() - 3) / 2;
        self.assoc.clear();
        for z in zs {
            let mut best = (Real::INFINITY, usize::MAX);
            for j in 0..k_lm {
                let m = self.landmark(j);
                if (m - sensor.position()).norm() > self.search_radius {
                    continue;
                }
                let (hx, hm) = self.mount.jacobians(&pose, &m);
                let nu = range_bearing::innovation(z, &self.mount.observe(&pose, &m));
                let Some(c) = Chol2::new(&self.innovation_cov(j, &hx, &hm)) else {
                    continue;
                };
                let d2 = c.mahalanobis2(&nu);
                if d2 < best.0 {
                    best = (d2, j);
                }
            }
            self.assoc.push(if best.0 < self.gate_reject {
                Assoc::Update(best.1)
            } else if best.0 > self.gate_augment {
                Assoc::Augment
            } else {
                Assoc::Ignore
            });
        }
    }

    /// Sequential EKF update with landmark `j` (docs/estimators.md#ekf-slam), Joseph form in O(n²).
    fn update_one(&mut self, j: usize, z: &RangeBearing) {
        let pose = self.pose2();
        let m = self.landmark(j);
        let (hx, hm) = self.mount.jacobians(&pose, &m);
        let nu = range_bearing::innovation(z, &self.mount.observe(&pose, &m));
        let s = self.innovation_cov(j, &hx, &hm);
        let Some(chol) = Chol2::new(&s) else { return };
        let sinv = chol.inverse();
        let n = self.n();
        let (lx, ly) = (3 + 2 * j, 4 + 2 * j);
        self.pht.clear();
        for i in 0..n {
            let row = [
                self.pget(i, 0),
                self.pget(i, 1),
                self.pget(i, 2),
                self.pget(i, lx),
                self.pget(i, ly),
            ];
            let mut v = [0.0; 2];
            for (r, vr) in v.iter_mut().enumerate() {
                *vr = hx[(r, 0)] * row[0]
                    + hx[(r, 1)] * row[1]
                    + hx[(r, 2)] * row[2]
                    + hm[(r, 0)] * row[3]
                    + hm[(r, 1)] * row[4];
            }
            self.pht.push(v);
        }
        self.gain.clear();
        for a in &self.pht {
            let av = Vector2::new(a[0], a[1]);
            let k = sinv * av; // S⁻¹ symmetric: row i of K = (S⁻¹ (P Hᵀ)_iᵀ)ᵀ
            self.gain.push([k[0], k[1]]);
        }
        for i in 0..n {
            let k = self.gain[i];
            self.mu[i] += k[0] * nu[0] + k[1] * nu[1];
        }
        self.mu[2] = wrap_angle(self.mu[2]);
        let c = self.cap;
        for i in 0..n {
            let (ki, ai) = (self.gain[i], self.pht[i]);
            let ks = [
                ki[0] * s[(0, 0)] + ki[1] * s[(1, 0)],
                ki[0] * s[(0, 1)] + ki[1] * s[(1, 1)],
            ];
            for jj in i..n {
                let (kj, aj) = (self.gain[jj], self.pht[jj]);
                let v = self.p[i * c + jj]
                    - (ki[0] * aj[0] + ki[1] * aj[1])
                    - (ai[0] * kj[0] + ai[1] * kj[1])
                    + (ks[0] * kj[0] + ks[1] * kj[1]);
                self.p[i * c + jj] = v;
                self.p[jj * c + i] = v;
            }
        }
    }

    /// Appends a landmark from `z` (docs/estimators.md#ekf-slam "Augment").
    fn augment(&mut self, z: &RangeBearing, id: Option<u32>) {
        let pose = self.pose2();
        let (m, gz) = self.mount.inverse(&pose, z);
        let gxg = self.mount.inverse_jacobian_pose(&pose, z);
        let n = self.n();
        if n + 2 > self.cap {
            self.grow((2 * self.cap).max(n + 2));
        }
        // Cross terms P_m· = G_x^g P_x· (rows n, n+1; every existing column).
        for col in 0..n {
            let px = [self.pget(0, col), self.pget(1, col), self.pget(2, col)];
            for r in 0..2 {
                let v = gxg[(r, 0)] * px[0] + gxg[(r, 1)] * px[1] + gxg[(r, 2)] * px[2];
                self.pset(n + r, col, v);
                self.pset(col, n + r, v);
            }
        }
        let mut pxx = Matrix3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                pxx[(i, j)] = self.pget(i, j);
            }
        }
        let pmm = gxg * pxx * gxg.transpose() + gz * self.noise.r() * gz.transpose();
        for r in 0..2 {
            for cc in 0..2 {
                self.pset(n + r, n + cc, 0.5 * (pmm[(r, cc)] + pmm[(cc, r)]));
            }
        }
        self.mu.push(m.x);
        self.mu.push(m.y);
        self.ids.push(id);
    }

    fn grow(&mut self, cap: usize) {
        let mut p = vec![0.0; cap * cap];
        let n = self.n();
        for i in 0..n {
            p[i * cap..i * cap + n].copy_from_slice(&self.p[i * self.cap..i * self.cap + n]);
        }
        self.p = p;
        self.cap = cap;
    }

    fn observe(&mut self, zs: &[RangeBearing], ids: &TrueIds) {
        let k_lm = (self.n() - 3) / 2;
        match self.da {
            DataAssociation::Known => {
                self.known
                    .assign(ids.for_known_association(), &mut self.slots);
                self.assoc.clear();
                for s in &self.slots {
                    self.assoc.push(match *s {
                        None => Assoc::Ignore,
                        Some(slot) if slot < k_lm => Assoc::Update(slot),
                        Some(_) => Assoc::Augment,
                    });
                }
            }
            _ => self.associate_gated(zs),
        }
        for (k, z) in zs.iter().enumerate() {
            if let Assoc::Update(j) = self.assoc[k] {
                self.update_one(j, z);
            }
        }
        for (k, z) in zs.iter().enumerate() {
            if self.assoc[k] == Assoc::Augment {
                let id =
                    (self.da == DataAssociation::Known).then(|| ids.for_known_association()[k]);
                self.augment(z, id);
            }
        }
    }
}

impl Estimator for EkfSlam {
    fn step(&mut self, frame: &SensorFrame) {
        self.predict(&frame.control, frame.dt);
        if let Some(obs) = &frame.landmarks
            && !obs.z.is_empty()
        {
            self.observe(&obs.z, &obs.ids);
        }
    }

    fn pose(&self) -> PoseEstimate {
        let mut cov = Matrix3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                cov[(i, j)] = self.pget(i, j);
            }
        }
        PoseEstimate {
            pose: Pose2::new(self.mu[0], self.mu[1], self.mu[2]),
            cov,
        }
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        let mut out = Vec::with_capacity(self.ids.len());
        self.landmarks_into(&mut out);
        out
    }

    fn landmarks_into(&self, out: &mut Vec<LandmarkEstimate>) {
        out.clear();
        out.extend((0..self.ids.len()).map(|j| {
            let (a, b) = (3 + 2 * j, 4 + 2 * j);
            LandmarkEstimate {
                id: self.ids[j],
                mean: self.landmark(j),
                cov: Matrix2::new(
                    self.pget(a, a),
                    self.pget(a, b),
                    self.pget(b, a),
                    self.pget(b, b),
                ),
            }
        }));
    }
}
