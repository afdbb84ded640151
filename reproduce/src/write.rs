//! [`write_reproduction`]: `REPORT.md`, each paper's `summary.json`, and each run's own outputs
//! (the files of [`swarmslam_envs::output::write_outputs`]) under the output folder.

use super::{PaperReport, ReportHeader, render_report};
use std::path::{Path, PathBuf};
use swarmslam_envs::output::{OutputError, write_outputs};

/// The raw numbers of one paper as pretty-printed JSON with a final newline: the protocol text,
/// every run (label, scenario file, trials, wall time, the estimator entries as run, and the
/// run's [`swarmslam_envs::runner::RunSummary`]) and the paper's extra numbers.
pub fn paper_summary_json(report: &PaperReport) -> String {
    let runs: Vec<serde_json::Value> = report
        .runs
        .iter()
        .map(|m| {
            serde_json::json!({
                "label": m.label,
                "scenario_file": m.scenario_file,
                "trials": m.trials,
                "wall_s": m.wall_s,
                "estimators": m.estimators,
                "summary": m.summary,
            })
        })
        .collect();
    let v = serde_json::json!({
        "paper": report.paper.name(),
        "protocol": report.protocol,
        "wall_s": report.wall_s,
        "runs": runs,
        "extra": report.extra,
    });
    // Plain values, strings and serialisable summaries: this cannot fail.
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}

/// A folder name for a run label: lowercase ASCII letters, digits and `-`.
pub fn run_dir_name(label: &str) -> String {
    let mut out = String::with_capacity(label.len());
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if c == '.' {
            out.push('p');
        } else if !out.ends_with('-') {
            out.push('-');
        }
    }
    out.trim_matches('-').to_owned()
}

/// Writes `dir/REPORT.md`, `dir/<paper>/summary.json` and every run's outputs in
/// `dir/<paper>/<run>/`; returns the paths of the report and the summaries.
///
/// # Errors
/// [`OutputError`] naming the file that could not be written.
pub fn write_reproduction(
    dir: &Path,
    header: &ReportHeader,
    reports: &[PaperReport],
) -> Result<Vec<PathBuf>, OutputError> {
    for r in reports {
        let paper_dir = dir.join(r.paper.name());
        for m in &r.runs {
            write_outputs(&m.result, &paper_dir.join(run_dir_name(&m.label)))?;
        }
    }
    write_report_files(dir, header, reports)
}

/// [`write_reproduction`] but for the runs' outputs, which a reproduction with a
/// [`crate::RunStore`] in `dir` has written as each run finished: `dir/REPORT.md` and each
/// paper's `summary.json`, figures and data files. Returns the paths of the report and the
/// summaries.
///
/// # Errors
/// [`OutputError`] naming the file that could not be written.
pub fn write_report_files(
    dir: &Path,
    header: &ReportHeader,
    reports: &[PaperReport],
) -> Result<Vec<PathBuf>, OutputError> {
    let mut written = Vec::new();
    for r in reports {
        let paper_dir = dir.join(r.paper.name());
        let path = paper_dir.join("summary.json");
        write_file(&path, &paper_summary_json(r))?;
        written.push(path);
        for f in &r.figures {
            let path = paper_dir.join(&f.file);
            write_file(&path, &f.svg)?;
            written.push(path);
        }
        for (file, text) in &r.data_files {
            let path = paper_dir.join(file);
            write_file(&path, text)?;
            written.push(path);
        }
    }
    let path = dir.join("REPORT.md");
    write_file(&path, &render_report(header, reports))?;
    written.insert(0, path);
    Ok(written)
}

fn write_file(path: &Path, text: &str) -> Result<(), OutputError> {
    let io = |p: &Path, e: std::io::Error| OutputError::Io {
        path: p.to_owned(),
        message: e.to_string(),
    };
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| io(parent, e))?;
    }
    swarmslam_envs::atomic_write::write_bytes_atomically(path, text.as_bytes())
        .map_err(|e| io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_labels_become_folder_names() {
        assert_eq!(run_dir_name("non-circular N=50"), "non-circular-n-50");
        assert_eq!(run_dir_name("φ0 = 0.005"), "0-0p005");
        assert_eq!(run_dir_name("case TR"), "case-tr");
    }
}
