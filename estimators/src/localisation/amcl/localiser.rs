//! [`Amcl`]: adaptive Monte Carlo localisation on the known floor plan, after ROS `amcl` and
//! *Probabilistic Robotics* ch. 4–6 and 8 (docs/estimators.md#amcl).

use super::clusters::Clusterer;
use super::config::{AmclConfig, AmclInit, LaserModel, MAX_MAP_CELLS};
use super::kld::{BinSet, PoseBins, kld_limit};
use super::likelihood_field::LikelihoodField;
use super::odometry_motion::{decompose, noise_sigmas, sample};
use super::recovery::LikelihoodAverages;
use super::scan_score::{FieldScratch, beam_score, field_scores, pose_score};
use crate::metrics::chi_square::standard_normal_quantile;
use crate::particle::{Lineages, distinct_poses, effective_sample_size};
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use nalgebra::Matrix3;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use std::sync::Arc;
use swarmslam_core::{
    MotionModel, OccupancyMap, Pose2, PoseEstimate, Real, ScanLayout, SensorFrame, SimRng,
    stream_rng, wrap_angle,
};

/// Tries of the rejection sampler for a uniform free pose before it walks to the next free cell.
const FREE_POSE_TRIES: usize = 1000;

/// The particle filter. Built per trial from the scenario's occupancy map (handed over in
/// [`EstimatorContext::occupancy_map`], rasterised from the world's static geometry: never the
/// true pose).
///
/// Every control step integrates the odometry reading with the scenario's filter-form motion model
/// into an odometry pose. A scan triggers a filter update when the odometry pose has moved
/// `update_min_d` or turned `update_min_a` since the last update (the first scan always updates):
/// the particles move by the odometry increment through `sample_motion_model_odometry`, are
/// weighted by the laser model, and every `resample_interval` updates are resampled with
/// KLD-sampling (and random free-space poses when augmented MCL's averages say the filter is
/// lost). The reported pose is the heaviest cluster's weighted mean composed with the odometry
/// since the last update; its covariance is the cluster's.
#[derive(Clone, Debug)]
pub struct Amcl {
    config: AmclConfig,
    map: Arc<OccupancyMap>,
    field: Option<Arc<LikelihoodField>>,
    layout: Arc<ScanLayout>,
    offset: Pose2,
    motion: MotionModel,
    /// Indices of the beams used, `laser_max_beams` evenly spread.
    beams: Vec<usize>,
    /// Sensor-frame end points `(x, y)` of the used beams of the current scan (likelihood field)
    /// or `(bearing, range)` (beam model); beams with no return are left out of the field model.
    ends: Vec<(Real, Real)>,
    particles: Vec<Pose2>,
    weights: Vec<Real>,
    scratch: Vec<Pose2>,
    cumulative: Vec<Real>,
    bins: PoseBins,
    binset: BinSet,
    clusterer: Clusterer,
    lineages: Lineages,
    pose_bits: Vec<[u64; 3]>,
    /// Per-particle sensor frames and end-point cells of the current weighting, and its scan
    /// scores.
    frames: FieldScratch,
    scores: Vec<Real>,
    kld_z: Real,
    rng: SimRng,
    odom: Pose2,
    odom_at_update: Pose2,
    updated_once: bool,
    updates: u64,
    averages: LikelihoodAverages,
    injected: usize,
    filter_estimate: PoseEstimate,
    estimate: PoseEstimate,
    diagnostics: Diagnostics,
}

impl Amcl {
    /// Builds the filter: the likelihood field of the map (likelihood-field model), and
    /// `max_particles` particles drawn from the start distribution.
    ///
    /// # Errors
    /// Invalid parameters; [`EstimatorError::MissingSensor`] without a lidar or an occupancy map;
    /// [`EstimatorError::InvalidParameter`] (`map_resolution`) if the map has no free or no
    /// occupied cell or more than [`MAX_MAP_CELLS`] cells.
    pub fn new(config: &AmclConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        config.validate()?;
        let missing = |sensor: &str| EstimatorError::MissingSensor {
            estimator: ctx.id.clone(),
            sensor: sensor.into(),
        };
        let layout = ctx
            .lidar_layout
            .clone()
            .ok_or_else(|| missing("sensors.lidar"))?;
        let map = ctx
            .occupancy_map
            .clone()
            .ok_or_else(|| missing("occupancy_map"))?;
        let bad_map = |message: String| EstimatorError::InvalidParameter {
            field: "map_resolution".into(),
            message,
        };
        let (w, h) = map.dims();
        if w.saturating_mul(h) > MAX_MAP_CELLS {
            return Err(bad_map(format!(
                "the occupancy map has {w} × {h} cells, more than {MAX_MAP_CELLS}"
            )));
        }
        if map.free_count() == 0 {
            return Err(bad_map("the occupancy map has no free cell".into()));
        }
        let field = match config.laser_model_type {
            LaserModel::LikelihoodField => Some(Arc::new(
                LikelihoodField::new(
                    &map,
                    config.laser_likelihood_max_dist,
                    config.laser_z_hit,
                    config.laser_z_rand,
                    config.laser_sigma_hit,
                    layout.range_max,
                )
                .ok_or_else(|| bad_map("the occupancy map has no occupied cell".into()))?,
            )),
            LaserModel::Beam => None,
        };
        let beams = subsample(layout.beams, config.laser_max_beams);
        let n = config.max_particles;
        let mut amcl = Self {
            map,
            field,
            offset: ctx.sensor_offset,
            motion: ctx.motion,
            ends: Vec::with_capacity(beams.len()),
            beams,
            layout,
            particles: Vec::with_capacity(n),
            weights: Vec::with_capacity(n),
            scratch: Vec::with_capacity(n),
            cumulative: Vec::with_capacity(n),
            bins: PoseBins::new(config.kld_bin_xy, config.kld_bin_theta_deg.to_radians()),
            binset: BinSet::with_capacity(n),
            clusterer: Clusterer::default(),
            lineages: Lineages::new(n),
            pose_bits: Vec::with_capacity(n),
            frames: FieldScratch::with_capacity(n),
            scores: Vec::with_capacity(n),
            kld_z: standard_normal_quantile(config.kld_z),
            rng: stream_rng(ctx.trial_seed, &ctx.id),
            odom: ctx.initial_pose,
            odom_at_update: ctx.initial_pose,
            updated_once: false,
            updates: 0,
            averages: LikelihoodAverages::new(
                config.recovery_alpha_slow,
                config.recovery_alpha_fast,
                config.recovery_bias_correction,
            ),
            injected: 0,
            filter_estimate: PoseEstimate {
                pose: ctx.initial_pose,
                cov: Matrix3::zeros(),
            },
            estimate: PoseEstimate {
                pose: ctx.initial_pose,
                cov: Matrix3::zeros(),
            },
            diagnostics: Diagnostics::default(),
            config: config.clone(),
        };
        amcl.initialise(ctx.initial_pose);
        Ok(amcl)
    }

    fn initialise(&mut self, start: Pose2) {
        let n = self.config.max_particles;
        self.particles.clear();
        for _ in 0..n {
            let p = match self.config.init {
                AmclInit::Local => {
                    let mut g = || -> Real { StandardNormal.sample(&mut self.rng) };
                    Pose2 {
                        x: start.x + self.config.initial_cov_xx.sqrt() * g(),
                        y: start.y + self.config.initial_cov_yy.sqrt() * g(),
                        theta: wrap_angle(start.theta + self.config.initial_cov_aa.sqrt() * g()),
                    }
                }
                AmclInit::Global => free_pose(&self.map, &mut self.rng),
            };
            self.particles.push(p);
        }
        self.weights.clear();
        self.weights.resize(n, 1.0 / n as Real);
        self.lineages.reset(n);
        self.refresh_estimate();
        self.diagnostics.particle_count = Some(n);
        self.diagnostics.lineages = Some(n);
        self.diagnostics.injected = Some(0);
        self.diagnostics.distinct_poses =
            Some(distinct_poses(&self.particles, &mut self.pose_bits));
    }

    /// The particle poses.
    pub fn particle_poses(&self) -> &[Pose2] {
        &self.particles
    }

    /// Random poses injected at the last resampling (augmented MCL).
    pub fn injected(&self) -> usize {
        self.injected
    }

    /// Filter updates so far (scans that passed the `update_min_d` / `update_min_a` test).
    pub fn updates(&self) -> u64 {
        self.updates
    }

    fn moved_enough(&self) -> bool {
        let (a, b) = (&self.odom_at_update, &self.odom);
        (b.x - a.x).hypot(b.y - a.y) >= self.config.update_min_d
            || wrap_angle(b.theta - a.theta).abs() >= self.config.update_min_a
    }

    fn filter_update(&mut self, ranges: &[Real]) {
        // The particles stand at the odometry pose of the last update (the start pose before the
        // first one), so even the first update moves them by the odometry since then.
        let d = decompose(&self.odom_at_update, &self.odom);
        let c = &self.config;
        let alpha = [c.odom_alpha1, c.odom_alpha2, c.odom_alpha3, c.odom_alpha4];
        let sigma = noise_sigmas(alpha, d.0, d.1, d.2);
        for p in &mut self.particles {
            *p = sample(p, d, sigma, &mut self.rng);
        }
        self.updated_once = true;
        self.odom_at_update = self.odom;
        self.updates += 1;
        self.weigh(ranges);
        self.injected = 0;
        if self
            .updates
            .is_multiple_of(u64::from(self.config.resample_interval))
        {
            self.resample();
        }
        self.refresh_estimate();
        self.diagnostics.evaluations = self.weights.len() as u64;
        self.diagnostics.injected = Some(self.injected);
        self.diagnostics.distinct_poses =
            Some(distinct_poses(&self.particles, &mut self.pose_bits));
    }

    /// Multiplies each weight by the laser model's score `1 + Σ_beams p_z³` (ROS's combination;
    /// docs/estimators.md#amcl says why not the product), normalises, and updates augmented
    /// MCL's averages with the weighted mean score.
    fn weigh(&mut self, ranges: &[Real]) {
        let range_max = self.layout.range_max;
        self.ends.clear();
        for &j in &self.beams {
            let r = ranges[j];
            let a = self.layout.angle(j);
            match self.config.laser_model_type {
                LaserModel::LikelihoodField => {
                    if r.is_finite() && r < range_max {
                        self.ends.push((r * a.cos(), r * a.sin()));
                    }
                }
                LaserModel::Beam => {
                    let obs = if r.is_finite() {
                        r.min(range_max)
                    } else {
                        range_max
                    };
                    self.ends.push((a, obs));
                }
            }
        }
        match (&self.field, self.config.laser_model_type) {
            (Some(field), LaserModel::LikelihoodField) => field_scores(
                field,
                &self.particles,
                &self.offset,
                &self.ends,
                &mut self.frames,
                &mut self.scores,
            ),
            _ => {
                self.scores.clear();
                self.scores.extend(self.particles.iter().map(|p| {
                    let s = p.compose(&self.offset);
                    beam_score(&self.config, &self.map, &s, &self.ends, range_max)
                }));
            }
        }
        let mut total = 0.0;
        for (w, &score) in self.weights.iter_mut().zip(&self.scores) {
            *w *= score;
            total += *w;
        }
        if !(total.is_finite() && total > 0.0) {
            let n = self.weights.len() as Real;
            self.weights.iter_mut().for_each(|w| *w = 1.0 / n);
            self.diagnostics.weight_collapse_events += 1;
        } else {
            self.weights.iter_mut().for_each(|w| *w /= total);
        }
        self.diagnostics.neff = Some(effective_sample_size(&self.weights));
        if self.config.recovery() && total.is_finite() {
            // The weighted mean score is the filter's estimate of the scan's marginal likelihood
            // (Probabilistic Robotics Table 8.3's w_avg). Decision: ROS divides by the particle
            // count as well, which makes the averages jump when KLD changes the count.
            self.averages.update(total);
        }
    }

    /// KLD-sampling with random injection (ROS `pf_update_resample`): draws particles
    /// independently by weight (or, with probability `max(0, 1 − w_fast/w_slow)`, uniformly in
    /// free space) until the count reaches the KLD bound of the bins occupied so far.
    fn resample(&mut self) {
        let c = &self.config;
        let w_diff = if c.recovery() {
            self.averages.injection_probability()
        } else {
            0.0
        };
        self.cumulative.clear();
        let mut acc = 0.0;
        for &w in &self.weights {
            acc += w;
            self.cumulative.push(acc);
        }
        let last = self.particles.len() - 1;
        let field = match c.laser_model_type {
            LaserModel::LikelihoodField => self.field.as_deref(),
            LaserModel::Beam => None,
        };
        let range_max = self.layout.range_max;
        // The scan score of a sensor-guided injection candidate (`recovery_candidates`).
        let score =
            |p: &Pose2| pose_score(field, c, &self.map, &self.offset, &self.ends, range_max, p);
        self.scratch.clear();
        self.binset.clear();
        self.lineages.begin();
        while self.scratch.len() < c.max_particles {
            let p = if w_diff > 0.0 && self.rng.random::<Real>() < w_diff {
                self.injected += 1;
                self.lineages.push_new();
                let mut best = free_pose(&self.map, &mut self.rng);
                if c.recovery_candidates > 1 {
                    let mut best_score = score(&best);
                    for _ in 1..c.recovery_candidates {
                        let q = free_pose(&self.map, &mut self.rng);
                        let s = score(&q);
                        if s > best_score {
                            (best, best_score) = (q, s);
                        }
                    }
                }
                best
            } else {
                let r = self.rng.random::<Real>() * acc;
                let i = self.cumulative.partition_point(|&x| x <= r).min(last);
                self.lineages.push_copy(i);
                self.particles[i]
            };
            self.scratch.push(p);
            let k = self.binset.insert(self.bins.key(&p));
            if self.scratch.len()
                >= kld_limit(k, c.kld_err, self.kld_z, c.min_particles, c.max_particles)
            {
                break;
            }
        }
        std::mem::swap(&mut self.particles, &mut self.scratch);
        self.lineages.finish();
        self.diagnostics.resamplings += 1;
        self.diagnostics.lineages = Some(self.lineages.surviving());
        let n = self.particles.len();
        self.weights.clear();
        self.weights.resize(n, 1.0 / n as Real);
        self.diagnostics.particle_count = Some(n);
    }

    fn refresh_estimate(&mut self) {
        let stats = self
            .clusterer
            .cluster(&self.particles, &self.weights, &self.bins);
        self.filter_estimate = PoseEstimate {
            pose: stats.best.mean,
            cov: stats.best.cov,
        };
    }
}

/// `max_beams` beam indices spread evenly over `beams` (ROS: every `(beams − 1)/(max − 1)`-th),
/// all of them if there are fewer.
fn subsample(beams: usize, max_beams: usize) -> Vec<usize> {
    if beams <= max_beams {
        return (0..beams).collect();
    }
    let step = (beams - 1) as Real / (max_beams - 1) as Real;
    (0..max_beams)
        .map(|k| ((k as Real * step).round() as usize).min(beams - 1))
        .collect()
}

/// A pose uniform over the map's free cells (rejection sampling; after [`FREE_POSE_TRIES`]
/// misses, the first free cell at or after a random one), heading uniform.
fn free_pose(map: &OccupancyMap, rng: &mut SimRng) -> Pose2 {
    let (w, h) = map.dims();
    let res = map.resolution();
    let o = map.origin();
    let theta = wrap_angle(rng.random_range(-std::f64::consts::PI..std::f64::consts::PI));
    for _ in 0..FREE_POSE_TRIES {
        let x = o[0] + rng.random::<Real>() * w as Real * res;
        let y = o[1] + rng.random::<Real>() * h as Real * res;
        if let Some((i, j)) = map.cell(x, y)
            && map.is_free(i, j)
        {
            return Pose2 { x, y, theta };
        }
    }
    let start = rng.random_range(0..w * h);
    let k = (0..w * h)
        .map(|d| (start + d) % (w * h))
        .find(|&k| map.cells()[k] == OccupancyMap::FREE)
        .unwrap_or(start);
    let c = map.cell_center(k % w, k / w);
    Pose2 {
        x: c[0],
        y: c[1],
        theta,
    }
}

impl Estimator for Amcl {
    fn step(&mut self, frame: &SensorFrame) {
        self.diagnostics.evaluations = 0;
        self.diagnostics.neff = None;
        self.odom = self.motion.predict(&self.odom, &frame.control, frame.dt);
        if let Some(scan) = &frame.lidar
            && scan.ranges.len() == self.layout.beams
            && (!self.updated_once || self.moved_enough())
        {
            self.filter_update(&scan.ranges);
        }
        // The filter's pose carried forward by the odometry since its last update (what ROS
        // publishes through the odom → map transform).
        let since = self.odom_at_update.inverse().compose(&self.odom);
        self.estimate = PoseEstimate {
            pose: self.filter_estimate.pose.compose(&since),
            cov: self.filter_estimate.cov,
        };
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
                .zip(self.weights.iter().copied()),
        );
    }

    fn likelihood_field(&self) -> Option<&LikelihoodField> {
        self.field.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beams_are_spread_over_the_whole_scan() {
        assert_eq!(subsample(5, 30), vec![0, 1, 2, 3, 4]);
        let b = subsample(360, 30);
        assert_eq!((b.len(), b[0], b[29]), (30, 0, 359));
        assert!(b.windows(2).all(|w| w[1] > w[0]));
    }
}
