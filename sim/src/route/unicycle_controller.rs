//! The docs/models.md#unicycle-and-differential-drive waypoint controller for unicycle-type robots (D4).

use swarmslam_core::{Control, Point2, Pose2, wrap_angle};

/// `e = wrap(atan2(w_y − y, w_x − x) − θ)`, `ω = clamp(k_ω e, ±ω_max)`, `v = v_nom max(0.2, cos e)`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnicycleController {
    /// Heading gain k_ω, 1/s.
    pub k_w: f64,
    /// Yaw-rate limit ω_max, rad/s.
    pub w_max: f64,
    /// Nominal speed v_nom, m/s.
    pub speed: f64,
}

impl UnicycleController {
    /// The command toward waypoint `wp` from `pose`.
    pub fn steer_toward(&self, pose: &Pose2, wp: &Point2) -> Control {
        let e = wrap_angle((wp.y - pose.y).atan2(wp.x - pose.x) - pose.theta);
        Control::new(
            self.speed * e.cos().max(0.2),
            (self.k_w * e).clamp(-self.w_max, self.w_max),
        )
    }
}
