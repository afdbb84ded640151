//! [`ViewTransform`]: world metres ↔ screen points, with pan, zoom and fit.

use egui::{Pos2, Rect, Vec2, pos2};
use swarmslam_core::Point2;

/// Smallest and largest zoom, screen points per metre.
const ZOOM_RANGE: (f32, f32) = (0.05, 2000.0);

/// Maps world coordinates (metres, y up) to screen points (y down): `screen = origin + scale ·
/// (x − center.x, −(y − center.y))`, `origin` the canvas centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// World point at the canvas centre, metres.
    pub center: [f64; 2],
    /// Screen points per metre.
    pub scale: f32,
    /// The canvas on screen (set every frame).
    pub rect: Rect,
}

impl Default for ViewTransform {
    fn default() -> Self {
        Self {
            center: [0.0, 0.0],
            scale: 10.0,
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::splat(100.0)),
        }
    }
}

impl ViewTransform {
    /// Screen position of world point `p`.
    pub fn to_screen(&self, p: Point2) -> Pos2 {
        let c = self.rect.center();
        pos2(
            c.x + self.scale * (p.x - self.center[0]) as f32,
            c.y - self.scale * (p.y - self.center[1]) as f32,
        )
    }

    /// World point under screen position `s`.
    pub fn to_world(&self, s: Pos2) -> Point2 {
        let c = self.rect.center();
        Point2::new(
            self.center[0] + f64::from((s.x - c.x) / self.scale),
            self.center[1] - f64::from((s.y - c.y) / self.scale),
        )
    }

    /// A world length in screen points.
    pub fn len(&self, metres: f64) -> f32 {
        self.scale * metres as f32
    }

    /// Moves the view by a screen-space drag `delta`.
    pub fn pan(&mut self, delta: Vec2) {
        self.center[0] -= f64::from(delta.x / self.scale);
        self.center[1] += f64::from(delta.y / self.scale);
    }

    /// Zooms by `factor` keeping the world point under `anchor` fixed on screen.
    pub fn zoom_at(&mut self, anchor: Pos2, factor: f32) {
        let before = self.to_world(anchor);
        self.scale = (self.scale * factor).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
        let after = self.to_world(anchor);
        self.center[0] += before.x - after.x;
        self.center[1] += before.y - after.y;
    }

    /// Fits the world box `(lo, hi)` into the canvas with a 5 % margin.
    pub fn fit(&mut self, lo: Point2, hi: Point2) {
        let w = (hi.x - lo.x).max(1e-3) as f32;
        let h = (hi.y - lo.y).max(1e-3) as f32;
        let s = (self.rect.width() / w).min(self.rect.height() / h) * 0.95;
        self.scale = s.clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
        self.center = [0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_zoom_and_fit() {
        let mut t = ViewTransform {
            rect: Rect::from_min_size(pos2(10.0, 20.0), Vec2::new(400.0, 200.0)),
            ..ViewTransform::default()
        };
        t.fit(Point2::new(0.0, 0.0), Point2::new(40.0, 10.0));
        // 400/40 = 10, 200/10 = 20: the width limits, with the margin.
        assert!((t.scale - 9.5).abs() < 1e-5);
        let p = Point2::new(3.0, 7.0);
        assert!((t.to_world(t.to_screen(p)) - p).norm() < 1e-4);
        // y up in the world is up on the screen.
        assert!(t.to_screen(Point2::new(0.0, 1.0)).y < t.to_screen(Point2::new(0.0, 0.0)).y);
        let anchor = pos2(100.0, 50.0);
        let w = t.to_world(anchor);
        t.zoom_at(anchor, 2.0);
        assert!((t.to_world(anchor) - w).norm() < 1e-4);
        t.pan(Vec2::new(19.0, 0.0));
        assert!((t.to_world(anchor).x - (w.x - 1.0)).abs() < 1e-4);
    }
}
