//! [`Route`]: the route of `[route]`, built for the scenario's robot.

use super::generated_loop::comb_loop;
use super::lawnmower::lawnmower;
use super::{
    BaileySteering, CircleRoute, ScriptRoute, Steering, UnicycleController, WaypointRoute,
    read_waypoint_file,
};
use crate::SimError;
use crate::config::{ControllerConfig, RouteConfig};
use crate::robot::Drive;
use crate::robot::checks::{finite, positive};
use swarmslam_core::{Control, Point2, Pose2};

/// What a route asks for at one control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RouteStep {
    /// The command, in the robot's native units (before the robot's limits).
    pub command: Control,
    /// True if the route is complete after this step.
    pub last: bool,
}

/// A route, ready to run.
#[derive(Clone, Debug, PartialEq)]
pub enum Route {
    /// Waypoints (given, read from a file, or generated).
    Waypoints(WaypointRoute),
    /// A circle of constant commands.
    Circle(CircleRoute),
    /// Open-loop segments.
    Script(ScriptRoute),
    /// Commands come from outside; never complete.
    External,
}

impl Route {
    /// Builds `[route]` for `drive` with control step `dt`.
    ///
    /// Waypoints of `file` are appended to `points`. The bicycle follows waypoints with Bailey's
    /// `compute_steering` at its nominal speed (its steering limits); other robots with the docs/models.md#unicycle-and-differential-drive
    /// controller at their nominal speed. A bicycle's circle of radius r (about its front axle)
    /// steers `G = ±asin(WB / r)`, which needs `r ≥ WB / sin(G_max)`.
    ///
    /// # Errors
    /// [`SimError`] naming the `route.*` key of an invalid value or unreadable file.
    pub fn from_config(cfg: &RouteConfig, drive: &Drive, dt: f64) -> Result<Self, SimError> {
        let steering = |c: &ControllerConfig| -> Result<Steering, SimError> {
            Ok(match drive {
                Drive::Bicycle(b) => Steering::Bailey(BaileySteering {
                    speed: b.speed,
                    max_steer: b.max_steer,
                    max_steer_rate: b.max_steer_rate,
                    dt,
                    steer: 0.0,
                }),
                _ => Steering::Unicycle(UnicycleController {
                    k_w: positive("route.controller.k_w", c.k_w)?,
                    w_max: positive("route.controller.w_max", c.w_max)?,
                    speed: drive.nominal_speed(),
                }),
            })
        };
        Ok(match cfg {
            RouteConfig::Waypoints {
                points,
                file,
                at_waypoint,
                loops,
                controller,
            } => {
                let mut p = points_of("route.points", points)?;
                if let Some(f) = file {
                    p.extend(read_waypoint_file(f)?);
                }
                if p.is_empty() {
                    return Err(SimError::invalid(
                        "route.points",
                        "a waypoint route needs at least one waypoint in `points` or `file`",
                    ));
                }
                let at = positive("route.at_waypoint", *at_waypoint)?;
                Route::Waypoints(WaypointRoute::new(
                    p,
                    at,
                    loops_of(*loops)?,
                    steering(controller)?,
                ))
            }
            RouteConfig::Loop {
                min,
                max,
                loops,
                at_waypoint,
                controller,
            } => {
                let (min, max) = rectangle(*min, *max)?;
                let at = positive("route.at_waypoint", *at_waypoint)?;
                Route::Waypoints(WaypointRoute::new(
                    comb_loop(min, max),
                    at,
                    loops_of(*loops)?,
                    steering(controller)?,
                ))
            }
            RouteConfig::Lawnmower {
                min,
                max,
                spacing,
                at_waypoint,
                controller,
            } => {
                let (min, max) = rectangle(*min, *max)?;
                let spacing = positive("route.spacing", *spacing)?;
                let at = positive("route.at_waypoint", *at_waypoint)?;
                Route::Waypoints(WaypointRoute::new(
                    lawnmower(min, max, spacing),
                    at,
                    1,
                    steering(controller)?,
                ))
            }
            RouteConfig::Circle {
                center,
                radius,
                loops,
                ccw,
            } => {
                points_of("route.center", std::slice::from_ref(center))?;
                let r = positive("route.radius", *radius)?;
                let v = positive("robot.speed", drive.nominal_speed())?;
                let sign = if *ccw { 1.0 } else { -1.0 };
                let w = match drive {
                    Drive::Bicycle(b) => {
                        let s = b.wheelbase / r;
                        if s > b.max_steer.sin() {
                            return Err(SimError::invalid(
                                "route.radius",
                                format!(
                                    "a bicycle with wheelbase {} m and steering limit {:.1}° \
                                     cannot drive a circle of radius {r} m",
                                    b.wheelbase,
                                    b.max_steer.to_degrees()
                                ),
                            ));
                        }
                        sign * s.asin()
                    }
                    _ => sign * v / r,
                };
                let steps = f64::from(loops_of(*loops)?) * std::f64::consts::TAU * r / (v * dt);
                Route::Circle(CircleRoute::new(Control::new(v, w), steps.round() as u64))
            }
            RouteConfig::Script { segments } => {
                if segments.is_empty() {
                    return Err(SimError::invalid(
                        "route.segments",
                        "a script needs at least one segment",
                    ));
                }
                let mut s = Vec::with_capacity(segments.len());
                for (i, seg) in segments.iter().enumerate() {
                    let key = |k: &str| format!("route.segments[{i}].{k}");
                    let d = positive(&key("duration"), seg.duration)?;
                    let u = Control::new(finite(&key("v"), seg.v)?, finite(&key("w"), seg.w)?);
                    s.push((u, ((d / dt).round() as u64).max(1)));
                }
                Route::Script(ScriptRoute::new(s))
            }
            RouteConfig::External => Route::External,
        })
    }

    /// The next command from the true (sensor) pose. `None` for an external route.
    pub fn next(&mut self, pose: &Pose2) -> Option<RouteStep> {
        let (command, last) = match self {
            Route::Waypoints(w) => w.next(pose),
            Route::Circle(c) => c.advance(),
            Route::Script(s) => s.advance(),
            Route::External => return None,
        };
        Some(RouteStep { command, last })
    }

    /// The waypoints a route follows (empty for circle, script and external routes).
    pub fn waypoints(&self) -> &[Point2] {
        match self {
            Route::Waypoints(w) => &w.points,
            _ => &[],
        }
    }
}

fn points_of(field: &str, points: &[[f64; 2]]) -> Result<Vec<Point2>, SimError> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let key = format!("{field}[{i}]");
            Ok(Point2::new(finite(&key, p[0])?, finite(&key, p[1])?))
        })
        .collect()
}

fn loops_of(loops: u32) -> Result<u32, SimError> {
    if loops == 0 {
        return Err(SimError::invalid("route.loops", "must be at least 1"));
    }
    Ok(loops)
}

fn rectangle(min: [f64; 2], max: [f64; 2]) -> Result<([f64; 2], [f64; 2]), SimError> {
    points_of("route.min", &[min])?;
    points_of("route.max", &[max])?;
    if !(min[0] < max[0] && min[1] < max[1]) {
        return Err(SimError::invalid(
            "route.max",
            format!("must lie above and right of route.min {min:?}, got {max:?}"),
        ));
    }
    Ok((min, max))
}
