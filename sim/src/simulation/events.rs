//! Scripted events (`[[events]]`), converted to the control step they happen at.

use crate::config::EventConfig;
use swarmslam_core::Pose2;

/// A kidnap: at the end of control step `step` (0-based), after the physics and before the
/// sensors, the robot's reference pose jumps to `to` with zero velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Kidnap {
    /// The 0-based control step at whose end it happens.
    pub step: u64,
    /// Destination reference pose.
    pub to: Pose2,
}

/// The kidnaps of validated `events`, sorted by step (stable: equal steps keep file order). An
/// event at time `t` fires at the end of the first control step ending at or after `t`:
/// `step = max(0, ceil(t/Δt − 10⁻⁹) − 1)`.
pub(crate) fn kidnaps(events: &[EventConfig], dt: f64) -> Vec<Kidnap> {
    let mut out = Vec::with_capacity(events.len());
    for e in events {
        let EventConfig::Kidnap { t, to, heading_deg } = e;
        let step = ((t / dt - 1e-9).ceil() as u64).saturating_sub(1);
        out.push(Kidnap {
            step,
            to: Pose2::new(to[0], to[1], heading_deg.to_radians()),
        });
    }
    out.sort_by_key(|k| k.step);
    out
}
