//! [`Episode`]: one episode's simulation, estimator, task state and the held sensor readings.

use crate::gym::belief::Belief;
use crate::gym::initial::InitialSensors;
use crate::gym::registry::TaskParams;
use crate::gym::tasks::{StepContext, TaskSetup, TaskState, TaskStep};
use crate::gym::{EnvError, TaskKind};
use crate::trial_setup::{SetupError, TrialSetup};
use std::sync::OnceLock;
use swarmslam_core::{Control, Point2, Pose2, PoseEstimate};
use swarmslam_estimators::{Estimator, EstimatorConfig};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Simulation, StepStatus};

/// What an [`Episode`] is built from (fixed for the environment's lifetime).
pub(crate) struct EpisodeConfig<'a> {
    /// The task.
    pub kind: TaskKind,
    /// Its resolved parameters.
    pub params: &'a TaskParams,
    /// The physical sections of the scenario.
    pub sim: &'a SimConfig,
    /// The estimator run in the loop, if any.
    pub estimator: Option<&'a EstimatorConfig>,
    /// Capacity reserved for the trails (the episode length limit, at most [`MAX_TRAIL`]), so
    /// stepping never reallocates.
    pub trail_capacity: usize,
}

/// Most points a trail keeps: a full trail drops every other point, so it always spans the whole
/// episode at a resolution that halves each time it fills.
pub(crate) const MAX_TRAIL: usize = 4096;

/// Appends `p` to a trail, first halving it (in place, no allocation) when it is full.
fn push_decimated(trail: &mut Vec<Point2>, p: Point2) {
    if trail.len() == trail.capacity() {
        let mut k = 0;
        trail.retain(|_| {
            k += 1;
            k % 2 == 1
        });
    }
    trail.push(p);
}

/// One episode in progress.
pub(crate) struct Episode {
    /// The episode's seed (the simulation's trial seed).
    pub seed: u64,
    /// The simulation.
    pub sim: Simulation,
    /// The estimator in the loop.
    pub estimator: Option<Box<dyn Estimator>>,
    /// Its estimate after the latest frame.
    pub estimate: Option<PoseEstimate>,
    /// Its whole belief and the latest landmark observations (the active-SLAM tasks, when an
    /// estimator runs).
    pub belief: Option<Belief>,
    /// The task's state.
    pub task: TaskState,
    /// Ranges of the latest lidar scan, metres (`INFINITY` = invalid); the t = 0 scan at first.
    pub lidar: Vec<f64>,
    /// True sensor pose when the latest scan was taken (for drawing the hits).
    pub lidar_pose: Pose2,
    /// Latest methane reading, mg/m³ (the t = 0 sample at first).
    pub methane: f64,
    /// Latest odometry (0 before the first step).
    pub odometry: Control,
    /// Control steps taken.
    pub steps: u32,
    /// Contacts summed over the episode.
    pub collisions: u32,
    /// Contacts during the latest step.
    pub collisions_step: u32,
    /// Reward summed over the episode.
    pub episode_return: f64,
    /// The episode has ended (terminated or truncated).
    pub done: bool,
    /// The task was accomplished.
    pub success: bool,
    /// True positions from the start on (decimated when long, see [`MAX_TRAIL`]).
    pub trail: Vec<Point2>,
    /// Estimated positions from the start on, when an estimator runs (decimated likewise).
    pub estimate_trail: Vec<Point2>,
    /// The (clamped) actions of the episode so far, in order: replaying them after a reset with
    /// [`Self::seed`] rebuilds the episode exactly (`Env::snapshot`).
    pub actions: Vec<[f64; 2]>,
    /// The picture's static layer (floor, plume, obstacles, landmarks), drawn on first render.
    pub background: OnceLock<Vec<u8>>,
}

impl Episode {
    /// Builds the simulation, the estimator and the task state for an episode seeded `seed`, and
    /// takes the t = 0 readings with `initial` (without it the lidar reads all-invalid and the
    /// methane 0 until the first step).
    ///
    /// # Errors
    /// [`EnvError::Sim`], [`EnvError::Estimator`], or the task's [`EnvError::InvalidArgument`].
    pub(crate) fn new(
        cfg: &EpisodeConfig<'_>,
        seed: u64,
        initial: Option<&mut InitialSensors>,
    ) -> Result<Self, EnvError> {
        let configs = cfg.estimator.map_or(&[][..], std::slice::from_ref);
        let TrialSetup {
            sim, estimators, ..
        } = TrialSetup::new(cfg.sim, configs, seed).map_err(|e| match e {
            SetupError::Simulation(e) => EnvError::Sim(e),
            SetupError::Estimator { source, .. } => EnvError::Estimator(source),
        })?;
        let estimator = estimators.into_iter().next();
        let estimate = estimator.as_ref().map(|e| e.pose());
        let belief = estimator
            .as_deref()
            .filter(|_| cfg.kind.is_active_slam())
            .map(|e| Belief::new(e, sim.world().layout.landmarks.len()));
        let beams = sim.lidar_layout().map_or(0, |l| l.beams);
        let start = sim.truth();
        let capacity = cfg.trail_capacity.saturating_add(1).min(MAX_TRAIL);
        let mut trail = Vec::with_capacity(capacity);
        trail.push(start.position());
        let mut estimate_trail = Vec::new();
        if let Some(e) = &estimate {
            estimate_trail.reserve_exact(capacity);
            estimate_trail.push(e.pose.position());
        }
        let mut lidar = vec![f64::INFINITY; beams];
        let mut methane = 0.0;
        // The sensors sit at the mount offset (`sensors.offset`) from the robot pose.
        let sensor = sim.sensor_pose();
        if let Some(init) = initial {
            init.scan(&sim, &sensor, seed, &mut lidar);
            lidar.resize(beams, f64::INFINITY);
            methane = init.methane(&sim, &sensor, seed);
        }
        let task = TaskState::new(
            cfg.kind,
            cfg.params,
            &TaskSetup {
                sim: &sim,
                config: cfg.sim,
                has_estimator: estimator.is_some(),
                methane,
                belief: belief.as_ref(),
            },
        )?;
        Ok(Self {
            seed,
            sim,
            estimator,
            estimate,
            belief,
            task,
            lidar,
            lidar_pose: sensor,
            methane,
            odometry: Control::default(),
            steps: 0,
            collisions: 0,
            collisions_step: 0,
            episode_return: 0.0,
            done: false,
            success: false,
            trail,
            estimate_trail,
            actions: Vec::with_capacity(cfg.trail_capacity.min(MAX_TRAIL)),
            background: OnceLock::new(),
        })
    }

    /// Runs one control step with `command`, feeds the estimator, updates the held readings and
    /// scores the step.
    pub(crate) fn step(&mut self, command: Control) -> (TaskStep, StepStatus) {
        let status = self.sim.step(Some(command));
        let frame = self.sim.frame();
        if let Some(est) = &mut self.estimator {
            est.step(frame);
            self.estimate = Some(est.pose());
            if let Some(b) = &mut self.belief {
                b.update(est.as_ref(), frame.landmarks.as_ref());
            }
        }
        let truth = self.sim.truth();
        if let Some(scan) = &frame.lidar {
            let n = self.lidar.len().min(scan.ranges.len());
            self.lidar[..n].copy_from_slice(&scan.ranges[..n]);
            self.lidar_pose = self.sim.sensor_pose();
        }
        if let Some(m) = frame.methane {
            self.methane = m;
        }
        self.odometry = frame.control;
        self.collisions_step = self.sim.collisions_this_step();
        self.collisions = self.collisions.saturating_add(self.collisions_step);
        self.steps += 1;
        push_decimated(&mut self.trail, truth.position());
        if let Some(e) = &self.estimate {
            push_decimated(&mut self.estimate_trail, e.pose.position());
        }
        let verdict = self.task.step(&StepContext {
            truth,
            estimate: self.estimate.as_ref(),
            collisions: self.collisions_step,
            methane: self.methane,
            belief: self.belief.as_ref(),
        });
        self.episode_return += verdict.reward;
        (verdict, status)
    }
}
