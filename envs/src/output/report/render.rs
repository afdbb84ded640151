//! [`render_report`]: the whole `report.svg`, drawn into memory.

use super::error_band::ErrorBand;
use super::errors_panel::draw_errors;
use super::map::draw_map;
use super::nees_panel::{MAX_CURVE_POINTS, draw_nees};
use crate::output::OutputError;
use crate::runner::{NeesSeries, RunResult, TrialRecord};
use plotters::prelude::*;
use swarmslam_sim::WorldLayout;

/// Width of the report and height of its panels, pixels: the map on top, the error panel below
/// it, and the NEES panel when an estimator reports a covariance.
const WIDTH: u32 = 1000;
const MAP_HEIGHT: u32 = 1000;
const PANEL_HEIGHT: u32 = 450;

/// What `report.svg` draws: the run's identity and world, trial 0 (the first trial done), the
/// error bands and the NEES series. Built from a run in memory ([`Self::of`]) or, for a streamed
/// run, from its builders.
pub(crate) struct ReportInputs<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Trial 0's world.
    pub world: &'a WorldLayout,
    /// Estimator ids, in scenario order.
    pub estimator_ids: &'a [String],
    /// The run's landmark association gate, metres.
    pub d_gate: f64,
    /// Trials done.
    pub trials: usize,
    /// The first trial done, drawn on the map.
    pub first: Option<&'a TrialRecord>,
    /// Per estimator, its position-error band.
    pub bands: Vec<ErrorBand>,
    /// The NEES series of the estimators that report a covariance, with their indices.
    pub nees: Vec<(usize, NeesSeries)>,
}

impl<'a> ReportInputs<'a> {
    /// The inputs of the report of `result`.
    pub(crate) fn of(result: &'a RunResult) -> Self {
        let n = result.estimator_ids.len();
        Self {
            scenario: &result.scenario,
            world: &result.world,
            estimator_ids: &result.estimator_ids,
            d_gate: result.d_gate,
            trials: result.trials.len(),
            first: result.trials.first(),
            bands: (0..n).map(|i| ErrorBand::of(result, i)).collect(),
            nees: (0..n)
                .filter_map(|i| NeesSeries::of(result, i).map(|s| (i, s)))
                .collect(),
        }
    }

    /// Draws `report.svg`: top-down map of trial 0 over the position error against time, and
    /// the trial-averaged NEES against its band when some estimator reports a covariance.
    pub(crate) fn render(&self) -> Result<String, OutputError> {
        let mut svg = String::new();
        {
            let panels = if self.nees.is_empty() { 1 } else { 2 };
            let size = (WIDTH, MAP_HEIGHT + panels * PANEL_HEIGHT);
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            root.fill(&WHITE).map_err(plot)?;
            let (top, rest) = root.split_vertically(MAP_HEIGHT);
            draw_map(&top, self).map_err(OutputError::Plot)?;
            let (errors, consistency) = rest.split_vertically(PANEL_HEIGHT);
            draw_errors(&errors, self).map_err(OutputError::Plot)?;
            draw_nees(&consistency, self, MAX_CURVE_POINTS).map_err(OutputError::Plot)?;
            root.present().map_err(plot)?;
        }
        Ok(svg)
    }
}

/// Draws `report.svg` of `result`: top-down map of trial 0 over the position error against time,
/// and the trial-averaged NEES against its band when some estimator reports a covariance.
///
/// # Errors
/// [`OutputError::Plot`] if plotters reports a drawing error.
pub fn render_report(result: &RunResult) -> Result<String, OutputError> {
    ReportInputs::of(result).render()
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
    let inputs = ReportInputs::of(result);
    if inputs.nees.is_empty() {
        return Ok(None);
    }
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (WIDTH, PANEL_HEIGHT + 100)).into_drawing_area();
        root.fill(&WHITE).map_err(plot)?;
        draw_nees(&root, &inputs, max_points.max(2)).map_err(OutputError::Plot)?;
        root.present().map_err(plot)?;
    }
    Ok(Some(svg))
}

fn plot(e: impl std::fmt::Display) -> OutputError {
    OutputError::Plot(e.to_string())
}
