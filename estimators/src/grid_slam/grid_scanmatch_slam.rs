//! Grid-based scan-matching SLAM without odometry (`grid_scanmatch_slam`, docs/estimators.md#grid_scanmatch_slam,
//! P4, D26).
//!
//! Sensor mount: not modelled; a non-zero `sensors.offset` is refused at build time
//! ([`crate::EstimatorError::UnsupportedSensorOffset`]) rather than run biased.

use super::{OccupancyGrid, ScanFitness};
use crate::optim::{
    AnyOptimiser, Bounds, FaConfig, Fitness, Optimiser, OptimiserConfig, PsoConfig, Start,
};
use crate::{Diagnostics, Estimator, EstimatorContext, EstimatorError};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use swarmslam_core::{LidarScan, Pose2, PoseEstimate, SensorFrame, SimRng, stream_rng, wrap_angle};

/// The swarm that minimises the scan-matching objective.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GridOptimizer {
    /// Particle swarm optimisation (docs/estimators.md#pso).
    #[default]
    Pso,
    /// Firefly algorithm (docs/estimators.md#fa).
    Fa,
}

/// `kind = "grid_scanmatch_slam"` parameters (docs/estimators.md#grid_scanmatch_slam; defaults P4's and D26).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridScanMatchConfig {
    /// Cell size c_s, metres. Default: 0.02.
    pub cell_size: f64,
    /// Map extent `[x_min, y_min, x_max, y_max]`, metres; `None` = the initial pose ± 10 m
    /// (**Decision**). Default: none.
    pub extent: Option<[f64; 4]>,
    /// Smallest valid range, metres. Default: 0.03 (UTM-30LX).
    pub range_min: f64,
    /// Largest valid range, metres. Default: 30.
    pub range_max: f64,
    /// Search half-width of δx and δy, metres. Default: 0.10 (D26).
    pub bound_xy: f64,
    /// Search half-width of δθ, radians. Default: 0.10 (D26).
    pub bound_theta: f64,
    /// `optimizer = "pso" | "fa"`. Default: pso.
    pub optimizer: GridOptimizer,
    /// Swarm size m. Default: 100.
    pub agents: usize,
    /// Iterations K per scan. Default: 500.
    pub iterations: usize,
    /// PSO parameters (P4: w = 0.729, c1 = c2 = 1.4955).
    pub pso: PsoConfig,
    /// FA parameters (P4: β0 = 0.2, γ = 6.5, α = U(0,1)).
    pub fa: FaConfig,
    /// Mark a `(2k+1)²` neighbourhood per endpoint. Default: 0 (faithful to P4).
    pub dilate: usize,
    /// Seed agent 0 at z = 0 (others uniform). Default: false.
    pub seed_zero: bool,
}

impl Default for GridScanMatchConfig {
    fn default() -> Self {
        Self {
            cell_size: 0.02,
            extent: None,
            range_min: 0.03,
            range_max: 30.0,
            bound_xy: 0.10,
            bound_theta: 0.10,
            optimizer: GridOptimizer::Pso,
            agents: 100,
            iterations: 500,
            pso: PsoConfig::default(),
            fa: FaConfig::default(),
            dilate: 0,
            seed_zero: false,
        }
    }
}

/// Largest number of grid cells (10⁸ bytes).
pub const MAX_GRID_CELLS: f64 = 1e8;

impl GridScanMatchConfig {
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
        for (k, v) in [
            ("cell_size", self.cell_size),
            ("range_max", self.range_max),
            ("bound_xy", self.bound_xy),
            ("bound_theta", self.bound_theta),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(k, format!("must be finite and > 0, got {v}"));
            }
        }
        if !(self.range_min.is_finite() && (0.0..self.range_max).contains(&self.range_min)) {
            return bad(
                "range_min",
                format!("must be in [0, range_max), got {}", self.range_min),
            );
        }
        if let Some(e) = self.extent {
            if !(e.iter().all(|v| v.is_finite()) && e[2] > e[0] && e[3] > e[1]) {
                return bad(
                    "extent",
                    format!("must be finite with x_max > x_min, y_max > y_min, got {e:?}"),
                );
            }
            let cells =
                ((e[2] - e[0]) / self.cell_size).ceil() * ((e[3] - e[1]) / self.cell_size).ceil();
            if cells > MAX_GRID_CELLS {
                return bad(
                    "extent",
                    format!("{cells} cells exceed the limit of {MAX_GRID_CELLS}"),
                );
            }
        } else if (20.0 / self.cell_size).powi(2) > MAX_GRID_CELLS {
            return bad(
                "cell_size",
                format!("too small for the default 20 m extent: {}", self.cell_size),
            );
        }
        if self.agents == 0 {
            return bad("agents", "must be ≥ 1".into());
        }
        if self.iterations == 0 {
            return bad("iterations", "must be ≥ 1".into());
        }
        self.optimiser_config()
            .validate()
            .map_err(|e| EstimatorError::InvalidParameter {
                field: match self.optimizer {
                    GridOptimizer::Pso => "pso".into(),
                    GridOptimizer::Fa => "fa".into(),
                },
                message: e.to_string(),
            })
    }

    fn optimiser_config(&self) -> OptimiserConfig {
        match self.optimizer {
            GridOptimizer::Pso => OptimiserConfig::Pso(self.pso.clone()),
            GridOptimizer::Fa => OptimiserConfig::Fa(self.fa.clone()),
        }
    }
}

/// Scan-matching SLAM on a binary grid: each scan's pose increment `z = (δx, δy, δθ)` (world
/// frame, odometry not used, per P4) minimises the fraction of valid beam endpoints on empty
/// cells; then the endpoints at the new pose are marked.
///
/// The first scan is placed at the context's initial pose (map frame = world frame). The swarm is
/// re-started for every scan (fresh uniform start in the box); all buffers are allocated once.
#[derive(Clone, Debug)]
pub struct GridScanMatchSlam {
    config: GridScanMatchConfig,
    grid: OccupancyGrid,
    pose: Pose2,
    optimiser: AnyOptimiser,
    /// Valid beam endpoints of the current scan, robot frame (reused).
    beams: Vec<[f64; 2]>,
    start: Vec<f64>,
    rng: SimRng,
    started: bool,
    last_cost: Option<f64>,
    diagnostics: Diagnostics,
}

impl GridScanMatchSlam {
    /// Builds the estimator.
    ///
    /// # Errors
    /// Invalid parameters, [`EstimatorError::MissingSensor`] without a lidar, or
    /// [`EstimatorError::UnsupportedSensorOffset`] for a non-zero `sensors.offset` (scan points
    /// are projected from the robot pose: a mounted lidar would bias the map and the matching).
    pub fn new(
        config: &GridScanMatchConfig,
        ctx: &EstimatorContext,
    ) -> Result<Self, EstimatorError> {
        config.validate()?;
        ctx.require_zero_sensor_offset("grid_scanmatch_slam")?;
        let layout = ctx
            .lidar_layout
            .as_ref()
            .ok_or_else(|| EstimatorError::MissingSensor {
                estimator: ctx.id.clone(),
                sensor: "sensors.lidar".into(),
            })?;
        let p = ctx.initial_pose;
        let e = config
            .extent
            .unwrap_or([p.x - 10.0, p.y - 10.0, p.x + 10.0, p.y + 10.0]);
        let (bxy, bth) = (config.bound_xy, config.bound_theta);
        let bounds = Bounds::symmetric(&[bxy, bxy, bth]).map_err(|err| {
            EstimatorError::InvalidParameter {
                field: "bound_xy".into(),
                message: err.to_string(),
            }
        })?;
        let optimiser = config
            .optimiser_config()
            .build(config.agents, bounds)
            .map_err(|err| EstimatorError::InvalidParameter {
                field: "agents".into(),
                message: err.to_string(),
            })?;
        Ok(Self {
            grid: OccupancyGrid::new(e[0], e[1], e[2], e[3], config.cell_size),
            config: config.clone(),
            pose: p,
            optimiser,
            beams: Vec::with_capacity(layout.beams),
            start: vec![0.0; 3 * config.agents],
            rng: stream_rng(ctx.trial_seed, &ctx.id),
            started: false,
            last_cost: None,
            diagnostics: Diagnostics::default(),
        })
    }

    /// The map.
    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }

    /// `f(z*)` of the last matched scan.
    pub fn last_cost(&self) -> Option<f64> {
        self.last_cost
    }

    /// The objective `f(z)` of `scan` at the increment `z = (δx, δy, δθ)` from the current pose,
    /// against the current map: what the swarm would score for `z` if `scan` were the next scan.
    ///
    /// A probe for studies of the objective (P4's f(z*) against f at the true increment); it
    /// projects the scan's endpoints into a fresh vector, so it is not for hot loops.
    pub fn cost_at(&self, scan: &LidarScan, z: [f64; 3]) -> f64 {
        let mut points = Vec::with_capacity(scan.ranges.len());
        push_endpoints(&self.config, scan, &mut points);
        let mut f = ScanFitness {
            grid: &self.grid,
            pose: [self.pose.x, self.pose.y, self.pose.theta],
            points: &points,
        };
        f.eval(&z)
    }

    fn mark(&mut self) {
        let (x, y) = (self.pose.x, self.pose.y);
        let (s, c) = self.pose.theta.sin_cos();
        for p in &self.beams {
            let (px, py) = (x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]);
            self.grid.mark(px, py, self.config.dilate);
        }
    }

    fn match_scan(&mut self) {
        let fitness_pose = [self.pose.x, self.pose.y, self.pose.theta];
        let mut f = ScanFitness {
            grid: &self.grid,
            pose: fitness_pose,
            points: &self.beams,
        };
        let start = if self.config.seed_zero {
            let b = self.optimiser.population().bounds().clone();
            for (i, x) in self.start.chunks_exact_mut(3).enumerate() {
                if i == 0 {
                    x.fill(0.0);
                } else {
                    b.sample(&mut self.rng, x);
                }
            }
            Start::Positions(&self.start)
        } else {
            Start::Uniform
        };
        let ok = self
            .optimiser
            .start(start, self.config.iterations, &mut f, &mut self.rng)
            .is_ok();
        let mut ok = ok;
        while ok && !self.optimiser.is_finished() {
            ok = self.optimiser.iterate(&mut f, &mut self.rng).is_ok();
        }
        let pop = self.optimiser.population();
        // The population counts evaluations since its last `start`, i.e. this scan's match.
        self.diagnostics.evaluations = pop.evaluations();
        if !ok {
            // Internal: the optimiser was validated at build time; keep the pose unchanged.
            return;
        }
        let z = pop.best_position();
        self.last_cost = Some(pop.best_cost());
        self.pose = Pose2 {
            x: self.pose.x + z[0],
            y: self.pose.y + z[1],
            theta: wrap_angle(self.pose.theta + z[2]),
        };
    }
}

/// Appends the robot-frame endpoints of `scan`'s valid beams (range in
/// `[range_min, range_max]`) to `out`.
fn push_endpoints(config: &GridScanMatchConfig, scan: &LidarScan, out: &mut Vec<[f64; 2]>) {
    let (lo, hi) = (config.range_min, config.range_max);
    for (j, &d) in scan.ranges.iter().enumerate() {
        if d.is_finite() && (lo..=hi).contains(&d) {
            out.push(ScanFitness::beam_point(d, scan.layout.angle(j)));
        }
    }
}

impl Estimator for GridScanMatchSlam {
    fn step(&mut self, frame: &SensorFrame) {
        self.diagnostics.evaluations = 0;
        let Some(scan) = &frame.lidar else {
            return;
        };
        self.beams.clear();
        push_endpoints(&self.config, scan, &mut self.beams);
        if self.started {
            self.match_scan();
        }
        self.started = true;
        self.mark();
    }

    fn pose(&self) -> PoseEstimate {
        PoseEstimate {
            pose: self.pose,
            cov: Matrix3::zeros(),
        }
    }

    fn diagnostics(&self) -> Diagnostics {
        self.diagnostics
    }

    fn occupancy(&self) -> Option<&OccupancyGrid> {
        Some(&self.grid)
    }
}
