//! [`render_report`]: the whole `report.svg`, drawn into memory.

use super::errors_panel::draw_errors;
use super::map::draw_map;
use crate::output::OutputError;
use crate::runner::RunResult;
use plotters::prelude::*;

/// Size of the report, pixels: the map takes the top 1000, the error panel the rest.
const SIZE: (u32, u32) = (1000, 1450);
const MAP_HEIGHT: u32 = 1000;

/// Draws `report.svg` of `result`: top-down map of trial 0 over the position error against time.
///
/// # Errors
/// [`OutputError::Plot`] if plotters reports a drawing error.
pub fn render_report(result: &RunResult) -> Result<String, OutputError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot)?;
        let (top, bottom) = root.split_vertically(MAP_HEIGHT);
        draw_map(&top, result).map_err(OutputError::Plot)?;
        draw_errors(&bottom, result).map_err(OutputError::Plot)?;
        root.present().map_err(plot)?;
    }
    Ok(svg)
}

fn plot(e: impl std::fmt::Display) -> OutputError {
    OutputError::Plot(e.to_string())
}
