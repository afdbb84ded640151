//! `swarmslam reproduce PAPER`: runs the protocols of the source papers (p0 … p4), the consistency study, or all, on the
//! shipped scenarios and writes `REPORT.md`, each paper's `summary.json` and every run's outputs.
//!
//! ```text
//! swarmslam reproduce all --out runs/reproduce
//! swarmslam reproduce p0 --trials 2 --quiet
//! swarmslam reproduce all --trials p3=1,p4=2
//! ```

use super::{CliError, print_out};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use std::time::{SystemTime, UNIX_EPOCH};
use swarmslam_reproduce::{
    Block, Outcome, Paper, PaperReport, ReportHeader, ReproduceOptions, TrialCounts, reproduce,
    write_reproduction,
};

/// The shipped scenarios of this source tree.
const BUILT_IN_SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

/// Arguments of `swarmslam reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// The paper: p0, p1, p2, p3, p4, consistency, or all.
    pub paper: String,
    /// Output folder: `REPORT.md`, `<paper>/summary.json` and each run's outputs.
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
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the selected papers one after the other; the report is rewritten after each paper, so a
/// long `all` run leaves the finished papers on disk even if a later one fails.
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
    };
    let header = header();
    let mut reports: Vec<PaperReport> = Vec::with_capacity(papers.len());
    for paper in papers {
        bar.set_prefix(paper.to_string());
        let report = reproduce(paper, &options);
        let report = match report {
            Ok(r) => r,
            Err(e) => {
                bar.finish_and_clear();
                return Err(e.into());
            }
        };
        let line = outcome_line(&report);
        reports.push(report);
        write_reproduction(&args.out, &header, &reports)?;
        bar.suspend(|| print_out(&line))?;
    }
    bar.finish_and_clear();
    print_out(&format!(
        "wrote {} (and <paper>/summary.json, one folder per run)\n",
        args.out.join("REPORT.md").display()
    ))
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

/// The report header: this command line, the time, the commit and the machine.
fn header() -> ReportHeader {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let profile = if cfg!(debug_assertions) {
        "debug build"
    } else {
        "release build"
    };
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    ReportHeader {
        command: format!("swarmslam {}", args.join(" ")),
        date: utc_now(),
        commit: commit(),
        machine: format!(
            "{cores} logical cores available ({}/{}), {profile}; the machine is shared with other \
             jobs, so timings are indicative and only their ratios within one run are compared",
            std::env::consts::OS,
            std::env::consts::ARCH
        ),
    }
}

/// The source tree's commit (`git rev-parse`), noting uncommitted changes; `unknown` without git.
fn commit() -> String {
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
    };
    match git(&["rev-parse", "HEAD"]) {
        Some(hash) => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"])
                .is_some_and(|s| !s.is_empty());
            if dirty {
                format!("{hash} (the working tree had uncommitted changes)")
            } else {
                hash
            }
        }
        None => "unknown (not a git checkout)".to_owned(),
    }
}

/// The current time as `YYYY-MM-DD HH:MM UTC`.
fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, rem) = (secs / 86_400, secs % 86_400);
    let (y, m, d) = civil_from_days(days as i64);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        (rem % 3600) / 60
    )
}

/// Days since 1970-01-01 to a proleptic Gregorian date (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_convert() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_454), (2026, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
    }
}
