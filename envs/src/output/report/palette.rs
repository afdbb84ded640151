//! Colours of the report: black for the truth, the Tableau-10 cycle for the estimators.

use plotters::style::RGBColor;

/// The colour of the true trajectory.
pub const TRUTH_COLOUR: RGBColor = RGBColor(0, 0, 0);

/// Obstacle fill.
pub const OBSTACLE_FILL: RGBColor = RGBColor(200, 200, 200);

/// Obstacle outlines and walls.
pub const OBSTACLE_EDGE: RGBColor = RGBColor(110, 110, 110);

/// Landmark markers.
pub const LANDMARK_COLOUR: RGBColor = RGBColor(140, 86, 75);

/// Tableau 10 (as in matplotlib), without the brown used for landmarks: distinct on screen and in print.
const CYCLE: [RGBColor; 9] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour of estimator `i` (in scenario order); repeats after nine estimators.
pub fn estimator_colour(i: usize) -> RGBColor {
    CYCLE[i % CYCLE.len()]
}

/// `#RRGGBB` of a colour, as the SVG backend writes it.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}
