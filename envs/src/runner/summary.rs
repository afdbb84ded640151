//! [`RunSummary`]: the per-estimator metric summaries of a run (the `summary.json` file).

use super::map_counts::MapCounts;
use super::{NeesSummary, ParticleHealthSummary, RecoverySummary};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use swarmslam_estimators::metrics::MetricSummary;

/// The summary of a run: `scenario`, `seed`, `trials`, and per estimator id its
/// `position_rmse_m`, `heading_rmse_deg` and `time_per_step_us`, each a [`MetricSummary`]
/// (`pooled`, `mean`, `std`, `per_trial`), and where they apply `landmark_rmse_m` and
/// `map_counts` (estimators that return a map), `nees` (estimators that report a covariance),
/// `evals_per_step` (estimators that count fitness / similarity evaluations) and `recovery_s`
/// (runs with kidnaps). Keys that do not apply are left out of the JSON.
///
/// The summary of an interrupted run (some trials never finished) also says `"complete": false`
/// with `trials_planned` and the indices of the trials done (`trials_done`); a complete run's
/// summary has none of these keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// Base seed.
    pub seed: u64,
    /// Number of trials (done).
    pub trials: u32,
    /// False for an interrupted run, whose summary covers the finished trials only.
    #[serde(skip_serializing_if = "is_true")]
    pub complete: bool,
    /// Of an interrupted run, the trials it was to have.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trials_planned: Option<u32>,
    /// Of an interrupted run, the indices of the trials done (the `per_trial` entries' trials).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trials_done: Option<Vec<u32>>,
    /// Per estimator, in scenario order (serialised as a JSON object keyed by id).
    #[serde(serialize_with = "ordered_map")]
    pub estimators: Vec<(String, EstimatorSummary)>,
}

/// The metrics of one estimator over the trials of a run (docs/estimators.md#metrics).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EstimatorSummary {
    /// True for an offline estimator (the `smoother`), which saw the whole run before it answered:
    /// a reference to read the filters against, not a filter.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub offline: bool,
    /// Position RMSE over the evaluation steps, metres.
    pub position_rmse_m: MetricSummary,
    /// Wrapped heading RMSE over the evaluation steps, degrees.
    pub heading_rmse_deg: MetricSummary,
    /// RMSE of the final map over the matched pairs, metres (by id, or by the gated Hungarian
    /// assignment for maps without ids: [`association_for`](swarmslam_estimators::metrics::association_for)); present when the estimator returned
    /// landmarks in some trial, `null` for a trial where nothing matched.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub landmark_rmse_m: Option<MetricSummary>,
    /// Matched, missed and spurious landmarks of the final map (docs/estimators.md#metrics), with the same
    /// association as `landmark_rmse_m`; present when `landmark_rmse_m` is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub map_counts: Option<MapCounts>,
    /// Pose NEES against its χ² band; present when the estimator reports a covariance.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nees: Option<NeesSummary>,
    /// Fitness / similarity evaluations per evaluation (observation) step, P3's "similarity
    /// evaluations per step" (docs/estimators.md#metrics): per trial the evaluations of the whole trial over its
    /// evaluation steps, pooled over all trials; present when the estimator counts evaluations.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evals_per_step: Option<MetricSummary>,
    /// Recovery after the scenario's kidnaps (docs/estimators.md#kidnap-recovery); present when the run has kidnaps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub recovery_s: Option<RecoverySummary>,
    /// The particle set's health (docs/estimators.md#particle-set-health); present for particle
    /// filters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub particle_health: Option<ParticleHealthSummary>,
    /// Wall-clock time inside the estimator's `step`, microseconds per control step. The pooled
    /// value is total time over total steps. Not reproducible: it depends on the machine and load.
    pub time_per_step_us: MetricSummary,
}

impl RunSummary {
    /// Pretty-printed JSON with a final newline.
    pub fn to_json(&self) -> String {
        // Serialising plain structs of strings, integers and `Option<f64>` cannot fail.
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// The summary of estimator `id`, if the run has it.
    pub fn estimator(&self, id: &str) -> Option<&EstimatorSummary> {
        self.estimators
            .iter()
            .find(|(k, _)| k == id)
            .map(|(_, s)| s)
    }
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_true(b: &bool) -> bool {
    *b
}

/// Serialises `(key, value)` pairs as a JSON object, keeping their order.
fn ordered_map<S: Serializer>(
    entries: &[(String, EstimatorSummary)],
    serializer: S,
) -> Result<S::Ok, S::Error> {
    let mut map = serializer.serialize_map(Some(entries.len()))?;
    for (k, v) in entries {
        map.serialize_entry(k, v)?;
    }
    map.end()
}

#[cfg(test)]
mod tests {
    use super::super::synthetic::synthetic_result;
    use approx::assert_relative_eq;

    #[test]
    fn summary_of_known_errors() {
        let s = synthetic_result().summary();
        assert_eq!((s.scenario.as_str(), s.seed, s.trials), ("synthetic", 7, 2));
        let dr = s.estimator("dr").unwrap();
        let p = &dr.position_rmse_m;
        assert_relative_eq!(p.per_trial[0].unwrap(), 0.5, epsilon = 1e-12);
        assert_relative_eq!(p.per_trial[1].unwrap(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(p.pooled.unwrap(), 0.625f64.sqrt(), epsilon = 1e-12);
        assert_relative_eq!(p.mean.unwrap(), 0.75, epsilon = 1e-12);
        assert_relative_eq!(p.std.unwrap(), 0.5 / 2f64.sqrt(), epsilon = 1e-12);
        assert_relative_eq!(dr.heading_rmse_deg.pooled.unwrap(), 2.0, epsilon = 1e-9);
        assert!(dr.landmark_rmse_m.is_none());
        assert_relative_eq!(dr.time_per_step_us.pooled.unwrap(), 10.0, epsilon = 1e-12);

        let slam = s.estimator("slam").unwrap();
        assert_eq!(slam.position_rmse_m.per_trial[0], Some(0.0));
        assert_relative_eq!(
            slam.position_rmse_m.pooled.unwrap(),
            0.005f64.sqrt(),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            slam.heading_rmse_deg.pooled.unwrap(),
            0.5f64.sqrt(),
            epsilon = 1e-9
        );
        let lm = slam.landmark_rmse_m.as_ref().unwrap();
        assert_relative_eq!(lm.pooled.unwrap(), 0.125f64.sqrt(), epsilon = 1e-12);
        assert_relative_eq!(lm.per_trial[1].unwrap(), 0.125f64.sqrt(), epsilon = 1e-12);
        let t = &slam.time_per_step_us;
        assert_eq!(t.per_trial, vec![Some(100.0), Some(200.0)]);
        assert_relative_eq!(t.pooled.unwrap(), 150.0, epsilon = 1e-12);
    }

    #[test]
    fn json_keeps_scenario_order_and_omits_absent_maps() {
        let json = synthetic_result().summary_json();
        assert!(json.ends_with("}\n"));
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["scenario"], "synthetic");
        assert_eq!(v["trials"], 2);
        let est = v["estimators"].as_object().unwrap();
        assert!(json.find("\"dr\"").unwrap() < json.find("\"slam\"").unwrap());
        assert!(est["dr"].get("landmark_rmse_m").is_none());
        for key in [
            "position_rmse_m",
            "heading_rmse_deg",
            "landmark_rmse_m",
            "time_per_step_us",
        ] {
            let m = &est["slam"][key];
            for field in ["pooled", "mean", "std"] {
                assert!(m[field].is_number(), "{key}.{field}: {m}");
            }
            assert_eq!(m["per_trial"].as_array().unwrap().len(), 2);
        }
    }

    #[test]
    fn a_map_without_ids_is_scored_by_gated_assignment() {
        let mut r = synthetic_result();
        for t in &mut r.trials {
            t.estimators[1].landmarks[0].id = None;
        }
        let landmarks = |r: &crate::runner::RunResult| {
            let s = r.summary();
            s.estimator("slam")
                .unwrap()
                .landmark_rmse_m
                .clone()
                .unwrap()
        };
        // Both estimates lie within the 3 m gate of their landmark: the same score as by id.
        assert_relative_eq!(
            landmarks(&r).pooled.unwrap(),
            0.125f64.sqrt(),
            epsilon = 1e-12
        );
        // With a 0.4 m gate the 0.5 m-off estimate is unmatched; the exact one remains.
        r.d_gate = 0.4;
        assert_eq!(landmarks(&r).per_trial, vec![Some(0.0), Some(0.0)]);
    }
}
