//! [`FrameSource`]: where a trial's frames and truth come from — the simulation
//! ([`SimFrames`], `swarmslam run`) or an exported log (`swarmslam replay`,
//! [`crate::replay`]). The trial loop ([`super::trial::drive_trial`]) does not know which.

use swarmslam_core::{Pose2, SensorFrame};
use swarmslam_sim::{Simulation, StepStatus, WorldLayout};

/// The control steps of one trial, one frame at a time, with the truth beside each.
pub(crate) trait FrameSource {
    /// Moves to the next control step; false when the trial has ended.
    fn advance(&mut self) -> bool;
    /// The frame of the current step (after a successful [`Self::advance`]).
    fn frame(&self) -> &SensorFrame;
    /// The true pose after the current step (before the first, the start pose).
    fn truth(&self) -> Pose2;
    /// The true sensor pose `truth ⊕ offset` after the current step.
    fn sensor_pose(&self) -> Pose2;
    /// The trial's world (static geometry, landmarks).
    fn layout(&self) -> &WorldLayout;
    /// True if the trial ended because the route was complete (meaningful once
    /// [`Self::advance`] returned false).
    fn route_complete(&self) -> bool;
}

/// The simulation as a frame source: each step is simulated when asked for.
pub(crate) struct SimFrames {
    sim: Simulation,
    status: StepStatus,
}

impl SimFrames {
    /// Wraps a simulation at t = 0.
    pub(crate) fn new(sim: Simulation) -> Self {
        Self {
            sim,
            status: StepStatus::Running,
        }
    }
}

impl FrameSource for SimFrames {
    fn advance(&mut self) -> bool {
        if self.sim.is_done() {
            return false;
        }
        self.status = self.sim.step(None);
        true
    }

    fn frame(&self) -> &SensorFrame {
        self.sim.frame()
    }

    fn truth(&self) -> Pose2 {
        self.sim.truth()
    }

    fn sensor_pose(&self) -> Pose2 {
        self.sim.sensor_pose()
    }

    fn layout(&self) -> &WorldLayout {
        &self.sim.world().layout
    }

    fn route_complete(&self) -> bool {
        self.status == StepStatus::RouteComplete
    }
}
