//! [`ScriptRoute`]: open-loop command segments (P2's straight line, P4's translation/rotation cases).

use swarmslam_core::Control;

/// Segments `(command, steps)` played in order; a segment of `duration` seconds lasts
/// `max(1, round(duration / Δt))` control steps.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptRoute {
    /// The segments: command and number of control steps.
    pub segments: Vec<(Control, u64)>,
    /// Current segment.
    segment: usize,
    /// Steps played in the current segment.
    steps: u64,
}

impl ScriptRoute {
    /// A script of `(command, steps)` segments (non-empty, steps ≥ 1).
    pub fn new(segments: Vec<(Control, u64)>) -> Self {
        Self {
            segments,
            segment: 0,
            steps: 0,
        }
    }

    /// The command for the next step and whether it is the last.
    pub fn advance(&mut self) -> (Control, bool) {
        let (u, n) = self.segments[self.segment];
        self.steps += 1;
        if self.steps >= n && self.segment + 1 < self.segments.len() {
            self.segment += 1;
            self.steps = 0;
            return (u, false);
        }
        (
            u,
            self.steps >= n && self.segment + 1 == self.segments.len(),
        )
    }
}
