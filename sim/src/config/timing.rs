use super::TruthMode;
use super::check::{Table, is_whole};
use super::limits::{MAX_CONTROL_STEPS, MAX_SUBSTEPS};
use crate::SimError;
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

impl TimingConfig {
    /// Checks the values at key path `path` (`timing`): positive times and rates, at most
    /// [`MAX_CONTROL_STEPS`] control steps, and with `truth = "physics"` a whole number (≥ 1, at
    /// most [`MAX_SUBSTEPS`]) of physics steps per control step.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str, truth: TruthMode) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("physics_hz", self.physics_hz)?;
        at.positive("dt_controls", self.dt_controls)?;
        at.positive("max_time", self.max_time)?;
        let steps = self.max_time / self.dt_controls;
        if steps > MAX_CONTROL_STEPS {
            return Err(at.invalid(
                "max_time",
                format!(
                    "{steps:.0} control steps of {} s exceed the limit of {MAX_CONTROL_STEPS:.0}; \
                     shorten max_time or lengthen dt_controls",
                    self.dt_controls
                ),
            ));
        }
        if truth == TruthMode::Physics {
            let n = self.dt_controls * self.physics_hz;
            if !is_whole(n) || n.round() < 1.0 {
                return Err(at.invalid(
                    "physics_hz",
                    format!(
                        "dt_controls · physics_hz must be a whole number of physics steps ≥ 1 in \
                         physics mode, got {} · {} = {n}",
                        self.dt_controls, self.physics_hz
                    ),
                ));
            }
            if n > MAX_SUBSTEPS {
                return Err(at.invalid(
                    "physics_hz",
                    format!(
                        "{n:.0} physics steps per control step exceed the limit of \
                         {MAX_SUBSTEPS:.0}"
                    ),
                ));
            }
        }
        Ok(())
    }
}
