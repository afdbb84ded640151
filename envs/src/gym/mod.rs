//! # The Gym-style environment core
//!
//! Reinforcement-learning environments over the simulator with an estimator in the loop, the Rust
//! side of the Python package's Gymnasium environments (`swarmslam/PipelineDistrict-v0`,
//! `swarmslam/TransformerTank-v0`, `swarmslam/LandmarkField-v0`, `swarmslam/Scenario-v0`).
//!
//! - [`registered_tasks`] lists the tasks with their docstrings, default scenarios and limits.
//! - [`Env`] is one environment: [`Env::reset`], [`Env::step`] with an action in `[-1, 1]²`,
//!   [`Env::write_obs`] into a flat `f32` buffer laid out by [`Env::obs_spec`], [`Env::info`],
//!   [`Env::render_rgb`].
//! - [`VecEnv`] steps `n` of them in parallel into preallocated batches, with Gymnasium 1.x's
//!   autoreset modes ([`AutoresetMode`]).
//!
//! Determinism: an episode is a pure function of the scenario, the options and the episode seed;
//! sub-env `i` of a [`VecEnv`] seeded `s` equals an [`Env`] seeded `s + i`.
//!
//! ```no_run
//! use swarmslam_envs::gym::{Env, EnvOptions, TaskKind};
//! let opts = EnvOptions::default().with_override("sensors.lidar.beams", 180i64);
//! let mut env = Env::new(TaskKind::from_id("swarmslam/PipelineDistrict-v0")?, opts)?;
//! env.reset(Some(7))?;
//! let out = env.step([0.5, -0.2])?;
//! let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
//! env.write_obs(&mut obs);
//! println!("reward {} at t = {} s", out.reward, env.info().t);
//! # Ok::<(), swarmslam_envs::gym::EnvError>(())
//! ```

mod action;
mod belief;
mod env;
mod episode;
mod error;
mod info;
mod initial;
mod obs;
mod obs_slam;
mod options;
mod raster;
mod registry;
mod render;
mod reset_options;
mod seeding;
mod step_team;
mod tasks;
mod vec_env;
mod worker_pool;

pub use action::ACTION_TOLERANCE;
pub use env::{Env, EnvSnapshot, StepOutcome};
pub use error::EnvError;
pub use info::Info;
pub use obs::{COV_BOUND, METHANE_SATURATION, ObsField, ObsSpec};
pub use options::EnvOptions;
pub use registry::{TaskInfo, TaskKind, TaskParam, registered_tasks};
pub use reset_options::{LANDMARK_SPACING, RANDOM_WIND_SPEED, ResetOptions};
pub use seeding::SeedState;
pub use vec_env::{AutoresetMode, MAX_ENVS, VecEnv};
