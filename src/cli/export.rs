//! `swarmslam export SCENARIO --out DIR`: each trial's measurement log (docs/log_format.md).

use super::run::TrialArgs;
use super::{CliError, print_out};
use clap::Args;
use std::path::PathBuf;
use std::sync::Arc;
use swarmslam_envs::export::export_scenario;
use swarmslam_envs::runner::RunOptions;
use swarmslam_envs::scenario::Scenario;

/// Arguments of `swarmslam export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The scenario file (`scenarios/*.toml`).
    pub scenario: PathBuf,
    /// Output folder: `log.json`, `scenario.toml` and one `trial-NNN.npz` and `trial-NNN.mcap`
    /// per trial.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Trials, seed and time limit, as for `swarmslam run` (trial m is the trial `run` drives).
    #[command(flatten)]
    pub trials: TrialArgs,
    /// No progress line.
    #[arg(long)]
    pub quiet: bool,
}

/// Records the trials and writes the export.
pub fn export(args: &ExportArgs) -> Result<(), CliError> {
    let scenario = Scenario::load(&args.scenario)?;
    let quiet = args.quiet;
    let options = RunOptions {
        progress: Some(Arc::new(move |done, total| {
            if !quiet {
                eprintln!("exported trial {done}/{total}");
            }
        })),
        ..args.trials.options()
    };
    let summary = export_scenario(&scenario, &options, &args.out)?;
    let steps: usize = summary.steps.iter().sum();
    print_out(&format!(
        "wrote {} files to {} (log.json, scenario.toml, trial-*.npz, trial-*.mcap, trial-*.g2o with a landmark detector): {} trial{}, {} control steps\n",
        summary.files.len(),
        summary.dir.display(),
        summary.steps.len(),
        if summary.steps.len() == 1 { "" } else { "s" },
        steps
    ))
}
