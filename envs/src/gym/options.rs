//! [`EnvOptions`]: how an environment is configured beyond its task.

use std::path::PathBuf;

/// Everything that configures an environment besides its [`crate::gym::TaskKind`].
///
/// ```
/// use swarmslam_envs::gym::EnvOptions;
/// let opts = EnvOptions::default()
///     .with_override("sensors.lidar.beams", 180i64)
///     .with_param("collision_penalty", 2.0);
/// assert_eq!(opts.render_size, (400, 400));
/// assert_eq!(opts.overrides[0].0, "sensors.lidar.beams");
/// ```
#[derive(Clone, Debug)]
pub struct EnvOptions {
    /// The scenario file to load. `None`: the task's built-in default scenario
    /// ([`crate::gym::TaskInfo::default_scenario`], embedded in the library).
    pub scenario_path: Option<PathBuf>,
    /// Dotted-key overrides `("sensors.lidar.beams", 360)` written into the scenario's TOML text
    /// before it is parsed, so an unknown key fails exactly as it would in the file. Array
    /// elements are addressed by index, `estimators.0.particles` or `estimators[0].particles`.
    /// Missing tables on the way are created (`sensors.methane.sigma` adds a methane sensor).
    pub overrides: Vec<crate::scenario::Override>,
    /// The `id` of the `[[estimators]]` entry run in the loop. `None`: the first entry, if any;
    /// `Some("none")`: no estimator even if the scenario lists some.
    pub estimator: Option<String>,
    /// Size of [`crate::gym::Env::render_rgb`] images, `(width, height)` in pixels (default 400 × 400).
    pub render_size: (u32, u32),
    /// Task parameters `("collision_penalty", 2.0)`, by the names listed in
    /// [`crate::gym::TaskInfo::params`]; unknown names are an error.
    pub params: Vec<(String, f64)>,
    /// Episode length limit in control steps (truncation). `None`: the task's
    /// [`crate::gym::TaskInfo::max_episode_steps`].
    pub max_episode_steps: Option<u32>,
    /// Clip finite action components outside `[-1, 1]` into it instead of rejecting them with
    /// [`crate::gym::EnvError::InvalidAction`] (NaN and infinite components are still rejected).
    /// Default `false`.
    pub clip_actions: bool,
    /// The reset options of every reset that names none ([`crate::gym::Env::reset`], and the
    /// vector env's autoresets); e.g. `randomize: true` randomizes every episode.
    pub reset_options: crate::gym::ResetOptions,
}

impl Default for EnvOptions {
    fn default() -> Self {
        Self {
            scenario_path: None,
            overrides: Vec::new(),
            estimator: None,
            render_size: (400, 400),
            params: Vec::new(),
            max_episode_steps: None,
            clip_actions: false,
            reset_options: crate::gym::ResetOptions::default(),
        }
    }
}

impl EnvOptions {
    /// Loads `path` instead of the task's default scenario.
    pub fn with_scenario(mut self, path: impl Into<PathBuf>) -> Self {
        self.scenario_path = Some(path.into());
        self
    }

    /// Adds the override `key = value` (see [`Self::overrides`]).
    pub fn with_override(mut self, key: &str, value: impl Into<toml_edit::Value>) -> Self {
        self.overrides.push((key.to_owned(), value.into()));
        self
    }

    /// Sets task parameter `name` (see [`Self::params`]).
    pub fn with_param(mut self, name: &str, value: f64) -> Self {
        self.params.push((name.to_owned(), value));
        self
    }

    /// Selects the estimator run in the loop (see [`Self::estimator`]).
    pub fn with_estimator(mut self, id: &str) -> Self {
        self.estimator = Some(id.to_owned());
        self
    }
}
