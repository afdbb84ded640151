//! The consistency panel: the trial-averaged pose NEES (ANEES) against time for every estimator
//! that reports a covariance, on a log scale, with the run's 95 % χ² band.

use super::chart_style::{draw_legend, draw_mesh, err};
use super::decimate::decimate;
use super::palette::colour;
use super::render::ReportInputs;
use plotters::coord::Shift;
use plotters::prelude::*;
use swarmslam_sim::debug_draw::DrawRole;

/// Most points drawn per curve in `report.svg`.
pub(super) const MAX_CURVE_POINTS: usize = 4000;
/// The y range of the log axis; values beyond it are drawn at its edge (collapsed filters reach
/// 10²⁸, which would squeeze the band into a line).
const Y_RANGE: (f64, f64) = (1e-2, 1e8);

/// Draws the panel into `area` (nothing to draw without `series`).
pub(super) fn draw_nees<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    inputs: &ReportInputs<'_>,
    max_points: usize,
) -> Result<(), String> {
    let series = &inputs.nees;
    let Some((_, first)) = series.first() else {
        return Ok(());
    };
    let band = first.band;
    let m = inputs.trials;
    let title = format!(
        "pose NEES averaged over {m} trial{} (log scale); grey = 95 % band [{:.2}, {:.2}]",
        if m == 1 { "" } else { "s" },
        band.lower,
        band.upper
    );
    let area = area.titled(&title, ("sans-serif", 20)).map_err(err)?;
    let t_max = series
        .iter()
        .flat_map(|(_, s)| s.t.iter().copied())
        .filter(|t| t.is_finite())
        .fold(0.0, f64::max);
    let t_max = if t_max > 0.0 { t_max } else { 1.0 };
    let mut chart = ChartBuilder::on(&area)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_max, (Y_RANGE.0..Y_RANGE.1).log_scale())
        .map_err(err)?;
    draw_mesh(&mut chart, "t [s]", "ANEES")?;
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(0.0, band.lower), (t_max, band.upper)],
            BLACK.mix(0.12).filled(),
        )))
        .map_err(err)?;
    for (i, s) in series {
        let colour = colour(DrawRole::Estimate(*i));
        let idx: Vec<usize> = (0..s.average.len().min(s.t.len())).collect();
        let curve: Vec<(f64, f64)> = decimate(&idx, max_points)
            .into_iter()
            .map(|k| (s.t[k], s.average[k]))
            .filter(|p| p.1.is_finite())
            .map(|(t, v)| (t, v.clamp(Y_RANGE.0, Y_RANGE.1)))
            .collect();
        let style = colour.stroke_width(2);
        let label = format!(
            "{}{}",
            inputs.estimator_ids[*i],
            if s.regularised > 0 {
                format!(" ({} covariances regularised)", s.regularised)
            } else {
                String::new()
            }
        );
        chart
            .draw_series(LineSeries::new(curve, style))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}
