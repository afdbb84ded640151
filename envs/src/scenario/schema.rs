//! The scenario file format: the top-level table of a `scenarios/*.toml` file.

use serde::{Deserialize, Serialize};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_sim::config::{
    EventConfig, RobotConfig, RouteConfig, SensorsConfig, StartConfig, TimingConfig, TruthMode,
    WorldConfig,
};

/// The schema version this build reads.
pub const SCHEMA_VERSION: u32 = 1;

/// One scenario: world, robot, route, sensors with their noise, events, estimators and trials.
///
/// Strict: unknown keys anywhere are errors. See `scenarios/README.md` for every key.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Must equal [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Short name; the default output folder is `runs/<name>/`. Default: the file stem.
    #[serde(default)]
    pub name: Option<String>,
    /// One-line description shown by `swarmslam list`.
    #[serde(default)]
    pub description: String,
    /// Base seed; trial m uses `seed + m` (docs/models.md#seeding-and-monte-carlo-trials). Default 1.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Number of Monte Carlo trials (default 1).
    #[serde(default = "default_trials")]
    pub trials: u32,
    /// Truth source: `"physics"` (default) or `"kinematic"`.
    #[serde(default)]
    pub truth: TruthMode,
    /// `[timing]`.
    #[serde(default)]
    pub timing: TimingConfig,
    /// `[start]`: the robot's start pose.
    #[serde(default)]
    pub start: StartConfig,
    /// `[world]`.
    pub world: WorldConfig,
    /// `[robot]`.
    pub robot: RobotConfig,
    /// `[route]` (default: external commands).
    #[serde(default)]
    pub route: RouteConfig,
    /// `[sensors]`.
    #[serde(default)]
    pub sensors: SensorsConfig,
    /// `[[events]]`.
    #[serde(default)]
    pub events: Vec<EventConfig>,
    /// `[[estimators]]`: the estimators compared on the same data.
    #[serde(default)]
    pub estimators: Vec<EstimatorConfig>,
    /// `[evaluation]`: metric settings.
    #[serde(default)]
    pub evaluation: EvaluationConfig,
}

/// `[evaluation]`: how the metrics are computed (docs/estimators.md#metrics).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EvaluationConfig {
    /// Landmark-RMSE association gate d_gate, metres (default 3).
    pub d_gate: f64,
}

impl Default for EvaluationConfig {
    fn default() -> Self {
        Self { d_gate: 3.0 }
    }
}

fn default_seed() -> u64 {
    1
}
fn default_trials() -> u32 {
    1
}
