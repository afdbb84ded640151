//! # swarmslam_sim — the physical side of swarmslam
//!
//! A Rapier 2D world (walls, obstacles, point features), robots that move by the forces their
//! actuators apply, and the sensors they carry (lidar, landmark detector, odometry, methane).
//! The simulator knows nothing about estimators: it produces [`swarmslam_core::SensorFrame`]s and
//! the ground truth, and `swarmslam_envs` composes the two.

pub mod config;
pub mod convert;
pub mod debug_draw;
pub mod error;
pub mod geometry;
pub mod robot;
pub mod route;
pub mod sensor;
pub mod simulation;
pub mod world;
pub mod worlds;

pub use error::SimError;
pub use geometry::{Obstacle, ObstacleKind, Primitive};
pub use robot::{Drive, Robot, step_robots};
pub use route::Route;
pub use sensor::{LandmarkDetector, Lidar, LidarSpec, MeanderingPlume, MethaneSensor, Plume};
pub use simulation::{Simulation, StepStatus};
pub use world::{Actuator, Landmark, Mover, Oil, Overlap, World, WorldLayout};
pub use worlds::build_layout;
