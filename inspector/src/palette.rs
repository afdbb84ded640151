//! Colours: the world's roles, the truth, and each estimator (the same cycle as `report.svg`).

use egui::Color32;
use swarmslam_envs::output::estimator_colour;
use swarmslam_sim::debug_draw::ColorRole;

/// The true path and robot.
pub const TRUTH: Color32 = Color32::from_rgb(20, 20, 20);
/// Canvas background.
pub const BACKGROUND: Color32 = Color32::from_rgb(250, 250, 246);
/// Lidar rays.
pub const LIDAR_RAY: Color32 = Color32::from_rgba_premultiplied(200, 40, 40, 60);
/// Lidar hits.
pub const LIDAR_HIT: Color32 = Color32::from_rgb(210, 30, 30);
/// The selection highlight.
pub const SELECTION: Color32 = Color32::from_rgb(255, 140, 0);

/// Estimator `i`'s colour (scenario order), as in `report.svg`.
pub fn estimator(i: usize) -> Color32 {
    let c = estimator_colour(i);
    Color32::from_rgb(c.0, c.1, c.2)
}

/// The colour of a world shape.
pub fn role(r: ColorRole) -> Color32 {
    match r {
        ColorRole::Wall => Color32::from_rgb(90, 90, 90),
        ColorRole::Building => Color32::from_rgb(120, 120, 140),
        ColorRole::Fence => Color32::from_rgb(150, 130, 90),
        ColorRole::Winding => Color32::from_rgb(184, 115, 51),
        ColorRole::Equipment => Color32::from_rgb(100, 120, 100),
        ColorRole::Object => Color32::from_rgb(110, 140, 110),
        ColorRole::Landmark => Color32::from_rgb(140, 86, 75),
        ColorRole::KeyLandmark => Color32::from_rgb(200, 30, 120),
        ColorRole::Inspection => Color32::from_rgb(0, 150, 200),
        ColorRole::LeakSource => Color32::from_rgb(230, 120, 0),
        ColorRole::Mover => Color32::from_rgb(60, 60, 200),
        ColorRole::Bounds => Color32::from_rgb(180, 180, 180),
    }
}

/// A heat colour for `u ∈ [0, 1]` (transparent yellow → opaque red), premultiplied.
pub fn heat(u: f32) -> Color32 {
    let u = u.clamp(0.0, 1.0);
    let r = 255.0;
    let g = 220.0 * (1.0 - u);
    let a = 200.0 * u;
    Color32::from_rgba_unmultiplied(r as u8, g as u8, 0, a as u8)
}
