use serde::{Deserialize, Serialize};

/// `[timing]`: the physics rate, the control step and the time limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimingConfig {
    /// Physics rate, Hz (default 100). Each control step runs `dt_controls · physics_hz` physics steps,
    /// which must be a whole number in physics mode.
    pub physics_hz: f64,
    /// Control step Δt, seconds (default 0.1): controller, odometry and estimator prediction rate.
    pub dt_controls: f64,
    /// Hard time limit of a trial, seconds (default 600). A trial also ends when the route ends.
    pub max_time: f64,
}

impl Default for TimingConfig {
    fn default() -> Self {
        Self {
            physics_hz: 100.0,
            dt_controls: 0.1,
            max_time: 600.0,
        }
    }
}
