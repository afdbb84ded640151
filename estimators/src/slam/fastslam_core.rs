//! The FastSLAM filter cycle shared by `fastslam1`, `fastslam2`, `simple_fastslam` and the
//! swarm-refined variants: particles with shared maps, prediction, one observation step
//! (association, an optional [`UpdateHook`], weights, map updates), reporting (docs/estimators.md#what-a-particle-filter-reports) and
//! resampling (docs/estimators.md#particle-weights-and-resampling). The per-particle updates of FastSLAM 1.0 and 2.0 are in `fastslam_update`.
//!
//! Allocation: every per-scan buffer (association sets, candidate pairs, FastSLAM 2.0's stacked
//! innovation) lives in buffers reused for all particles and scans, and resampling writes into a
//! second particle vector that is swapped in, so steady-state steps allocate nothing except the
//! landmark-tree nodes that a write must copy because another particle still shares them
//! (`O(log M)` small nodes per updated landmark; unshared nodes are mutated in place).

use super::association::{Association, AssociationScratch, KnownIds, UnknownAssociation};
use super::config::{DataAssociation, FastSlamConfig, InitMode, MapEstimate};
use super::fastslam_hook::UpdateHook;
use super::fastslam_particle::{
    Particle, Scan, apply_observations, associate_particle, prior_log_likelihood, prune,
};
use super::fastslam_update::{UpdateScratch, Variant};
use super::landmark_ekf::Landmark;
use super::landmark_map::LandmarkMap;
use super::noise::FilterNoise;
use super::sensor_mount::SensorMount;
use crate::particle::{Lineages, LogWeights, Resampler, distinct_poses, weighted_pose_moments};
use crate::{Diagnostics, EstimatorContext, EstimatorError, LandmarkSensorSpec};
use nalgebra::{Matrix2, Matrix3, Vector2};
use rand::Rng;
use rand_distr::StandardNormal;
use swarmslam_core::{
    Control, LandmarkEstimate, MotionModel, Pose2, PoseEstimate, RangeBearing, Real, SensorFrame,
    SimRng, stream_rng,
};

/// Buffers reused for every particle and scan.
#[derive(Clone, Debug, Default)]
struct Scratch {
    /// Known association: the slot of every observation's id.
    slots: Vec<Option<usize>>,
    assoc_buf: AssociationScratch,
    prune: Vec<usize>,
    update: UpdateScratch,
}

/// The shared state of a FastSLAM filter.
pub(crate) struct FastSlamCore {
    variant: Variant,
    motion: MotionModel,
    noise: FilterNoise,
    mount: SensorMount,
    da: DataAssociation,
    unknown: UnknownAssociation,
    /// The sensor whose range and field of view landmark pruning uses (docs/estimators.md#data-association), if it is on.
    pruning: Option<LandmarkSensorSpec>,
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
    /// Per-particle association sets of the current scan.
    assoc: Vec<Vec<Association>>,
    estimate: PoseEstimate,
    best_map: LandmarkMap<Landmark>,
    snapshot: Vec<(Real, LandmarkMap<Landmark>)>,
    neff: Real,
    hook: Option<Box<dyn UpdateHook>>,
    /// Track each particle's motion prior for the hook ([`UpdateHook::wants_motion_prior`]).
    track_prior: bool,
    lineages: Lineages,
    resamplings: u64,
    /// Distinct poses of the weighted set the last estimate came from.
    distinct: usize,
    pose_bits: Vec<[u64; 3]>,
}

impl FastSlamCore {
    /// Builds the filter (`cfg` is validated here).
    pub fn new(
        cfg: &FastSlamConfig,
        ctx: &EstimatorContext,
        variant: Variant,
    ) -> Result<Self, EstimatorError> {
        cfg.validate(variant.is_v2())?;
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
                    prior: pose,
                    map: LandmarkMap::new(),
                }
            })
            .collect();
        let weights = LogWeights::uniform(n);
        let mut core = Self {
            variant,
            motion: ctx.motion,
            noise,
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
            pruning: cfg.prune_counters.then_some(sensor),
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
            assoc: vec![Vec::new(); n],
            estimate: PoseEstimate::certain(x0),
            best_map: LandmarkMap::new(),
            snapshot: Vec::with_capacity(n),
            hook: None,
            track_prior: false,
            lineages: Lineages::new(n),
            resamplings: 0,
            distinct: 0,
            pose_bits: Vec::with_capacity(n),
        };
        core.report();
        core.distinct = distinct_poses(core.particles.iter().map(|p| &p.pose), &mut core.pose_bits);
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
        core.track_prior = hook.wants_motion_prior();
        core.hook = Some(hook);
        Ok(core)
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
                self.observe(&obs.z, ids);
            }
            _ => self.report(),
        }
    }

    /// Prediction (docs/estimators.md#fastslam1, docs/estimators.md#fastslam2): optional per-particle control perturbation `u_i ~ N(u, Q_e)`;
    /// FastSLAM 2.0 also propagates `P_v ← G_x P_v G_xᵀ + G_u Q_e G_uᵀ` at the pre-step mean.
    fn predict(&mut self, u: &Control, dt: Real) {
        let (sv, sw) = self.noise.control_sigmas(u);
        let q = self.noise.q(u);
        let v2 = self.variant.is_v2();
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
            if self.track_prior {
                if !v2 {
                    let gx = self.motion.jacobian_state(&p.prior, u, dt);
                    let gu = self.motion.jacobian_control(&p.prior, u, dt);
                    let pv = gx * p.pv * gx.transpose() + gu * q * gu.transpose();
                    p.pv = 0.5 * (pv + pv.transpose());
                }
                p.prior = self.motion.predict(&p.prior, u, dt);
            }
        }
    }

    /// The observation step of one scan:
    ///
    /// 1. every particle's association set, fixed for the scan (docs/estimators.md#swarm-refined-fastslam decision 3);
    /// 2. the hook, if any, moves the predicted poses (docs/estimators.md#swarm-refined-fastslam);
    /// 3. each particle's weight and map update ([`Variant::update_particle`]), or, when the
    ///    hook replaces resampling, the weights from the prior maps at the moved poses (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam);
    /// 4. normalisation and the report (docs/estimators.md#what-a-particle-filter-reports);
    /// 5. with a replacing hook: its replacement when `N_eff < N_th`, then the map updates at
    ///    the final poses (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam);
    /// 6. the reported map (highest weight, or the weighted snapshot), then resampling when
    ///    `N_eff < N_th` unless the hook replaced it (docs/estimators.md#particle-weights-and-resampling).
    fn observe(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        let mut hook = self.hook.take();
        let deferred = hook.as_ref().is_some_and(|h| h.replaces_resampling());
        self.associate_and_weigh(hook.as_deref_mut(), deferred, zs, ids);
        self.neff = self.weights.normalise();
        self.report();
        self.distinct = distinct_poses(self.particles.iter().map(|p| &p.pose), &mut self.pose_bits);
        let best = self.weights.argmax();
        let resample = self.threshold.is_none_or(|t| self.neff < t);
        if let Some(h) = hook.as_mut().filter(|_| deferred) {
            if resample {
                h.replace_resampling(
                    &mut self.particles,
                    &mut self.assoc,
                    self.weights.normalised(),
                    self.neff,
                    &mut self.rng,
                    &mut self.lineages,
                );
                self.resamplings += 1;
                self.weights.reset_uniform();
            }
            self.update_maps(zs, ids);
        }
        self.hook = hook;
        self.best_map = self.particles[best].map.clone();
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
        if resample && !deferred {
            self.resample();
        }
        if self.track_prior {
            // The next prior starts at the posterior pose (FastSLAM 2.0 resets P_v itself).
            let v1 = !self.variant.is_v2();
            for p in &mut self.particles {
                p.prior = p.pose;
                if v1 {
                    p.pv = Matrix3::zeros();
                }
            }
        }
    }

    /// Steps 1–3 of [`Self::observe`]: the association sets, the hook's refinement and the
    /// weights (with the map updates unless `deferred`).
    fn associate_and_weigh(
        &mut self,
        hook: Option<&mut (dyn UpdateHook + 'static)>,
        deferred: bool,
        zs: &[RangeBearing],
        ids: Option<&[u32]>,
    ) {
        let Self {
            variant,
            noise,
            mount,
            unknown,
            pruning,
            particles,
            weights,
            rng,
            known,
            scratch,
            assoc,
            ..
        } = self;
        if let Some(ids) = ids {
            known.assign(ids, &mut scratch.slots);
        }
        let scan = Scan {
            zs,
            ids,
            r: noise.r(),
            mount,
            create_term: if unknown.mode == DataAssociation::Ml {
                unknown.ln_p0
            } else {
                0.0
            },
        };
        let v2 = variant.is_v2();
        for (p, a) in particles.iter().zip(assoc.iter_mut()) {
            associate_particle(
                p,
                &scan,
                unknown,
                v2,
                &scratch.slots,
                &mut scratch.assoc_buf,
                a,
            );
        }
        if let Some(h) = hook {
            h.refine(particles, weights.normalised(), assoc, &scan, rng);
            if let Some(c) = h.log_weight_corrections() {
                for (lw, c) in weights.log_mut().iter_mut().zip(c) {
                    *lw += c;
                }
            }
        }
        let logw = weights.log_mut();
        for ((p, lw), a) in particles.iter_mut().zip(logw.iter_mut()).zip(assoc.iter()) {
            if deferred {
                *lw += prior_log_likelihood(p, &scan, a);
                continue;
            }
            variant.update_particle(p, lw, &scan, a, rng, &mut scratch.update);
            if let Some(sensor) = pruning {
                let touched = &scratch.update.touched;
                prune(p, sensor, mount, a, touched, &mut scratch.prune);
            }
        }
    }

    /// EKF updates and creations of every particle with the stored association sets; the
    /// likelihoods are discarded (the weights were computed before, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam).
    fn update_maps(&mut self, zs: &[RangeBearing], ids: Option<&[u32]>) {
        let scan = Scan {
            zs,
            ids,
            r: self.noise.r(),
            mount: &self.mount,
            create_term: 0.0,
        };
        let touched = &mut self.scratch.update.touched;
        for (p, a) in self.particles.iter_mut().zip(self.assoc.iter()) {
            touched.clear();
            apply_observations(p, &scan, a, touched);
            if let Some(sensor) = &self.pruning {
                prune(p, sensor, &self.mount, a, touched, &mut self.scratch.prune);
            }
        }
    }

    /// Caches the weighted mean and covariance (docs/estimators.md#what-a-particle-filter-reports).
    fn report(&mut self) {
        let v2 = self.variant.is_v2();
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
        self.lineages.resampled(&self.ancestors);
        self.resamplings += 1;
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
        let mut out = Vec::new();
        self.landmarks_into(&mut out);
        out
    }

    /// [`Self::landmarks`] into `out` (cleared first): allocation-free for the `max_weight` map
    /// once `out` holds the map's size; the `weighted_mean` map allocates its accumulators.
    pub fn landmarks_into(&self, out: &mut Vec<LandmarkEstimate>) {
        out.clear();
        match self.map_estimate {
            MapEstimate::MaxWeight => self.best_map.for_each(|_, l| out.push(l.estimate())),
            MapEstimate::WeightedMean => out.append(&mut weighted_mean_map(&self.snapshot)),
        }
    }

    /// `N_eff` of the last update (before resampling), the hook's evaluations and the collapse
    /// count.
    pub fn diagnostics(&self) -> Diagnostics {
        Diagnostics {
            neff: Some(self.neff),
            evaluations: self.hook.as_ref().map_or(0, |h| h.evaluations()),
            weight_collapse_events: self.weights.collapse_events(),
            particle_count: Some(self.particles.len()),
            distinct_poses: Some(self.distinct),
            lineages: Some(self.lineages.surviving()),
            resamplings: self.resamplings,
            ..Diagnostics::default()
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
