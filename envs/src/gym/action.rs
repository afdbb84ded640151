//! Actions: validation of the agent's `[-1, 1]²` action and its mapping to the robot's command.

use crate::gym::EnvError;
use swarmslam_core::{Control, MotionModel};

/// How far outside `[-1, 1]` an action component may be (rounding of a float32 action space)
/// before it is rejected; accepted values are clamped into `[-1, 1]`.
pub const ACTION_TOLERANCE: f64 = 1e-6;

/// Maps `a ∈ [-1, 1]²` linearly to the robot's native command `(a₀·v_max, a₁·w_max)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ActionMap {
    /// Speed limit, m/s.
    pub v_max: f64,
    /// Yaw-rate limit (rad/s) or steering limit (rad).
    pub w_max: f64,
    /// Clip finite out-of-range components into `[-1, 1]` instead of rejecting them.
    pub clip: bool,
}

impl ActionMap {
    /// Checks `a` and returns it clamped into `[-1, 1]²`.
    ///
    /// # Errors
    /// [`EnvError::InvalidAction`] if a component is not finite or, unless [`Self::clip`], lies
    /// outside `[-1 − ACTION_TOLERANCE, 1 + ACTION_TOLERANCE]`.
    pub(crate) fn normalise(&self, a: &[f64; 2]) -> Result<[f64; 2], EnvError> {
        for (i, x) in a.iter().enumerate() {
            if !x.is_finite() {
                return Err(EnvError::InvalidAction(format!(
                    "component {i} is {x}; actions must be finite numbers in [-1, 1]"
                )));
            }
            if !self.clip && x.abs() > 1.0 + ACTION_TOLERANCE {
                return Err(EnvError::InvalidAction(format!(
                    "component {i} is {x}, outside [-1, 1] (clip_actions=True clips it instead)"
                )));
            }
        }
        Ok([a[0].clamp(-1.0, 1.0), a[1].clamp(-1.0, 1.0)])
    }

    /// The command of a [`Self::normalise`]d action.
    pub(crate) fn command(&self, a: &[f64; 2]) -> Control {
        Control::new(a[0] * self.v_max, a[1] * self.w_max)
    }
}

/// The meaning of the two action components for a robot with motion model `m`.
pub(crate) fn action_meaning(m: &MotionModel) -> &'static str {
    match m {
        MotionModel::Bicycle { .. } => {
            "a[0] in [-1, 1] -> forward speed v = a[0] * v_max (m/s); a[1] in [-1, 1] -> \
             steering angle = a[1] * max_steer (rad, positive = left); the simulator applies the \
             robot's steering-rate and speed limits"
        }
        MotionModel::Unicycle => {
            "a[0] in [-1, 1] -> forward speed v = a[0] * v_max (m/s); a[1] in [-1, 1] -> \
             yaw rate w = a[1] * w_max (rad/s, positive = counter-clockwise); the simulator \
             applies the robot's own limits"
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_map_linearly_and_bad_ones_are_rejected() {
        let m = ActionMap {
            v_max: 0.5,
            w_max: 2.0,
            clip: false,
        };
        let command = |a: [f64; 2]| m.normalise(&a).map(|a| m.command(&a));
        assert_eq!(command([1.0, -0.5]).unwrap(), Control::new(0.5, -1.0));
        assert_eq!(command([1.0 + 1e-7, 0.0]).unwrap(), Control::new(0.5, 0.0));
        for bad in [
            [f64::NAN, 0.0],
            [0.0, f64::INFINITY],
            [1.01, 0.0],
            [0.0, -2.0],
        ] {
            assert!(
                matches!(command(bad), Err(EnvError::InvalidAction(_))),
                "{bad:?}"
            );
        }
    }

    #[test]
    fn clipping_clamps_finite_components_and_still_rejects_nan() {
        let m = ActionMap {
            v_max: 0.5,
            w_max: 2.0,
            clip: true,
        };
        assert_eq!(m.normalise(&[3.0, -1.5]).unwrap(), [1.0, -1.0]);
        assert_eq!(m.normalise(&[0.25, -0.5]).unwrap(), [0.25, -0.5]);
        for bad in [[f64::NAN, 0.0], [0.0, f64::NEG_INFINITY]] {
            assert!(
                matches!(m.normalise(&bad), Err(EnvError::InvalidAction(_))),
                "{bad:?}"
            );
        }
    }
}
