//! `swarmslam replay LOG_DIR`: estimators on an exported log instead of the simulator, with the
//! outputs of `swarmslam run` (docs/log_format.md#replay).

use super::CliError;
use super::run::write_and_print;
use clap::Args;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use swarmslam_envs::export::read_log;
use swarmslam_envs::replay::{ReplayError, replay_log};
use swarmslam_envs::runner::RunOptions;
use swarmslam_envs::scenario::Scenario;

/// Arguments of `swarmslam replay`.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The export folder (`swarmslam export … --out LOG_DIR`).
    pub log_dir: PathBuf,
    /// Run this scenario file's `[[estimators]]` (and `[evaluation]`) instead of the log's own;
    /// the rest of the file is ignored: the log fixes the world, robot, sensors and trials.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Output folder (default: `runs/<scenario name>-replay/`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads for the trials (default: one per core). Results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
}

/// Replays the log, writes the outputs and prints the table.
pub fn replay(args: &ReplayArgs) -> Result<(), CliError> {
    let estimators = args.scenario.as_deref().map(Scenario::load).transpose()?;
    let out = match &args.out {
        Some(out) => out.clone(),
        None => {
            let log = read_log(&args.log_dir).map_err(ReplayError::from)?;
            Path::new("runs").join(format!("{}-replay", log.scenario.name()))
        }
    };
    let quiet = args.quiet;
    let options = RunOptions {
        threads: args.threads,
        progress: Some(Arc::new(move |done, total| {
            if !quiet {
                eprintln!("replayed trial {done}/{total}");
            }
        })),
        ..RunOptions::default()
    };
    let result = replay_log(&args.log_dir, estimators.as_ref(), options)?;
    write_and_print(&result, &out, false)
}
