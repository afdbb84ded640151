//! The report's colours: [`DrawRole::rgb`], the table shared with the Gym frame and the inspector.

use plotters::style::RGBColor;
use swarmslam_sim::debug_draw::DrawRole;

/// The colour of `role` for plotters.
pub fn colour(role: DrawRole) -> RGBColor {
    let [r, g, b] = role.rgb();
    RGBColor(r, g, b)
}

/// `#RRGGBB` of a colour, as the SVG backend writes it.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}
