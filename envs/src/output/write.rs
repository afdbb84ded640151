//! [`write_outputs`]: every output file of a run, rendered in memory first, then written.

use super::landmarks_csv::map_flags;
use super::report::render_report;
use super::tum::tum_trajectory;
use super::{OutputError, errors_csv, landmarks_csv, particles_csv};
use crate::atomic_write::write_bytes_atomically;
use crate::runner::{RunResult, TrialRecord};
use std::path::{Path, PathBuf};

/// The files [`write_outputs`] wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WrittenOutputs {
    /// The output folder.
    pub dir: PathBuf,
    /// Every file written, in writing order.
    pub files: Vec<PathBuf>,
}

/// The folder of trial `m` inside the output folder: `trial-000`, `trial-001`, …
pub fn trial_dir_name(trial: u32) -> String {
    format!("trial-{trial:03}")
}

/// Every output file of `result` as `(path relative to the output folder, contents)`:
/// `summary.json`, `errors.csv`, `report.svg`, and per trial `trial-NNN/truth.tum`,
/// `trial-NNN/<estimator id>.tum` holding exactly the evaluation steps (the RMSE's samples) and,
/// for every estimator that returns a map ([`has_map`](super::has_map)), `trial-NNN/<estimator id>_landmarks.csv`,
/// and for every estimator whose particle count adapts, `trial-NNN/<estimator id>_particles.csv`.
///
/// # Errors
/// [`OutputError::Plot`].
pub fn render_outputs(result: &RunResult) -> Result<Vec<(PathBuf, String)>, OutputError> {
    let mapping = map_flags(result);
    let mut files = vec![
        (PathBuf::from("summary.json"), result.summary_json()),
        (PathBuf::from("errors.csv"), errors_csv(result)),
        (PathBuf::from("report.svg"), render_report(result)?),
    ];
    for trial in &result.trials {
        files.extend(trial_files(
            trial,
            &result.estimator_ids,
            &mapping,
            result.d_gate,
        ));
    }
    Ok(files)
}

/// The files of `trial`'s folder ([`render_outputs`]) in a run with estimators `ids`, where
/// `mapping[i]` says whether estimator `i` returns a map in some trial and `d_gate` is the run's
/// association gate.
pub(crate) fn trial_files(
    trial: &TrialRecord,
    ids: &[String],
    mapping: &[bool],
    d_gate: f64,
) -> Vec<(PathBuf, String)> {
    let dir = PathBuf::from(trial_dir_name(trial.trial));
    let mut files = vec![(
        dir.join("truth.tum"),
        tum_trajectory(&trial.eval_t, trial.eval_truth.iter().copied()),
    )];
    for (i, (id, track)) in ids.iter().zip(&trial.estimators).enumerate() {
        files.push((
            dir.join(format!("{id}.tum")),
            tum_trajectory(&trial.eval_t, track.eval.iter().map(|e| e.pose)),
        ));
        if !track.health.is_empty() {
            files.push((
                dir.join(format!("{id}_particles.csv")),
                particles_csv(&trial.eval_t, &track.health),
            ));
        }
        if mapping[i] {
            files.push((
                dir.join(format!("{id}_landmarks.csv")),
                landmarks_csv(trial, i, d_gate),
            ));
        }
    }
    files
}

/// Writes every output of `result` into `dir` (created if needed; existing files of the same
/// names are replaced, other files are left alone). Each file is written atomically
/// ([`crate::atomic_write`]): a reader sees the old file or the whole new one.
///
/// Everything is rendered in memory before the first file is written, so a rendering error
/// leaves `dir` untouched.
///
/// # Errors
/// As [`render_outputs`], or [`OutputError::Io`] naming the file that could not be written.
pub fn write_outputs(result: &RunResult, dir: &Path) -> Result<WrittenOutputs, OutputError> {
    let rendered = render_outputs(result)?;
    let mut written = Vec::with_capacity(rendered.len());
    for (rel, text) in rendered {
        written.push(write_file(dir, &rel, &text)?);
    }
    Ok(WrittenOutputs {
        dir: dir.to_owned(),
        files: written,
    })
}

/// Writes `text` as `dir/rel` atomically (creating its folder) and returns the path.
pub(crate) fn write_file(dir: &Path, rel: &Path, text: &str) -> Result<PathBuf, OutputError> {
    let path = dir.join(rel);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| io_error(parent, &e))?;
    }
    write_bytes_atomically(&path, text.as_bytes()).map_err(|e| io_error(&path, &e))?;
    Ok(path)
}

/// [`OutputError::Io`] for `path`, without the OS error number.
pub(crate) fn io_error(path: &Path, e: &std::io::Error) -> OutputError {
    let text = e.to_string();
    let message = match text.rfind(" (os error ") {
        Some(i) if text.ends_with(')') => text[..i].to_owned(),
        _ => text,
    };
    OutputError::Io {
        path: path.to_owned(),
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::{ERRORS_CSV_HEADER, LANDMARKS_CSV_HEADER, colour, hex, parse_tum};
    use crate::runner::synthetic::synthetic_result;
    use swarmslam_sim::debug_draw::DrawRole;

    fn file<'a>(files: &'a [(PathBuf, String)], name: &str) -> &'a str {
        &files.iter().find(|(p, _)| p == Path::new(name)).unwrap().1
    }

    #[test]
    fn renders_every_file() {
        let files = render_outputs(&synthetic_result()).unwrap();
        let names: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
        assert_eq!(
            names,
            [
                "summary.json",
                "errors.csv",
                "report.svg",
                "trial-000/truth.tum",
                "trial-000/dr.tum",
                "trial-000/slam.tum",
                "trial-000/slam_landmarks.csv",
                "trial-001/truth.tum",
                "trial-001/dr.tum",
                "trial-001/slam.tum",
                "trial-001/slam_landmarks.csv",
            ]
        );
    }

    #[test]
    fn tum_files_reproduce_the_per_trial_rmse() {
        let result = synthetic_result();
        let summary = result.summary();
        let files = render_outputs(&result).unwrap();
        for trial in 0..2 {
            let truth = parse_tum(file(&files, &format!("trial-00{trial}/truth.tum"))).unwrap();
            for id in ["dr", "slam"] {
                let est = parse_tum(file(&files, &format!("trial-00{trial}/{id}.tum"))).unwrap();
                assert_eq!(est.len(), truth.len());
                let sq: f64 = truth
                    .iter()
                    .zip(&est)
                    .map(|((t0, a), (t1, b))| {
                        assert_eq!(t0, t1);
                        a.distance(b).powi(2)
                    })
                    .sum();
                let rmse = (sq / truth.len() as f64).sqrt();
                let expected = summary.estimator(id).unwrap().position_rmse_m.per_trial[trial];
                assert!(
                    (rmse - expected.unwrap()).abs() < 1e-8,
                    "{id} trial {trial}"
                );
            }
        }
    }

    #[test]
    fn errors_csv_has_a_row_per_trial_step_and_estimator() {
        let csv = errors_csv(&synthetic_result());
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], ERRORS_CSV_HEADER.trim_end());
        assert_eq!(lines.len(), 1 + 2 * 4 * 2);
        assert_eq!(lines[1], "0,0.200000000,dr,0.500000000,2.000000000");
        assert_eq!(lines[2], "0,0.200000000,slam,0.000000000,0.000000000");
        assert_eq!(lines[16], "1,0.800000000,slam,0.100000000,-1.000000000");
    }

    #[test]
    fn landmarks_csv_lists_the_final_map_with_its_paired_truth() {
        let result = synthetic_result();
        let files = render_outputs(&result).unwrap();
        let csv = file(&files, "trial-001/slam_landmarks.csv");
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], LANDMARKS_CSV_HEADER.trim_end());
        assert_eq!(lines.len(), 3);
        // Landmark 0 is 0.5 m off its truth (5, 3); landmark 1 is exact.
        assert_eq!(
            lines[1],
            "0,5.300000000,3.400000000,1.000000000,0.000000000,1.000000000,\
             0,5.000000000,3.000000000,0.500000000"
        );
        assert!(lines[2].ends_with(",1,0.000000000,-2.000000000,0.000000000"));
        // Without ids and with a 0.4 m gate the far estimate is spurious: empty truth columns.
        let mut r = result;
        r.d_gate = 0.4;
        r.trials[1].estimators[1].landmarks[0].id = None;
        let csv = landmarks_csv(&r.trials[1], 1, r.d_gate);
        let lines: Vec<&str> = csv.lines().collect();
        assert!(
            lines[1].starts_with(",5.300000000,") && lines[1].ends_with(",,,"),
            "{csv}"
        );
        assert!(
            lines[2].ends_with(",1,0.000000000,-2.000000000,0.000000000"),
            "{csv}"
        );
        // Dead reckoning has no map, so no file.
        assert!(!files.iter().any(|(p, _)| p.ends_with("dr_landmarks.csv")));
    }

    #[test]
    fn report_is_an_svg_with_a_path_per_estimator() {
        let svg = render_report(&synthetic_result()).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for (i, id) in ["dr", "slam"].iter().enumerate() {
            let stroke = format!("stroke=\"{}\"", hex(colour(DrawRole::Estimate(i))));
            let paths = svg
                .match_indices("<polyline")
                .filter(|(at, _)| svg[*at..].split('>').next().unwrap().contains(&stroke))
                .count();
            // Map path, error curve and both legend swatches at least.
            assert!(paths >= 4, "{id}: {paths} polylines");
            // Legend entries: plotters writes text content on its own line.
            assert!(svg.contains(&format!(">\n{id}\n</text>")), "{id}");
        }
        // The band of two trials is drawn as a translucent polygon.
        assert!(svg.contains("<polygon opacity=\"0.18\""));
        // The final map of trial 0: one ring per slam landmark in its colour, none for dr.
        let rings = |i: usize| {
            let stroke = format!("stroke=\"{}\"", hex(colour(DrawRole::Estimate(i))));
            svg.match_indices("<circle")
                .filter(|(at, _)| svg[*at..].split('>').next().unwrap().contains(&stroke))
                .count()
        };
        assert_eq!((rings(0), rings(1)), (0, 2));
    }

    #[test]
    fn writes_into_a_new_folder_and_reports_io_errors() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("runs").join("synthetic");
        let result = synthetic_result();
        let written = write_outputs(&result, &dir).unwrap();
        assert_eq!(written.files.len(), 11);
        let summary = std::fs::read_to_string(dir.join("summary.json")).unwrap();
        assert_eq!(summary, result.summary_json());
        assert!(dir.join("trial-001/slam.tum").is_file());

        let blocker = tmp.path().join("file");
        std::fs::write(&blocker, "x").unwrap();
        let e = write_outputs(&result, &blocker.join("out")).unwrap_err();
        assert!(matches!(e, OutputError::Io { .. }), "{e}");
        assert!(e.to_string().starts_with("cannot write "), "{e}");
    }
}
