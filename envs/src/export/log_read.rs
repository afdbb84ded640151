//! [`read_log`]: an export folder's `log.json` and the scenario stored with it, read back and
//! checked (format, version, the trial list), for `swarmslam replay`.

use super::{LOG_FORMAT, LOG_VERSION, LogError};
use crate::scenario::Scenario;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One trial of an export, as `log.json` lists it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoggedTrial {
    /// Trial index `m`.
    pub trial: u32,
    /// Its seed `trial_seed(seed, m)`.
    pub seed: u64,
    /// Its archive, inside the export folder.
    pub file: PathBuf,
    /// Control steps recorded.
    pub steps: usize,
    /// True if the route was complete (else the time limit ended the trial).
    pub route_complete: bool,
}

/// An export folder, read back: the scenario it was recorded from and its trials.
#[derive(Clone, Debug)]
pub struct ExportedLog {
    /// The folder.
    pub dir: PathBuf,
    /// The scenario as exported (its overrides applied), loaded from [`super::SCENARIO_FILE`].
    pub scenario: Scenario,
    /// The trials, in trial order.
    pub trials: Vec<LoggedTrial>,
}

fn json_error(path: &Path, message: impl Into<String>) -> LogError {
    LogError::Json {
        path: path.to_owned(),
        message: message.into(),
    }
}

/// Reads the export in `dir`: `log.json` (which must be of format [`LOG_FORMAT`] and version
/// [`LOG_VERSION`]) and the scenario stored beside it.
///
/// # Errors
/// [`LogError::Io`] if a file is missing or unreadable, [`LogError::Json`] for a malformed
/// `log.json`, [`LogError::Format`] / [`LogError::Version`] for another format or version,
/// [`LogError::Scenario`] if the stored scenario does not load.
pub fn read_log(dir: &Path) -> Result<ExportedLog, LogError> {
    let path = dir.join("log.json");
    let text = std::fs::read_to_string(&path).map_err(|source| LogError::Io {
        path: path.clone(),
        source,
    })?;
    let log: Value = serde_json::from_str(&text).map_err(|e| json_error(&path, e.to_string()))?;
    let format = log.get("format").and_then(Value::as_str).unwrap_or("");
    if format != LOG_FORMAT {
        return Err(LogError::Format {
            path,
            found: format.to_owned(),
        });
    }
    let version = log.get("version").cloned().unwrap_or(Value::Null);
    if version.as_u64() != Some(u64::from(LOG_VERSION)) {
        return Err(LogError::Version {
            path,
            found: version.to_string(),
            supported: LOG_VERSION,
        });
    }
    let scenario_name = log
        .get("scenario_file")
        .and_then(Value::as_str)
        .ok_or_else(|| json_error(&path, "no `scenario_file`"))?;
    let scenario_path = dir.join(plain_name(&path, scenario_name)?);
    let scenario_text = std::fs::read_to_string(&scenario_path).map_err(|source| LogError::Io {
        path: scenario_path.clone(),
        source,
    })?;
    let scenario = Scenario::from_str(&scenario_text, &scenario_path)?;
    let trials = log
        .get("trials")
        .and_then(Value::as_array)
        .ok_or_else(|| json_error(&path, "no `trials` list"))?
        .iter()
        .enumerate()
        .map(|(i, t)| logged_trial(&path, dir, i, t))
        .collect::<Result<Vec<_>, _>>()?;
    if trials.len() != scenario.trials() as usize {
        return Err(json_error(
            &path,
            format!(
                "{} trials listed, the stored scenario has {}",
                trials.len(),
                scenario.trials()
            ),
        ));
    }
    Ok(ExportedLog {
        dir: dir.to_owned(),
        scenario,
        trials,
    })
}

/// `name` if it is a bare file name (no folder, so a log cannot point outside its folder).
fn plain_name<'a>(path: &Path, name: &'a str) -> Result<&'a str, LogError> {
    if Path::new(name).file_name().and_then(|n| n.to_str()) == Some(name) {
        Ok(name)
    } else {
        Err(json_error(path, format!("`{name}` is not a file name")))
    }
}

/// Entry `i` of `log.json`'s `trials`, which must be trial `i`.
fn logged_trial(path: &Path, dir: &Path, i: usize, t: &Value) -> Result<LoggedTrial, LogError> {
    let bad = |what: &str| json_error(path, format!("trials[{i}]: {what}"));
    let uint = |key: &str| {
        t.get(key)
            .and_then(Value::as_u64)
            .ok_or_else(|| bad(&format!("no `{key}`")))
    };
    let trial = u32::try_from(uint("trial")?).map_err(|_| bad("`trial` out of range"))?;
    if usize::try_from(trial).ok() != Some(i) {
        return Err(bad(&format!("is trial {trial}, expected {i}")));
    }
    let file = t
        .get("file")
        .and_then(Value::as_str)
        .ok_or_else(|| bad("no `file`"))?;
    Ok(LoggedTrial {
        trial,
        seed: uint("seed")?,
        file: dir.join(plain_name(path, file)?),
        steps: usize::try_from(uint("steps")?).map_err(|_| bad("`steps` out of range"))?,
        route_complete: t
            .get("route_complete")
            .and_then(Value::as_bool)
            .ok_or_else(|| bad("no `route_complete`"))?,
    })
}
