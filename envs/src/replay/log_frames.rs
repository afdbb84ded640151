//! [`LogFrames`]: an exported trial as a [`FrameSource`], the frames and truth read back from its
//! archive.

use crate::runner::FrameSource;
use swarmslam_core::{Pose2, SensorFrame};
use swarmslam_sim::WorldLayout;

/// The frames of one logged trial, handed out in order.
pub(crate) struct LogFrames {
    frames: Vec<SensorFrame>,
    truth: Vec<Pose2>,
    truth_initial: Pose2,
    offset: Pose2,
    layout: WorldLayout,
    route_complete: bool,
    /// Index of the current frame plus one (0 before the first).
    next: usize,
}

impl LogFrames {
    /// The trial of `frames` with the true pose after each (`truth`, as long as `frames`) and
    /// before the first, the sensor mount `offset`, its world and how it ended.
    pub(crate) fn new(
        frames: Vec<SensorFrame>,
        truth: Vec<Pose2>,
        truth_initial: Pose2,
        offset: Pose2,
        layout: WorldLayout,
        route_complete: bool,
    ) -> Self {
        Self {
            frames,
            truth,
            truth_initial,
            offset,
            layout,
            route_complete,
            next: 0,
        }
    }
}

impl FrameSource for LogFrames {
    fn advance(&mut self) -> bool {
        if self.next >= self.frames.len().min(self.truth.len()) {
            return false;
        }
        self.next += 1;
        true
    }

    fn frame(&self) -> &SensorFrame {
        &self.frames[self.next.saturating_sub(1)]
    }

    fn truth(&self) -> Pose2 {
        match self.next.checked_sub(1) {
            Some(i) => self.truth[i],
            None => self.truth_initial,
        }
    }

    fn sensor_pose(&self) -> Pose2 {
        // As the simulation computes it: the truth itself, bit for bit, with a zero offset.
        let truth = self.truth();
        if self.offset == Pose2::default() {
            truth
        } else {
            truth.compose(&self.offset)
        }
    }

    fn layout(&self) -> &WorldLayout {
        &self.layout
    }

    fn route_complete(&self) -> bool {
        self.route_complete
    }
}
