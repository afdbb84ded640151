//! The [`Estimator`] trait every estimator implements.

use crate::EstimatorError;
use crate::grid_slam::OccupancyGrid;
use crate::localisation::amcl::LikelihoodField;
use swarmslam_core::{LandmarkEstimate, Pose2, PoseEstimate, SensorFrame};

/// Per-step diagnostics an estimator may report (all optional).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// Effective sample size of the weights after the last update (particle filters).
    pub neff: Option<f64>,
    /// Fitness / similarity evaluations performed in the last step (swarm methods, P3).
    pub evaluations: u64,
    /// How often the weights have collapsed and been reset to uniform (docs/estimators.md#particle-weights-and-resampling), cumulative.
    pub weight_collapse_events: u64,
    /// Number of particles held after the last step (particle filters; it adapts with `amcl`'s
    /// KLD-sampling); `None` for estimators without a particle set.
    pub particle_count: Option<usize>,
    /// Distinct particle poses (bit-exact) of the set the last estimate came from; `None` for
    /// estimators without a particle set (docs/estimators.md#particle-set-health).
    pub distinct_poses: Option<usize>,
    /// Lineages of the initial particle set that some particle still descends from, after the
    /// last step; `None` for estimators without a particle set.
    pub lineages: Option<usize>,
    /// Resamplings (or swarm replacements of the set) so far, cumulative.
    pub resamplings: u64,
    /// Poses drawn afresh by the last resampling (`amcl`'s augmented MCL); `None` for filters
    /// without such a recovery.
    pub injected: Option<usize>,
    /// Particles whose swarm-refined pose lies on a face of the shared search box after the
    /// last step's refinement (0 on steps without one); `None` for filters without a swarm step.
    pub on_box_face: Option<usize>,
}

/// An estimator run in the loop: one call to [`Estimator::step`] per control step.
pub trait Estimator: Send {
    /// Consumes one control step's controls and measurements.
    fn step(&mut self, frame: &SensorFrame);

    /// The current pose estimate (docs/estimators.md#what-a-particle-filter-reports: after the update, before resampling, on observation steps).
    fn pose(&self) -> PoseEstimate;

    /// The current map, if the estimator builds one (docs/estimators.md#what-a-particle-filter-reports: the highest-weight particle's).
    fn landmarks(&self) -> Vec<LandmarkEstimate> {
        Vec::new()
    }

    /// Replaces the contents of `out` with [`Self::landmarks`], reusing its allocation: the
    /// accessor for hot loops (the Gym step). Estimators that build a map override it so that it
    /// allocates nothing once `out` has grown to the map's size; the default calls
    /// [`Self::landmarks`] (one allocation per call).
    fn landmarks_into(&self, out: &mut Vec<LandmarkEstimate>) {
        out.clear();
        out.append(&mut self.landmarks());
    }

    /// Diagnostics of the last step.
    fn diagnostics(&self) -> Diagnostics {
        Diagnostics::default()
    }

    /// Appends the particle (or swarm) poses and normalised weights, for display. Default: none.
    fn particles(&self, out: &mut Vec<(Pose2, f64)>) {
        let _ = out;
    }

    /// Appends the optimiser swarm of the last step, for display: the individuals' poses at the
    /// start and after each iteration, `n` poses per iteration in agent order, and returns `n`
    /// (0, with nothing appended, if no swarm ran). Default: none.
    fn swarm(&self, out: &mut Vec<Pose2>) -> usize {
        let _ = out;
        0
    }

    /// The occupancy grid the estimator maps into, if it builds one (grid SLAM). Default: none.
    fn occupancy(&self) -> Option<&OccupancyGrid> {
        None
    }

    /// Offline estimators only (the `smoother`): called once after the last step, returns the
    /// revised estimate at every evaluation step of the run (the steps with an observation, in
    /// order), which replace the ones [`Self::pose`] reported during the run. Default: `None`, an
    /// online estimator.
    ///
    /// # Errors
    /// [`EstimatorError::Failed`] if the solve fails.
    fn finish(&mut self) -> Result<Option<Vec<PoseEstimate>>, EstimatorError> {
        Ok(None)
    }

    /// The likelihood field the estimator scores scans with, if it has one (`amcl`). Default:
    /// none.
    fn likelihood_field(&self) -> Option<&LikelihoodField> {
        None
    }
}
