//! `registered_tasks()`, `TaskInfo`, `TaskParam` and `ObsField`: the native registry and the
//! observation spec as Python objects.

use pyo3::prelude::*;
use swarmslam_envs::gym::{self, ObsField as RustObsField, TaskParam as RustTaskParam};

/// A numeric task parameter (set through `gymnasium.make(..., params={name: value})`).
#[pyclass(module = "swarmslam._swarmslam", frozen, get_all)]
#[derive(Clone, Debug)]
pub struct TaskParam {
    /// Name, e.g. `collision_penalty`.
    pub name: String,
    /// Default value.
    pub default: f64,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// Whether the value must be a whole number.
    pub integer: bool,
    /// Unit, empty when dimensionless.
    pub unit: String,
    /// One-line description.
    pub doc: String,
}

impl From<&RustTaskParam> for TaskParam {
    fn from(p: &RustTaskParam) -> Self {
        Self {
            name: p.name.to_owned(),
            default: p.default,
            min: p.min,
            max: p.max,
            integer: p.integer,
            unit: p.unit.to_owned(),
            doc: p.doc.to_owned(),
        }
    }
}

#[pymethods]
impl TaskParam {
    fn __repr__(&self) -> String {
        format!(
            "TaskParam(name={:?}, default={}, min={}, max={}, unit={:?})",
            self.name, self.default, self.min, self.max, self.unit
        )
    }
}

/// What the registry knows about one task.
#[pyclass(module = "swarmslam._swarmslam", frozen, get_all)]
#[derive(Clone, Debug)]
pub struct TaskInfo {
    /// Gymnasium id, e.g. `swarmslam/PipelineDistrict-v0`.
    pub id: String,
    /// File name of the default scenario (embedded in the library).
    pub default_scenario: String,
    /// Episode time limit in control steps (Gymnasium's `max_episode_steps`).
    pub max_episode_steps: u32,
    /// The Gymnasium-style docstring (Description, Action Space, Observation Space, Rewards,
    /// Starting State, Episode End, Arguments, Version History).
    pub doc: String,
    /// The task's numeric parameters with their defaults.
    pub params: Vec<TaskParam>,
    /// Gymnasium's `reward_threshold` (the bonuses of a completed episode at the defaults), or
    /// `None` where the task has none.
    pub reward_threshold: Option<f64>,
}

#[pymethods]
impl TaskInfo {
    fn __repr__(&self) -> String {
        format!(
            "TaskInfo(id={:?}, default_scenario={:?}, max_episode_steps={})",
            self.id, self.default_scenario, self.max_episode_steps
        )
    }
}

/// One field of the observation `Dict` (bounds and units from the Rust `ObsSpec`).
#[pyclass(module = "swarmslam._swarmslam", frozen, get_all)]
#[derive(Clone, Debug)]
pub struct ObsField {
    /// Field name (`lidar`, `odometry`, `methane`, `estimate_pose`, `estimate_cov`, `targets`).
    pub name: String,
    /// Shape, row-major.
    pub shape: Vec<usize>,
    /// Lower bound of every element.
    pub low: f32,
    /// Upper bound of every element.
    pub high: f32,
    /// Units of the elements.
    pub unit: String,
    /// One-line description.
    pub doc: String,
}

impl From<&RustObsField> for ObsField {
    fn from(f: &RustObsField) -> Self {
        Self {
            name: f.name.to_owned(),
            shape: f.shape.clone(),
            low: f.low,
            high: f.high,
            unit: f.unit.to_owned(),
            doc: f.doc.to_owned(),
        }
    }
}

#[pymethods]
impl ObsField {
    fn __repr__(&self) -> String {
        format!(
            "ObsField(name={:?}, shape={:?}, low={}, high={}, unit={:?})",
            self.name, self.shape, self.low, self.high, self.unit
        )
    }
}

/// Every registered task, in registration order.
#[pyfunction]
pub fn registered_tasks() -> Vec<TaskInfo> {
    gym::registered_tasks()
        .iter()
        .map(|t| TaskInfo {
            id: t.id.to_owned(),
            default_scenario: t.default_scenario.to_owned(),
            max_episode_steps: t.max_episode_steps,
            doc: t.doc.to_owned(),
            params: t.params.iter().map(TaskParam::from).collect(),
            reward_threshold: t.reward_threshold,
        })
        .collect()
}
