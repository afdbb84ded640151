use serde::{Deserialize, Serialize};

/// `[[events]]`: something that happens to the world at a given time, without telling the estimators.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EventConfig {
    /// Teleport the robot ("kidnapped robot") at time `t` to `to = [x, y]` with heading `heading_deg`.
    /// Its velocity is zeroed; odometry does not see the jump.
    Kidnap {
        /// Time of the kidnap, seconds.
        t: f64,
        /// Destination position `[x, y]`, metres.
        to: [f64; 2],
        /// Destination heading, degrees (default 0).
        #[serde(default)]
        heading_deg: f64,
    },
}
