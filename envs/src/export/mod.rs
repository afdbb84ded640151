//! `swarmslam export`: each trial's complete measurement log, for estimators and tools outside the
//! crate (docs/log_format.md).
//!
//! An export folder holds `log.json` (format, scenario, what an estimator is told about the robot
//! and its sensors, the world's landmarks, the trials, and the description of every array) and one
//! `trial-NNN.npz` per trial, which numpy reads without this package (`numpy.load`),
//! `trial-NNN.mcap`, the same frames as messages Foxglove opens, and, for a
//! scenario with a landmark detector, `trial-NNN.g2o`: the landmark-SLAM factor graph in g2o's
//! format. Trial `m` is
//! recorded from the simulation seeded `trial_seed(seed, m)`, the one a `swarmslam run` of the
//! same scenario and seed drives, so the frames are the ones the built-in estimators see.

mod arrays;
mod g2o;
mod log_read;
mod mcap_log;
mod meta;
mod npz;
mod npz_read;
mod read_error;
mod trial_file;
mod trial_read;

pub use arrays::{ARRAYS, ArraySpec};
pub use log_read::{ExportedLog, LoggedTrial, read_log};
pub use mcap_log::ODOMETRY_FRAME;
pub use read_error::LogError;
pub use trial_read::{TrialLog, read_trial};

use crate::rounds::Round;
use crate::runner::{Progress, RunError, RunOptions, map_trials, scenario_of_run};
use crate::scenario::Scenario;
use crate::trial_setup::{OccupancyMaps, SetupError, needs_reference_db, record_reference_db};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use swarmslam_core::{OccupancyMap, trial_seed};

/// Name of the format in `log.json`.
pub const LOG_FORMAT: &str = "swarmslam-log";
/// Version of the format; a reader refuses a version it does not know. Version 2 added the
/// stored scenario ([`SCENARIO_FILE`]), which `swarmslam replay` needs.
pub const LOG_VERSION: u32 = 2;
/// The file, beside `log.json`, holding the scenario as exported (overrides applied) in the
/// scenario-file format: what `swarmslam replay` rebuilds the trials' context and estimators from.
pub const SCENARIO_FILE: &str = "scenario.toml";

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// A bad option, or a trial that cannot be built (as for `swarmslam run`).
    #[error(transparent)]
    Run(#[from] RunError),
    /// The scenario could not be written in the scenario-file format.
    #[error("cannot store the scenario as TOML: {0}")]
    Scenario(String),
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// What was written.
#[derive(Clone, Debug, PartialEq)]
pub struct ExportSummary {
    /// The folder.
    pub dir: PathBuf,
    /// The files written, `log.json` and the scenario first.
    pub files: Vec<PathBuf>,
    /// Control steps per trial.
    pub steps: Vec<usize>,
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> ExportError + '_ {
    move |source| ExportError::Io {
        path: path.to_owned(),
        source,
    }
}

/// Writes `path` with `write` atomically ([`crate::atomic_write::write_atomically`]).
fn write_atomically(
    path: &Path,
    write: impl FnOnce(BufWriter<std::fs::File>) -> std::io::Result<BufWriter<std::fs::File>>,
) -> Result<(), ExportError> {
    crate::atomic_write::write_atomically(path, write).map_err(io_error(path))
}

/// The file name of trial `m`.
pub fn trial_file_name(m: u32) -> String {
    format!("trial-{m:03}.npz")
}

/// The file name of trial `m`'s MCAP log.
pub fn mcap_file_name(m: u32) -> String {
    format!("trial-{m:03}.mcap")
}

/// The file name of trial `m`'s g2o graph.
pub fn g2o_file_name(m: u32) -> String {
    format!("trial-{m:03}.g2o")
}

/// Records every trial of `scenario` (with the `options`' trials, seed and time limit; the rest of
/// `options` is ignored but `threads` and `progress`) and writes the export into `dir`.
///
/// # Errors
/// [`ExportError::Run`] for a bad option or a trial that cannot be built, [`ExportError::Io`] if a
/// file cannot be written.
pub fn export_scenario(
    scenario: &Scenario,
    options: &RunOptions,
    dir: &Path,
) -> Result<ExportSummary, ExportError> {
    let scenario = scenario_of_run(scenario, options)?;
    // Before anything is written: a scenario that cannot be stored fails the export at once.
    let scenario_text =
        toml::to_string(scenario.file()).map_err(|e| ExportError::Scenario(e.to_string()))?;
    let sim = scenario.sim_config();
    let estimators = scenario.estimators();
    let resolution = estimators.iter().find_map(|e| e.kind.map_resolution());
    std::fs::create_dir_all(dir).map_err(io_error(dir))?;
    let progress = Progress::new(options, 0, scenario.trials() as usize);
    type First = (Round, Option<Arc<OccupancyMap>>);
    let one = |m: u32| -> Result<(meta::TrialMeta, Option<First>), ExportError> {
        let seed = trial_seed(scenario.seed(), u64::from(m));
        let setup = |e: SetupError| -> ExportError {
            match e {
                SetupError::Simulation(source) => RunError::Simulation { trial: m, source },
                SetupError::Estimator { id, source } => RunError::Estimator {
                    trial: m,
                    id,
                    source,
                },
            }
            .into()
        };
        let round = Round::record(&sim, seed).map_err(setup)?;
        let reference = if needs_reference_db(estimators) {
            record_reference_db(&sim, seed).map_err(setup)?
        } else {
            None
        };
        let occupancy = match resolution {
            Some(r) => Some(
                OccupancyMaps::default()
                    .get(round.layout(), r, "export")
                    .map_err(setup)?,
            ),
            None => None,
        };
        let path = dir.join(trial_file_name(m));
        write_atomically(&path, |w| {
            trial_file::write_trial(w, &round, reference.as_ref(), occupancy.as_deref())
        })?;
        write_atomically(&dir.join(mcap_file_name(m)), |w| {
            mcap_log::write_mcap(w, &round)
        })?;
        let has_graph = g2o::has_graph(&round);
        if has_graph {
            write_atomically(&dir.join(g2o_file_name(m)), |mut w| {
                g2o::write_g2o(&mut w, &round)?;
                Ok(w)
            })?;
        }
        progress.tick();
        let trial = meta::TrialMeta {
            trial: m,
            seed,
            file: trial_file_name(m),
            mcap: mcap_file_name(m),
            steps: round.frames().len(),
            route_complete: round.route_complete(),
            has_reference: reference.is_some(),
            g2o: has_graph.then(|| g2o_file_name(m)),
        };
        // Trial 0's round describes the robot, its sensors and the world for log.json.
        Ok((trial, (m == 0).then_some((round, occupancy))))
    };
    let trials = scenario.trials();
    let results = map_trials((0..trials).collect(), options.threads, one)?;
    let mut metas = Vec::with_capacity(results.len());
    let mut first = None;
    for r in results {
        let (m, round) = r?;
        metas.push(m);
        first = first.or(round);
    }
    let steps = metas.iter().map(|m| m.steps).collect();
    let log = meta::log_json(
        &scenario,
        &metas,
        first.as_ref().map(|f| &f.0),
        first.as_ref().and_then(|f| f.1.as_deref()),
    );
    let scenario_path = dir.join(SCENARIO_FILE);
    write_atomically(&scenario_path, |mut w| {
        w.write_all(scenario_text.as_bytes())?;
        Ok(w)
    })?;
    let log_path = dir.join("log.json");
    write_atomically(&log_path, |mut w| {
        serde_json::to_writer_pretty(&mut w, &log)?;
        w.write_all(b"\n")?;
        Ok(w)
    })?;
    let mut files = vec![log_path, scenario_path];
    for m in &metas {
        files.push(dir.join(&m.file));
        files.push(dir.join(&m.mcap));
        if let Some(g) = &m.g2o {
            files.push(dir.join(g));
        }
    }
    Ok(ExportSummary {
        dir: dir.to_owned(),
        files,
        steps,
    })
}

#[cfg(test)]
mod read_tests;
#[cfg(test)]
mod tests;
