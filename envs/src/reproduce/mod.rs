//! Reproductions of the five source papers (issue 3 §4): each paper's protocol (docs/protocols.md)
//! run on the shipped scenario files, our numbers beside the paper's, and whether our result
//! shows the qualitative expectation docs/protocols.md states.
//!
//! [`reproduce`] runs one paper and returns a [`PaperReport`]; [`write_reproduction`] writes
//! `REPORT.md` ([`render_report`]), each paper's `summary.json` and every run's own outputs.
//! A protocol loads a shipped scenario with [`crate::scenario::Scenario::load`], overrides its
//! estimator list (and, where the protocol needs it, a few keys), and runs it with
//! [`crate::runner::run_scenario`]. Nothing here is tuned toward a paper's number: the estimators
//! run with the parameters docs/protocols.md gives, and a disagreement is reported as such.

mod cells;
mod derived;
mod error;
mod options;
mod p0;
mod p1;
mod p2;
mod p3;
mod p4;
mod p4_sweep;
mod paper;
mod protocol;
mod report;
mod section;
#[cfg(test)]
mod testdata;
mod verdicts;
mod write;

pub use error::ReproduceError;
pub use options::{ReproduceOptions, ReproduceProgress, TrialCounts};
pub use paper::Paper;
pub use protocol::Measured;
pub use report::{ReportHeader, render_report};
pub use section::{Block, Outcome, PaperReport, Section, Table, Verdict};
pub use write::{paper_summary_json, run_dir_name, write_reproduction};

use std::time::Instant;

/// Runs `paper`'s protocol and returns its report.
///
/// # Errors
/// [`ReproduceError`] if a shipped scenario cannot be loaded or a run fails.
pub fn reproduce(paper: Paper, options: &ReproduceOptions) -> Result<PaperReport, ReproduceError> {
    let start = Instant::now();
    let protocol = protocol::Protocol::new(paper, options);
    let mut report = match paper {
        Paper::P0 => p0::run(&protocol)?,
        Paper::P1 => p1::run(&protocol)?,
        Paper::P2 => p2::run(&protocol)?,
        Paper::P3 => p3::run(&protocol)?,
        Paper::P4 => p4::run(&protocol)?,
    };
    if let Some(t) = options.max_time {
        report.protocol.push_str(&format!(
            " **Shortened run:** every trial was cut at {t} s of simulated time by --max-time, so \
             the numbers are not the protocol's."
        ));
    }
    if let Some(n) = options.trials.for_paper(paper) {
        report.protocol.push_str(&format!(
            " **Reduced run:** --trials set {n} trial(s) per run instead of the protocol's count."
        ));
    }
    report.wall_s = start.elapsed().as_secs_f64();
    Ok(report)
}
