//! Value checks of a whole scenario, after parsing and reading its data files: the physical
//! sections (delegated to [`swarmslam_sim::config::SimConfig::validate`]), the scenario's own
//! keys, the estimator entries, and the checks that need the world's geometry
//! ([`super::placement`]).
//!
//! Validation stops at the first problem, in file order, so that the one message a user sees is
//! the first thing to fix.

use super::ScenarioFile;
use super::data_file::DataFileOrigin;
use super::load::sim_config;
use super::placement::check_placement;
use std::collections::BTreeSet;
use swarmslam_estimators::EstimatorError;
use swarmslam_sim::SimError;

/// Largest number of Monte Carlo trials.
pub const MAX_TRIALS: u32 = 100_000;
/// Estimator ids that would overwrite another output file of a run (`truth.tum`).
pub const RESERVED_IDS: [&str; 1] = ["truth"];
/// Largest number of `[[estimators]]` entries.
pub const MAX_ESTIMATORS: usize = 1_000;
/// Largest number of particles of any estimator entry.
pub const MAX_PARTICLES: i64 = 1_000_000;

/// `Ok` if `id` may name an estimator: non-empty, only ASCII letters, digits, `_`, `-` and `.`
/// (it names output files), and not reserved ([`RESERVED_IDS`]); else what is wrong with it.
///
/// # Errors
/// The message, e.g. `"a b" is not usable in file names: use letters, digits, ...`.
pub fn check_estimator_id(id: &str) -> Result<(), String> {
    if id.is_empty()
        || !id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(format!(
            "{id:?} is not usable in file names: use letters, digits, `_`, `-`, `.`"
        ));
    }
    if RESERVED_IDS.contains(&id) {
        return Err(format!(
            "the id {id:?} is reserved (a run writes the ground truth to {id}.tum); give this \
             estimator another `id`"
        ));
    }
    Ok(())
}

/// One validation problem: the key path and what is wrong with its value.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Issue {
    /// Key path, e.g. `estimators[1].particles`.
    pub field: String,
    /// What is wrong (one line).
    pub message: String,
}

impl Issue {
    pub(crate) fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl From<SimError> for Issue {
    fn from(e: SimError) -> Self {
        let SimError::Invalid { field, message } = e;
        Issue::new(field, message)
    }
}

/// The one range check of a trial count, for the scenario's `trials` and for every caller's
/// trial-count option: the message, without the key.
///
/// # Errors
/// `must be between 1 and MAX_TRIALS, got n`.
pub fn check_trials(n: u32) -> Result<(), String> {
    if (1..=MAX_TRIALS).contains(&n) {
        Ok(())
    } else {
        Err(format!("must be between 1 and {MAX_TRIALS}, got {n}"))
    }
}

/// Checks `file` (its data files already read into `data_files`) whose name is `name`; the first
/// problem found.
pub(crate) fn validate(
    file: &ScenarioFile,
    name: &str,
    data_files: &[DataFileOrigin],
) -> Result<(), Issue> {
    scenario_keys(file, name)?;
    let sim = sim_config(file);
    sim.validate()?;
    check_placement(&sim, data_files)?;
    estimators(file)?;
    estimator_sensors(file, &sim)?;
    evaluation(file)
}

fn scenario_keys(file: &ScenarioFile, name: &str) -> Result<(), Issue> {
    let source = if file.name.is_some() {
        ""
    } else {
        " (the file stem; set `name` to choose another)"
    };
    if name.is_empty()
        || name.starts_with('.')
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(Issue::new(
            "name",
            format!(
                "{name:?}{source} is not usable as a folder name: use letters, digits, `_`, `-` \
                 and `.` (not first)"
            ),
        ));
    }
    check_trials(file.trials).map_err(|m| Issue::new("trials", m))
}

fn estimators(file: &ScenarioFile) -> Result<(), Issue> {
    let list = &file.estimators;
    if list.len() > MAX_ESTIMATORS {
        return Err(Issue::new(
            "estimators",
            format!(
                "{} entries exceed the limit of {MAX_ESTIMATORS}",
                list.len()
            ),
        ));
    }
    let mut seen = BTreeSet::new();
    for (i, e) in list.iter().enumerate() {
        let id = e.id();
        let id_field = if e.id.is_some() {
            format!("estimators[{i}].id")
        } else {
            format!("estimators[{i}].kind")
        };
        check_estimator_id(id).map_err(|m| Issue::new(id_field.clone(), m))?;
        if !seen.insert(id) {
            return Err(Issue::new(
                id_field,
                format!("estimator id {id:?} is used twice; give one of them another `id`"),
            ));
        }
        particles(i, e)?;
        e.validate().map_err(|err| match err {
            EstimatorError::InvalidParameter { field, message } => {
                Issue::new(format!("estimators[{i}].{field}"), message)
            }
            other => Issue::new(format!("estimators[{i}]"), other.to_string()),
        })?;
    }
    Ok(())
}

/// Every estimator that localises or maps from lidar scans has a `[sensors.lidar]` to read.
fn estimator_sensors(
    file: &ScenarioFile,
    sim: &swarmslam_sim::config::SimConfig,
) -> Result<(), Issue> {
    if sim.sensors.lidar.is_some() {
        return Ok(());
    }
    for (i, e) in file.estimators.iter().enumerate() {
        if e.kind.needs_lidar() {
            return Err(Issue::new(
                format!("estimators[{i}].kind"),
                format!(
                    "`{}` works on lidar scans, and the scenario has no [sensors.lidar]",
                    e.kind.name()
                ),
            ));
        }
    }
    Ok(())
}

/// A size guard that holds whatever the estimator kind: no entry may ask for more than
/// [`MAX_PARTICLES`] particles (each kind's own `validate` checks the lower bound).
fn particles(i: usize, e: &swarmslam_estimators::EstimatorConfig) -> Result<(), Issue> {
    let Ok(toml::Value::Table(t)) = toml::Value::try_from(e) else {
        return Ok(());
    };
    for key in ["particles", "n_particles"] {
        if let Some(n) = t.get(key).and_then(toml::Value::as_integer)
            && n > MAX_PARTICLES
        {
            return Err(Issue::new(
                format!("estimators[{i}].{key}"),
                format!("{n} particles exceed the limit of {MAX_PARTICLES}"),
            ));
        }
    }
    Ok(())
}

fn evaluation(file: &ScenarioFile) -> Result<(), Issue> {
    let d = file.evaluation.d_gate;
    if !(d.is_finite() && d > 0.0) {
        return Err(Issue::new(
            "evaluation.d_gate",
            format!("must be > 0, got {d}"),
        ));
    }
    Ok(())
}
