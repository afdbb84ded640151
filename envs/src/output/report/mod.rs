//! `report.svg`: a top-down map of trial 0 and the position error over time (plotters, SVG).

mod bounds;
mod decimate;
mod error_band;
mod errors_panel;
mod map;
mod palette;
mod render;

pub use error_band::ErrorBand;
pub use palette::{colour, hex};
pub use render::render_report;
