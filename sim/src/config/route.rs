use super::check::Table;
use super::limits::MAX_LIST;
use crate::SimError;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `[route]`: what the robot's controller follows, `kind = "..."` plus parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RouteConfig {
    /// A waypoint list, followed with Bailey's `compute_steering` (bicycle) or the docs/models.md#unicycle-and-differential-drive controller.
    Waypoints {
        /// Waypoints `[[x, y], …]`, metres.
        #[serde(default)]
        points: Vec<[f64; 2]>,
        /// A TOML data file whose `waypoints = [[x, y], …]` are appended, relative to the scenario
        /// file. The scenario loader reads it and appends its waypoints to `points`; the simulator
        /// reads no file, so it must be `None` by the time a simulation is built.
        #[serde(default)]
        file: Option<PathBuf>,
        /// Switch to the next waypoint within this distance, metres (default 1.0).
        #[serde(default = "default_at_waypoint")]
        at_waypoint: f64,
        /// Number of loops through the list (default 1).
        #[serde(default = "one")]
        loops: u32,
        /// Controller gains (unicycle-type robots).
        #[serde(default)]
        controller: ControllerConfig,
    },
    /// A circle driven by constant commands `v`, `ω = ±v/r` (no waypoint controller; P1 circular route).
    Circle {
        /// Centre `[x, y]`, metres.
        center: [f64; 2],
        /// Radius, metres.
        radius: f64,
        /// Number of loops (default 1).
        #[serde(default = "one")]
        loops: u32,
        /// Counter-clockwise (default true).
        #[serde(default = "yes")]
        ccw: bool,
    },
    /// A generated closed loop with narrow passages and sharp turns inside `[min, max]`, followed
    /// with the waypoint controller.
    Loop {
        /// Lower-left corner of the area, metres.
        min: [f64; 2],
        /// Upper-right corner, metres.
        max: [f64; 2],
        /// Number of loops (default 1).
        #[serde(default = "one")]
        loops: u32,
        /// Switch distance, metres (default 0.3).
        #[serde(default = "default_at_waypoint_small")]
        at_waypoint: f64,
        /// Controller gains.
        #[serde(default)]
        controller: ControllerConfig,
    },
    /// A generated lawnmower sweep of `[min, max]` with rows `spacing` apart.
    Lawnmower {
        /// Lower-left corner, metres.
        min: [f64; 2],
        /// Upper-right corner, metres.
        max: [f64; 2],
        /// Row spacing, metres.
        spacing: f64,
        /// Switch distance, metres (default 0.3).
        #[serde(default = "default_at_waypoint_small")]
        at_waypoint: f64,
        /// Controller gains.
        #[serde(default)]
        controller: ControllerConfig,
    },
    /// Open-loop commands: each segment holds `(v, w)` for `duration` seconds (P2 line, P4 cases).
    Script {
        /// The segments, in order.
        segments: Vec<ScriptSegment>,
    },
    /// No route: commands come from outside (the Gym env's agent). The trial runs to `max_time`.
    /// The default.
    #[default]
    External,
}

/// One open-loop command segment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScriptSegment {
    /// How long to hold the command, seconds.
    pub duration: f64,
    /// Forward speed, m/s.
    pub v: f64,
    /// Yaw rate ω, rad/s (unicycle-type robots) or steering angle, rad (bicycle).
    #[serde(default)]
    pub w: f64,
}

/// Gains of the docs/models.md#unicycle-and-differential-drive waypoint controller (D4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerConfig {
    /// Heading gain k_ω, 1/s (default 2.0).
    pub k_w: f64,
    /// Yaw-rate limit ω_max, rad/s (default 1.0).
    pub w_max: f64,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            k_w: 2.0,
            w_max: 1.0,
        }
    }
}

impl RouteConfig {
    /// Checks the route at key path `path` (`route`): finite points, positive distances and
    /// gains, loop counts in `1..=MAX_LOOPS`, at most [`MAX_LIST`] waypoints, rows or segments,
    /// and no unread `file`.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        match self {
            RouteConfig::Waypoints {
                points,
                file,
                at_waypoint,
                loops,
                controller,
            } => {
                at.points("points", points)?;
                if file.is_some() {
                    return Err(at.invalid("file", UNREAD_FILE));
                }
                if points.is_empty() {
                    return Err(at.invalid(
                        "points",
                        "a waypoint route needs at least one waypoint in `points` or `file`",
                    ));
                }
                at.positive("at_waypoint", *at_waypoint)?;
                at.loops("loops", *loops)?;
                controller.validate(&at.key("controller"))
            }
            RouteConfig::Circle {
                center,
                radius,
                loops,
                ..
            } => {
                at.point("center", *center)?;
                at.positive("radius", *radius)?;
                at.loops("loops", *loops)
            }
            RouteConfig::Loop {
                min,
                max,
                loops,
                at_waypoint,
                controller,
            } => {
                at.rectangle("min", "max", *min, *max)?;
                at.loops("loops", *loops)?;
                at.positive("at_waypoint", *at_waypoint)?;
                controller.validate(&at.key("controller"))
            }
            RouteConfig::Lawnmower {
                min,
                max,
                spacing,
                at_waypoint,
                controller,
            } => {
                at.rectangle("min", "max", *min, *max)?;
                at.positive("spacing", *spacing)?;
                let rows = (max[1] - min[1]) / spacing;
                if rows > MAX_LIST as f64 {
                    return Err(at.invalid(
                        "spacing",
                        format!("{rows:.0} rows exceed the limit of {MAX_LIST}"),
                    ));
                }
                at.positive("at_waypoint", *at_waypoint)?;
                controller.validate(&at.key("controller"))
            }
            RouteConfig::Script { segments } => {
                if segments.is_empty() {
                    return Err(at.invalid("segments", "a script needs at least one segment"));
                }
                at.list_len("segments", segments.len())?;
                for (i, s) in segments.iter().enumerate() {
                    let seg = at.key(&format!("segments[{i}]"));
                    let seg = Table(&seg);
                    seg.positive("duration", s.duration)?;
                    seg.finite("v", s.v)?;
                    seg.finite("w", s.w)?;
                }
                Ok(())
            }
            RouteConfig::External => Ok(()),
        }
    }
}

/// Why a data-file key is rejected by the simulator.
pub(crate) const UNREAD_FILE: &str = "data files are read by the scenario loader \
     (swarmslam_envs::scenario), which appends their points to the inline list; the simulator \
     reads no file";

impl ControllerConfig {
    /// Checks the gains at key path `path` (`route.controller`): positive.
    ///
    /// # Errors
    /// [`SimError::Invalid`] naming the offending key.
    pub fn validate(&self, path: &str) -> Result<(), SimError> {
        let at = Table(path);
        at.positive("k_w", self.k_w)?;
        at.positive("w_max", self.w_max)
    }
}

fn default_at_waypoint() -> f64 {
    1.0
}
fn default_at_waypoint_small() -> f64 {
    0.3
}
fn one() -> u32 {
    1
}
fn yes() -> bool {
    true
}
