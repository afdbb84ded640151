//! The lower panel: position error against time per estimator, with the Monte Carlo band.

use super::chart_style::{draw_legend, draw_mesh, err};
use super::decimate::decimate;
use super::palette::colour;
use super::render::ReportInputs;
use plotters::coord::Shift;
use plotters::prelude::*;
use swarmslam_sim::debug_draw::DrawRole;

/// Most points drawn per curve.
const MAX_CURVE_POINTS: usize = 4000;

/// Draws the error panel of `inputs` into `area`.
pub(super) fn draw_errors<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    inputs: &ReportInputs<'_>,
) -> Result<(), String> {
    let m = inputs.trials;
    let title = if m > 1 {
        format!("position error: RMSE over {m} trials at each evaluation step, band = min–max")
    } else {
        "position error at each evaluation step (trial 0)".to_owned()
    };
    let area = area.titled(&title, ("sans-serif", 20)).map_err(err)?;
    let bands = &inputs.bands;
    let finite = |v: &f64| v.is_finite();
    let t_max = bands
        .iter()
        .flat_map(|b| b.t.iter().copied())
        .filter(finite)
        .fold(0.0, f64::max);
    let e_max = bands
        .iter()
        .flat_map(|b| b.max.iter().chain(&b.centre).copied())
        .filter(finite)
        .fold(0.0, f64::max);
    let t_max = if t_max > 0.0 { t_max } else { 1.0 };
    let e_max = if e_max > 0.0 { e_max * 1.05 } else { 1.0 };

    let mut chart = ChartBuilder::on(&area)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_max, 0.0..e_max)
        .map_err(err)?;
    draw_mesh(&mut chart, "t [s]", "position error [m]")?;

    for (i, (band, id)) in bands.iter().zip(inputs.estimator_ids).enumerate() {
        let colour = colour(DrawRole::Estimate(i));
        let samples: Vec<usize> =
            decimate(&(0..band.t.len()).collect::<Vec<_>>(), MAX_CURVE_POINTS);
        if m > 1 {
            let upper = samples.iter().map(|&k| (band.t[k], band.max[k]));
            let lower = samples.iter().rev().map(|&k| (band.t[k], band.min[k]));
            let ring: Vec<(f64, f64)> = upper.chain(lower).filter(|p| p.1.is_finite()).collect();
            if ring.len() > 2 {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        ring,
                        colour.mix(0.18).filled(),
                    )))
                    .map_err(err)?;
            }
        }
        let curve: Vec<(f64, f64)> = samples
            .iter()
            .map(|&k| (band.t[k], band.centre[k]))
            .filter(|p| p.1.is_finite())
            .collect();
        let style = colour.stroke_width(2);
        chart
            .draw_series(LineSeries::new(curve, style))
            .map_err(err)?
            .label(id.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}
