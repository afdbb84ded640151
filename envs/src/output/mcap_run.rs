//! `trial-NNN/run.mcap` (`swarmslam run --mcap`): one trial's truth and estimates as an MCAP file
//! Foxglove opens (docs/log_format.md#mcap-of-a-run).
//!
//! | topic | schema | when |
//! |---|---|---|
//! | `/truth/tf` | `foxglove.FrameTransform` `world` → `base` | every control-track sample (t = 0 and every control step) when the trial kept its control track, else every evaluation step |
//! | `/landmarks/truth` | `foxglove.SceneUpdate` in `world` | once, at t = 0: the true landmarks the trial observed |
//! | `/estimators/<id>/pose` | `foxglove.PoseInFrame` in `world` | every evaluation step |
//! | `/estimators/<id>/tf` | `foxglove.FrameTransform` `world` → `<id>/base` | every control-track sample, when kept |
//! | `/estimators/<id>/map` | `foxglove.SceneUpdate` in `world` | once, at the trial's last time: the final map, for an estimator that maps |

use super::landmarks_csv::map_flags;
use super::{OutputError, trial_dir_name};
use crate::foxglove::messages::{
    Marker, MarkerStyle, frame_transform, nanos, pose_in_frame, scene_update,
};
use crate::foxglove::{
    BASE_FRAME, McapLog, Schema, TRUTH_TOPIC, WORLD_FRAME, write_true_landmarks,
};
use crate::runner::{RunResult, TrialRecord};
use std::io::{self, Cursor};
use std::path::{Path, PathBuf};
use swarmslam_sim::debug_draw::DrawRole;

/// The MCAP file's name inside each trial folder.
pub const RUN_MCAP: &str = "run.mcap";

/// Trial `k` of `result` (an index into [`RunResult::trials`]) as the bytes of an MCAP file.
///
/// # Errors
/// MCAP's limit of 65 535 channels (the file is written into memory).
///
/// # Panics
/// If `k` is not an index into [`RunResult::trials`].
pub fn trial_mcap(result: &RunResult, k: usize) -> io::Result<Vec<u8>> {
    let mapping = map_flags(result);
    mcap_of_trial(&result.trials[k], &result.estimator_ids, &mapping)
}

/// The MCAP of `trial` of a run with estimators `ids`, where `mapping[i]` says whether estimator
/// `i` returns a map (in some trial of the run).
fn mcap_of_trial(trial: &TrialRecord, ids: &[String], mapping: &[bool]) -> io::Result<Vec<u8>> {
    let mut log = McapLog::new(Cursor::new(Vec::new()))?;
    let truth_tf = log.topic(TRUTH_TOPIC, Schema::FrameTransform)?;
    let seen = trial.seen_landmarks.iter().map(|l| (l.id, l.position));
    write_true_landmarks(&mut log, seen)?;
    let (truth_t, truth) = if trial.control_truth.is_empty() {
        (&trial.eval_t, &trial.eval_truth)
    } else {
        (&trial.control_t, &trial.control_truth)
    };
    for (&t, p) in truth_t.iter().zip(truth) {
        let ns = nanos(t);
        log.write(
            truth_tf,
            ns,
            &frame_transform(ns, WORLD_FRAME, BASE_FRAME, p),
        )?;
    }
    let end = nanos(
        trial
            .eval_t
            .iter()
            .chain(&trial.control_t)
            .copied()
            .fold(0.0, f64::max),
    );
    for (i, (id, track)) in ids.iter().zip(&trial.estimators).enumerate() {
        let pose = log.topic(&format!("/estimators/{id}/pose"), Schema::PoseInFrame)?;
        for (&t, e) in trial.eval_t.iter().zip(&track.eval) {
            let ns = nanos(t);
            log.write(pose, ns, &pose_in_frame(ns, WORLD_FRAME, &e.pose))?;
        }
        if !track.control.is_empty() {
            let tf = log.topic(&format!("/estimators/{id}/tf"), Schema::FrameTransform)?;
            for (&t, p) in trial.control_t.iter().zip(&track.control) {
                let ns = nanos(t);
                log.write(
                    tf,
                    ns,
                    &frame_transform(ns, WORLD_FRAME, &format!("{id}/base"), p),
                )?;
            }
        }
        if mapping[i] {
            let map = log.topic(&format!("/estimators/{id}/map"), Schema::SceneUpdate)?;
            let markers: Vec<Marker> = track
                .landmarks
                .iter()
                .map(|l| Marker {
                    at: l.mean,
                    id: l.id.map(u64::from),
                })
                .collect();
            let style = MarkerStyle {
                diameter: 0.25,
                rgb: DrawRole::Estimate(i).rgb(),
            };
            let update = scene_update(end, WORLD_FRAME, &format!("{id}/map"), style, &markers);
            log.write(map, end, &update)?;
        }
    }
    Ok(log.finish()?.into_inner())
}

/// Writes [`trial_mcap`] of every trial of `result` as `dir/trial-NNN/run.mcap`, and returns the
/// paths, in trial order.
///
/// # Errors
/// [`OutputError::Io`] naming the file that could not be rendered or written.
pub fn write_mcaps(result: &RunResult, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
    let mapping = map_flags(result);
    result
        .trials
        .iter()
        .map(|trial| write_trial_mcap(dir, trial, &result.estimator_ids, &mapping))
        .collect()
}

/// Writes the MCAP of `trial` ([`trial_mcap`]) as `dir/trial-NNN/run.mcap` and returns its path.
pub(crate) fn write_trial_mcap(
    dir: &Path,
    trial: &TrialRecord,
    ids: &[String],
    mapping: &[bool],
) -> Result<PathBuf, OutputError> {
    let folder = dir.join(trial_dir_name(trial.trial));
    let path = folder.join(RUN_MCAP);
    let failed = |e: io::Error| OutputError::Io {
        path: path.clone(),
        message: e.to_string(),
    };
    let bytes = mcap_of_trial(trial, ids, mapping).map_err(failed)?;
    std::fs::create_dir_all(&folder).map_err(failed)?;
    crate::atomic_write::write_bytes_atomically(&path, &bytes).map_err(failed)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::foxglove::read_back::{self, assert_close};
    use crate::runner::synthetic::synthetic_result;
    use std::collections::BTreeMap;

    /// `(topic, schema) -> (log time, message)` of an MCAP file.
    fn read(bytes: &[u8]) -> BTreeMap<(String, String), Vec<(u64, serde_json::Value)>> {
        let mut by_schema = BTreeMap::new();
        for (topic, messages) in read_back::topics(bytes) {
            let schema = messages[0].0.clone();
            let messages = messages.into_iter().map(|(_, t, m)| (t, m)).collect();
            by_schema.insert((topic, schema), messages);
        }
        by_schema
    }

    fn key(topic: &str, schema: &str) -> (String, String) {
        (topic.to_owned(), schema.to_owned())
    }

    #[test]
    fn a_trial_file_holds_the_truth_every_estimate_and_the_final_maps() {
        let result = synthetic_result();
        let topics = read(&trial_mcap(&result, 1).unwrap());
        let counts: Vec<(&str, &str, usize)> = topics
            .iter()
            .map(|((t, s), m)| (t.as_str(), s.as_str(), m.len()))
            .collect();
        assert_eq!(
            counts,
            [
                ("/estimators/dr/pose", "foxglove.PoseInFrame", 4),
                ("/estimators/dr/tf", "foxglove.FrameTransform", 9),
                ("/estimators/slam/map", "foxglove.SceneUpdate", 1),
                ("/estimators/slam/pose", "foxglove.PoseInFrame", 4),
                ("/estimators/slam/tf", "foxglove.FrameTransform", 9),
                ("/landmarks/truth", "foxglove.SceneUpdate", 1),
                ("/truth/tf", "foxglove.FrameTransform", 9),
            ]
        );
        let trial = &result.trials[1];
        let poses = &topics[&key("/estimators/dr/pose", "foxglove.PoseInFrame")];
        for ((ns, m), (t, e)) in poses
            .iter()
            .zip(trial.eval_t.iter().zip(&trial.estimators[0].eval))
        {
            assert_eq!(*ns, nanos(*t));
            assert_close(&m["pose"]["position"]["x"], e.pose.x);
            assert_close(&m["pose"]["position"]["y"], e.pose.y);
            assert_eq!(m["frame_id"], "world");
        }
        let truth = &topics[&key("/truth/tf", "foxglove.FrameTransform")];
        assert_eq!(truth[8].0, 800_000_000);
        assert_close(&truth[8].1["translation"]["x"], trial.control_truth[8].x);
        let (end, map) = &topics[&key("/estimators/slam/map", "foxglove.SceneUpdate")][0];
        assert_eq!(*end, 800_000_000, "the map at the trial's last time");
        let spheres = map["entities"][0]["spheres"].as_array().unwrap();
        assert_eq!(spheres.len(), 2);
        assert_close(&spheres[0]["pose"]["position"]["x"], 5.3);
        assert_eq!(map["entities"][0]["texts"][1]["text"], "1");
        let tf = &topics[&key("/estimators/slam/tf", "foxglove.FrameTransform")];
        assert_eq!(tf[0].1["child_frame_id"], "slam/base");
    }

    #[test]
    fn without_control_tracks_the_truth_is_at_the_evaluation_steps() {
        let mut result = synthetic_result();
        for t in &mut result.trials {
            t.control_t.clear();
            t.control_truth.clear();
            for e in &mut t.estimators {
                e.control.clear();
            }
        }
        let topics = read(&trial_mcap(&result, 0).unwrap());
        let truth = &topics[&key("/truth/tf", "foxglove.FrameTransform")];
        assert_eq!(truth.len(), 4);
        assert!(
            !topics
                .keys()
                .any(|(t, _)| t.ends_with("/tf") && t != "/truth/tf")
        );
        let tmp = tempfile::tempdir().unwrap();
        let written = write_mcaps(&result, tmp.path()).unwrap();
        assert_eq!(
            written,
            [
                tmp.path().join("trial-000/run.mcap"),
                tmp.path().join("trial-001/run.mcap")
            ]
        );
        assert_eq!(
            std::fs::read(&written[0]).unwrap(),
            trial_mcap(&result, 0).unwrap()
        );
    }
}
