//! # swarmslam_reproduce — the five source papers' protocols, for `swarmslam reproduce`
//!
//! Reproductions of the five source papers: each paper's protocol (docs/protocols.md)
//! run on the shipped scenario files, our numbers beside the paper's, and whether our result
//! shows the qualitative expectation docs/protocols.md states.
//!
//! [`reproduce`] runs one paper and returns a [`PaperReport`]; [`write_reproduction`] writes
//! `REPORT.md` ([`render_report`]), each paper's `summary.json` and every run's own outputs.
//! With a [`RunStore`], each run keeps its finished trials on disk as they end and writes its
//! outputs itself, so that a reproduction stopped through [`ReproduceOptions::cancel`] resumes
//! where it stopped ([`write_report_files`] then writes the rest).
//! A protocol loads a shipped scenario with [`swarmslam_envs::scenario::Scenario::load`], overrides its
//! estimator list (and, where the protocol needs it, a few keys), and runs it with
//! [`swarmslam_envs::runner::run_scenario`]. Nothing here is tuned toward a paper's number: the estimators
//! run with the parameters docs/protocols.md gives, and a disagreement is reported as such.

mod consistency_study;
mod error;
mod markdown;
mod options;
mod p0_pso_fastslam;
mod p1_consistency;
mod p1_key_landmarks;
mod p1_quadruped_swarm_fastslam;
mod p2_laser_feature_fastslam;
mod p3_kidnap_tracking;
mod p4_firefly_scan_matching;
mod p4_objective_bias;
mod p4_parameter_sweeps;
mod paper;
mod protocol;
mod report_model;
mod run_statistics;
mod swarm_ablation;
mod table_cells;
#[cfg(test)]
mod testdata;
mod verdicts;
mod write;

pub use error::ReproduceError;
pub use markdown::{ReportHeader, render_report};
pub use options::{ReproduceOptions, ReproduceProgress, RunStore, TrialCounts};
pub use paper::Paper;
pub use protocol::Measured;
pub use report_model::{Block, Figure, Outcome, PaperReport, Section, Table, Verdict};
pub use write::{paper_summary_json, run_dir_name, write_report_files, write_reproduction};

use std::time::Instant;

/// Runs `paper`'s protocol and returns its report.
///
/// # Errors
/// [`ReproduceError`] if a shipped scenario cannot be loaded or a run fails.
pub fn reproduce(paper: Paper, options: &ReproduceOptions) -> Result<PaperReport, ReproduceError> {
    let start = Instant::now();
    let protocol = protocol::Protocol::new(paper, options);
    let mut report = match paper {
        Paper::P0 => p0_pso_fastslam::run(&protocol)?,
        Paper::P1 => p1_quadruped_swarm_fastslam::run(&protocol)?,
        Paper::P2 => p2_laser_feature_fastslam::run(&protocol)?,
        Paper::P3 => p3_kidnap_tracking::run(&protocol)?,
        Paper::P4 => p4_firefly_scan_matching::run(&protocol)?,
        Paper::Consistency => consistency_study::run(&protocol)?,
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
    if let Some(n) = options.start_stride
        && paper == Paper::P3
    {
        report.protocol.push_str(&format!(
            " **Reduced run:** --start-stride restarted localisation at every {n}th scan instead              of every {}th.",
            p3_kidnap_tracking::START_STRIDE
        ));
    }
    report.wall_s = start.elapsed().as_secs_f64();
    Ok(report)
}
