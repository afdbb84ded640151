//! The `[[estimators]]` entries of a scenario: `kind = "..."` plus the kind's parameters.

use crate::{DeadReckoning, Estimator, EstimatorContext, EstimatorError};
use serde::{Deserialize, Serialize};

/// One `[[estimators]]` entry: an optional `id` (default: the kind's name) and the estimator.
///
/// Unknown keys are still rejected: `flatten` hands every key but `id` to [`EstimatorKind`], whose
/// variants deny unknown fields (serde does not support `deny_unknown_fields` next to `flatten`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorConfig {
    /// Name used in tables, output files and the estimator's RNG stream (default: the kind, e.g.
    /// `fastslam1`). Must be unique within a scenario.
    #[serde(default)]
    pub id: Option<String>,
    /// The estimator and its parameters.
    #[serde(flatten)]
    pub kind: EstimatorKind,
}

/// The estimator kinds, selected by `kind = "..."`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EstimatorKind {
    /// Odometry integration, no observations (§2.0).
    DeadReckoning(DeadReckoningConfig),
}

/// `kind = "dead_reckoning"`: no parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeadReckoningConfig {}

impl EstimatorKind {
    /// The kind's identifier as written in scenario files.
    pub fn name(&self) -> &'static str {
        match self {
            EstimatorKind::DeadReckoning(_) => "dead_reckoning",
        }
    }

    /// Every kind with a one-line description (for `swarmslam list`).
    pub fn catalogue() -> &'static [(&'static str, &'static str)] {
        &[(
            "dead_reckoning",
            "odometry integration with first-order covariance; ignores observations",
        )]
    }
}

impl EstimatorConfig {
    /// A `dead_reckoning` entry.
    pub fn dead_reckoning() -> Self {
        Self {
            id: None,
            kind: EstimatorKind::DeadReckoning(DeadReckoningConfig {}),
        }
    }

    /// The entry's id: `id` if set, else the kind's name.
    pub fn id(&self) -> &str {
        self.id.as_deref().unwrap_or(self.kind.name())
    }

    /// Checks the parameters without building (used by `swarmslam validate`).
    ///
    /// # Errors
    /// [`EstimatorError::InvalidParameter`] naming the offending field.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        match &self.kind {
            EstimatorKind::DeadReckoning(_) => Ok(()),
        }
    }

    /// Builds the estimator for one trial.
    ///
    /// # Errors
    /// As [`Self::validate`], or [`EstimatorError::MissingSensor`].
    pub fn build(&self, ctx: &EstimatorContext) -> Result<Box<dyn Estimator>, EstimatorError> {
        self.validate()?;
        Ok(match &self.kind {
            EstimatorKind::DeadReckoning(_) => Box::new(DeadReckoning::new(ctx)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_parse_with_optional_id_and_reject_unknown_keys() {
        let c: EstimatorConfig = toml::from_str("kind = \"dead_reckoning\"\nid = \"dr\"").unwrap();
        assert_eq!(c.id(), "dr");
        let c: EstimatorConfig = toml::from_str("kind = \"dead_reckoning\"").unwrap();
        assert_eq!(c.id(), "dead_reckoning");
        let e = toml::from_str::<EstimatorConfig>("kind = \"dead_reckoning\"\nparticles = 3")
            .unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{e}");
        let e = toml::from_str::<EstimatorConfig>("kind = \"dead_reckonin\"").unwrap_err();
        assert!(e.to_string().contains("unknown variant"), "{e}");
    }
}
