//! [`Route`]: the route of `[route]`, built for the scenario's robot.

use super::generated_loop::comb_loop;
use super::lawnmower::lawnmower;
use super::{
    BaileySteering, CircleRoute, ScriptRoute, Steering, UnicycleController, WaypointRoute,
};
use crate::SimError;
use crate::config::{ControllerConfig, RouteConfig};
use crate::robot::Drive;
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
    /// Builds a validated `[route]` ([`RouteConfig::validate`]) for `drive` with control step
    /// `dt`.
    ///
    /// The bicycle follows waypoints with Bailey's `compute_steering` at its nominal speed (its
    /// steering limits); other robots with the docs/models.md#unicycle-and-differential-drive controller at their nominal speed. A
    /// bicycle's circle of radius r (about its front axle) steers `G = ±asin(WB / r)`, which
    /// needs `r ≥ WB / sin(G_max)`.
    ///
    /// # Errors
    /// [`SimError`] for a circle the robot cannot drive: a bicycle whose steering limit is too
    /// small for the radius, or a robot whose nominal speed is 0.
    pub fn from_config(cfg: &RouteConfig, drive: &Drive, dt: f64) -> Result<Self, SimError> {
        debug_assert_eq!(cfg.validate("route"), Ok(()), "unvalidated route");
        let steering = |c: &ControllerConfig| match drive {
            Drive::Bicycle(b) => Steering::Bailey(BaileySteering {
                speed: b.speed,
                max_steer: b.max_steer,
                max_steer_rate: b.max_steer_rate,
                dt,
                steer: 0.0,
            }),
            _ => Steering::Unicycle(UnicycleController {
                k_w: c.k_w,
                w_max: c.w_max,
                speed: drive.nominal_speed(),
            }),
        };
        Ok(match cfg {
            RouteConfig::Waypoints {
                points,
                at_waypoint,
                loops,
                controller,
                ..
            } => Route::Waypoints(WaypointRoute::new(
                points_of(points),
                *at_waypoint,
                *loops,
                steering(controller),
            )),
            RouteConfig::Loop {
                min,
                max,
                loops,
                at_waypoint,
                controller,
            } => Route::Waypoints(WaypointRoute::new(
                comb_loop(*min, *max),
                *at_waypoint,
                *loops,
                steering(controller),
            )),
            RouteConfig::Lawnmower {
                min,
                max,
                spacing,
                at_waypoint,
                controller,
            } => Route::Waypoints(WaypointRoute::new(
                lawnmower(*min, *max, *spacing),
                *at_waypoint,
                1,
                steering(controller),
            )),
            RouteConfig::Circle {
                radius, loops, ccw, ..
            } => {
                let r = *radius;
                // Validated ≥ 0; a circle needs motion.
                let v = drive.nominal_speed();
                if v <= 0.0 {
                    return Err(SimError::invalid(
                        "robot.speed",
                        format!("a circle route needs a speed > 0, got {v}"),
                    ));
                }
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
                let steps = f64::from(*loops) * std::f64::consts::TAU * r / (v * dt);
                Route::Circle(CircleRoute::new(Control::new(v, w), steps.round() as u64))
            }
            RouteConfig::Script { segments } => {
                let s = segments
                    .iter()
                    .map(|seg| {
                        let steps = ((seg.duration / dt).round() as u64).max(1);
                        (Control::new(seg.v, seg.w), steps)
                    })
                    .collect();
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

fn points_of(points: &[[f64; 2]]) -> Vec<Point2> {
    points.iter().map(|p| Point2::new(p[0], p[1])).collect()
}
