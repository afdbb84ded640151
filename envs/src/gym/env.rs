//! [`Env`]: one environment — a scenario, a task, an estimator in the loop — stepped by an agent.

use crate::gym::action::{ActionMap, action_meaning};
use crate::gym::episode::{Episode, EpisodeConfig};
use crate::gym::initial::InitialSensors;
use crate::gym::obs::{ObsInput, ObsLayout, ObsShape, ObsSpec};
use crate::gym::obs_slam::SlamShape;
use crate::gym::registry::TaskParams;
use crate::gym::seeding::{SeedState, SeedStream};
use crate::gym::{EnvError, EnvOptions, Info, ResetOptions, TaskKind, render};
use crate::scenario::Scenario;
use std::path::PathBuf;
use swarmslam_core::{MotionModel, wrap_angle};
use swarmslam_estimators::EstimatorConfig;
use swarmslam_sim::StepStatus;
use swarmslam_sim::config::SimConfig;

/// The result of one [`Env::step`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepOutcome {
    /// Reward of the step.
    pub reward: f64,
    /// The episode reached a terminal state of the task.
    pub terminated: bool,
    /// The episode was cut short: `max_episode_steps` reached or the scenario's `max_time` passed.
    pub truncated: bool,
}

/// What [`Env::restore`] needs to rebuild an environment exactly: its seed stream and the
/// current episode as its seed and actions (a pickled environment in Python).
#[derive(Clone, Debug, PartialEq)]
pub struct EnvSnapshot {
    /// Where the environment's seed stream stands.
    pub seeds: SeedState,
    /// The current episode, if one was started: its seed and the (clamped) actions taken.
    pub episode: Option<(u64, Vec<[f64; 2]>)>,
    /// The reset options the current episode was started with.
    pub options: ResetOptions,
}

/// One environment: a scenario's simulation with an estimator in the loop, scored by a task.
///
/// ```no_run
/// use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};
/// let mut env = Env::new(TaskKind::PipelineDistrict, EnvOptions::default())?;
/// env.reset(Some(42))?;
/// let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
/// loop {
///     let out = env.step([1.0, 0.0])?;
///     env.write_obs(&mut obs);
///     if out.terminated || out.truncated {
///         break;
///     }
/// }
/// # Ok::<(), swarmslam_envs::gym::EnvError>(())
/// ```
pub struct Env {
    kind: TaskKind,
    params: TaskParams,
    scenario_name: String,
    config: SimConfig,
    estimator: Option<EstimatorConfig>,
    max_episode_steps: u32,
    layout: ObsLayout,
    actions: ActionMap,
    motion: MotionModel,
    dt: f64,
    render_size: (u32, u32),
    seeds: SeedStream,
    initial: InitialSensors,
    episode: Option<Episode>,
    /// The options of resets that name none.
    default_options: ResetOptions,
    /// The options the current episode was started with.
    options: ResetOptions,
}

impl Env {
    /// Loads the scenario (the task's default or `opts.scenario_path`), applies the overrides,
    /// builds one simulation to check that everything fits together and fixes the observation
    /// spec. Call [`Self::reset`] before stepping.
    ///
    /// # Errors
    /// [`EnvError::Scenario`] for a missing or bad file or override, [`EnvError::Sim`] /
    /// [`EnvError::Estimator`] if the simulation or estimator cannot be built, and
    /// [`EnvError::InvalidArgument`] for an unknown estimator id or task parameter, a bad render
    /// size or a scenario that lacks what the task needs.
    pub fn new(task: TaskKind, opts: EnvOptions) -> Result<Env, EnvError> {
        Self::with_seed_offset(task, &opts, 0)
    }

    /// As [`Self::new`], with the unseeded default seed `scenario.seed + offset` (sub-env `offset`
    /// of a [`crate::gym::VecEnv`]).
    pub(crate) fn with_seed_offset(
        task: TaskKind,
        opts: &EnvOptions,
        offset: u64,
    ) -> Result<Env, EnvError> {
        let info = task.info();
        let params = TaskParams::resolve(task, info.params, &opts.params)?;
        let (w, h) = opts.render_size;
        if !(1..=8192).contains(&w) || !(1..=8192).contains(&h) {
            return Err(EnvError::argument(format!(
                "render_size must be between 1 and 8192 pixels per side, got {w} x {h}"
            )));
        }
        let max_episode_steps = opts.max_episode_steps.unwrap_or(info.max_episode_steps);
        if max_episode_steps == 0 {
            return Err(EnvError::argument("max_episode_steps must be at least 1"));
        }
        let scenario = load_scenario(task, opts)?;
        let estimator = select_estimator(&scenario, opts.estimator.as_deref())?;
        let config = scenario.sim_config();
        let default_seed = scenario.seed().wrapping_add(offset);
        let probe = Episode::new(
            &EpisodeConfig {
                kind: task,
                params: &params,
                sim: &config,
                estimator: estimator.as_ref(),
                trail_capacity: 0,
            },
            default_seed,
            None,
        )?;
        let initial = InitialSensors::new(&config, &probe.sim);
        let (v_max, w_max) = probe.sim.command_limits();
        let noise = probe.sim.odometry_noise();
        let bound_v = 1.5 * v_max + 6.0 * (noise.sigma_v + noise.k_v * v_max);
        let bound_w = 1.5 * w_max + 6.0 * (noise.sigma_w + noise.k_w * w_max + noise.k_wv * v_max);
        let bounds = probe.sim.world().layout.bounds;
        let layout = ObsLayout::new(&ObsShape {
            lidar: probe.sim.lidar_layout().map(|l| (l.beams, l.range_max)),
            odometry_bound: bound_v.max(bound_w),
            methane: config.sensors.methane.is_some(),
            estimate: probe.estimator.is_some(),
            world_bounds: ([bounds.0.x, bounds.0.y], [bounds.1.x, bounds.1.y]),
            targets: probe.task.targets().len(),
            slam: slam_shape(task, &params, &config)?,
        });
        Ok(Env {
            kind: task,
            params,
            scenario_name: scenario.name().to_owned(),
            motion: probe.sim.motion_model(),
            dt: config.timing.dt_controls,
            config,
            estimator,
            max_episode_steps,
            layout,
            actions: ActionMap {
                v_max,
                w_max,
                clip: opts.clip_actions,
            },
            render_size: opts.render_size,
            seeds: SeedStream::new(default_seed),
            initial,
            episode: None,
            default_options: opts.reset_options.clone(),
            options: ResetOptions::default(),
        })
    }

    /// Starts a new episode. `Some(seed)` reseeds deterministically; `None` continues the
    /// environment's seed stream (the first unseeded reset uses the scenario's `seed`).
    ///
    /// # Errors
    /// As [`Self::new`], should the simulation fail to build for this seed.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        let options = self.default_options.clone();
        self.reset_with(seed, &options)
    }

    /// As [`Self::reset`], with this episode's scenario changed by `options` (instead of the
    /// default options of [`EnvOptions::reset_options`]). A rejected option leaves the seed
    /// stream as it was and no episode running.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] for a bad option (see [`ResetOptions`]); otherwise as
    /// [`Self::reset`].
    pub fn reset_with(
        &mut self,
        seed: Option<u64>,
        options: &ResetOptions,
    ) -> Result<(), EnvError> {
        let saved = self.seeds.clone();
        let seed = self.seeds.next(seed);
        self.episode = None;
        let custom;
        let sim = if options.is_empty() {
            &self.config
        } else {
            match options.apply(&self.config, seed, self.task()) {
                Ok(cfg) => {
                    custom = cfg;
                    &custom
                }
                Err(e) => {
                    self.seeds = saved;
                    return Err(e);
                }
            }
        };
        self.episode = Some(Episode::new(
            &EpisodeConfig {
                kind: self.kind,
                params: &self.params,
                sim,
                estimator: self.estimator.as_ref(),
                trail_capacity: self.max_episode_steps as usize,
            },
            seed,
            Some(&mut self.initial),
        )?);
        self.options.clone_from(options);
        Ok(())
    }

    /// Applies `action` for one control step.
    ///
    /// # Errors
    /// [`EnvError::NotReset`] before the first reset or after the episode ended;
    /// [`EnvError::InvalidAction`] for a NaN, infinite or out-of-range component (the state is
    /// left unchanged).
    pub fn step(&mut self, action: [f64; 2]) -> Result<StepOutcome, EnvError> {
        let ep = match &mut self.episode {
            Some(ep) if !ep.done => ep,
            _ => return Err(EnvError::NotReset),
        };
        let action = self.actions.normalise(&action)?;
        ep.actions.push(action);
        let (verdict, status) = ep.step(self.actions.command(&action));
        let terminated = verdict.terminated;
        let truncated =
            !terminated && (ep.steps >= self.max_episode_steps || status == StepStatus::TimeLimit);
        ep.success |= verdict.success;
        ep.done = terminated || truncated;
        Ok(StepOutcome {
            reward: verdict.reward,
            terminated,
            truncated,
        })
    }

    /// Checks `action` without stepping.
    ///
    /// # Errors
    /// [`EnvError::InvalidAction`] as [`Self::step`] would return it.
    pub fn check_action(&self, action: &[f64; 2]) -> Result<(), EnvError> {
        self.actions.normalise(action).map(|_| ())
    }

    /// The seed stream's position and the current episode (see [`EnvSnapshot`]).
    pub fn snapshot(&self) -> EnvSnapshot {
        EnvSnapshot {
            seeds: self.seeds.state(),
            episode: self
                .episode
                .as_ref()
                .map(|ep| (ep.seed, ep.actions.clone())),
            options: self.options.clone(),
        }
    }

    /// Brings this environment to the state `snapshot` was taken in, by resetting with the
    /// episode's seed and replaying its actions (bit-identical, as every episode is a pure
    /// function of its seed and actions). The environment must have been built with the same
    /// scenario and options as the one the snapshot came from.
    ///
    /// # Errors
    /// As [`Self::reset`] and [`Self::step`]; [`EnvError::InvalidArgument`] if the episode ends
    /// before all its actions are replayed (a snapshot of a differently configured env).
    pub fn restore(&mut self, snapshot: &EnvSnapshot) -> Result<(), EnvError> {
        self.episode = None;
        if let Some((seed, actions)) = &snapshot.episode {
            self.reset_with(Some(*seed), &snapshot.options)?;
            for (k, a) in actions.iter().enumerate() {
                if !self.is_running() {
                    return Err(EnvError::argument(format!(
                        "the snapshot's episode has {} actions but this env ended it after {k}: \
                         it was taken from a differently configured env",
                        actions.len()
                    )));
                }
                self.step(*a)?;
            }
        }
        self.seeds = SeedStream::from_state(snapshot.seeds);
        Ok(())
    }

    /// The observation's fields, bounds and units.
    pub fn obs_spec(&self) -> &ObsSpec {
        &self.layout.spec
    }

    /// Writes the current flattened observation (fields concatenated in spec order) into `out`.
    /// After `reset` it holds the readings at the start pose (lidar, methane) and zero odometry;
    /// before the first reset every element is 0.
    ///
    /// # Panics
    /// If `out.len() != self.obs_spec().flat_len()` (a caller bug).
    pub fn write_obs(&self, out: &mut [f32]) {
        assert_eq!(
            out.len(),
            self.layout.spec.flat_len(),
            "write_obs: buffer length must equal obs_spec().flat_len()"
        );
        let Some(ep) = &self.episode else {
            out.fill(0.0);
            return;
        };
        self.layout.write(
            &ObsInput {
                lidar: &ep.lidar,
                odometry: ep.odometry,
                methane: ep.methane,
                estimate: ep.estimate.as_ref(),
                targets: ep.task.targets(),
                belief: ep.belief.as_ref(),
            },
            out,
        );
    }

    /// Diagnostics of the current state (all defaults before the first reset).
    pub fn info(&self) -> Info {
        let Some(ep) = &self.episode else {
            return Info::default();
        };
        let truth = ep.sim.truth();
        let estimate = ep.estimate.map(|e| e.pose);
        Info {
            true_pose: truth,
            estimate,
            position_error: estimate.map(|e| e.distance(&truth)),
            heading_error: estimate.map(|e| wrap_angle(e.theta - truth.theta).abs()),
            collisions: ep.collisions,
            t: ep.steps as f64 * self.dt,
            collisions_step: ep.collisions_step,
            steps: ep.steps,
            episode_seed: ep.seed,
            success: ep.success,
            episode_return: ep.episode_return,
        }
    }

    /// The true positions `[x, y]` (metres) of the current episode's landmarks, in id order:
    /// truth, for analysis and plots, never part of an observation. Empty before the first reset.
    pub fn true_landmarks(&self) -> Vec<[f64; 2]> {
        self.episode.as_ref().map_or_else(Vec::new, |ep| {
            ep.sim
                .world()
                .layout
                .landmarks
                .iter()
                .map(|l| [l.position.x, l.position.y])
                .collect()
        })
    }

    /// Draws the top-down view (world, targets, trail, lidar hits, particles, estimate, robot)
    /// into `out`, resized to `height · width · 3` bytes of row-major RGB, and returns
    /// `(height, width)`. Before the first reset the image is a plain background.
    pub fn render_rgb(&self, out: &mut Vec<u8>) -> (usize, usize) {
        let (w, h) = (self.render_size.0 as usize, self.render_size.1 as usize);
        out.resize(w * h * 3, 0);
        render::draw(self.episode.as_ref(), out, w, h);
        (h, w)
    }

    /// What the two action components mean for this robot.
    pub fn action_meaning(&self) -> &'static str {
        action_meaning(&self.motion)
    }

    /// The task.
    pub fn task(&self) -> TaskKind {
        self.kind
    }

    /// The scenario's name.
    pub fn scenario_name(&self) -> &str {
        &self.scenario_name
    }

    /// The episode length limit in control steps.
    pub fn max_episode_steps(&self) -> u32 {
        self.max_episode_steps
    }

    /// Length of one control step, seconds (`1/dt` is the natural render frame rate).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The command limits `(v_max, w_max)` that the action `[1, 1]` maps to.
    pub fn command_limits(&self) -> (f64, f64) {
        (self.actions.v_max, self.actions.w_max)
    }

    /// True when an episode has started and not yet ended.
    pub fn is_running(&self) -> bool {
        self.episode.as_ref().is_some_and(|e| !e.done)
    }
}

/// Loads the scenario file (or the task's built-in default text) with the overrides written in.
fn load_scenario(task: TaskKind, opts: &EnvOptions) -> Result<Scenario, EnvError> {
    let info = task.info();
    Ok(match &opts.scenario_path {
        Some(path) => Scenario::load_with(path, &opts.overrides)?,
        None => Scenario::from_str_with(
            info.default_scenario_text(),
            PathBuf::from("scenarios").join(info.default_scenario),
            &opts.overrides,
        )?,
    })
}

/// The sizes of the active-SLAM observation fields (`None` for the other tasks).
///
/// # Errors
/// [`EnvError::InvalidArgument`] for an active-SLAM task on a scenario without a landmark sensor.
fn slam_shape(
    task: TaskKind,
    params: &TaskParams,
    config: &SimConfig,
) -> Result<Option<SlamShape>, EnvError> {
    if !task.is_active_slam() {
        return Ok(None);
    }
    let Some(sensor) = &config.sensors.landmarks else {
        return Err(EnvError::argument(format!(
            "{} needs a landmark sensor: give the scenario [sensors.landmarks]",
            task.name()
        )));
    };
    Ok(Some(SlamShape {
        observations: params.get("max_observations") as usize,
        nearest: params.get("nearest_landmarks") as usize,
        range_max: sensor.max_range,
        map_bound: 0.0,
    }))
}

/// The `[[estimators]]` entry to run: `id` if given (`"none"`: no estimator), else the first.
fn select_estimator(
    scenario: &Scenario,
    id: Option<&str>,
) -> Result<Option<EstimatorConfig>, EnvError> {
    let all = scenario.estimators();
    match id {
        None => Ok(all.first().cloned()),
        Some(id) => match all.iter().find(|e| e.id() == id) {
            Some(e) => Ok(Some(e.clone())),
            None if id == "none" => Ok(None),
            None => {
                let ids: Vec<_> = all.iter().map(|e| e.id()).collect();
                Err(EnvError::argument(format!(
                    "the scenario has no estimator `{id}`; its estimators: {}",
                    if ids.is_empty() {
                        "none".to_owned()
                    } else {
                        ids.join(", ")
                    }
                )))
            }
        },
    }
}
