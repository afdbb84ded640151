//! The batch-optimal reference (`smoother`, docs/estimators.md#smoother): after the run, nonlinear
//! least squares over every pose at an evaluation step and every landmark, in known-association
//! mode. It is **offline**: it sees the whole run before it answers, so it is the reference a
//! filter's error is read against, not a competitor (the floor only where its noise model is the
//! robot's, docs/estimators.md#smoother).

mod graph;
mod layout;
mod marginals;
mod residuals;
mod solve;

pub use graph::{FactorGraph, GraphBuilder, LandmarkFactor, ODOMETRY_FLOOR, OdometryFactor};
pub use solve::{ObservationModel, Solution, SolveError, SolveSettings, cost, solve};

use crate::{DeadReckoning, Estimator, EstimatorContext, EstimatorError};
use marginals::SelectedInverse;
use nalgebra::{Matrix2, Matrix3};
use serde::{Deserialize, Serialize};
use swarmslam_core::{LandmarkEstimate, PoseEstimate, Real, SensorFrame};

/// `kind = "smoother"`: Levenberg–Marquardt settings and whether to compute marginals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SmootherConfig {
    /// Most linearisations (default 1000).
    pub max_iterations: u32,
    /// Stop once a step lowers the cost by less than this fraction of it (default 1e-12).
    pub relative_tolerance: Real,
    /// Report each pose's and landmark's marginal covariance (selected inversion of the
    /// information matrix at the optimum); off, the covariances are zero and NEES is meaningless
    /// (default true).
    pub covariances: bool,
    /// σ_v the odometry factors are weighted with, m/s, instead of the scenario's odometry
    /// model (its speed-proportional term dropped), as the filters' `q_sigma_v`. Default: the
    /// scenario's, which is optimal only if the odometry sensor's noise is the whole motion error.
    pub q_sigma_v: Option<Real>,
    /// σ_w the odometry factors are weighted with, rad (bicycle steering) or rad/s (yaw rate),
    /// instead of the scenario's, as the filters' `q_sigma_w`.
    pub q_sigma_w: Option<Real>,
}

impl Default for SmootherConfig {
    fn default() -> Self {
        let s = SolveSettings::default();
        Self {
            max_iterations: s.max_iterations,
            relative_tolerance: s.relative_tolerance,
            covariances: true,
            q_sigma_v: None,
            q_sigma_w: None,
        }
    }
}

impl SmootherConfig {
    /// Checks the parameters.
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the field.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        if self.max_iterations == 0 {
            return Err(EstimatorError::InvalidParameter {
                field: "max_iterations".into(),
                message: "must be at least 1".into(),
            });
        }
        for (field, v) in [("q_sigma_v", self.q_sigma_v), ("q_sigma_w", self.q_sigma_w)] {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0)
            {
                return Err(EstimatorError::InvalidParameter {
                    field: field.into(),
                    message: format!("must be a positive finite standard deviation, got {v}"),
                });
            }
        }
        if !(self.relative_tolerance.is_finite() && self.relative_tolerance >= 0.0) {
            return Err(EstimatorError::InvalidParameter {
                field: "relative_tolerance".into(),
                message: format!(
                    "must be a non-negative number, got {}",
                    self.relative_tolerance
                ),
            });
        }
        Ok(())
    }
}

/// `ctx` with the odometry noise the factors are weighted with: `config`'s `q_sigma_*` where set.
fn weighted(ctx: &EstimatorContext, config: &SmootherConfig) -> EstimatorContext {
    let mut ctx = ctx.clone();
    ctx.control_noise = ctx
        .control_noise
        .with_constant(config.q_sigma_v, config.q_sigma_w);
    ctx
}

/// The full-SLAM smoother: records the run's factor graph step by step ([`GraphBuilder`]),
/// reports dead reckoning while the run lasts, and solves the graph in [`Estimator::finish`].
#[derive(Clone, Debug)]
pub struct Smoother {
    id: String,
    config: SmootherConfig,
    model: ObservationModel,
    builder: GraphBuilder,
    online: DeadReckoning,
    landmarks: Vec<LandmarkEstimate>,
    solution: Option<Solution>,
}

impl Smoother {
    /// Starts an empty graph at the context's initial pose.
    ///
    /// # Errors
    /// [`EstimatorError::MissingSensor`] without a landmark detector, or an invalid config.
    pub fn new(config: &SmootherConfig, ctx: &EstimatorContext) -> Result<Self, EstimatorError> {
        config.validate()?;
        let sensor = ctx
            .landmark_sensor
            .ok_or_else(|| EstimatorError::MissingSensor {
                estimator: ctx.id.clone(),
                sensor: "sensors.landmarks".into(),
            })?;
        for (field, sigma) in [("sigma_r", sensor.sigma_r), ("sigma_b", sensor.sigma_b)] {
            if !(sigma.is_finite() && sigma > 0.0) {
                return Err(EstimatorError::InvalidParameter {
                    field: format!("sensors.landmarks.{field}"),
                    message: format!(
                        "the smoother weights each observation by 1/σ², so it needs a noisy \
                         detector (σ > 0), got {sigma}"
                    ),
                });
            }
        }
        Ok(Self {
            id: ctx.id.clone(),
            config: config.clone(),
            model: ObservationModel {
                sigma_r: sensor.sigma_r,
                sigma_b: sensor.sigma_b,
                mount: ctx.sensor_offset,
            },
            builder: GraphBuilder::new(&weighted(ctx, config)),
            online: DeadReckoning::new(ctx),
            landmarks: Vec::new(),
            solution: None,
        })
    }

    /// The solution of the last [`Estimator::finish`], if it ran.
    pub fn solution(&self) -> Option<&Solution> {
        self.solution.as_ref()
    }

    /// The graph recorded so far.
    pub fn graph(&self) -> &FactorGraph {
        self.builder.graph()
    }
}

impl Estimator for Smoother {
    fn step(&mut self, frame: &SensorFrame) {
        self.online.step(frame);
        self.builder.step(frame);
    }

    fn pose(&self) -> PoseEstimate {
        self.online.pose()
    }

    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        self.landmarks.clone()
    }

    fn finish(&mut self) -> Result<Option<Vec<PoseEstimate>>, EstimatorError> {
        let graph = self.builder.graph();
        let settings = SolveSettings {
            max_iterations: self.config.max_iterations,
            relative_tolerance: self.config.relative_tolerance,
            ..SolveSettings::default()
        };
        let (solution, factor) =
            solve::solve_with_factor(graph, &self.model, &settings).map_err(|e| {
                EstimatorError::Failed {
                    estimator: self.id.clone(),
                    message: e.to_string(),
                }
            })?;
        if !solution.converged {
            // A reference short of its optimum would pass for the optimum it is not.
            return Err(EstimatorError::Failed {
                estimator: self.id.clone(),
                message: format!(
                    "Levenberg–Marquardt did not converge in max_iterations = {} (cost {:.6e} → \
                     {:.6e}, still falling by more than relative_tolerance = {:e}); raise \
                     max_iterations",
                    solution.iterations,
                    solution.initial_cost,
                    solution.final_cost,
                    self.config.relative_tolerance
                ),
            });
        }
        let marginals = if self.config.covariances {
            factor
                .as_ref()
                .and_then(|(layout, chol)| Some((layout, SelectedInverse::new(chol.l())?)))
        } else {
            None
        };
        let pose_cov = |i: usize| match &marginals {
            Some((layout, sel)) if i > 0 => sel.block::<3>(layout.pose_start[i]),
            _ => Matrix3::zeros(),
        };
        let landmark_cov = |l: usize| match &marginals {
            Some((layout, sel)) => sel.block::<2>(layout.landmark_start[l]),
            None => Matrix2::zeros(),
        };
        let estimates = solution
            .poses
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, p)| PoseEstimate {
                pose: *p,
                cov: pose_cov(i),
            })
            .collect();
        self.landmarks = solution
            .landmarks
            .iter()
            .zip(&graph.landmark_ids)
            .enumerate()
            .map(|(l, (m, &id))| LandmarkEstimate {
                id: Some(id),
                mean: *m,
                cov: landmark_cov(l),
            })
            .collect();
        self.landmarks.sort_by_key(|l| l.id);
        self.solution = Some(solution);
        Ok(Some(estimates))
    }
}

#[cfg(test)]
mod tests;
