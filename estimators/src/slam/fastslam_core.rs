//! The particle machinery shared by `fastslam1` and `fastslam2`: particles with shared maps,
//! prediction, data association, weights, reporting (docs/estimators.md#what-a-particle-filter-reports) and resampling (docs/estimators.md#particle-weights-and-resampling).
//!
//! Allocation: every per-scan buffer (associations, candidate pairs, FastSLAM 2.0's stacked
//! innovation) lives in one [`Scratch`] reused for all particles, and resampling writes into a
//! second particle vector that is swapped in, so steady-state steps allocate nothing except the
//! landmark-tree nodes that a write must copy because another particle still shares them
//! (`O(log M)` small nodes per updated landmark; unshared nodes are mutated in place).

use super::association::{
    Association, AssociationScratch, KnownIds, UnknownAssociation, associate_unknown,
};
use super::config::{DataAssociation, FastSlamConfig, InitMode, JointWeight, MapEstimate};
use super::landmark_ekf::{Landmark, update_landmark};
use super::landmark_map::LandmarkMap;
use super::noise::FilterNoise;
use super::sensor_mount::SensorMount;
use super::{fastslam1, fastslam2};
use crate::particle::{LogWeights, Resampler, weighted_pose_moments};
use crate::{Diagnostics, EstimatorContext, EstimatorError, LandmarkSensorSpec};
use nalgebra::{Matrix2, Matrix3, Vector2};
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{
    Control, LandmarkEstimate, MotionModel, Pose2, PoseEstimate, RangeBearing, Real, SensorFrame,
    SimRng, stream_rng, wrap_angle,
};

/// Which FastSLAM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Variant {
    /// FastSLAM 1.0: motion-model proposal.
    V1,
    /// FastSLAM 2.0: improved proposal.
    V2(JointWeight),
}

/// One particle: the latest pose of its sampled path, FastSLAM 2.0's predicted pose covariance
/// `P_v` (zero right after sampling, always zero in FastSLAM 1.0) and its shared map.
#[derive(Clone, Debug)]
pub(crate) struct Particle {
    pub pose: Pose2,
    pub pv: Matrix3<Real>,
    pub map: LandmarkMap<Landmark>,
}

/// What the per-particle update of one scan needs besides the particle.
pub(crate) struct Scan<'a> {
    /// The observations.
    pub zs: &'a [RangeBearing],
    /// Their true ids, in known association only.
    pub ids: Option<&'a [u32]>,
    /// `R_e`.
    pub r: &'a Matrix2<Real>,
    /// The landmark sensor's mount (`EstimatorContext::sensor_offset`).
    pub mount: &'a SensorMount,
    /// Log-weight term per created landmark: `ln p0` for `ml`, 0 otherwise.
    pub create_term: Real,
}

/// Buffers reused for every particle and scan.
#[derive(Clone, Debug, Default)]
pub(crate) struct Scratch {
    pub slots: Vec<Option<usize>>,
    pub assoc: Vec<Association>,
    pub assoc_buf: AssociationScratch,
    /// Slots updated or created in this scan for the current particle.
    pub touched: Vec<usize>,
    pub prune: Vec<usize>,
    pub fs2: fastslam2::Fs2Scratch,
}

/// The shared state of a FastSLAM filter.
pub(crate) struct FastSlamCore {
    variant: Variant,
    motion: MotionModel,
    noise: FilterNoise,
    sensor: LandmarkSensorSpec,
    mount: SensorMount,
    da: DataAssociation,
    unknown: UnknownAssociation,
    prune_counters: bool,
    map_estimate: MapEstimate,
    predict_noise: bool,
    threshold: Option<Real>,
    resampler: Resampler,
    particles: Vec<Particle>,
    spare: Vec<Particle>,
    weights: LogWeights,
    ancestors: Vec<usize>,
    rng: SimRng,
    known: KnownIds,
    scratch: Scratch,
    estimate: PoseEstimate,
    best_map: LandmarkMap<Landmark>,
    snapshot: Vec<(Real, LandmarkMap<Landmark>)>,
    neff: Real,
    hook: Option<Box<dyn UpdateHook>>,
    /// Per-particle association sets of the current scan (hooked filters only).
    assoc_all: Vec<Vec<Association>>,
}

/// A step inserted into the FastSLAM cycle by the swarm-refined variants (docs/estimators.md#swarm-refined-fastslam, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam): it moves
/// the predicted poses after data association and before weighting, and may replace resampling.
pub(crate) trait UpdateHook: Send {
    /// Moves particle poses. `prev_weights` are the normalised weights of the previous step,
    /// `assoc[i]` is particle `i`'s association set, fixed for this scan (docs/estimators.md#swarm-refined-fastslam decision 3).
    fn refine(
        &mut self,
        particles: &mut [Particle],
        prev_weights: &[Real],
        assoc: &[Vec<Association>],
        scan: &Scan<'_>,
        rng: &mut SimRng,
    );

    /// If true, resampling is replaced by [`UpdateHook::replace_resampling`] and the order of
    /// docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam (ISCSO-FastSLAM) is used: weights from the prior maps, report, replacement, then the
    /// EKF updates at the final poses.
    fn replaces_resampling(&self) -> bool {
        false
    }

    /// The replacement of resampling (LWPO), called when `N_eff < N_th` with the normalised
    /// weights, before the map updates; a particle that takes another's map must also take its
    /// association set in `assoc`. The core then resets the weights to uniform.
    fn replace_resampling(
        &mut self,
        _particles: &mut [Particle],
        _assoc: &mut [Vec<Association>],
        _weights: &[Real],
        _neff: Real,
        _rng: &mut SimRng,
    ) {
    }

    /// Objective evaluations of the last observation step.
    fn evaluations(&self) -> u64;

    /// For downcasting to the concrete hook (its reports).
    fn as_any(&self) -> &dyn std::any::Any;
}

impl FastSlamCore {
    /// Builds the filter (`cfg` is validated here).
    pub fn new(
        cfg: &FastSlamConfig,
        ctx: &EstimatorContext,
        variant: Variant,
    ) -> Result<Self, EstimatorError> {
        cfg.validate(matches!(variant, Variant::V2(_)))?;
        let noise = FilterNoise::resolve(ctx, &cfg.noise_overrides(), &ctx.id)?;
        let sensor = ctx
            .landmark_sensor
            .ok_or_else(|| EstimatorError::MissingSensor {
                estimator: ctx.id.clone(),
                sensor: "sensors.landmarks".to_string(),
            })?;
        let mut rng = stream_rng(ctx.trial_seed, &ctx.id);
        let n = cfg.particles;
        let x0 = ctx.initial_pose;
        let particles: Vec<Particle> = (0..n)
            .map(|_| {
                let pose = match cfg.init {
                    InitMode::Exact => x0,
                    InitMode::UniformBox => {
                        let h = cfg.init_half_xy;
                        let ht = cfg.init_half_theta_deg.to_radians();
                        Pose2::new(
                            x0.x + h * (2.0 * rng.random::<Real>() - 1.0),
                            x0.y + h * (2.0 * rng.random::<Real>() - 1.0),
                            x0.theta + ht * (2.0 * rng.random::<Real>() - 1.0),
                        )
                    }
                };
                Particle {
                    pose,
                    pv: Matrix3::zeros(),
                    map: LandmarkMap::new(),
                }
            })
            .collect();
        let weights = LogWeights::uniform(n);
        let mut core = Self {
            variant,
            motion: ctx.motion,
            noise,
            sensor,
            mount: SensorMount::from_context(ctx),
            da: cfg.da,
            unknown: UnknownAssociation {
                mode: cfg.da,
                ln_p0: cfg.p0.ln(),
                gate_reject: cfg.gate_reject,
                gate_augment: cfg.gate_augment,
                search_radius: sensor.max_range + cfg.ml_range_margin,
                exclusive: cfg.exclusive_da,
            },
            prune_counters: cfg.prune_counters,
            map_estimate: cfg.map_estimate,
            predict_noise: cfg.predict_noise.unwrap_or(matches!(variant, Variant::V1)),
            threshold: cfg.neff_threshold_particles(),
            resampler: cfg.resampler,
            spare: particles.clone(),
            particles,
            neff: weights.neff(),
            weights,
            ancestors: Vec::with_capacity(n),
            rng,
            known: KnownIds::default(),
            scratch: Scratch::default(),
            estimate: PoseEstimate::certain(x0),
            best_map: LandmarkMap::new(),
            snapshot: Vec::with_capacity(n),
            hook: None,
            assoc_all: Vec::new(),
        };
        core.report();
        Ok(core)
    }

    /// Builds a filter with an [`UpdateHook`] (swarm-refined FastSLAM).
    pub fn with_hook(
        cfg: &FastSlamConfig,
        ctx: &EstimatorContext,
        variant: Variant,
        hook: Box<dyn UpdateHook>,
    ) -> Result<Self, EstimatorError> {
        let mut core = Self::new(cfg, ctx, variant)?;
        core.assoc_all = vec![Vec::new(); cfg.particles];
        core.hook = Some(hook);
        Ok(core)
    }

    /// The observation step of a hooked filter: associate all, refine, then weight / update.
    fn hooked_update(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        let Some(mut hook) = self.hook.take() else {
            return;
        };
        let Self {
            variant,
            noise,
            sensor,
            mount,
            unknown,
            prune_counters,
            particles,
            weights,
            rng,
            known,
            scratch,
            assoc_all,
            ..
        } = self;
        if let Some(ids) = ids {
            known.assign(ids, &mut scratch.slots);
        }
        let r = noise.r();
        let scan = Scan {
            zs,
            ids,
            r,
            mount,
            create_term: if unknown.mode == DataAssociation::Ml {
                unknown.ln_p0
            } else {
                0.0
            },
        };
        let v2 = matches!(variant, Variant::V2(_));
        for (p, out) in particles.iter().zip(assoc_all.iter_mut()) {
            associate_particle(p, &scan, unknown, v2, scratch, out);
        }
        hook.refine(particles, weights.normalised(), assoc_all, &scan, rng);
        let deferred = hook.replaces_resampling();
        if deferred {
            // docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam order: weights from the prior maps at the moved poses.
            for ((p, a), lw) in particles
                .iter()
                .zip(assoc_all.iter())
                .zip(weights.log_mut().iter_mut())
            {
                *lw += prior_log_likelihood(p, &scan, a);
            }
            self.neff = self.weights.normalise();
            self.report();
            let best = self.weights.argmax();
            if self.threshold.is_none_or(|t| self.neff < t) {
                hook.replace_resampling(
                    &mut self.particles,
                    &mut self.assoc_all,
                    self.weights.normalised(),
                    self.neff,
                    &mut self.rng,
                );
                self.weights.reset_uniform();
            }
            self.apply_all(zs, ids);
            self.best_map = self.particles[best].map.clone();
        } else {
            let logw = weights.log_mut();
            for ((p, lw), a) in particles
                .iter_mut()
                .zip(logw.iter_mut())
                .zip(assoc_all.iter())
            {
                scratch.assoc.clear();
                scratch.assoc.extend_from_slice(a);
                scratch.touched.clear();
                match *variant {
                    Variant::V1 => fastslam1::update_particle(p, lw, &scan, scratch),
                    Variant::V2(joint) => {
                        fastslam2::update_particle(p, lw, &scan, joint, rng, scratch)
                    }
                }
                if *prune_counters {
                    prune(
                        p,
                        sensor,
                        mount,
                        &scratch.assoc,
                        &scratch.touched,
                        &mut scratch.prune,
                    );
                }
            }
            self.neff = self.weights.normalise();
            self.report();
            self.best_map = self.particles[self.weights.argmax()].map.clone();
        }
        self.hook = Some(hook);
    }

    /// EKF updates and creations of every particle with the stored association sets; the
    /// likelihoods are discarded (the weights were computed before, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
    fn apply_all(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        let scan = Scan {
            zs,
            ids,
            r: self.noise.r(),
            mount: &self.mount,
            create_term: 0.0,
        };
        for (p, a) in self.particles.iter_mut().zip(self.assoc_all.iter()) {
            self.scratch.touched.clear();
            apply_observations(p, &scan, a, &mut self.scratch.touched);
            if self.prune_counters {
                prune(
                    p,
                    &self.sensor,
                    &self.mount,
                    a,
                    &self.scratch.touched,
                    &mut self.scratch.prune,
                );
            }
        }
    }

    /// One control step: predict, then (on observation steps) update, report and resample.
    pub fn step(&mut self, frame: &SensorFrame) {
        self.step_with(&frame.control, frame.dt, frame.landmarks.as_ref());
    }

    /// [`Self::step`] with observations that do not come from the frame (e.g. landmarks
    /// extracted from its lidar scan by `simple_fastslam`).
    pub fn step_with(
        &mut self,
        control: &Control,
        dt: Real,
        landmarks: Option<&swarmslam_core::LandmarkObservations>,
    ) {
        self.predict(control, dt);
        match landmarks {
            Some(obs) if !obs.z.is_empty() => {
                let ids =
                    (self.da == DataAssociation::Known).then(|| obs.ids.for_known_association());
                if self.hook.is_some() {
                    self.hooked_step(&obs.z, ids);
                    return;
                }
                self.update(&obs.z, ids);
                self.neff = self.weights.normalise();
                self.report();
                self.best_map = self.particles[self.weights.argmax()].map.clone();
                if self.map_estimate == MapEstimate::WeightedMean {
                    self.snapshot.clear();
                    let w = self.weights.normalised();
                    self.snapshot.extend(
                        self.particles
                            .iter()
                            .zip(w)
                            .map(|(p, &w)| (w, p.map.clone())),
                    );
                }
                if self.threshold.is_none_or(|t| self.neff < t) {
                    self.resample();
                }
            }
            _ => self.report(),
        }
    }

    /// The observation step with a hook: update (see [`Self::hooked_update`]), map snapshot and
    /// resampling unless the hook replaced it.
    fn hooked_step(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        self.hooked_update(zs, ids);
        let replaced = self.hook.as_ref().is_some_and(|h| h.replaces_resampling());
        if self.map_estimate == MapEstimate::WeightedMean {
            self.snapshot.clear();
            let w = self.weights.normalised();
            self.snapshot.extend(
                self.particles
                    .iter()
                    .zip(w)
                    .map(|(p, &w)| (w, p.map.clone())),
            );
        }
        if !replaced && self.threshold.is_none_or(|t| self.neff < t) {
            self.resample();
        }
    }

    /// Prediction (docs/estimators.md#fastslam1, docs/estimators.md#fastslam2): optional per-particle control perturbation `u_i ~ N(u, Q_e)`;
    /// FastSLAM 2.0 also propagates `P_v ← G_x P_v G_xᵀ + G_u Q_e G_uᵀ` at the pre-step mean.
    fn predict(&mut self, u: &Control, dt: Real) {
        let (sv, sw) = self.noise.control_sigmas(u);
        let q = self.noise.q(u);
        let v2 = matches!(self.variant, Variant::V2(_));
        for p in &mut self.particles {
            let ui = if self.predict_noise {
                let e1: Real = self.rng.sample(StandardNormal);
                let e2: Real = self.rng.sample(StandardNormal);
                Control::new(u.v + sv * e1, u.w + sw * e2)
            } else {
                *u
            };
            if v2 {
                let gx = self.motion.jacobian_state(&p.pose, &ui, dt);
                let gu = self.motion.jacobian_control(&p.pose, &ui, dt);
                let pv = gx * p.pv * gx.transpose() + gu * q * gu.transpose();
                p.pv = 0.5 * (pv + pv.transpose());
            }
            p.pose = self.motion.predict(&p.pose, &ui, dt);
        }
    }

    /// Associates and updates every particle for one scan.
    fn update(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        let Self {
            variant,
            noise,
            sensor,
            mount,
            unknown,
            prune_counters,
            particles,
            weights,
            rng,
            known,
            scratch,
            ..
        } = self;
        if let Some(ids) = ids {
            known.assign(ids, &mut scratch.slots);
        }
        let r = noise.r();
        let scan = Scan {
            zs,
            ids,
            r,
            mount,
            create_term: if unknown.mode == DataAssociation::Ml {
                unknown.ln_p0
            } else {
                0.0
            },
        };
        let logw = weights.log_mut();
        let v2 = matches!(variant, Variant::V2(_));
        for (p, lw) in particles.iter_mut().zip(logw.iter_mut()) {
            let mut assoc = std::mem::take(&mut scratch.assoc);
            associate_particle(p, &scan, unknown, v2, scratch, &mut assoc);
            scratch.assoc = assoc;
            scratch.touched.clear();
            match *variant {
                Variant::V1 => fastslam1::update_particle(p, lw, &scan, scratch),
                Variant::V2(joint) => fastslam2::update_particle(p, lw, &scan, joint, rng, scratch),
            }
            if *prune_counters {
                prune(
                    p,
                    sensor,
                    mount,
                    &scratch.assoc,
                    &scratch.touched,
                    &mut scratch.prune,
                );
            }
        }
    }

    /// Caches the weighted mean and covariance (docs/estimators.md#what-a-particle-filter-reports).
    fn report(&mut self) {
        let v2 = matches!(self.variant, Variant::V2(_));
        let m = weighted_pose_moments(
            self.particles
                .iter()
                .map(|p| (&p.pose, v2.then_some(&p.pv))),
            self.weights.normalised(),
        );
        self.estimate = PoseEstimate {
            pose: m.mean,
            cov: m.cov,
        };
    }

    /// Resamples (docs/estimators.md#particle-weights-and-resampling): copies particle roots only, then resets the weights to uniform.
    fn resample(&mut self) {
        self.resampler.resample(
            self.weights.normalised(),
            &mut self.rng,
            &mut self.ancestors,
        );
        for (dst, &a) in self.spare.iter_mut().zip(&self.ancestors) {
            dst.clone_from(&self.particles[a]);
        }
        std::mem::swap(&mut self.particles, &mut self.spare);
        self.weights.reset_uniform();
    }

    /// The update hook, if any.
    pub fn hook(&self) -> Option<&dyn UpdateHook> {
        self.hook.as_deref()
    }

    /// The reported pose estimate.
    pub fn pose(&self) -> PoseEstimate {
        self.estimate
    }

    /// The reported map (docs/estimators.md#what-a-particle-filter-reports).
    pub fn landmarks(&self) -> Vec<LandmarkEstimate> {
        match self.map_estimate {
            MapEstimate::MaxWeight => self.best_map.iter().map(|(_, l)| l.estimate()).collect(),
            MapEstimate::WeightedMean => weighted_mean_map(&self.snapshot),
        }
    }

    /// `N_eff` of the last update (before resampling), the hook's evaluations and the collapse
    /// count.
    pub fn diagnostics(&self) -> Diagnostics {
        Diagnostics {
            neff: Some(self.neff),
            evaluations: self.hook.as_ref().map_or(0, |h| h.evaluations()),
            weight_collapse_events: self.weights.collapse_events(),
        }
    }

    /// Particle poses and their current normalised weights.
    pub fn particles(&self, out: &mut Vec<(Pose2, Real)>) {
        out.extend(
            self.particles
                .iter()
                .zip(self.weights.normalised())
                .map(|(p, &w)| (p.pose, w)),
        );
    }
}

/// The association set of one particle: from the shared id table (`known`) or by
/// [`associate_unknown`] at the particle's pose.
fn associate_particle(
    p: &Particle,
    scan: &Scan<'_>,
    unknown: &UnknownAssociation,
    v2: bool,
    scratch: &mut Scratch,
    out: &mut Vec<Association>,
) {
    if scan.ids.is_some() {
        out.clear();
        out.extend(scratch.slots.iter().map(|s| match *s {
            None => Association::Ignore,
            Some(slot) if p.map.contains(slot) => Association::Update(slot),
            Some(slot) => Association::Create(Some(slot)),
        }));
    } else {
        let pv = v2.then_some(&p.pv);
        associate_unknown(
            &p.map,
            &p.pose,
            scan.mount,
            pv,
            scan.zs,
            scan.r,
            unknown,
            &mut scratch.assoc_buf,
            out,
        );
    }
}

/// FastSLAM 1.0's weight term of one scan from the prior landmarks, without touching the map:
/// `Σ log N(ν; 0, S)` over updates plus `create_term` per creation (docs/estimators.md#fastslam1, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
pub(crate) fn prior_log_likelihood(p: &Particle, scan: &Scan<'_>, assoc: &[Association]) -> Real {
    let mut logl = 0.0;
    for (k, a) in assoc.iter().enumerate() {
        match *a {
            Association::Update(slot) => {
                let Some(lm) = p.map.get(slot) else {
                    return Real::NEG_INFINITY;
                };
                let lin = super::landmark_ekf::Linearised::new(
                    &p.pose,
                    scan.mount,
                    lm,
                    &scan.zs[k],
                    scan.r,
                );
                match super::gaussian::Chol2::new(&lin.s) {
                    Some(c) => logl += c.log_density(&lin.nu),
                    None => return Real::NEG_INFINITY,
                }
            }
            Association::Create(_) => logl += scan.create_term,
            Association::Ignore => {}
        }
    }
    logl
}

/// Applies the updates and creations of one scan to a particle's map, in observation order.
/// Returns the sum of the update log-likelihoods (docs/estimators.md#landmark-ekf) plus `create_term` per created landmark;
/// records every touched slot.
pub(crate) fn apply_observations(
    p: &mut Particle,
    scan: &Scan<'_>,
    assoc: &[Association],
    touched: &mut Vec<usize>,
) -> Real {
    let mut logl = 0.0;
    let pose = p.pose;
    for (k, a) in assoc.iter().enumerate() {
        let z = &scan.zs[k];
        match *a {
            Association::Update(slot) => {
                logl += p
                    .map
                    .update(slot, |lm| update_landmark(lm, &pose, scan.mount, z, scan.r))
                    .unwrap_or(Real::NEG_INFINITY);
                touched.push(slot);
            }
            Association::Create(slot) => {
                let id = scan.ids.map(|ids| ids[k]);
                let lm = Landmark::from_observation(&pose, scan.mount, z, scan.r, id);
                let slot = match slot {
                    Some(s) => {
                        p.map.insert(s, lm);
                        s
                    }
                    None => p.map.push(lm),
                };
                logl += scan.create_term;
                touched.push(slot);
            }
            Association::Ignore => {}
        }
    }
    logl
}

/// Landmark pruning (docs/estimators.md#data-association, *Probabilistic Robotics* Table 13.2): counters of associated landmarks
/// go up by one; those inside the sensor range and field of view of the particle's sensor pose
/// (`x ⊕ l`) that were not touched go down by one and are deleted below zero. Created landmarks
/// start at 1.
fn prune(
    p: &mut Particle,
    sensor: &LandmarkSensorSpec,
    mount: &SensorMount,
    assoc: &[Association],
    touched: &[usize],
    buf: &mut Vec<usize>,
) {
    buf.clear();
    let pose = mount.sensor_pose(&p.pose);
    let full_circle = sensor.fov >= std::f64::consts::TAU;
    p.map
        .for_each_within([pose.x, pose.y], sensor.max_range, |slot, lm| {
            let b = wrap_angle((lm.mean.y - pose.y).atan2(lm.mean.x - pose.x) - pose.theta);
            if (full_circle || b.abs() <= 0.5 * sensor.fov) && !touched.contains(&slot) {
                buf.push(slot);
            }
        });
    for &slot in buf.iter() {
        let gone = p.map.update(slot, |lm| {
            lm.counter -= 1;
            lm.counter < 0
        });
        if gone == Some(true) {
            p.map.remove(slot);
        }
    }
    for a in assoc {
        if let Association::Update(slot) = *a {
            p.map.update(slot, |lm| lm.counter += 1);
        }
    }
}

/// The per-slot weighted mean of the maps (known association: slots are ids), with the mixture
/// covariance `Σ w (Σ_i + μ_i μ_iᵀ) / Σ w − μ̄ μ̄ᵀ`.
/// Per-slot accumulator of [`weighted_mean_map`]: `(Σ w, Σ w μ, Σ w (Σ + μ μᵀ), id)`.
type SlotMoments = (Real, Vector2<Real>, Matrix2<Real>, Option<u32>);

fn weighted_mean_map(snapshot: &[(Real, LandmarkMap<Landmark>)]) -> Vec<LandmarkEstimate> {
    let slots = snapshot
        .iter()
        .map(|(_, m)| m.next_slot())
        .max()
        .unwrap_or(0);
    let mut acc: Vec<SlotMoments> = vec![(0.0, Vector2::zeros(), Matrix2::zeros(), None); slots];
    for (w, map) in snapshot {
        map.for_each(|slot, lm| {
            let a = &mut acc[slot];
            a.0 += w;
            a.1 += *w * lm.mean;
            a.2 += *w * (lm.cov + lm.mean * lm.mean.transpose());
            a.3 = lm.id;
        });
    }
    acc.into_iter()
        .filter(|a| a.0 > 0.0)
        .map(|(w, m, s, id)| {
            let mean = m / w;
            let cov = s / w - mean * mean.transpose();
            LandmarkEstimate {
                id,
                mean,
                cov: 0.5 * (cov + cov.transpose()),
            }
        })
        .collect()
}
