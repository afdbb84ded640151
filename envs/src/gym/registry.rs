//! The task registry: [`TaskKind`], [`TaskInfo`], [`TaskParam`] and [`registered_tasks`].

use crate::gym::EnvError;
use crate::gym::tasks;

/// The registered tasks. Each variant's documentation is the task's Gymnasium-style docstring
/// (also available as [`TaskInfo::doc`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TaskKind {
    #[doc = include_str!("tasks/leak_search.md")]
    PipelineDistrict,
    #[doc = include_str!("tasks/inspection_tour.md")]
    TransformerTank,
    #[doc = include_str!("tasks/waypoint_tour.md")]
    LandmarkField,
    #[doc = include_str!("tasks/route_follow.md")]
    Scenario,
    #[doc = include_str!("tasks/active_slam.md")]
    ActiveSlam,
    #[doc = include_str!("tasks/active_slam_district.md")]
    ActiveSlamDistrict,
}

/// A numeric task parameter, settable through [`crate::gym::EnvOptions::params`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskParam {
    /// Name, e.g. `collision_penalty`.
    pub name: &'static str,
    /// Default value.
    pub default: f64,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// Whether the value must be a whole number (a step count or a flag).
    pub integer: bool,
    /// Unit, e.g. `m` or `1/step`; empty when dimensionless.
    pub unit: &'static str,
    /// One-line description.
    pub doc: &'static str,
}

impl TaskParam {
    /// A parameter declaration (for the task tables).
    pub(crate) const fn new(
        name: &'static str,
        default: f64,
        min: f64,
        max: f64,
        integer: bool,
        unit: &'static str,
        doc: &'static str,
    ) -> Self {
        Self {
            name,
            default,
            min,
            max,
            integer,
            unit,
            doc,
        }
    }
}

/// What the registry knows about one task.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskInfo {
    /// The task.
    pub kind: TaskKind,
    /// Gymnasium id, e.g. `swarmslam/PipelineDistrict-v0`.
    pub id: &'static str,
    /// File name of the default scenario under `scenarios/` (embedded in the library, so no
    /// file is needed at run time).
    pub default_scenario: &'static str,
    /// Time limit in control steps: the episode is truncated after this many steps.
    pub max_episode_steps: u32,
    /// The Gymnasium-style docstring (Markdown): Description, Action Space, Observation Space,
    /// Rewards, Starting State, Episode End, Arguments, Version History.
    pub doc: &'static str,
    /// The task's parameters with their defaults.
    pub params: &'static [TaskParam],
    /// Gymnasium's `reward_threshold`: the return of a solved episode. Here the bonuses a
    /// completed episode earns with the default parameters and scenario (its docstring's
    /// Rewards section); `None` where no such figure exists (`Scenario-v0`, any scenario).
    pub reward_threshold: Option<f64>,
}

impl TaskInfo {
    /// The text of [`Self::default_scenario`] as embedded at build time.
    pub fn default_scenario_text(&self) -> &'static str {
        match self.kind {
            TaskKind::PipelineDistrict => {
                include_str!("../../../scenarios/gym_pipeline_district.toml")
            }
            TaskKind::TransformerTank => {
                include_str!("../../../scenarios/gym_transformer_tank.toml")
            }
            TaskKind::LandmarkField | TaskKind::Scenario => {
                include_str!("../../../scenarios/gym_landmark_field.toml")
            }
            TaskKind::ActiveSlam => include_str!("../../../scenarios/gym_active_slam.toml"),
            TaskKind::ActiveSlamDistrict => {
                include_str!("../../../scenarios/gym_active_slam_district.toml")
            }
        }
    }
}

impl TaskKind {
    /// Every task, in registration order.
    pub const ALL: [TaskKind; 6] = [
        TaskKind::PipelineDistrict,
        TaskKind::TransformerTank,
        TaskKind::LandmarkField,
        TaskKind::Scenario,
        TaskKind::ActiveSlam,
        TaskKind::ActiveSlamDistrict,
    ];

    /// Looks a task up by id, with or without the `swarmslam/` namespace
    /// (`"PipelineDistrict-v0"` or `"swarmslam/PipelineDistrict-v0"`).
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] naming the registered ids.
    pub fn from_id(id: &str) -> Result<TaskKind, EnvError> {
        let bare = id.strip_prefix("swarmslam/").unwrap_or(id);
        TaskKind::ALL
            .into_iter()
            .find(|k| k.name() == bare)
            .ok_or_else(|| {
                let known: Vec<_> = TaskKind::ALL.iter().map(|k| k.id()).collect();
                EnvError::argument(format!(
                    "unknown task id `{id}`; registered: {}",
                    known.join(", ")
                ))
            })
    }

    /// The Gymnasium id with its namespace, e.g. `swarmslam/PipelineDistrict-v0`.
    pub fn id(self) -> &'static str {
        self.info().id
    }

    /// The id without the namespace, e.g. `PipelineDistrict-v0`.
    pub fn name(self) -> &'static str {
        let id = self.id();
        &id["swarmslam/".len()..]
    }

    /// The task's registry entry.
    pub fn info(self) -> TaskInfo {
        match self {
            TaskKind::PipelineDistrict => tasks::leak_search::INFO,
            TaskKind::TransformerTank => tasks::inspection_tour::INFO,
            TaskKind::LandmarkField => tasks::waypoint_tour::INFO,
            TaskKind::Scenario => tasks::route_follow::INFO,
            TaskKind::ActiveSlam => tasks::active_slam::INFO,
            TaskKind::ActiveSlamDistrict => tasks::active_slam::DISTRICT_INFO,
        }
    }

    /// True for the active-SLAM tasks, whose observation holds the estimator's belief.
    pub(crate) fn is_active_slam(self) -> bool {
        matches!(self, TaskKind::ActiveSlam | TaskKind::ActiveSlamDistrict)
    }
}

/// Every registered task (what the Python package registers with Gymnasium).
pub fn registered_tasks() -> Vec<TaskInfo> {
    TaskKind::ALL.iter().map(|k| k.info()).collect()
}

/// Resolved task parameters: the defaults with the user's values applied, in declaration order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TaskParams {
    values: Vec<(&'static str, f64)>,
}

impl TaskParams {
    /// Applies `given` to the defaults of `spec`.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] for an unknown name, a non-finite value, a value outside
    /// `[min, max]`, or a fractional value for an integer parameter.
    pub(crate) fn resolve(
        task: TaskKind,
        spec: &'static [TaskParam],
        given: &[(String, f64)],
    ) -> Result<Self, EnvError> {
        let mut values: Vec<_> = spec.iter().map(|p| (p.name, p.default)).collect();
        for (name, value) in given {
            let Some(i) = spec.iter().position(|p| p.name == name) else {
                let known: Vec<_> = spec.iter().map(|p| p.name).collect();
                return Err(EnvError::argument(format!(
                    "{} has no parameter `{name}`; its parameters: {}",
                    task.name(),
                    if known.is_empty() {
                        "none".to_owned()
                    } else {
                        known.join(", ")
                    }
                )));
            };
            let p = &spec[i];
            if !value.is_finite() || *value < p.min || *value > p.max {
                return Err(EnvError::argument(format!(
                    "parameter `{name}` must be a finite number in [{}, {}], got {value}",
                    p.min, p.max
                )));
            }
            if p.integer && value.fract() != 0.0 {
                return Err(EnvError::argument(format!(
                    "parameter `{name}` must be a whole number, got {value}"
                )));
            }
            values[i].1 = *value;
        }
        Ok(Self { values })
    }

    /// The value of `name`.
    ///
    /// # Panics
    /// If the task declares no such parameter (an internal bug: names are constants).
    pub(crate) fn get(&self, name: &str) -> f64 {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .unwrap_or_else(|| panic!("task parameter `{name}` is not declared"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_with_and_without_namespace() {
        for k in TaskKind::ALL {
            assert_eq!(TaskKind::from_id(k.id()).unwrap(), k);
            assert_eq!(TaskKind::from_id(k.name()).unwrap(), k);
            assert!(k.id().starts_with("swarmslam/") && k.id().ends_with("-v0"));
        }
        let e = TaskKind::from_id("CartPole-v1").unwrap_err().to_string();
        assert!(
            e.contains("CartPole-v1") && e.contains("swarmslam/Scenario-v0"),
            "{e}"
        );
    }

    #[test]
    fn every_doc_has_the_gymnasium_headings_and_lists_its_params() {
        for info in registered_tasks() {
            let mut at = 0;
            for h in [
                "## Description",
                "## Action Space",
                "## Observation Space",
                "## Rewards",
                "## Starting State",
                "## Episode End",
                "## Arguments",
                "## Version History",
            ] {
                let i = info.doc[at..]
                    .find(h)
                    .unwrap_or_else(|| panic!("{}: `{h}` missing or out of order", info.id));
                at += i + h.len();
            }
            for p in info.params {
                assert!(
                    info.doc.contains(&format!("`{}`", p.name)),
                    "{}: {}",
                    info.id,
                    p.name
                );
                assert!(p.min <= p.default && p.default <= p.max, "{}", p.name);
            }
            assert!(info.max_episode_steps > 0);
        }
    }

    #[test]
    fn params_resolve_and_reject_bad_values() {
        let spec = TaskKind::PipelineDistrict.info().params;
        let p = TaskParams::resolve(
            TaskKind::PipelineDistrict,
            spec,
            &[("collision_penalty".into(), 3.0)],
        )
        .unwrap();
        assert_eq!(p.get("collision_penalty"), 3.0);
        assert_eq!(p.get("success_radius"), 1.0);
        for bad in [
            ("colision_penalty", 1.0),
            ("collision_penalty", f64::NAN),
            ("success_radius", -1.0),
            ("dwell_steps", 2.5),
        ] {
            let e = TaskParams::resolve(TaskKind::PipelineDistrict, spec, &[(bad.0.into(), bad.1)])
                .unwrap_err();
            assert!(matches!(e, EnvError::InvalidArgument(_)), "{e}");
            assert!(e.to_string().contains(bad.0), "{e}");
        }
    }
}
