//! `swarmslam run SCENARIO`: the trials, a progress bar, the summary table and the output files.
//!
//! The output folder is held for the run ([`RunDir`]: a lock, `run.json`, and each finished
//! trial's record in `records/` as soon as it is done). SIGINT or SIGTERM stops the run: the
//! trials in flight are dropped, the finished ones written (`summary.json` says
//! `"complete": false`), and `--resume` continues from their records.

use super::interrupt::Interrupts;
use super::resume::CommandLine;
use super::table::summary_table;
use super::{CliError, print_out};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use swarmslam_envs::output::{
    Existing, RunDir, RunIdentity, StreamOptions, write_mcaps, write_outputs,
    write_streamed_outputs,
};
use swarmslam_envs::runner::{
    ControlTracks, RunOptions, RunResult, RunSummary, run_scenario_streamed, scenario_of_run,
};
use swarmslam_envs::scenario::Scenario;

/// The scenario run without arguments: `scenarios/default.toml` of this source tree.
const BUILT_IN_DEFAULT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/default.toml");

/// What a command may change about a scenario's trials (`run`, `export`).
#[derive(Debug, Default, Args)]
pub struct TrialArgs {
    /// Number of Monte Carlo trials (default: the scenario's `trials`).
    #[arg(long, value_name = "N")]
    pub trials: Option<u32>,
    /// Base seed; trial m uses seed + m (default: the scenario's `seed`).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Time limit of each trial, seconds (default: the scenario's `timing.max_time`).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub max_time: Option<f64>,
}

impl TrialArgs {
    /// The run options these arguments set (the rest default).
    pub fn options(&self) -> RunOptions {
        RunOptions {
            trials: self.trials,
            seed: self.seed,
            max_time_override: self.max_time,
            ..RunOptions::default()
        }
    }
}

/// Arguments of `swarmslam run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario file (`scenarios/*.toml`).
    pub scenario: PathBuf,
    /// Trials, seed and time limit.
    #[command(flatten)]
    pub trials: TrialArgs,
    /// Output folder (default: `runs/<scenario name>/`). A folder holding another run's outputs
    /// is refused unless `--force` or `--resume` is given (the same run again rewrites its own);
    /// a folder another run is writing into is refused always.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the outputs of an earlier run in the output folder (its `summary.json`,
    /// `errors.csv`, `report.svg`, `run.json`, `records/` and `trial-NNN/`; other files stay).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// Continue the interrupted run in the output folder: the trials whose records it holds are
    /// not run again, and the outputs equal an uninterrupted run's (timings aside). Needs the
    /// same scenario file, trials, seed, time limit and `--mcap`; an empty folder starts afresh.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads for the trials (default: one per core). Results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Also write `trial-NNN/run.mcap` per trial (truth, every estimator's poses and final map,
    /// for Foxglove); keeps every trial's per-control-step track.
    #[arg(long)]
    pub mcap: bool,
}

impl RunArgs {
    /// `run scenarios/default.toml` with the scenario's own settings: the source tree's copy when
    /// it exists (`cargo run` from anywhere), else `./scenarios/default.toml`.
    pub fn default_scenario() -> Self {
        let built_in = Path::new(BUILT_IN_DEFAULT);
        let scenario = if built_in.is_file() {
            built_in.to_owned()
        } else {
            PathBuf::from("scenarios").join("default.toml")
        };
        Self {
            scenario,
            trials: TrialArgs::default(),
            out: None,
            force: false,
            resume: false,
            quiet: false,
            threads: None,
            mcap: false,
        }
    }
}

/// Runs the trials (storing each finished trial's record in the output folder), writes the
/// outputs and prints the table; interrupted, writes the finished trials' outputs and returns
/// [`CliError::Interrupted`].
pub fn run(args: &RunArgs) -> Result<(), CliError> {
    let scenario = Scenario::load(&args.scenario)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("runs").join(scenario.name()));
    let control_tracks = if args.mcap {
        ControlTracks::All
    } else {
        ControlTracks::default()
    };
    let base = RunOptions {
        threads: args.threads,
        control_tracks,
        ..args.trials.options()
    };
    let identity = RunIdentity::of(&scenario_of_run(&scenario, &base)?, control_tracks);
    let existing = Existing::from_flags(args.force, args.resume);
    let (dir, finished) = RunDir::open(&out, &identity, existing)?;
    let dir = Arc::new(dir);
    let interrupts = Interrupts::install()?;
    let bar = progress_bar(u64::from(identity.trials), args.quiet);
    bar.set_position(finished.len() as u64);
    let on_trial = bar.clone();
    let store = Arc::clone(&dir);
    let options = RunOptions {
        progress: Some(Arc::new(move |done, _total| {
            on_trial.set_position(done as u64)
        })),
        cancel: Some(interrupts.flag()),
        on_record: Some(Arc::new(move |record| {
            store.store(record).map_err(|e| e.to_string())
        })),
        ..base
    };
    // Each record goes to disk as its trial ends and is dropped; the outputs are then written
    // from the stored records one at a time, so memory does not grow with the trial count.
    let run = run_scenario_streamed(&scenario, options, &finished);
    bar.finish_and_clear();
    let run = run?;
    let written = write_streamed_outputs(
        &out,
        run.meta.clone(),
        &run.world,
        &run.trials_done,
        |m| dir.load(m),
        StreamOptions { mcap: args.mcap },
    )?;
    if run.is_complete() {
        return print_summary(&written.summary, &written.dir, written.files, args.mcap);
    }
    let (signal, code) = interrupts.received().unwrap_or(("a signal", 130));
    Err(CliError::Interrupted {
        code,
        message: format!(
            "interrupted by {signal} after {} of {} trials; their outputs are in {} \
             (summary.json says \"complete\": false); resume with: {}",
            run.trials_done.len(),
            run.meta.trials_planned,
            out.display(),
            resume_command(args, &out)
        ),
    })
}

/// The command line that resumes the run of `args` into `out`.
fn resume_command(args: &RunArgs, out: &Path) -> String {
    let t = &args.trials;
    CommandLine::new("run")
        .arg(&args.scenario.display().to_string())
        .option("--trials", t.trials)
        .option("--seed", t.seed)
        .option("--max-time", t.max_time)
        .switch("--mcap", args.mcap)
        .resume_into(out)
}

/// Writes the outputs of `result` into `out` (with `mcap`, also each trial's `run.mcap`) and
/// prints the summary table: what `replay` ends with.
pub fn write_and_print(result: &RunResult, out: &Path, mcap: bool) -> Result<(), CliError> {
    let mut written = write_outputs(result, out)?;
    if mcap {
        written.files.extend(write_mcaps(result, out)?);
    }
    print_summary(&result.summary(), &written.dir, written.files.len(), mcap)
}

/// Prints the summary table of a run and the count of `files` written into `dir`.
fn print_summary(
    summary: &RunSummary,
    dir: &Path,
    files: usize,
    mcap: bool,
) -> Result<(), CliError> {
    let mut text = format!(
        "{} — {} trial{}, seed {}\n\n",
        summary.scenario,
        summary.trials,
        if summary.trials == 1 { "" } else { "s" },
        summary.seed
    );
    text.push_str(&summary_table(summary));
    text.push_str(&format!(
        "\nwrote {} files to {} (summary.json, errors.csv, report.svg, trial-*/*.tum{})\n",
        files,
        dir.display(),
        if mcap { ", trial-*/run.mcap" } else { "" }
    ));
    print_out(&text)
}

/// A bar on stderr when it is a terminal and `--quiet` is not given, else a hidden one.
fn progress_bar(trials: u64, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(trials);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} trials  {elapsed_precise} (eta {eta})")
    {
        bar.set_style(style);
    }
    bar
}
