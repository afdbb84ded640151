//! [`ExtraEstimator`]: an estimator a caller adds to a run beside the scenario's own (e.g. one
//! written in Python), built afresh for every trial on the context the scenario's estimators get.
//!
//! This is the one hook the trial loop has for estimators that no scenario entry describes: the
//! trial builds them after its own ([`crate::trial_setup::TrialSetup`]) and steps them on the same
//! frames, so they see exactly the data the built-in ones see (common random numbers) and their
//! tracks land in the same [`super::TrialRecord`], after the scenario's.

use crate::scenario::check_estimator_id;
use std::collections::BTreeSet;
use std::fmt;
use std::sync::Arc;
use swarmslam_estimators::{Estimator, EstimatorContext, EstimatorError};

/// Builds one trial's instance of an extra estimator from its context (`ctx.id` is the
/// estimator's id, `ctx.trial_seed` the trial's seed).
pub type BuildFn =
    Arc<dyn Fn(&EstimatorContext) -> Result<Box<dyn Estimator>, EstimatorError> + Send + Sync>;

/// An estimator added to a run by its caller ([`super::RunOptions::extra_estimators`]).
#[derive(Clone)]
pub struct ExtraEstimator {
    /// Its id: the name of its row in the summary and of its `<id>.tum` files. The scenario's
    /// rules for ids apply ([`check_estimator_id`]) and it must differ from every other id of
    /// the run.
    pub id: String,
    /// Called at the start of every trial.
    pub build: BuildFn,
}

impl fmt::Debug for ExtraEstimator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ExtraEstimator")
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

/// Checks the ids of `extra` against the rules and against `taken` (the scenario's ids).
///
/// # Errors
/// The message naming the first bad or repeated id.
pub(crate) fn check_extra_ids<'a>(
    taken: impl IntoIterator<Item = &'a str>,
    extra: &[ExtraEstimator],
) -> Result<(), String> {
    let mut seen: BTreeSet<&str> = taken.into_iter().collect();
    for e in extra {
        check_estimator_id(&e.id).map_err(|m| format!("estimator {:?}: {m}", e.id))?;
        if !seen.insert(&e.id) {
            return Err(format!(
                "estimator id {:?} is used twice (the scenario's ids and the extra estimators' \
                 must all differ)",
                e.id
            ));
        }
    }
    Ok(())
}
