//! [`WaypointRoute`]: a waypoint list followed in loops, with the switching rule of docs/models.md#bicycle-model.

use super::{BaileySteering, UnicycleController};
use swarmslam_core::{Control, Point2, Pose2};

/// Which controller follows the waypoints.
#[derive(Clone, Debug, PartialEq)]
pub enum Steering {
    /// Bailey's `compute_steering` (bicycle).
    Bailey(BaileySteering),
    /// The docs/models.md#unicycle-and-differential-drive controller (D4, unicycle-type robots).
    Unicycle(UnicycleController),
}

/// Waypoints visited in order, `loops` times.
///
/// Every control step (Bailey's `compute_steering` step 1): if the squared distance to the current
/// waypoint is below `at_waypoint²`, switch to the next one (one switch per step at most). Past the
/// last waypoint the next loop starts at the first while loops remain; otherwise the route is
/// complete. A first waypoint equal to the start is therefore reached, and skipped, on the first
/// step. On the step where a loop ends the controller is not run: the previous command is held for
/// that step (Bailey's main loop moves the vehicle with the unchanged G), and on the final loop
/// that step is the last one.
#[derive(Clone, Debug, PartialEq)]
pub struct WaypointRoute {
    /// The waypoints, metres.
    pub points: Vec<Point2>,
    /// Switching distance, metres.
    pub at_waypoint: f64,
    /// The controller.
    pub steering: Steering,
    /// Index of the current waypoint.
    index: usize,
    /// Loops left, including the current one.
    loops_left: u32,
    /// Waypoints reached so far (switches), over all loops.
    reached: u64,
    /// The last command, held when a loop ends.
    last: Control,
}

impl WaypointRoute {
    /// A route through `points` (non-empty), `loops ≥ 1` times.
    pub fn new(points: Vec<Point2>, at_waypoint: f64, loops: u32, steering: Steering) -> Self {
        Self {
            points,
            at_waypoint,
            steering,
            index: 0,
            loops_left: loops.max(1),
            reached: 0,
            last: Control::default(),
        }
    }

    /// Index of the current waypoint.
    pub fn index(&self) -> usize {
        self.index
    }

    /// Waypoint switches so far, over all loops.
    pub fn reached(&self) -> u64 {
        self.reached
    }

    /// The command for the next control step from the true pose, and whether it is the last step.
    pub fn next(&mut self, pose: &Pose2) -> (Control, bool) {
        let wp = self.points[self.index];
        let d2 = (wp.x - pose.x).powi(2) + (wp.y - pose.y).powi(2);
        if d2 < self.at_waypoint * self.at_waypoint {
            self.reached += 1;
            self.index += 1;
            if self.index >= self.points.len() {
                self.index = 0;
                let hold = match &self.steering {
                    Steering::Bailey(b) => b.hold(),
                    Steering::Unicycle(_) => self.last,
                };
                self.loops_left -= 1;
                return (hold, self.loops_left == 0);
            }
        }
        let wp = self.points[self.index];
        self.last = match &mut self.steering {
            Steering::Bailey(b) => b.steer_toward(pose, &wp),
            Steering::Unicycle(c) => c.steer_toward(pose, &wp),
        };
        (self.last, false)
    }
}
