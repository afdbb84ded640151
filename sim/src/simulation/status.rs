//! [`StepStatus`]: whether the episode goes on after a step.

/// What [`crate::Simulation::step`] reports. Once terminal, it stays so: stepping again does nothing
/// and returns the same status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StepStatus {
    /// The episode continues.
    Running,
    /// The route is complete (last waypoint of the last loop, end of a circle or script).
    RouteComplete,
    /// `timing.max_time` is reached.
    TimeLimit,
}

impl StepStatus {
    /// True unless [`StepStatus::Running`].
    pub fn is_terminal(self) -> bool {
        self != StepStatus::Running
    }
}
