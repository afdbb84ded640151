//! Colours: [`DrawRole::rgb`], the table shared with the Gym frame and `report.svg`, as egui
//! colours, and the plume's opacity ramp.

use egui::Color32;
use swarmslam_sim::debug_draw::DrawRole;

/// The colour of `role`.
pub fn color(role: DrawRole) -> Color32 {
    let [r, g, b] = role.rgb();
    Color32::from_rgb(r, g, b)
}

/// Estimator `i`'s colour (scenario order).
pub fn estimator(i: usize) -> Color32 {
    color(DrawRole::Estimate(i))
}

/// The plume's colour at relative concentration `u ∈ [0, 1]`: transparent to mostly opaque.
pub fn plume(u: f32) -> Color32 {
    let [r, g, b] = DrawRole::Plume.rgb();
    let a = 0.8 * u.clamp(0.0, 1.0);
    Color32::from_rgba_unmultiplied(r, g, b, (255.0 * a) as u8)
}
