//! [`solve`]: Levenberg–Marquardt on a [`FactorGraph`], the normal equations factored by a sparse
//! Cholesky decomposition (`nalgebra-sparse`) in the smoother's elimination order (`layout.rs`).

use super::graph::FactorGraph;
use super::layout::{BlockPair, Layout};
use super::residuals::{Linearised, linearise};
use nalgebra::{DVector, Matrix2};
use nalgebra_sparse::factorization::{CscCholesky, CscSymbolicCholesky};
use swarmslam_core::{Point2, Pose2, Real, wrap_angle};

/// When Levenberg–Marquardt stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveSettings {
    /// Most linearisations.
    pub max_iterations: u32,
    /// Stop once an accepted step lowers the cost by less than this fraction of it.
    pub relative_tolerance: Real,
    /// The damping λ of the first step (the Marquardt term is `λ·diag(JᵀΩJ)`).
    pub initial_lambda: Real,
}

impl Default for SolveSettings {
    fn default() -> Self {
        Self {
            max_iterations: 1000,
            relative_tolerance: 1e-12,
            initial_lambda: 1e-4,
        }
    }
}

/// The sensor model of the observation factors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObservationModel {
    /// Range noise σ_r, metres.
    pub sigma_r: Real,
    /// Bearing noise σ_b, radians.
    pub sigma_b: Real,
    /// The sensor mount in the robot frame.
    pub mount: Pose2,
}

/// The optimum and how it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The pose nodes (node 0 as given).
    pub poses: Vec<Pose2>,
    /// The landmark variables.
    pub landmarks: Vec<Point2>,
    /// `½ Σ eᵀΩe` at the initial values.
    pub initial_cost: Real,
    /// `½ Σ eᵀΩe` at the solution (GTSAM's `graph.error(values)`).
    pub final_cost: Real,
    /// Linearisations performed.
    pub iterations: u32,
    /// True if the relative tolerance was met before the iteration limit.
    pub converged: bool,
}

/// Why a solve failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A residual or Jacobian was not finite (e.g. a landmark on the sensor).
    #[error("the cost is not finite at iteration {iteration}")]
    NotFinite {
        /// The linearisation it happened at.
        iteration: u32,
    },
    /// The damped normal equations stayed indefinite for every damping tried.
    #[error("the normal equations could not be factored (damping reached {lambda:e})")]
    Indefinite {
        /// The last damping tried.
        lambda: Real,
    },
}

/// The normal equations `H δ = −g` of one linearisation.
pub(crate) struct Normal {
    /// CSC values of `H = JᵀΩJ` (pattern of [`Layout::pattern`]).
    pub h: Vec<Real>,
    /// `g = JᵀΩe`.
    pub g: DVector<Real>,
    /// `½ Σ eᵀΩe`.
    pub cost: Real,
}

/// Adds one factor's `JᵀΩJ` and `JᵀΩe` into `n`.
fn accumulate(layout: &Layout, blocks: &BlockPair, lin: &Linearised, n: &mut Normal) {
    let dim = lin.dim;
    for (ia, a) in blocks.iter().enumerate() {
        let Some((sa, da)) = *a else { continue };
        for i in 0..da {
            let mut gi = 0.0;
            for k in 0..dim {
                gi += lin.jacobian(ia, k, i) * lin.weighted_error[k];
            }
            n.g[sa + i] += gi;
        }
        for (ib, b) in blocks.iter().enumerate() {
            let Some((sb, db)) = *b else { continue };
            for c in 0..db {
                let at = layout.position(sa, sb, 0, c);
                for r in 0..da {
                    let mut v = 0.0;
                    for k in 0..dim {
                        for l in 0..dim {
                            v +=
                                lin.jacobian(ia, k, r) * lin.omega[(k, l)] * lin.jacobian(ib, l, c);
                        }
                    }
                    n.h[at + r] += v;
                }
            }
        }
    }
}

/// Linearises every factor of `graph` at `(poses, landmarks)` into `n`.
pub(crate) fn build_normal(
    graph: &FactorGraph,
    model: &ObservationModel,
    layout: &Layout,
    poses: &[Pose2],
    landmarks: &[Point2],
    n: &mut Normal,
) {
    n.h.iter_mut().for_each(|v| *v = 0.0);
    n.g.fill(0.0);
    n.cost = 0.0;
    let omega_z = observation_information(model);
    for (k, blocks) in layout.factor_blocks(graph).enumerate() {
        let lin = linearise(graph, model, &omega_z, poses, landmarks, k);
        n.cost += lin.cost;
        accumulate(layout, &blocks, &lin, n);
    }
}

/// `Ω = diag(1/σ_r², 1/σ_b²)`.
pub(crate) fn observation_information(model: &ObservationModel) -> Matrix2<Real> {
    Matrix2::new(model.sigma_r.powi(-2), 0.0, 0.0, model.sigma_b.powi(-2))
}

/// `½ Σ eᵀΩe` of every factor at `(poses, landmarks)`.
pub fn cost(
    graph: &FactorGraph,
    model: &ObservationModel,
    poses: &[Pose2],
    landmarks: &[Point2],
) -> Real {
    let omega_z = observation_information(model);
    (0..graph.odometry.len() + graph.observations.len())
        .map(|k| linearise(graph, model, &omega_z, poses, landmarks, k).cost)
        .sum()
}

/// `(poses, landmarks)` moved by `δ` (additive in x, y, θ; the heading wrapped).
fn retract(
    layout: &Layout,
    poses: &[Pose2],
    landmarks: &[Point2],
    delta: &DVector<Real>,
    out_poses: &mut [Pose2],
    out_landmarks: &mut [Point2],
) {
    for (i, (p, out)) in poses.iter().zip(out_poses.iter_mut()).enumerate() {
        *out = if i == 0 {
            *p
        } else {
            let s = layout.pose_start[i];
            Pose2::new(
                p.x + delta[s],
                p.y + delta[s + 1],
                wrap_angle(p.theta + delta[s + 2]),
            )
        };
    }
    for (l, (m, out)) in landmarks.iter().zip(out_landmarks.iter_mut()).enumerate() {
        let s = layout.landmark_start[l];
        *out = Point2::new(m.x + delta[s], m.y + delta[s + 1]);
    }
}

/// Solves `graph` from its initial values by Levenberg–Marquardt: each iteration linearises
/// every factor, factors `JᵀΩJ + λ·diag(JᵀΩJ)` by sparse Cholesky (symbolic analysis once, in the
/// smoother's elimination order: pose nodes in time order, each landmark after the last node
/// that sees it), and accepts the step if it lowers the cost (then λ ÷ 10),
/// else retries it with λ × 10. Node 0 is fixed.
///
/// # Errors
/// [`SolveError`] if the cost is not finite or the equations cannot be factored.
pub fn solve(
    graph: &FactorGraph,
    model: &ObservationModel,
    settings: &SolveSettings,
) -> Result<Solution, SolveError> {
    solve_with_factor(graph, model, settings).map(|(s, _)| s)
}

/// The layout of a solve and the Cholesky factor of `JᵀΩJ` at its solution.
pub(crate) type Factored = (Layout, CscCholesky<Real>);

/// [`solve`], also returning the layout and the Cholesky factor of the undamped `JᵀΩJ` at the
/// solution (for the marginals; `None` without free variables or if it is singular there).
pub(crate) fn solve_with_factor(
    graph: &FactorGraph,
    model: &ObservationModel,
    settings: &SolveSettings,
) -> Result<(Solution, Option<Factored>), SolveError> {
    let layout = Layout::new(graph);
    let mut poses = graph.poses.clone();
    let mut landmarks = graph.landmarks.clone();
    let initial_cost = cost(graph, model, &poses, &landmarks);
    if !initial_cost.is_finite() {
        return Err(SolveError::NotFinite { iteration: 0 });
    }
    let mut solution = Solution {
        poses: Vec::new(),
        landmarks: Vec::new(),
        initial_cost,
        final_cost: initial_cost,
        iterations: 0,
        converged: true,
    };
    if layout.dim == 0 {
        solution.poses = poses;
        solution.landmarks = landmarks;
        return Ok((solution, None));
    }
    let symbolic = CscSymbolicCholesky::factor(layout.pattern.clone());
    let mut normal = Normal {
        h: vec![0.0; layout.pattern.nnz()],
        g: DVector::zeros(layout.dim),
        cost: 0.0,
    };
    let mut damped = normal.h.clone();
    let mut chol: Option<CscCholesky<Real>> = None;
    let mut trial_poses = poses.clone();
    let mut trial_landmarks = landmarks.clone();
    let mut lambda = settings.initial_lambda;
    let mut current = initial_cost;
    solution.converged = false;
    while solution.iterations < settings.max_iterations {
        solution.iterations += 1;
        build_normal(graph, model, &layout, &poses, &landmarks, &mut normal);
        if !normal.cost.is_finite() {
            return Err(SolveError::NotFinite {
                iteration: solution.iterations,
            });
        }
        let mut accepted = false;
        while lambda < MAX_LAMBDA {
            damped.copy_from_slice(&normal.h);
            for &d in &layout.diagonal {
                damped[d] += lambda * normal.h[d].max(MIN_DIAGONAL);
            }
            let factored = match chol.as_mut() {
                Some(c) => c.refactor(&damped).is_ok(),
                None => CscCholesky::factor_numerical(symbolic.clone(), &damped)
                    .map(|c| chol = Some(c))
                    .is_ok(),
            };
            let Some(c) = chol.as_ref().filter(|_| factored) else {
                lambda *= 10.0;
                continue;
            };
            let delta = -c.solve(&normal.g).column(0).into_owned();
            retract(
                &layout,
                &poses,
                &landmarks,
                &delta,
                &mut trial_poses,
                &mut trial_landmarks,
            );
            let trial = cost(graph, model, &trial_poses, &trial_landmarks);
            if trial.is_finite() && trial <= current {
                let decrease = current - trial;
                std::mem::swap(&mut poses, &mut trial_poses);
                std::mem::swap(&mut landmarks, &mut trial_landmarks);
                current = trial;
                lambda = (lambda / 10.0).max(MIN_LAMBDA);
                accepted = true;
                solution.converged = decrease <= settings.relative_tolerance * current;
                break;
            }
            lambda *= 10.0;
        }
        if chol.is_none() {
            return Err(SolveError::Indefinite { lambda });
        }
        if !accepted {
            // No damping lowers the cost: the values are a minimum to working precision.
            solution.converged = true;
        }
        if !accepted || solution.converged {
            break;
        }
    }
    // The undamped factor at the solution, for the marginals.
    build_normal(graph, model, &layout, &poses, &landmarks, &mut normal);
    let factor = chol.and_then(|mut c| c.refactor(&normal.h).ok().map(|()| c));
    solution.poses = poses;
    solution.landmarks = landmarks;
    solution.final_cost = current;
    Ok((solution, factor.map(|f| (layout, f))))
}

/// Damping bounds, and the floor of a diagonal entry in the Marquardt term.
const MIN_LAMBDA: Real = 1e-12;
const MAX_LAMBDA: Real = 1e12;
const MIN_DIAGONAL: Real = 1e-9;
