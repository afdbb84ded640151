use super::TimingConfig;
use super::check::Table;
use crate::SimError;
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

impl EventConfig {
    /// Checks event `self` at key path `path` (`events[i]`) of a run timed by `timing`: a kidnap
    /// happens at a time in `[0, max_time]`, to a finite pose.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, timing: &TimingConfig) -> Result<(), SimError> {
        let at = Table(path);
        match self {
            EventConfig::Kidnap { t, to, heading_deg } => {
                at.non_negative("t", *t)?;
                if *t > timing.max_time {
                    return Err(at.invalid(
                        "t",
                        format!(
                            "{t} s is after timing.max_time = {} s: it would never happen",
                            timing.max_time
                        ),
                    ));
                }
                at.point("to", *to)?;
                at.finite("heading_deg", *heading_deg)
            }
        }
    }
}
