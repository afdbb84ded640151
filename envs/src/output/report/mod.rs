//! `report.svg`: a top-down map of trial 0, the position error over time and, for estimators that
//! report a covariance, the trial-averaged NEES against its χ² band (plotters, SVG).

mod bounds;
mod chart_style;
mod decimate;
mod error_band;
mod errors_panel;
mod map;
mod nees_panel;
mod palette;
mod render;

pub use error_band::ErrorBand;
pub(crate) use error_band::ErrorBandAccumulator;
pub use palette::{colour, hex};
pub(crate) use render::ReportInputs;
pub use render::{render_nees_figure, render_report};
