//! Synthetic lidar worlds for the localisation tests (shared by the `mcl*`, `dpso*` and
//! `grid_scanmatch*` tests): an analytic ray caster over wall segments and circles, a rectangular
//! loop route around a building, and reference databases built from it.

#![allow(dead_code)]

use rand::Rng;
use rand_distr::{Distribution, Normal};
use std::sync::Arc;
use swarmslam_core::{
    Control, LidarScan, OccupancyMap, Pose2, ScanLayout, SensorFrame, SimRng, wrap_angle,
};
use swarmslam_estimators::localisation::ReferenceDb;

/// Line segments `(x0, y0, x1, y1)` and circles `(cx, cy, r)`, metres.
#[derive(Clone, Debug, Default)]
pub struct World {
    pub segments: Vec<[f64; 4]>,
    pub circles: Vec<[f64; 3]>,
}

impl World {
    /// Adds the four edges of an axis-aligned box.
    pub fn add_box(&mut self, x0: f64, y0: f64, x1: f64, y1: f64) {
        self.segments.push([x0, y0, x1, y0]);
        self.segments.push([x1, y0, x1, y1]);
        self.segments.push([x1, y1, x0, y1]);
        self.segments.push([x0, y1, x0, y0]);
    }

    /// The smallest positive hit distance of the ray `o + t (cos a, sin a)`, or `INFINITY`.
    pub fn ray(&self, ox: f64, oy: f64, a: f64) -> f64 {
        let (dy, dx) = a.sin_cos();
        let mut best = f64::INFINITY;
        for s in &self.segments {
            let (ex, ey) = (s[2] - s[0], s[3] - s[1]);
            let den = dx * ey - dy * ex;
            if den.abs() < 1e-12 {
                continue;
            }
            let (wx, wy) = (s[0] - ox, s[1] - oy);
            let t = (wx * ey - wy * ex) / den;
            let u = (wx * dy - wy * dx) / den;
            if t > 1e-9 && (0.0..=1.0).contains(&u) && t < best {
                best = t;
            }
        }
        for c in &self.circles {
            let (fx, fy) = (ox - c[0], oy - c[1]);
            let b = fx * dx + fy * dy;
            let disc = b * b - (fx * fx + fy * fy - c[2] * c[2]);
            if disc < 0.0 {
                continue;
            }
            let sq = disc.sqrt();
            for t in [-b - sq, -b + sq] {
                if t > 1e-9 && t < best {
                    best = t;
                }
            }
        }
        best
    }

    /// A scan at `pose`: true ranges plus `N(0, sigma²)`, invalid (`INFINITY`) outside
    /// `[range_min, range_max)`.
    pub fn scan(
        &self,
        pose: &Pose2,
        layout: &ScanLayout,
        sigma: f64,
        rng: &mut SimRng,
    ) -> Vec<f64> {
        let noise = Normal::new(0.0, sigma.max(0.0)).unwrap();
        (0..layout.beams)
            .map(|j| {
                let r = self.ray(pose.x, pose.y, pose.theta + layout.angle(j));
                let r = if r.is_finite() && sigma > 0.0 {
                    r + noise.sample(rng)
                } else {
                    r
                };
                if r >= layout.range_min && r < layout.range_max {
                    r
                } else {
                    f64::INFINITY
                }
            })
            .collect()
    }
}

/// 360 beams at 1°, `[0.1, 30)` m (the P3 lidar, docs/protocols.md#p3).
pub fn lidar_360() -> Arc<ScanLayout> {
    Arc::new(ScanLayout {
        angle_min: -std::f64::consts::PI,
        angle_increment: std::f64::consts::TAU / 360.0,
        beams: 360,
        range_min: 0.1,
        range_max: 30.0,
    })
}

/// Route rectangle of the loop world: corners (0, 0) – (LOOP_W, LOOP_H), counter-clockwise.
pub const LOOP_W: f64 = 40.0;
/// Height of the loop rectangle, metres.
pub const LOOP_H: f64 = 24.0;

/// A small P3-like world: a building inside a 40 m × 24 m loop, outer walls with gaps, trees and
/// posts at pseudo-random offsets (fixed by a seed) so that places are distinguishable.
pub fn loop_world() -> World {
    let mut w = World::default();
    // Building and outer walls are deliberately off-centre: a point-symmetric world would make a
    // place and its 180°-mirror indistinguishable to a 360° scanner.
    w.add_box(6.0, 6.0, 28.0, 18.0); // building
    w.add_box(31.0, 9.0, 34.0, 15.0); // annex
    // Outer walls with a gap on each side.
    let (x0, y0, x1, y1) = (-12.0, -9.0, 55.0, 35.0);
    let (mx, my) = (0.4 * x0 + 0.6 * x1, 0.3 * y0 + 0.7 * y1);
    for (a, b) in [
        ([x0, y0], [mx - 4.0, y0]),
        ([mx + 4.0, y0], [x1, y0]),
        ([x1, y0], [x1, my - 4.0]),
        ([x1, my + 4.0], [x1, y1]),
        ([x1, y1], [mx + 4.0, y1]),
        ([mx - 4.0, y1], [x0, y1]),
        ([x0, y1], [x0, my + 4.0]),
        ([x0, my - 4.0], [x0, y0]),
    ] {
        w.segments.push([a[0], a[1], b[0], b[1]]);
    }
    let mut rng = swarmslam_core::stream_rng(3, "loop_world_trees");
    // Parked cars: 4.5 m × 1.8 m boxes 4 m outside the route at random arc positions, which break
    // the near mirror symmetry of building and walls.
    let perimeter = 2.0 * (LOOP_W + LOOP_H);
    for _ in 0..8 {
        let p = route_pose(rng.random_range(0.0..perimeter), 0.0);
        let (sn, cs) = p.theta.sin_cos();
        let (cx, cy) = (p.x + sn * 4.0, p.y - cs * 4.0);
        let (hx, hy) = if cs.abs() > 0.5 {
            (2.25, 0.9)
        } else {
            (0.9, 2.25)
        };
        w.add_box(cx - hx, cy - hy, cx + hx, cy + hy);
    }
    let mut s = 2.0;
    let mut side = 1.0;
    while s < perimeter {
        let p = route_pose(s, 0.0);
        let off = side * rng.random_range(3.0..5.5);
        let (sn, cs) = p.theta.sin_cos();
        let (cx, cy) = (p.x - sn * off, p.y + cs * off);
        // Keep trees out of the building and inside the outer walls.
        let in_building = (5.5..=34.5).contains(&cx) && (5.5..=18.5).contains(&cy);
        if !in_building && cx > x0 + 1.0 && cx < x1 - 1.0 && cy > y0 + 1.0 && cy < y1 - 1.0 {
            w.circles.push([cx, cy, rng.random_range(0.2..0.4)]);
        }
        s += rng.random_range(3.0..6.0);
        side = -side;
    }
    w
}

/// The pose at arc length `s` (mod the perimeter) along the loop, shifted `lateral` metres to the
/// left of the direction of travel; heading = the tangent.
pub fn route_pose(s: f64, lateral: f64) -> Pose2 {
    let per = 2.0 * (LOOP_W + LOOP_H);
    let s = s.rem_euclid(per);
    let (x, y, th) = if s < LOOP_W {
        (s, 0.0, 0.0)
    } else if s < LOOP_W + LOOP_H {
        (LOOP_W, s - LOOP_W, std::f64::consts::FRAC_PI_2)
    } else if s < 2.0 * LOOP_W + LOOP_H {
        (LOOP_W - (s - LOOP_W - LOOP_H), LOOP_H, std::f64::consts::PI)
    } else {
        (
            0.0,
            LOOP_H - (s - 2.0 * LOOP_W - LOOP_H),
            -std::f64::consts::FRAC_PI_2,
        )
    };
    let (sn, cs) = th.sin_cos();
    Pose2 {
        x: x - sn * lateral,
        y: y + cs * lateral,
        theta: wrap_angle(th),
    }
}

/// Perimeter of the loop, metres.
pub fn loop_length() -> f64 {
    2.0 * (LOOP_W + LOOP_H)
}

/// A training round: a noise-free-pose scan every `spacing` metres along the loop (lateral 0).
pub fn database(world: &World, layout: &Arc<ScanLayout>, spacing: f64, seed: u64) -> ReferenceDb {
    let mut rng = swarmslam_core::stream_rng(seed, "training_round");
    let n = (loop_length() / spacing).round() as usize;
    let entries = (0..n)
        .map(|k| {
            let p = route_pose(k as f64 * spacing, 0.0);
            (p, world.scan(&p, layout, 0.03, &mut rng))
        })
        .collect();
    ReferenceDb::new(layout.clone(), entries).unwrap()
}

/// The timing and noise of a synthetic test round.
#[derive(Clone, Copy, Debug)]
pub struct Round {
    /// Control steps.
    pub steps: usize,
    /// Control step, seconds.
    pub dt: f64,
    /// A scan every this many control steps.
    pub scan_every: usize,
    /// Range noise σ, metres.
    pub sigma: f64,
    /// Noise seed.
    pub seed: u64,
}

/// A test round as control frames: truth poses at every control step, with a scan every
/// `scan_every` steps. Controls are the exact unicycle increments between truth poses (so they
/// carry no noise; the filters still inject their own). `truth(t)` gives the pose at step t.
pub fn frames(
    world: &World,
    layout: &Arc<ScanLayout>,
    truth: &dyn Fn(usize) -> Pose2,
    round: Round,
) -> (Vec<SensorFrame>, Vec<Pose2>) {
    let Round {
        steps,
        dt,
        scan_every,
        sigma,
        seed,
    } = round;
    let mut rng = swarmslam_core::stream_rng(seed, "test_round");
    let mut out = Vec::with_capacity(steps);
    let mut poses = Vec::with_capacity(steps);
    for t in 1..=steps {
        let (a, b) = (truth(t - 1), truth(t));
        let dth = wrap_angle(b.theta - a.theta);
        let dist = (b.x - a.x).hypot(b.y - a.y);
        let lidar = (t % scan_every == 0).then(|| LidarScan {
            layout: layout.clone(),
            ranges: world.scan(&b, layout, sigma, &mut rng),
        });
        out.push(SensorFrame {
            step: t as u64 - 1,
            t: t as f64 * dt,
            dt,
            control: Control::new(dist / dt, dth / dt),
            lidar,
            ..Default::default()
        });
        poses.push(b);
    }
    (out, poses)
}

/// The world rasterised at `res` metres per cell over `[x0, x1) × [y0, y1)`: a cell is occupied if
/// a segment or circle comes within half a cell diagonal of its centre (the rule of the
/// simulator's floor plans).
pub fn occupancy_map(world: &World, res: f64, lo: [f64; 2], hi: [f64; 2]) -> OccupancyMap {
    let w = ((hi[0] - lo[0]) / res).ceil() as usize;
    let h = ((hi[1] - lo[1]) / res).ceil() as usize;
    let mut map = OccupancyMap::free(lo, res, w, h).unwrap();
    let reach = 0.5 * std::f64::consts::SQRT_2 * res;
    let cells = |a: f64, b: f64, o: f64, n: usize| {
        let i0 = (((a.min(b) - reach - o) / res).floor().max(0.0) as usize).min(n - 1);
        let i1 = (((a.max(b) + reach - o) / res).floor().max(0.0) as usize).min(n - 1);
        i0..=i1
    };
    for s in &world.segments {
        for j in cells(s[1], s[3], lo[1], h) {
            for i in cells(s[0], s[2], lo[0], w) {
                let c = map.cell_center(i, j);
                let (ex, ey) = (s[2] - s[0], s[3] - s[1]);
                let l2 = ex * ex + ey * ey;
                let t = (((c[0] - s[0]) * ex + (c[1] - s[1]) * ey) / l2).clamp(0.0, 1.0);
                let d = (c[0] - s[0] - t * ex).hypot(c[1] - s[1] - t * ey);
                if d <= reach {
                    map.set_occupied(i, j);
                }
            }
        }
    }
    for c in &world.circles {
        for j in cells(c[1] - c[2], c[1] + c[2], lo[1], h) {
            for i in cells(c[0] - c[2], c[0] + c[2], lo[0], w) {
                let p = map.cell_center(i, j);
                if (p[0] - c[0]).hypot(p[1] - c[1]) - c[2] <= reach {
                    map.set_occupied(i, j);
                }
            }
        }
    }
    map
}

/// [`occupancy_map`] of [`loop_world`] over its outer walls plus 1 m.
pub fn loop_map(world: &World, res: f64) -> OccupancyMap {
    occupancy_map(world, res, [-13.0, -10.0], [56.0, 36.0])
}

/// The `amcl/500x60` bench's filter and frames: `amcl` at the loop's start on its 5 cm map, held at
/// 500 particles (`min_particles = max_particles`), 60 beams, an update and a resampling on every
/// frame; `count` frames 0.3 m of odometry apart along the route, each with a scan (426 × 0.3 m ≈
/// one loop, so cycling through them keeps the track continuous).
pub fn amcl_500x60(count: u32) -> (Box<dyn swarmslam_estimators::Estimator>, Vec<SensorFrame>) {
    let world = loop_world();
    let layout = lidar_360();
    let ctx = swarmslam_estimators::EstimatorContext {
        lidar_layout: Some(layout.clone()),
        occupancy_map: Some(Arc::new(loop_map(&world, 0.05))),
        id: "bench".into(),
        ..swarmslam_estimators::EstimatorContext::new(
            route_pose(0.0, 0.0),
            swarmslam_core::MotionModel::Unicycle,
            0.1,
            1,
        )
    };
    let cfg: swarmslam_estimators::EstimatorConfig = toml::from_str(
        "kind = \"amcl\"\nmin_particles = 500\nmax_particles = 500\nlaser_max_beams = 60\n\
         resample_interval = 1\nupdate_min_d = 0.0\nupdate_min_a = 0.0",
    )
    .expect("valid entry");
    let est = cfg.build(&ctx).expect("builds");
    let mut rng = swarmslam_core::stream_rng(5, "amcl_bench");
    let frames = (1..=count)
        .map(|k| {
            let p = route_pose(0.3 * f64::from(k), 0.0);
            SensorFrame {
                step: u64::from(k),
                t: 0.5 * f64::from(k),
                dt: 0.5,
                control: Control::new(0.6, 0.0),
                lidar: Some(LidarScan {
                    layout: layout.clone(),
                    ranges: world.scan(&p, &layout, 0.03, &mut rng),
                }),
                ..Default::default()
            }
        })
        .collect();
    (est, frames)
}
