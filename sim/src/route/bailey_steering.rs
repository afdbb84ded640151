//! Bailey's `compute_steering` (docs/models.md#bicycle-model), the bicycle's waypoint controller.

use swarmslam_core::{Control, Point2, Pose2, wrap_angle};

/// Bailey's steering controller: turns the steering angle toward the current waypoint, rate- and
/// angle-limited, at constant speed.
#[derive(Clone, Debug, PartialEq)]
pub struct BaileySteering {
    /// Speed V, m/s (constant).
    pub speed: f64,
    /// Steering-angle limit MAXG, radians.
    pub max_steer: f64,
    /// Steering-rate limit RATEG, rad/s.
    pub max_steer_rate: f64,
    /// Control step Δt, seconds.
    pub dt: f64,
    /// Current steering angle G, radians (starts at 0).
    pub steer: f64,
}

impl BaileySteering {
    /// Steps 2–3 of docs/models.md#bicycle-model: `ΔG = wrap(atan2(w_y − y, w_x − x) − θ − G)`, `|ΔG| ≤ RATEG·Δt`,
    /// `G ← G + ΔG`, `|G| ≤ MAXG`; returns `(V, G)`.
    pub fn steer_toward(&mut self, pose: &Pose2, wp: &Point2) -> Control {
        let mut delta = wrap_angle((wp.y - pose.y).atan2(wp.x - pose.x) - pose.theta - self.steer);
        let max_delta = self.max_steer_rate * self.dt;
        if delta.abs() > max_delta {
            delta = max_delta.copysign(delta);
        }
        self.steer += delta;
        if self.steer.abs() > self.max_steer {
            self.steer = self.max_steer.copysign(self.steer);
        }
        self.hold()
    }

    /// `(V, G)` with the current steering angle unchanged (Bailey's step when a loop ends).
    pub fn hold(&self) -> Control {
        Control::new(self.speed, self.steer)
    }
}
