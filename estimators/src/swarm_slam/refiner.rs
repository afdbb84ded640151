//! The swarm step of swarm-refined FastSLAM (docs/estimators.md#swarm-refined-fastslam): offset frame around the
//! weighted mean, adaptive box, one individual per particle scored on its own map, personal-best
//! write-back; plus LWPO for ISCSO-FastSLAM (docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam). Plugged into the FastSLAM core as its
//! update hook.

use super::config::{
    BoxCentre, FitnessCov, LwpoConfig, Proposal, SwarmFastSlamConfig, SwarmVariant,
};
use super::fitness::{FitnessTerms, has_terms};
use super::lwpo::lwpo;
use super::motion_prior::{PoseGaussian, laplace_draw};
use crate::EstimatorError;
use crate::optim::{AnyOptimiser, Bounds, Optimiser, PerAgent, Start};
use crate::particle::{Lineages, weighted_pose_moments};
use crate::slam::Association;
use crate::slam::Chol2;
use crate::slam::fastslam_hook::UpdateHook;
use crate::slam::fastslam_particle::{Particle, Scan};
use swarmslam_core::{Pose2, Real, SimRng, wrap_angle};

/// What the last observation step's swarm step (and LWPO) did, for tests and the inspector.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SwarmStepReport {
    /// Whether the swarm ran (false when no particle had an associated landmark).
    pub ran: bool,
    /// Iterations run (≤ T; fewer after an early stop).
    pub iterations: usize,
    /// Objective evaluations of the step (the start's N included).
    pub evaluations: u64,
    /// The reference pose `x_ref` (weighted mean of the predicted particles).
    pub x_ref: Pose2,
    /// Box half-widths `b = (b_x m, b_y m, b_θ rad)`.
    pub half_widths: [Real; 3],
    /// Cost `J_i = −F_i` of every individual at its (clamped) start `y_i^0`.
    pub start_costs: Vec<Real>,
    /// Cost of the position written back to each particle (its personal best, or its final
    /// position without pbest write-back).
    pub final_costs: Vec<Real>,
    /// Particles moved by LWPO in this step (empty if LWPO did not run), ascending.
    pub lwpo_moved: Vec<usize>,
    /// Particles whose written-back position lies on a face of the search box (some component
    /// at ±b, where the optimiser's clamp puts it).
    pub on_face: usize,
    /// The swarm's world poses `x_ref ⊞ y_i` at the start and after each iteration, one block of
    /// N (agents in order) per iteration (empty if the swarm did not run), for the inspector.
    pub trace: Vec<Pose2>,
}

impl SwarmStepReport {
    /// Appends the world poses of every individual `y` of `positions` (N · 3 values), i.e. one
    /// iteration's block of [`Self::trace`]; `bases` holds each individual's own centre
    /// (`swarm.box_centre = "particle"`), else all share `x_ref`.
    fn push_trace(&mut self, positions: &[f64], bases: Option<&[Pose2]>) {
        let x_ref = self.x_ref;
        self.trace.extend(
            positions
                .chunks_exact(3)
                .enumerate()
                .map(|(i, y)| boxplus(bases.map_or(&x_ref, |b| &b[i]), y)),
        );
    }
}

/// The update hook of the four swarm-refined FastSLAM variants.
pub(crate) struct SwarmRefiner {
    optimiser: AnyOptimiser,
    iterations: usize,
    cov: FitnessCov,
    k_b: Real,
    b_min: [Real; 3],
    b_max: [Real; 3],
    pbest_write_back: bool,
    early_stop: Option<(Real, usize)>,
    lwpo: Option<LwpoConfig>,
    box_centre: BoxCentre,
    /// Add the motion prior's log-density to the fitness (`swarm.fitness_prior`).
    fitness_prior: bool,
    proposal: Proposal,
    /// Each particle's motion prior at this step (`None` where its covariance is unusable).
    priors: Vec<Option<PoseGaussian>>,
    /// The log-weight corrections of the Laplace proposal (empty otherwise).
    corrections: Vec<Real>,
    /// The predicted particle poses, each individual's centre with `BoxCentre::Particle`.
    bases: Vec<Pose2>,
    y0: Vec<f64>,
    poses: Vec<Pose2>,
    order: Vec<usize>,
    partner: Vec<Option<usize>>,
    report: SwarmStepReport,
}

impl SwarmRefiner {
    /// Builds the hook for `n` particles (`cfg` already validated).
    pub fn new(
        cfg: &SwarmFastSlamConfig,
        variant: SwarmVariant,
        n: usize,
    ) -> Result<Self, EstimatorError> {
        let bounds = Bounds::symmetric(&cfg.swarm.b_max).map_err(|e| invalid("swarm.b_max", e))?;
        let optimiser = cfg
            .optimiser(variant)
            .build(n, bounds)
            .map_err(|e| invalid(variant.optimiser_name(), e))?;
        let s = &cfg.swarm;
        Ok(Self {
            optimiser,
            iterations: s.iterations,
            cov: cfg.fitness_cov(variant),
            k_b: s.k_b,
            b_min: s.b_min,
            b_max: s.b_max,
            pbest_write_back: s.pbest_write_back,
            early_stop: cfg
                .early_stop(variant)
                .then_some((s.early_stop_tol, s.early_stop_patience)),
            lwpo: (variant == SwarmVariant::Iscso).then(|| cfg.lwpo.unwrap_or_default()),
            box_centre: s.box_centre,
            fitness_prior: s.fitness_prior,
            proposal: s.proposal,
            priors: Vec::with_capacity(n),
            corrections: Vec::with_capacity(n),
            bases: Vec::with_capacity(n),
            y0: vec![0.0; 3 * n],
            poses: Vec::with_capacity(n),
            order: Vec::with_capacity(n),
            partner: Vec::with_capacity(n),
            report: SwarmStepReport {
                start_costs: Vec::with_capacity(n),
                final_costs: Vec::with_capacity(n),
                lwpo_moved: Vec::with_capacity(n),
                ..SwarmStepReport::default()
            },
        })
    }

    /// The last step's report.
    pub fn report(&self) -> &SwarmStepReport {
        &self.report
    }

    /// Offset frame and box (docs/estimators.md#swarm-refined-fastslam decisions 4, 5): `x_ref`, `y_i^0 = x_i ⊟ x_ref` and
    /// `b_d = clamp(max(k_b σ_d, max_i |y_i,d^0|), b_min,d, b_max,d)` (per-particle boxes:
    /// `clamp(k_b σ_d, b_min,d, b_max,d)`).
    fn frame(&mut self, particles: &[Particle], prev_weights: &[Real]) -> (Pose2, [Real; 3]) {
        let m = weighted_pose_moments(particles.iter().map(|p| (&p.pose, None)), prev_weights);
        let x_ref = m.mean;
        let mut spread = [0.0; 3];
        for (p, y) in particles.iter().zip(self.y0.chunks_exact_mut(3)) {
            y[0] = p.pose.x - x_ref.x;
            y[1] = p.pose.y - x_ref.y;
            y[2] = wrap_angle(p.pose.theta - x_ref.theta);
            for d in 0..3 {
                spread[d] = Real::max(spread[d], y[d].abs());
            }
        }
        let mut b = [0.0; 3];
        for d in 0..3 {
            let sigma = m.cov[(d, d)].max(0.0).sqrt();
            // A shared box must hold every particle's start; a particle's own box starts at 0.
            let v = match self.box_centre {
                BoxCentre::Shared => (self.k_b * sigma).max(spread[d]),
                BoxCentre::Particle => self.k_b * sigma,
            };
            b[d] = if v.is_finite() {
                v.clamp(self.b_min[d], self.b_max[d])
            } else {
                self.b_max[d]
            };
        }
        (x_ref, b)
    }
}

impl SwarmRefiner {
    /// `swarm.proposal = "laplace"`: each particle's pose, now at the mode its individual found,
    /// is drawn from the Laplace approximation there, and its log-weight correction
    /// `ln p(x | prior) − ln q(x)` recorded. A particle without a usable prior or information
    /// keeps the mode with no correction.
    fn draw_from_laplace(
        &mut self,
        particles: &mut [Particle],
        assoc: &[Vec<Association>],
        scan: &Scan<'_>,
        rng: &mut SimRng,
    ) {
        for (i, p) in particles.iter_mut().enumerate() {
            let drawn = self.priors[i].as_ref().and_then(|prior| {
                let terms = FitnessTerms {
                    mount: scan.mount,
                    map: &p.map,
                    zs: scan.zs,
                    assoc: &assoc[i],
                    r: scan.r,
                    cov: self.cov,
                };
                let info = terms.information(&p.pose)?;
                laplace_draw(prior, &p.pose, &info, rng)
            });
            let c = match drawn {
                Some((x, c)) => {
                    p.pose = x;
                    c
                }
                None => 0.0,
            };
            self.corrections.push(c);
        }
    }
}

fn invalid(field: &str, e: impl std::fmt::Display) -> EstimatorError {
    EstimatorError::InvalidParameter {
        field: field.to_string(),
        message: e.to_string(),
    }
}

/// `x_ref ⊞ y` (docs/models.md#frames-poses-and-angles).
fn boxplus(x: &Pose2, y: &[f64]) -> Pose2 {
    Pose2::new(x.x + y[0], x.y + y[1], wrap_angle(x.theta + y[2]))
}

impl UpdateHook for SwarmRefiner {
    fn refine(
        &mut self,
        particles: &mut [Particle],
        prev_weights: &[Real],
        assoc: &[Vec<Association>],
        scan: &Scan<'_>,
        rng: &mut SimRng,
    ) {
        let r = &mut self.report;
        r.ran = false;
        r.iterations = 0;
        r.evaluations = 0;
        r.start_costs.clear();
        r.final_costs.clear();
        r.lwpo_moved.clear();
        r.on_face = 0;
        r.trace.clear();
        self.corrections.clear();
        if !assoc.iter().any(|a| has_terms(a)) {
            return;
        }
        let Some(r_chol) = Chol2::new(scan.r) else {
            return;
        };
        let (x_ref, b) = self.frame(particles, prev_weights);
        let per_particle = self.box_centre == BoxCentre::Particle;
        self.bases.clear();
        if per_particle {
            self.bases.extend(particles.iter().map(|p| p.pose));
            self.y0.iter_mut().for_each(|v| *v = 0.0);
        }
        let lo = [-b[0], -b[1], -b[2]];
        if self.optimiser.set_bounds(&lo, &b).is_err() {
            return;
        }
        self.priors.clear();
        if self.fitness_prior {
            self.priors.extend(
                particles
                    .iter()
                    .map(|p| PoseGaussian::regularised(p.prior, &p.pv)),
            );
        }
        let cov = self.cov;
        let parts: &[Particle] = particles;
        let bases: &[Pose2] = &self.bases;
        let priors: &[Option<PoseGaussian>] = &self.priors;
        let centre = |i: usize| if per_particle { &bases[i] } else { &x_ref };
        let terms = |i: usize| FitnessTerms {
            mount: scan.mount,
            map: &parts[i].map,
            zs: scan.zs,
            assoc: &assoc[i],
            r: scan.r,
            cov,
        };
        let mut cost = PerAgent(|i: usize, y: &[f64]| {
            let x = boxplus(centre(i), y);
            let prior = priors
                .get(i)
                .and_then(Option::as_ref)
                .map_or(0.0, |g| g.log_density(&x));
            -terms(i).log_likelihood(&x, &r_chol) - prior
        });
        let o = &mut self.optimiser;
        if o.start(Start::Positions(&self.y0), self.iterations, &mut cost, rng)
            .is_err()
        {
            return;
        }
        self.report
            .start_costs
            .extend_from_slice(o.population().costs());
        self.report.x_ref = x_ref;
        self.report
            .push_trace(o.population().positions(), per_particle.then_some(bases));
        let mut stale = 0;
        while !o.is_finished() {
            let before = o.population().best_cost();
            if o.iterate(&mut cost, rng).is_err() {
                break;
            }
            self.report.iterations += 1;
            self.report
                .push_trace(o.population().positions(), per_particle.then_some(bases));
            if let Some((tol, patience)) = self.early_stop {
                let gain = before - o.population().best_cost();
                stale = if gain < tol { stale + 1 } else { 0 };
                if stale >= patience {
                    break;
                }
            }
        }
        let pop = o.population();
        for (i, p) in particles.iter_mut().enumerate() {
            let (y, c) = if self.pbest_write_back {
                (pop.personal_best(i), pop.personal_best_costs()[i])
            } else {
                (pop.position(i), pop.costs()[i])
            };
            p.pose = boxplus(centre(i), y);
            self.report.final_costs.push(c);
            if y.iter().zip(&b).any(|(v, h)| v.abs() >= *h) {
                self.report.on_face += 1;
            }
        }
        self.report.ran = true;
        self.report.evaluations = pop.evaluations();
        self.report.x_ref = x_ref;
        self.report.half_widths = b;
        if self.proposal == Proposal::Laplace {
            self.draw_from_laplace(particles, assoc, scan, rng);
        }
    }

    fn replaces_resampling(&self) -> bool {
        self.lwpo.is_some()
    }

    fn wants_motion_prior(&self) -> bool {
        self.fitness_prior
    }

    fn log_weight_corrections(&self) -> Option<&[Real]> {
        (!self.corrections.is_empty()).then_some(self.corrections.as_slice())
    }

    fn replace_resampling(
        &mut self,
        particles: &mut [Particle],
        assoc: &mut [Vec<Association>],
        weights: &[Real],
        neff: Real,
        rng: &mut SimRng,
        lineages: &mut Lineages,
    ) {
        let Some(cfg) = self.lwpo else {
            return;
        };
        self.poses.clear();
        self.poses.extend(particles.iter().map(|p| p.pose));
        lwpo(
            &mut self.poses,
            weights,
            neff,
            rng,
            &mut self.order,
            &mut self.partner,
        );
        for (i, (p, &pose)) in particles.iter_mut().zip(&self.poses).enumerate() {
            p.pose = pose;
            if self.partner[i].is_some() {
                self.report.lwpo_moved.push(i);
            }
        }
        // A particle that takes another's map takes its history, and so its lineage; the maps are
        // copied in particle order below, so a partner replaced earlier passes on its new one.
        lineages.begin();
        for i in 0..particles.len() {
            match self.partner[i] {
                Some(a) if cfg.copy_map && a < i => lineages.push_like(a),
                Some(a) if cfg.copy_map => lineages.push_copy(a),
                _ => lineages.push_copy(i),
            }
        }
        lineages.finish();
        if cfg.copy_map {
            for i in 0..particles.len() {
                if let Some(a) = self.partner[i] {
                    let map = particles[a].map.clone();
                    particles[i].map = map;
                    let (src, dst) = if a < i {
                        let (l, r) = assoc.split_at_mut(i);
                        (&l[a], &mut r[0])
                    } else {
                        let (l, r) = assoc.split_at_mut(a);
                        (&r[0], &mut l[i])
                    };
                    dst.clone_from(src);
                }
            }
        }
    }

    fn evaluations(&self) -> u64 {
        self.report.evaluations
    }

    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}
