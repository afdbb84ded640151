//! The top-down picture of an episode: world, plume, route and targets, trails, lidar hits,
//! particles, the estimate with its 2σ ellipse, and the robot.
//!
//! Colours: floor white, outside grey; buildings and walls dark grey, fences brown, windings
//! copper, equipment steel blue, objects olive; landmarks navy dots; methane plume orange
//! (opacity ∝ log concentration); targets orange rings turning green when visited; the leak a red
//! ring of the success radius; true trail grey, estimated trail blue; lidar hits red; particles
//! purple; estimate blue; robot green with a black heading tick.

use crate::gym::episode::Episode;
use crate::gym::raster::{Canvas, Rgb};
use swarmslam_core::{Point2, Pose2};
use swarmslam_sim::ObstacleKind;
use swarmslam_sim::geometry::Primitive;

const OUTSIDE: Rgb = [225, 225, 225];
const FLOOR: Rgb = [252, 252, 250];
const LANDMARK: Rgb = [20, 40, 120];
const PLUME: Rgb = [255, 120, 0];
const ROUTE: Rgb = [150, 190, 230];
const TARGET: Rgb = [240, 140, 0];
const VISITED: Rgb = [40, 170, 60];
const LEAK: Rgb = [220, 20, 20];
const TRAIL: Rgb = [120, 120, 120];
const EST: Rgb = [30, 90, 230];
const HIT: Rgb = [230, 30, 30];
const PARTICLE: Rgb = [150, 50, 200];
const ROBOT: Rgb = [20, 150, 50];
const MOVER: Rgb = [200, 120, 40];

/// Concentration, mg/m³, at which the plume overlay reaches full opacity (log scale from 1).
const PLUME_FULL: f64 = 1000.0;

/// World → pixel mapping: uniform scale, y up, the world's bounds centred with a margin.
#[derive(Clone, Copy, Debug)]
struct View {
    scale: f64,
    x0: f64,
    y0: f64,
    min: Point2,
    max: Point2,
}

impl View {
    fn new(min: Point2, max: Point2, w: usize, h: usize) -> Self {
        let margin = 0.03 * w.min(h) as f64 + 2.0;
        let (dx, dy) = ((max.x - min.x).max(1e-6), (max.y - min.y).max(1e-6));
        let scale = ((w as f64 - 2.0 * margin) / dx)
            .min((h as f64 - 2.0 * margin) / dy)
            .max(1e-9);
        Self {
            scale,
            x0: (w as f64 - scale * dx) / 2.0,
            y0: (h as f64 - scale * dy) / 2.0,
            min,
            max,
        }
    }

    #[inline]
    fn px(&self, p: Point2) -> (f64, f64) {
        (
            self.x0 + (p.x - self.min.x) * self.scale,
            self.y0 + (self.max.y - p.y) * self.scale,
        )
    }

    #[inline]
    fn world(&self, x: f64, y: f64) -> Point2 {
        Point2::new(
            self.min.x + (x - self.x0) / self.scale,
            self.max.y - (y - self.y0) / self.scale,
        )
    }
}

fn obstacle_colour(kind: ObstacleKind) -> Rgb {
    match kind {
        ObstacleKind::Wall => [60, 60, 60],
        ObstacleKind::Building => [110, 110, 115],
        ObstacleKind::Fence => [140, 90, 50],
        ObstacleKind::Winding => [184, 115, 51],
        ObstacleKind::Equipment => [90, 120, 150],
        ObstacleKind::Object => [120, 130, 60],
    }
}

/// Draws `episode` (or a plain background before the first reset) into `out` (`w·h·3` bytes).
///
/// The static layer (floor, plume, obstacles, landmarks) is drawn once per episode and cached
/// in [`Episode::background`]; each frame copies it and draws the moving parts on top.
pub(crate) fn draw(episode: Option<&Episode>, out: &mut [u8], w: usize, h: usize) {
    let Some(ep) = episode else {
        Canvas::new(out, w, h).clear(OUTSIDE);
        return;
    };
    let layout = &ep.sim.world().layout;
    let view = View::new(layout.bounds.0, layout.bounds.1, w, h);
    let background = ep.background.get_or_init(|| {
        let mut bg = vec![0u8; w * h * 3];
        draw_static(ep, &view, &mut Canvas::new(&mut bg, w, h), w, h);
        bg
    });
    if background.len() == out.len() {
        out.copy_from_slice(background);
    } else {
        draw_static(ep, &view, &mut Canvas::new(out, w, h), w, h);
    }
    draw_dynamic(ep, &view, &mut Canvas::new(out, w, h));
}

/// Floor, plume overlay, static obstacles and landmarks.
fn draw_static(ep: &Episode, view: &View, c: &mut Canvas<'_>, w: usize, h: usize) {
    let layout = &ep.sim.world().layout;
    c.clear(OUTSIDE);
    let (fx0, fy0) = view.px(Point2::new(layout.bounds.0.x, layout.bounds.1.y));
    let (fx1, fy1) = view.px(Point2::new(layout.bounds.1.x, layout.bounds.0.y));
    c.fill_rect(fx0, fy0, fx1, fy1, FLOOR, 1.0);
    if let Some(plume) = &layout.plume {
        // Coarse cells keep the overlay cheap (~2 500 evaluations at 400 × 400).
        let cell = (w.max(h) / 50).max(2);
        let denom = PLUME_FULL.ln_1p();
        for cy in (fy0.max(0.0) as usize..(fy1 as usize).min(h)).step_by(cell) {
            for cx in (fx0.max(0.0) as usize..(fx1 as usize).min(w)).step_by(cell) {
                let p = view.world(cx as f64 + cell as f64 / 2.0, cy as f64 + cell as f64 / 2.0);
                let a = (plume.concentration(p).max(0.0).ln_1p() / denom).min(1.0);
                if a > 0.02 {
                    let (x1, y1) = ((cx + cell) as f64, (cy + cell) as f64);
                    c.fill_rect(cx as f64, cy as f64, x1, y1, PLUME, 0.55 * a as f32);
                }
            }
        }
    }
    let lw = (view.scale * 0.05).clamp(1.0, 3.0);
    for o in &layout.obstacles {
        let col = obstacle_colour(o.kind);
        match &o.shape {
            Primitive::Segment { a, b } => c.line(view.px(*a), view.px(*b), lw, col, 1.0),
            Primitive::Circle { center, radius } => {
                let (x, y) = view.px(*center);
                c.fill_circle(x, y, (radius * view.scale).max(1.0), col, 1.0);
            }
            Primitive::Box { .. } => {
                if let Some(k) = o.shape.box_corners() {
                    c.fill_polygon(&k.map(|p| view.px(p)), col, 1.0);
                }
            }
        }
    }
    let dot = (w.min(h) as f64 / 160.0).max(2.0);
    for l in &layout.landmarks {
        let (x, y) = view.px(l.position);
        c.dot(x, y, dot, LANDMARK, 1.0);
    }
}

/// Movers, route, targets, goal, trails, lidar hits, particles, estimate and robot.
fn draw_dynamic(ep: &Episode, view: &View, c: &mut Canvas<'_>) {
    let layout = &ep.sim.world().layout;
    for m in &layout.movers {
        let (x, y) = view.px(mover_position(m, ep.sim.time()));
        c.fill_circle(x, y, (m.radius * view.scale).max(2.0), MOVER, 1.0);
    }
    let route = ep.task.route();
    for seg in route.windows(2) {
        c.line(view.px(seg[0]), view.px(seg[1]), 2.0, ROUTE, 0.8);
    }
    let ring = (ep.task.target_radius() * view.scale).max(4.0);
    for t in ep.task.targets() {
        let (x, y) = view.px(t.position);
        if t.visited {
            c.fill_circle(x, y, ring, VISITED, 0.9);
        } else {
            c.ring(x, y, ring, 2.0, TARGET, 1.0);
        }
    }
    if let Some((source, radius)) = ep.task.goal() {
        let (x, y) = view.px(source);
        c.ring(x, y, (radius * view.scale).max(3.0), 2.0, LEAK, 1.0);
        c.line((x - 4.0, y - 4.0), (x + 4.0, y + 4.0), 2.0, LEAK, 1.0);
        c.line((x - 4.0, y + 4.0), (x + 4.0, y - 4.0), 2.0, LEAK, 1.0);
    }
    polyline(c, view, &ep.trail, TRAIL);
    polyline(c, view, &ep.estimate_trail, EST);
    if let Some(scan) = ep.sim.lidar_layout() {
        for (j, r) in ep.lidar.iter().enumerate() {
            if r.is_finite() {
                let a = ep.lidar_pose.theta + scan.angle(j);
                let p = ep.lidar_pose.position() + Point2::new(a.cos(), a.sin()) * *r;
                let (x, y) = view.px(p);
                c.dot(x, y, 2.0, HIT, 1.0);
            }
        }
    }
    if let Some(est) = &ep.estimator {
        let mut particles = Vec::new();
        est.particles(&mut particles);
        for (p, _) in &particles {
            let (x, y) = view.px(p.position());
            c.dot(x, y, 2.0, PARTICLE, 0.6);
        }
    }
    if let Some(e) = &ep.estimate {
        ellipse(
            c,
            view,
            &e.pose,
            [e.cov[(0, 0)], e.cov[(0, 1)], e.cov[(1, 1)]],
        );
        pose_marker(c, view, &e.pose, 4.0, EST);
    }
    let radius = (ep.sim.robot().drive().bounding_radius() * view.scale).max(4.0);
    let truth = ep.sim.truth();
    let (x, y) = view.px(truth.position());
    c.fill_circle(x, y, radius, ROBOT, 1.0);
    let tip = (
        x + radius * 1.6 * truth.theta.cos(),
        y - radius * 1.6 * truth.theta.sin(),
    );
    c.line((x, y), tip, 2.0, [0, 0, 0], 1.0);
}

/// Where a mover is at time `t`: along its track from `from` to `to`, wrapping around.
fn mover_position(m: &swarmslam_sim::world::Mover, t: f64) -> Point2 {
    let d = m.to - m.from;
    let len = d.norm();
    if len <= 0.0 || !len.is_finite() {
        return m.from;
    }
    let s = (m.offset + m.speed * t).rem_euclid(len);
    m.from + d * (s / len)
}

/// Draws a trail, merging runs of points closer than 1.5 px (a long trail has thousands).
fn polyline(c: &mut Canvas<'_>, view: &View, pts: &[Point2], col: Rgb) {
    let Some(first) = pts.first() else {
        return;
    };
    let mut last = view.px(*first);
    for (i, p) in pts.iter().enumerate().skip(1) {
        let q = view.px(*p);
        if (q.0 - last.0).hypot(q.1 - last.1) >= 1.5 || i + 1 == pts.len() {
            c.line(last, q, 1.5, col, 0.9);
            last = q;
        }
    }
}

fn pose_marker(c: &mut Canvas<'_>, view: &View, pose: &Pose2, size: f64, col: Rgb) {
    let (x, y) = view.px(pose.position());
    let (s, co) = pose.theta.sin_cos();
    let pts = [
        (x + 2.0 * size * co, y - 2.0 * size * s),
        (x - size * co + size * s, y + size * s + size * co),
        (x - size * co - size * s, y + size * s - size * co),
    ];
    c.fill_polygon(&pts, col, 1.0);
}

/// The 2σ ellipse of the position covariance `[σxx, σxy, σyy]` around `pose`.
fn ellipse(c: &mut Canvas<'_>, view: &View, pose: &Pose2, cov: [f64; 3]) {
    let [a, b, d] = cov;
    if !(a.is_finite() && b.is_finite() && d.is_finite()) || a + d <= 0.0 {
        return;
    }
    let mean = 0.5 * (a + d);
    let dev = (0.25 * (a - d).powi(2) + b * b).sqrt();
    let (l1, l2) = ((mean + dev).max(0.0), (mean - dev).max(0.0));
    let phi = 0.5 * (2.0 * b).atan2(a - d);
    let (r1, r2) = (2.0 * l1.sqrt(), 2.0 * l2.sqrt());
    let (s, co) = phi.sin_cos();
    let at = |k: usize| {
        let t = k as f64 * std::f64::consts::TAU / 36.0;
        let (u, v) = (r1 * t.cos(), r2 * t.sin());
        view.px(pose.position() + Point2::new(co * u - s * v, s * u + co * v))
    };
    for k in 0..36 {
        c.line(at(k), at(k + 1), 1.5, EST, 0.9);
    }
}
