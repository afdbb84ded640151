//! Size limits that keep a run from allocating absurdly, and the tolerance of the "whole
//! multiple" checks. [`super::SimConfig::validate`] enforces them.

/// Largest number of control steps one trial may take (`max_time / dt_controls`).
pub const MAX_CONTROL_STEPS: f64 = 2_000_000.0;
/// Largest number of physics steps per control step (`dt_controls · physics_hz`).
pub const MAX_SUBSTEPS: f64 = 10_000.0;
/// Largest number of lidar beams.
pub const MAX_BEAMS: usize = 100_000;
/// Largest number of lidar beam samples one trial may cast (`beams · max_time / dt`).
pub const MAX_BEAM_SAMPLES: f64 = 1e9;
/// Largest length of any list in the configuration (landmarks, objects, waypoints, segments).
pub const MAX_LIST: usize = 100_000;
/// Largest number of route loops.
pub const MAX_LOOPS: u32 = 10_000;
/// Largest expected number of false landmark detections per observation step.
pub const MAX_FALSE_RATE: f64 = 1_000.0;
/// Largest sphere diameter, metres (docs/models.md#sphere-in-oil: D ≤ 0.2 m).
pub const MAX_SPHERE_DIAMETER: f64 = 0.2;
/// Largest magnitude of each sensor mount offset coordinate `sensors.offset.position`, metres
/// (a mount on the robot, not a remote sensor).
pub const MAX_SENSOR_OFFSET: f64 = 10.0;
/// Largest tank floor side (`world.length`, `world.width`), metres: the wall features are laid
/// 1 m apart along each side, so a side must stay a size a tank can have.
pub const MAX_TANK_SIDE: f64 = 1_000.0;
/// Relative tolerance of the "whole multiple" checks (sensor periods, physics substeps).
pub const MULTIPLE_TOLERANCE: f64 = 1e-9;
