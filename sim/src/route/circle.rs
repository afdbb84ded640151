//! [`CircleRoute`]: a circle driven by constant commands, no controller (P1's circular route).

use swarmslam_core::Control;

/// Constant command for a whole number of control steps: `round(loops · 2πr / (v Δt))`.
#[derive(Clone, Debug, PartialEq)]
pub struct CircleRoute {
    /// The constant command: `(v, ±v/r)`, or `(V, ±asin(WB/r))` for the bicycle.
    pub command: Control,
    /// Control steps the route lasts.
    pub total_steps: u64,
    /// Steps commanded so far.
    steps: u64,
}

impl CircleRoute {
    /// A route holding `command` for `total_steps ≥ 1` steps.
    pub fn new(command: Control, total_steps: u64) -> Self {
        Self {
            command,
            total_steps: total_steps.max(1),
            steps: 0,
        }
    }

    /// The command for the next step and whether it is the last.
    pub fn advance(&mut self) -> (Control, bool) {
        self.steps += 1;
        (self.command, self.steps >= self.total_steps)
    }
}
