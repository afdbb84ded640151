//! Route geometry for the tasks: the scenario route's waypoints and progress along a polyline.

use super::TaskSetup;
use swarmslam_core::Point2;
use swarmslam_sim::config::RouteConfig;

/// The waypoints of the scenario's route in driving order (loops repeated), without the start.
///
/// Waypoint, loop and lawnmower routes give the simulator's waypoint list (file waypoints and
/// generated paths included); a circle is sampled every 5° from the start's angle around the
/// centre in the driving direction; script and external routes have none.
pub(crate) fn route_waypoints(setup: &TaskSetup<'_>) -> Vec<Point2> {
    let loops = match &setup.config.route {
        RouteConfig::Circle {
            center,
            radius,
            loops,
            ccw,
        } => {
            let c = Point2::new(center[0], center[1]);
            let start = setup.sim.initial_pose().position() - c;
            let a0 = start.y.atan2(start.x);
            let n = 72 * (*loops as usize);
            let sign = if *ccw { 1.0 } else { -1.0 };
            return (1..=n)
                .map(|k| {
                    let a = a0 + sign * k as f64 * std::f64::consts::TAU / 72.0;
                    c + Point2::new(a.cos(), a.sin()) * *radius
                })
                .collect();
        }
        RouteConfig::Waypoints { loops, .. } | RouteConfig::Loop { loops, .. } => *loops,
        RouteConfig::Lawnmower { .. } => 1,
        RouteConfig::Script { .. } | RouteConfig::External => 0,
    };
    let one = setup.sim.route().waypoints();
    let mut out = Vec::with_capacity(one.len() * loops as usize);
    for _ in 0..loops {
        out.extend_from_slice(one);
    }
    out
}

/// A polyline with cumulative arc lengths.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Polyline {
    points: Vec<Point2>,
    /// `cum[i]`: arc length from `points[0]` to `points[i]`, metres.
    cum: Vec<f64>,
}

impl Polyline {
    /// The polyline through `points` (consecutive duplicates are kept; they add zero length).
    pub(crate) fn new(points: Vec<Point2>) -> Self {
        let mut cum = Vec::with_capacity(points.len());
        let mut s = 0.0;
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                s += (p - points[i - 1]).norm();
            }
            cum.push(s);
        }
        Self { points, cum }
    }

    /// The vertices.
    pub(crate) fn points(&self) -> &[Point2] {
        &self.points
    }

    /// Total length, metres.
    pub(crate) fn length(&self) -> f64 {
        self.cum.last().copied().unwrap_or(0.0)
    }

    /// The closest point to `p` on the segments whose arc-length interval overlaps
    /// `[s_lo, s_hi]`, as `(arc length, distance)`; `None` without segments.
    pub(crate) fn project_window(&self, p: Point2, s_lo: f64, s_hi: f64) -> Option<(f64, f64)> {
        if self.points.len() < 2 {
            return None;
        }
        let first = self.cum[1..].partition_point(|&end| end < s_lo);
        let mut best: Option<(f64, f64)> = None;
        for i in first..self.points.len() - 1 {
            if self.cum[i] > s_hi {
                break;
            }
            let (a, b) = (self.points[i], self.points[i + 1]);
            let ab = b - a;
            let len2 = ab.norm_squared();
            let t = if len2 > 0.0 {
                ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let d = (a + ab * t - p).norm();
            let s = self.cum[i] + t * len2.sqrt();
            if best.is_none_or(|(_, bd)| d < bd) {
                best = Some((s, d));
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projection_respects_the_window_on_a_route_that_doubles_back() {
        // Out along y = 0 and back along y = 1: a point near (5, 0.4) projects onto the outbound
        // leg early in the route, onto the return leg late in it.
        let line = Polyline::new(vec![
            Point2::new(0.0, 0.0),
            Point2::new(10.0, 0.0),
            Point2::new(10.0, 1.0),
            Point2::new(0.0, 1.0),
        ]);
        assert_eq!(line.length(), 21.0);
        let p = Point2::new(5.0, 0.4);
        let (s, d) = line.project_window(p, 0.0, 8.0).unwrap();
        assert!((s - 5.0).abs() < 1e-12 && (d - 0.4).abs() < 1e-12);
        let (s, d) = line.project_window(p, 14.0, 21.0).unwrap();
        assert!((s - 16.0).abs() < 1e-12 && (d - 0.6).abs() < 1e-12);
        assert!(Polyline::new(vec![p]).project_window(p, 0.0, 1.0).is_none());
    }
}
