//! `swarmslam reproduce PAPER`: runs the protocols of the source papers (p0 … p4), the consistency study, or all, on the
//! shipped scenarios and writes `REPORT.md`, each paper's `summary.json` and every run's outputs.
//!
//! ```text
//! swarmslam reproduce all --out runs/reproduce
//! swarmslam reproduce p0 --trials 2 --quiet
//! swarmslam reproduce all --trials p3=1,p4=2
//! ```
//!
//! The output folder is held for the command ([`folder`]: a lock and `reproduce.json`), and each
//! run's folder in it keeps the run's finished trials as they end (a
//! [`swarmslam_envs::output::RunDir`]). SIGINT or SIGTERM stops the reproduction: the trials in
//! flight are dropped, the interrupted run's outputs are written with `"complete": false`, the
//! report keeps only the papers finished before, and `--resume` continues from the records.

mod folder;
mod header;

use super::interrupt::Interrupts;
use super::resume::CommandLine;
use super::{CliError, print_out};
use clap::Args;
use folder::ReproduceIdentity;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use swarmslam_envs::output::Existing;
use swarmslam_reproduce::{
    Block, Outcome, Paper, PaperReport, ReproduceError, ReproduceOptions, RunStore, TrialCounts,
    reproduce, write_report_files,
};

/// The shipped scenarios of this source tree.
const BUILT_IN_SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

/// Arguments of `swarmslam reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// The paper: p0, p1, p2, p3, p4, consistency, or all.
    pub paper: String,
    /// Output folder: `REPORT.md`, `<paper>/summary.json` and each run's outputs (with its
    /// finished trials' records, `records/`). A folder holding another reproduction's outputs
    /// (other papers, trial counts, time limit or start stride) is refused unless `--force` or
    /// `--resume` is given (the same reproduction again rewrites its own); a folder another
    /// command is writing into is refused always.
    #[arg(long, value_name = "DIR", default_value = "runs/reproduce")]
    pub out: PathBuf,
    /// Trials instead of the protocols' counts, for a quick run: N for every paper, or a comma
    /// list such as `p3=1,p4=2` (the report states every count used).
    #[arg(long, value_name = "N|pK=N,...")]
    pub trials: Option<String>,
    /// Folder of the shipped scenario files (default: this source tree's `scenarios/`, else
    /// `./scenarios`).
    #[arg(long, value_name = "DIR")]
    pub scenarios: Option<PathBuf>,
    /// Time limit of every trial, seconds, instead of the scenarios' (a shortened run for
    /// tests; the report says so).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub max_time: Option<f64>,
    /// P3's start stride instead of the protocol's 10: localisation restarts at every N-th scan of
    /// a test round (a larger N for a quick run; the report says so).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10_000))]
    pub start_stride: Option<u64>,
    /// Worker threads for the trials (default: one per core). Results do not depend on it.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Replace the outputs of an earlier reproduction in the output folder (`REPORT.md`, each
    /// paper's `summary.json`, and each run's outputs and records as the run starts; other files
    /// stay).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// Continue the interrupted reproduction in the output folder: the runs' trials whose
    /// records it holds are not run again (work outside the runs, such as P3's recorded rounds,
    /// is recomputed), and the outputs equal an uninterrupted reproduction's (timings aside).
    /// Needs the same paper, `--trials`, `--max-time`, `--start-stride` and scenario files.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the selected papers one after the other; the report is rewritten after each paper, so a
/// long `all` run leaves the finished papers on disk even if a later one fails. Interrupted,
/// keeps what finished and returns [`CliError::Interrupted`].
pub fn run(args: &ReproduceArgs) -> Result<(), CliError> {
    let papers = Paper::parse_selection(&args.paper)?;
    let trials = match &args.trials {
        Some(t) => TrialCounts::parse(t)?,
        None => TrialCounts::default(),
    };
    let scenarios = args.scenarios.clone().unwrap_or_else(|| {
        let built_in = Path::new(BUILT_IN_SCENARIOS);
        if built_in.is_dir() {
            built_in.to_owned()
        } else {
            PathBuf::from("scenarios")
        }
    });
    // Checked before the output folder is made: a bad folder writes nothing.
    if !scenarios.is_dir() {
        return Err(CliError::NoScenarios(scenarios));
    }
    let existing = Existing::from_flags(args.force, args.resume);
    let identity = ReproduceIdentity::of(&papers, &trials, args.max_time, args.start_stride);
    let _held = folder::hold(&args.out, &identity, existing)?;
    let interrupts = Interrupts::install()?;
    let bar = progress_bar(args.quiet);
    let on_trial = bar.clone();
    let options = ReproduceOptions {
        scenarios_dir: scenarios,
        trials,
        max_time: args.max_time,
        start_stride: args.start_stride.and_then(|n| usize::try_from(n).ok()),
        threads: args.threads,
        progress: Some(Arc::new(move |label: &str, done: usize, total: usize| {
            if done == 0 {
                on_trial.set_message(label.to_owned());
                on_trial.set_length(total as u64);
            }
            on_trial.set_position(done as u64);
        })),
        store: Some(RunStore {
            dir: args.out.clone(),
            existing,
        }),
        cancel: Some(interrupts.flag()),
    };
    let header = header::header();
    let mut reports: Vec<PaperReport> = Vec::with_capacity(papers.len());
    for &paper in &papers {
        if let (Some(signal), Some(last)) = (interrupts.received(), reports.last()) {
            bar.finish_and_clear();
            return Err(interrupted(
                args,
                Some(signal),
                &format!(
                    "after {} ({} of {} papers done, in REPORT.md)",
                    last.paper,
                    reports.len(),
                    papers.len()
                ),
            ));
        }
        bar.set_prefix(paper.to_string());
        let report = match reproduce(paper, &options) {
            Ok(r) => r,
            Err(e) => {
                bar.finish_and_clear();
                return Err(match e {
                    ReproduceError::Interrupted {
                        paper,
                        stage,
                        run_dir,
                    } => interrupted(
                        args,
                        interrupts.received(),
                        &stopped_in(paper, &stage, run_dir.as_deref()),
                    ),
                    e => e.into(),
                });
            }
        };
        let line = outcome_line(&report);
        reports.push(report);
        write_report_files(&args.out, &header, &reports)?;
        bar.suspend(|| print_out(&line))?;
    }
    bar.finish_and_clear();
    print_out(&format!(
        "wrote {} (and <paper>/summary.json, one folder per run)\n",
        args.out.join("REPORT.md").display()
    ))
}

/// What an interruption inside `paper` stopped and kept, for the message.
fn stopped_in(paper: Paper, stage: &str, run_dir: Option<&Path>) -> String {
    let kept = match run_dir {
        Some(dir) => format!(
            "; its finished trials are kept in {} (summary.json says \"complete\": false)",
            dir.display()
        ),
        None => String::new(),
    };
    format!("in {paper} during {stage}{kept}; REPORT.md has only the papers finished before")
}

/// [`CliError::Interrupted`] for a reproduction stopped by `signal` (name, exit status),
/// `what` saying where, with the command that resumes it.
fn interrupted(args: &ReproduceArgs, signal: Option<(&str, u8)>, what: &str) -> CliError {
    let (signal, code) = signal.unwrap_or(("a signal", 130));
    let resume = CommandLine::new("reproduce")
        .arg(&args.paper)
        .option("--trials", args.trials.as_deref())
        .option("--scenarios", args.scenarios.as_ref().map(|s| s.display()))
        .option("--max-time", args.max_time)
        .option("--start-stride", args.start_stride)
        .resume_into(&args.out);
    CliError::Interrupted {
        code,
        message: format!("interrupted by {signal} {what}; resume with: {resume}"),
    }
}

/// `P0: 12 s — yes 3, partly 1, no 0, not measured 0`.
fn outcome_line(r: &PaperReport) -> String {
    let mut counts = [0usize; 4];
    for s in &r.sections {
        for b in &s.blocks {
            if let Block::Verdicts(v) = b {
                for v in v {
                    counts[match v.outcome {
                        Outcome::Yes => 0,
                        Outcome::Partly => 1,
                        Outcome::No => 2,
                        Outcome::NotMeasured => 3,
                    }] += 1;
                }
            }
        }
    }
    format!(
        "{}: {:.0} s — yes {}, partly {}, no {}, not measured {}\n",
        r.paper, r.wall_s, counts[0], counts[1], counts[2], counts[3]
    )
}

/// A bar on stderr when it is a terminal and `--quiet` is not given, else a hidden one.
fn progress_bar(quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(1);
    if let Ok(style) = ProgressStyle::with_template(
        "{prefix} {msg:24} {bar:30} {pos}/{len} trials  {elapsed_precise}",
    ) {
        bar.set_style(style);
    }
    bar
}
