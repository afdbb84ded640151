//! [`render_report`]: the whole `report.svg`, drawn into memory.

use super::errors_panel::draw_errors;
use super::map::draw_map;
use super::nees_panel::{MAX_CURVE_POINTS, draw_nees, nees_series};
use crate::output::OutputError;
use crate::runner::RunResult;
use plotters::prelude::*;

/// Width of the report and height of its panels, pixels: the map on top, the error panel below
/// it, and the NEES panel when an estimator reports a covariance.
const WIDTH: u32 = 1000;
const MAP_HEIGHT: u32 = 1000;
const PANEL_HEIGHT: u32 = 450;

/// Draws `report.svg` of `result`: top-down map of trial 0 over the position error against time,
/// and the trial-averaged NEES against its band when some estimator reports a covariance.
///
/// # Errors
/// [`OutputError::Plot`] if plotters reports a drawing error.
pub fn render_report(result: &RunResult) -> Result<String, OutputError> {
    let mut svg = String::new();
    {
        let nees = nees_series(result);
        let panels = if nees.is_empty() { 1 } else { 2 };
        let size = (WIDTH, MAP_HEIGHT + panels * PANEL_HEIGHT);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot)?;
        let (top, rest) = root.split_vertically(MAP_HEIGHT);
        draw_map(&top, result).map_err(OutputError::Plot)?;
        let (errors, consistency) = rest.split_vertically(PANEL_HEIGHT);
        draw_errors(&errors, result).map_err(OutputError::Plot)?;
        draw_nees(&consistency, result, &nees, MAX_CURVE_POINTS).map_err(OutputError::Plot)?;
        root.present().map_err(plot)?;
    }
    Ok(svg)
}

/// The NEES panel of `report.svg` alone (the trial-averaged pose NEES of every estimator with a
/// covariance against the run's χ² band), with at most `max_points` points per curve: a figure
/// small enough to keep beside a report. `None` if no estimator reports a covariance.
///
/// # Errors
/// [`OutputError::Plot`] if plotters reports a drawing error.
pub fn render_nees_figure(
    result: &RunResult,
    max_points: usize,
) -> Result<Option<String>, OutputError> {
    let nees = nees_series(result);
    if nees.is_empty() {
        return Ok(None);
    }
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (WIDTH, PANEL_HEIGHT + 100)).into_drawing_area();
        root.fill(&WHITE).map_err(plot)?;
        draw_nees(&root, result, &nees, max_points.max(2)).map_err(OutputError::Plot)?;
        root.present().map_err(plot)?;
    }
    Ok(Some(svg))
}

fn plot(e: impl std::fmt::Display) -> OutputError {
    OutputError::Plot(e.to_string())
}
