//! [`Round`]: one drive of a scenario's route, its frames and truth kept for replay.

use crate::trial_setup::{OccupancyMaps, SetupError, build_estimator, estimator_context};
use std::sync::Arc;
use swarmslam_core::{Pose2, SensorFrame};
use swarmslam_estimators::localisation::ReferenceDb;
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorContext};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Simulation, StepStatus, WorldLayout};

/// One round: every frame of a simulation driven to its end, the true pose after each, and what
/// an estimator is told about the robot and its sensors on it.
pub struct Round {
    frames: Vec<SensorFrame>,
    truth: Vec<Pose2>,
    initial_truth: Pose2,
    scans: Vec<usize>,
    context: EstimatorContext,
    layout: WorldLayout,
    maps: OccupancyMaps,
    route_complete: bool,
}

impl Round {
    /// Drives the simulation of `sim` seeded `seed` to its end (route complete or the time limit;
    /// scripted events included, as configured) and records it.
    ///
    /// # Errors
    /// [`SetupError::Simulation`] if the simulation cannot be built.
    pub fn record(sim: &SimConfig, seed: u64) -> Result<Self, SetupError> {
        let mut simulation = Simulation::new(sim, seed).map_err(SetupError::Simulation)?;
        let context = estimator_context(&simulation, seed, "");
        let initial_truth = simulation.truth();
        let (mut frames, mut truth, mut scans) = (Vec::new(), Vec::new(), Vec::new());
        let mut status = StepStatus::Running;
        while !simulation.is_done() {
            status = simulation.step(None);
            let frame = simulation.frame();
            if frame.lidar.is_some() {
                scans.push(frames.len());
            }
            frames.push(frame.clone());
            truth.push(simulation.truth());
        }
        Ok(Self {
            frames,
            truth,
            initial_truth,
            scans,
            context,
            layout: simulation.world().layout.clone(),
            maps: OccupancyMaps::default(),
            route_complete: status == StepStatus::RouteComplete,
        })
    }

    /// True if the round ended because the route was complete (else at the time limit).
    pub fn route_complete(&self) -> bool {
        self.route_complete
    }

    /// The world the round was driven in (static geometry, landmarks).
    pub fn layout(&self) -> &WorldLayout {
        &self.layout
    }

    /// What the simulation told an estimator at the start of the round, exactly (the start pose
    /// as the simulation reports it; the round's seed and an empty id).
    pub fn recorded_context(&self) -> &EstimatorContext {
        &self.context
    }

    /// The frames, in time order.
    pub fn frames(&self) -> &[SensorFrame] {
        &self.frames
    }

    /// The true pose after each frame.
    pub fn truth(&self) -> &[Pose2] {
        &self.truth
    }

    /// Indices (into [`Self::frames`]) of the frames that carry a lidar scan.
    pub fn scans(&self) -> &[usize] {
        &self.scans
    }

    /// The true pose before frame `i` (the start pose for `i = 0`).
    pub fn truth_before(&self, i: usize) -> Pose2 {
        match i.checked_sub(1) {
            Some(j) => self.truth[j],
            None => self.initial_truth,
        }
    }

    /// The round as a reference-scan database: each scan with the true pose it was taken at
    /// (P3's training round; `None` without a lidar).
    ///
    /// # Errors
    /// [`SetupError::Estimator`] with id `reference_db` if the round has no scan or a scan is
    /// unusable.
    pub fn reference_db(&self) -> Result<Option<ReferenceDb>, SetupError> {
        let Some(layout) = self.context.lidar_layout.clone() else {
            return Ok(None);
        };
        let entries = self
            .scans
            .iter()
            .filter_map(|&i| {
                let scan = self.frames[i].lidar.as_ref()?;
                Some((self.truth[i], scan.ranges.clone()))
            })
            .collect();
        ReferenceDb::new(layout, entries)
            .map(Some)
            .map_err(|source| SetupError::Estimator {
                id: "reference_db".to_owned(),
                source,
            })
    }

    /// Builds the occupancy maps the map-based localisers of `estimators` need (once per
    /// resolution), so that [`Self::estimator`] can hand them out from a shared round.
    ///
    /// # Errors
    /// [`SetupError::Estimator`] if a map would be too large.
    pub fn prepare(&mut self, estimators: &[EstimatorConfig]) -> Result<(), SetupError> {
        for cfg in estimators {
            if let Some(resolution) = cfg.kind.map_resolution() {
                self.maps.get(&self.layout, resolution, cfg.id())?;
            }
        }
        Ok(())
    }

    /// What an estimator `id` starting before frame `start`, seeded `seed`, is told: the robot,
    /// its sensors, and the true pose there as its initial pose. For studies that build an
    /// estimator type directly to probe it (P4's objective at the true increment).
    pub fn context(&self, start: usize, seed: u64, id: &str) -> EstimatorContext {
        let mut ctx = self.context.clone();
        ctx.initial_pose = self.truth_before(start);
        ctx.trial_seed = seed;
        id.clone_into(&mut ctx.id);
        ctx
    }

    /// Builds estimator `cfg` to start before frame `start` (the true pose there is the run's
    /// shared initial pose), seeded `seed`, with the training round's `reference_db` and, for a
    /// map-based localiser, this round's occupancy map ([`build_estimator`]).
    ///
    /// # Errors
    /// [`SetupError::Estimator`] if the estimator cannot be built, or its occupancy map was not
    /// built by [`Self::prepare`].
    pub fn estimator(
        &self,
        cfg: &EstimatorConfig,
        start: usize,
        seed: u64,
        reference_db: Option<Arc<ReferenceDb>>,
    ) -> Result<Box<dyn Estimator>, SetupError> {
        let ctx = self.context(start, seed, cfg.id());
        build_estimator(ctx, cfg, reference_db, |resolution| {
            self.maps
                .built(resolution)
                .ok_or_else(|| SetupError::Estimator {
                    id: cfg.id().to_owned(),
                    source: swarmslam_estimators::EstimatorError::InvalidParameter {
                        field: "map_resolution".into(),
                        message: "no occupancy map was prepared at this resolution".into(),
                    },
                })
        })
    }
}
