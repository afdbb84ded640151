//! The top-down picture of an episode: world, plume, route and targets, trails, lidar hits,
//! particles, the estimate with its 2σ ellipse, and the robot.
//!
//! The world's shapes come from [`swarmslam_sim::debug_draw`] and every colour from its
//! [`DrawRole`] table, as in `report.svg` and the inspector. Obstacles are filled (walls drawn as
//! lines), landmarks and inspection points are dots, the plume tints the floor (opacity ∝ log
//! concentration), a task's targets are rings filled once visited, the leak is a cross inside a
//! ring of the success radius; then the true trail, the estimate's trail, particles, pose and 2σ
//! ellipse, the lidar hits, and the robot as a disc with a heading tick.

use crate::gym::episode::Episode;
use crate::gym::raster::Canvas;
use swarmslam_core::{Point2, Pose2};
use swarmslam_sim::debug_draw::{DebugShape, DrawRole, Rgb, draw_world, mover_shapes};

/// The estimator drawn in the picture (a Gym episode has one).
const ESTIMATE: DrawRole = DrawRole::Estimate(0);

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

/// Pixel sizes of the world's strokes and markers.
struct Sizes {
    /// Wall and outline width.
    line: f64,
    /// Landmark dot side.
    dot: f64,
}

impl Sizes {
    fn new(view: &View, w: usize, h: usize) -> Self {
        Self {
            line: (view.scale * 0.05).clamp(1.0, 3.0),
            dot: (w.min(h) as f64 / 160.0).max(2.0),
        }
    }
}

/// Draws `episode` (or a plain background before the first reset) into `out` (`w·h·3` bytes).
///
/// The static layer (floor, plume, the world's static shapes) is drawn once per episode and
/// cached in [`Episode::background`]; each frame copies it and draws the moving parts on top.
pub(crate) fn draw(episode: Option<&Episode>, out: &mut [u8], w: usize, h: usize) {
    let Some(ep) = episode else {
        Canvas::new(out, w, h).clear(DrawRole::Outside.rgb());
        return;
    };
    let layout = &ep.sim.world().layout;
    let view = View::new(layout.bounds.0, layout.bounds.1, w, h);
    let sizes = Sizes::new(&view, w, h);
    let background = ep.background.get_or_init(|| {
        let mut bg = vec![0u8; w * h * 3];
        draw_static(ep, &view, &sizes, &mut Canvas::new(&mut bg, w, h));
        bg
    });
    if background.len() == out.len() {
        out.copy_from_slice(background);
    } else {
        draw_static(ep, &view, &sizes, &mut Canvas::new(out, w, h));
    }
    draw_dynamic(ep, &view, &sizes, &mut Canvas::new(out, w, h));
}

/// Floor, plume overlay and the world's static shapes ([`draw_world`]).
fn draw_static(ep: &Episode, view: &View, sizes: &Sizes, c: &mut Canvas<'_>) {
    let layout = &ep.sim.world().layout;
    let (w, h) = (c.width(), c.height());
    c.clear(DrawRole::Outside.rgb());
    let (fx0, fy0) = view.px(Point2::new(layout.bounds.0.x, layout.bounds.1.y));
    let (fx1, fy1) = view.px(Point2::new(layout.bounds.1.x, layout.bounds.0.y));
    c.fill_rect(fx0, fy0, fx1, fy1, DrawRole::Floor.rgb(), 1.0);
    if let Some(plume) = &layout.plume {
        // Coarse cells keep the overlay cheap (~2 500 evaluations at 400 × 400).
        let cell = (w.max(h) / 50).max(2);
        let denom = PLUME_FULL.ln_1p();
        let colour = DrawRole::Plume.rgb();
        for cy in (fy0.max(0.0) as usize..(fy1 as usize).min(h)).step_by(cell) {
            for cx in (fx0.max(0.0) as usize..(fx1 as usize).min(w)).step_by(cell) {
                let p = view.world(cx as f64 + cell as f64 / 2.0, cy as f64 + cell as f64 / 2.0);
                let a = (plume.concentration(p).max(0.0).ln_1p() / denom).min(1.0);
                if a > 0.02 {
                    let (x1, y1) = ((cx + cell) as f64, (cy + cell) as f64);
                    c.fill_rect(cx as f64, cy as f64, x1, y1, colour, 0.55 * a as f32);
                }
            }
        }
    }
    let mut shapes = Vec::new();
    draw_world(layout, &mut shapes);
    for shape in &shapes {
        paint(c, view, sizes, shape);
    }
}

/// Movers, route, targets, goal, trails, lidar hits, particles, estimate and robot.
fn draw_dynamic(ep: &Episode, view: &View, sizes: &Sizes, c: &mut Canvas<'_>) {
    let world = ep.sim.world();
    for m in mover_shapes(&world.layout, world.mover_times()) {
        paint(c, view, sizes, &m);
    }
    let route = ep.task.route();
    for seg in route.windows(2) {
        c.line(
            view.px(seg[0]),
            view.px(seg[1]),
            2.0,
            DrawRole::Route.rgb(),
            0.8,
        );
    }
    let ring = (ep.task.target_radius() * view.scale).max(4.0);
    for t in ep.task.targets() {
        let (x, y) = view.px(t.position);
        if t.visited {
            c.fill_circle(x, y, ring, DrawRole::Visited.rgb(), 0.9);
        } else {
            c.ring(x, y, ring, 2.0, DrawRole::Inspection.rgb(), 1.0);
        }
    }
    if let Some((source, radius)) = ep.task.goal() {
        let (x, y) = view.px(source);
        let r = (radius * view.scale).max(3.0);
        c.ring(x, y, r, 2.0, DrawRole::LeakSource.rgb(), 1.0);
    }
    polyline(c, view, &ep.trail, DrawRole::Truth.rgb());
    polyline(c, view, &ep.estimate_trail, ESTIMATE.rgb());
    if let Some(scan) = ep.sim.lidar_layout() {
        for (j, r) in ep.lidar.iter().enumerate() {
            if r.is_finite() {
                let a = ep.lidar_pose.theta + scan.angle(j);
                let p = ep.lidar_pose.position() + Point2::new(a.cos(), a.sin()) * *r;
                let (x, y) = view.px(p);
                c.dot(x, y, 2.0, DrawRole::LidarHit.rgb(), 1.0);
            }
        }
    }
    if let Some(est) = &ep.estimator {
        let mut particles = Vec::new();
        est.particles(&mut particles);
        for (p, _) in &particles {
            let (x, y) = view.px(p.position());
            c.dot(x, y, 2.0, ESTIMATE.rgb(), 0.6);
        }
    }
    if let Some(e) = &ep.estimate {
        let cov = [
            [e.cov[(0, 0)], e.cov[(0, 1)]],
            [e.cov[(0, 1)], e.cov[(1, 1)]],
        ];
        if cov.iter().flatten().all(|v| v.is_finite()) && cov[0][0] + cov[1][1] > 0.0 {
            let ellipse = DebugShape::covariance_ellipse(e.pose.position(), cov, 2.0, ESTIMATE);
            paint(c, view, sizes, &ellipse);
        }
        pose_marker(c, view, &e.pose, 4.0, ESTIMATE.rgb());
    }
    let radius = (ep.sim.robot().drive().bounding_radius() * view.scale).max(4.0);
    let truth = ep.sim.truth();
    let (x, y) = view.px(truth.position());
    c.fill_circle(x, y, radius, DrawRole::Robot.rgb(), 1.0);
    let tip = (
        x + radius * 1.6 * truth.theta.cos(),
        y - radius * 1.6 * truth.theta.sin(),
    );
    c.line((x, y), tip, 2.0, DrawRole::Truth.rgb(), 1.0);
}

/// Paints one shape in its role's colour: obstacles filled (segments as lines), other outlines
/// thin, landmarks and inspection points as dots, the leak source as a cross.
fn paint(c: &mut Canvas<'_>, view: &View, sizes: &Sizes, shape: &DebugShape) {
    let role = shape.role();
    let col = role.rgb();
    match shape {
        DebugShape::Line { a, b, .. } => c.line(view.px(*a), view.px(*b), sizes.line, col, 1.0),
        DebugShape::Circle { center, radius, .. } => {
            let (x, y) = view.px(*center);
            let r = radius * view.scale;
            match role {
                DrawRole::Mover => c.fill_circle(x, y, r.max(2.0), col, 1.0),
                _ if role.is_obstacle() => c.fill_circle(x, y, r.max(1.0), col, 1.0),
                _ => c.ring(x, y, r.max(1.0), 1.0, col, 1.0),
            }
        }
        DebugShape::Polygon { points, .. } => {
            let corner = |k: usize| view.px(points[k % points.len()]);
            if role.is_obstacle() {
                // Boxes have four corners: no allocation for them.
                let mut few = [(0.0, 0.0); 8];
                if points.len() <= few.len() {
                    for (k, q) in few.iter_mut().enumerate().take(points.len()) {
                        *q = corner(k);
                    }
                    c.fill_polygon(&few[..points.len()], col, 1.0);
                } else {
                    let px: Vec<(f64, f64)> = (0..points.len()).map(corner).collect();
                    c.fill_polygon(&px, col, 1.0);
                }
            } else {
                for k in 0..points.len() {
                    c.line(corner(k), corner(k + 1), 1.0, col, 1.0);
                }
            }
        }
        DebugShape::Point { p, .. } => {
            let (x, y) = view.px(*p);
            match role {
                DrawRole::LeakSource => {
                    c.line((x - 4.0, y - 4.0), (x + 4.0, y + 4.0), 2.0, col, 1.0);
                    c.line((x - 4.0, y + 4.0), (x + 4.0, y - 4.0), 2.0, col, 1.0);
                }
                DrawRole::KeyLandmark => c.dot(x, y, 1.5 * sizes.dot, col, 1.0),
                _ => c.dot(x, y, sizes.dot, col, 1.0),
            }
        }
        DebugShape::Ellipse {
            center,
            half_axes,
            angle,
            ..
        } => {
            let (s, co) = angle.sin_cos();
            let at = |k: usize| {
                let t = k as f64 * std::f64::consts::TAU / 36.0;
                let (u, v) = (half_axes[0] * t.cos(), half_axes[1] * t.sin());
                view.px(*center + Point2::new(co * u - s * v, s * u + co * v))
            };
            for k in 0..36 {
                c.line(at(k), at(k + 1), 1.5, col, 0.9);
            }
        }
    }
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

/// A filled arrowhead at `pose`, `size` pixels.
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
