//! The P3 world (docs/models.md#building-loop): a closed loop round a building, with trees, lamp posts and
//! parked cars placed from `layout_seed`.
//!
//! - **Route** ([`LoopRoute`]): the rectangle `[0, 80] × [0, 50]` m with corners rounded to
//!   r = 4 m, counter-clockwise, 253.1 m long. Arc length `s = 0` at (4, 0), the start of the
//!   south straight (the docs/models.md#building-loop start pose (0, 0, 0) lies on its extension).
//! - **Building:** the solid rectangle (8, 8)–(72, 42).
//! - **Outer structures:** wall segments on the rectangle (−20, −20)–(100, 70) with a 10 m gap
//!   in the middle of each side.
//! - **Trees:** the first at `s ~ U(0, 8)`, then every `U(5, 11)` m (8 ± 3 m) while at least 5 m
//!   remain before the first again; alternately outside (first) and inside the loop, `U(3, 7)` m
//!   from it, radius `U(0.2, 0.4)` m.
//! - **Lamp posts:** at `s = 0, 20, 40, …`, 2.5 m outside, r = 0.1 m.
//! - **Parked cars:** 8 boxes 4.5 × 1.8 m at `s ~ U(0, L)`, parallel to the route, centres 4 m
//!   outside.
//!
//! All draws come from `stream_rng(layout_seed, "building_loop")` in the order trees, cars. The
//! cloudy changes come from a second stream, `stream_rng(layout_seed, "building_loop/cloudy")`,
//! so both conditions share the same base layout: 10 % of the trees (rounded) removed, 25 % of
//! the cars (2) shifted by ±3 m along the route, and movers: 4 pedestrians (r = 0.3 m, 1.2 m/s),
//! one on each straight track 3 m outside the route, and 2 moving cars (4.5 × 1.8 m, 5 m/s) on
//! the south and north tracks; tracks run the full side of the 86 × 56 m offset rectangle,
//! counter-clockwise, each mover at a uniform start offset, restarting at the track's start.
//! As docs/models.md#building-loop places them, the moving cars' lane overlaps the parked cars and lamp posts; movers are
//! kinematic and pass through them (the lidar sees the union).
//!
//! Landmarks: the tree centres, then the lamp-post centres (so ids differ between conditions).

use super::parts::{aligned_box, circle, landmarks, obstacle, segment};
use crate::config::{BuildingLoopConfig, WeatherCondition};
use crate::geometry::{ObstacleKind, Primitive};
use crate::world::{Mover, WorldLayout};
use rand::Rng;
use rand::seq::index::sample;
use std::f64::consts::{FRAC_PI_2, PI};
use swarmslam_core::{Point2, SimRng, stream_rng, wrap_angle};

/// The P3 route: a rectangle with rounded corners, driven counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopRoute {
    /// Lower-left corner of the (unrounded) rectangle, metres.
    pub min: Point2,
    /// Upper-right corner, metres.
    pub max: Point2,
    /// Corner radius, metres.
    pub corner_radius: f64,
}

impl LoopRoute {
    /// The docs/models.md#building-loop loop: `[0, 80] × [0, 50]` m, corners r = 4 m.
    pub fn p3() -> Self {
        Self {
            min: Point2::new(0.0, 0.0),
            max: Point2::new(80.0, 50.0),
            corner_radius: 4.0,
        }
    }

    /// Lengths of the straights along x and y, metres.
    fn straights(&self) -> (f64, f64) {
        let d = self.max - self.min;
        (
            d.x - 2.0 * self.corner_radius,
            d.y - 2.0 * self.corner_radius,
        )
    }

    /// Total length, metres.
    pub fn length(&self) -> f64 {
        let (sx, sy) = self.straights();
        2.0 * (sx + sy) + 2.0 * PI * self.corner_radius
    }

    /// Point and heading (radians) at arc length `s` (taken modulo the length); `s = 0` is the
    /// start of the south straight.
    pub fn pose_at(&self, s: f64) -> (Point2, f64) {
        let r = self.corner_radius;
        let (sx, sy) = self.straights();
        let arc = FRAC_PI_2 * r;
        let mut s = s.rem_euclid(self.length());
        // Pieces: straight, arc, straight, arc, … starting on the south side, heading east.
        let starts = [
            Point2::new(self.min.x + r, self.min.y),
            Point2::new(self.max.x, self.min.y + r),
            Point2::new(self.max.x - r, self.max.y),
            Point2::new(self.min.x, self.max.y - r),
        ];
        let centres = [
            Point2::new(self.max.x - r, self.min.y + r),
            Point2::new(self.max.x - r, self.max.y - r),
            Point2::new(self.min.x + r, self.max.y - r),
            Point2::new(self.min.x + r, self.min.y + r),
        ];
        for side in 0..4 {
            let heading = side as f64 * FRAC_PI_2;
            let len = if side % 2 == 0 { sx } else { sy };
            if s <= len {
                let p = starts[side] + Point2::new(heading.cos(), heading.sin()) * s;
                return (p, wrap_angle(heading));
            }
            s -= len;
            if s <= arc || side == 3 {
                let a = heading - FRAC_PI_2 + (s / r).min(FRAC_PI_2);
                let h = wrap_angle(heading + (s / r).min(FRAC_PI_2));
                return (centres[side] + Point2::new(a.cos(), a.sin()) * r, h);
            }
            s -= arc;
        }
        unreachable!("s was reduced modulo the length")
    }

    /// The point `offset` metres outside the route (negative: inside) at arc length `s`, and the
    /// route heading there.
    pub fn offset_point(&self, s: f64, offset: f64) -> (Point2, f64) {
        let (p, h) = self.pose_at(s);
        // Counter-clockwise loop: the outward normal is the tangent turned by −90°.
        (p + Point2::new(h.sin(), -h.cos()) * offset, h)
    }
}

/// Builds the building loop.
pub fn build(cfg: &BuildingLoopConfig) -> WorldLayout {
    let route = LoopRoute::p3();
    let len = route.length();
    let mut rng = stream_rng(cfg.layout_seed, "building_loop");
    let mut layout = WorldLayout {
        kind: "building_loop",
        bounds: (Point2::new(-20.0, -20.0), Point2::new(100.0, 70.0)),
        ..WorldLayout::default()
    };
    layout.obstacles.push(aligned_box(
        [40.0, 25.0],
        [32.0, 17.0],
        ObstacleKind::Building,
        "building",
    ));
    for w in outer_walls() {
        layout
            .obstacles
            .push(segment(w[0], w[1], ObstacleKind::Wall, "outer wall"));
    }

    // Trees: (centre, radius).
    let mut trees = Vec::new();
    let s0 = rng.random_range(0.0..8.0);
    let mut s = s0;
    let mut outside = true;
    while s < s0 + len - 5.0 {
        let offset = rng.random_range(3.0..7.0);
        let radius = rng.random_range(0.2..0.4);
        let (c, _) = route.offset_point(s, if outside { offset } else { -offset });
        trees.push((c, radius));
        outside = !outside;
        s += rng.random_range(5.0..11.0);
    }
    let lamps: Vec<Point2> = (0..)
        .map(|k| 20.0 * f64::from(k))
        .take_while(|&s| s < len)
        .map(|s| route.offset_point(s, 2.5).0)
        .collect();
    let mut cars: Vec<f64> = (0..8).map(|_| rng.random_range(0.0..len)).collect();

    if cfg.condition == WeatherCondition::Cloudy {
        let mut cloudy = stream_rng(cfg.layout_seed, "building_loop/cloudy");
        let n_remove = (0.1 * trees.len() as f64).round() as usize;
        let mut removed: Vec<usize> = sample(&mut cloudy, trees.len(), n_remove).into_vec();
        removed.sort_unstable();
        for i in removed.into_iter().rev() {
            trees.remove(i);
        }
        let n_shift = (0.25 * cars.len() as f64).round() as usize;
        for i in sample(&mut cloudy, cars.len(), n_shift).into_vec() {
            cars[i] += if cloudy.random_bool(0.5) { 3.0 } else { -3.0 };
        }
        layout.movers = movers(&route, &mut cloudy);
    }

    for &(c, r) in &trees {
        layout
            .obstacles
            .push(circle([c.x, c.y], r, ObstacleKind::Object, "tree"));
    }
    for c in &lamps {
        layout
            .obstacles
            .push(circle([c.x, c.y], 0.1, ObstacleKind::Object, "lamp post"));
    }
    for &s in &cars {
        let (center, yaw) = route.offset_point(s, 4.0);
        let shape = Primitive::Box {
            center,
            half_extents: [2.25, 0.9],
            yaw,
        };
        layout
            .obstacles
            .push(obstacle(shape, ObstacleKind::Object, "parked car"));
    }
    layout.landmarks = landmarks(
        trees
            .iter()
            .map(|&(c, _)| (c, "tree".to_owned()))
            .chain(lamps.iter().map(|&c| (c, "lamp post".to_owned()))),
    );
    layout
}

/// The eight outer wall segments: the rectangle (−20, −20)–(100, 70) with 10 m gaps mid-side.
fn outer_walls() -> [[[f64; 2]; 2]; 8] {
    [
        [[-20.0, -20.0], [35.0, -20.0]],
        [[45.0, -20.0], [100.0, -20.0]],
        [[100.0, -20.0], [100.0, 20.0]],
        [[100.0, 30.0], [100.0, 70.0]],
        [[100.0, 70.0], [45.0, 70.0]],
        [[35.0, 70.0], [-20.0, 70.0]],
        [[-20.0, 70.0], [-20.0, 30.0]],
        [[-20.0, 20.0], [-20.0, -20.0]],
    ]
}

/// Pedestrians and moving cars on the straight tracks 3 m outside the route.
fn movers(route: &LoopRoute, rng: &mut SimRng) -> Vec<Mover> {
    let (lo, hi) = (route.min, route.max);
    let o = 3.0;
    let tracks = [
        (
            Point2::new(lo.x - o, lo.y - o),
            Point2::new(hi.x + o, lo.y - o),
        ),
        (
            Point2::new(hi.x + o, lo.y - o),
            Point2::new(hi.x + o, hi.y + o),
        ),
        (
            Point2::new(hi.x + o, hi.y + o),
            Point2::new(lo.x - o, hi.y + o),
        ),
        (
            Point2::new(lo.x - o, hi.y + o),
            Point2::new(lo.x - o, lo.y - o),
        ),
    ];
    let mover = |(from, to): (Point2, Point2), radius, half_width, speed, rng: &mut SimRng| Mover {
        radius,
        half_width,
        from,
        to,
        speed,
        offset: rng.random_range(0.0..(to - from).norm()),
    };
    let mut out: Vec<Mover> = tracks
        .iter()
        .map(|&t| mover(t, 0.3, None, 1.2, rng))
        .collect();
    for t in [tracks[0], tracks[2]] {
        out.push(mover(t, 2.25, Some(0.9), 5.0, rng));
    }
    out
}
