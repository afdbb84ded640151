//! The top-down panel: world obstacles and landmarks, the true path and every estimator's path
//! and final map of trial 0 (each estimated landmark a ring in the estimator's colour, joined to
//! the true landmark the metrics paired it with), with a legend.

use super::bounds::Bounds;
use super::decimate::decimate;
use super::palette::{
    LANDMARK_COLOUR, OBSTACLE_EDGE, OBSTACLE_FILL, TRUTH_COLOUR, estimator_colour,
};
use crate::runner::{RunResult, TrialRecord};
use plotters::coord::Shift;
use plotters::prelude::*;
use swarmslam_core::{Point2, Pose2};
use swarmslam_estimators::metrics::association_for;
use swarmslam_sim::Primitive;

/// Most points drawn per path.
const MAX_PATH_POINTS: usize = 4000;
/// Margin around the plot and sizes of the axis-label areas, pixels.
const MARGIN: u32 = 12;
const X_LABELS: u32 = 40;
const Y_LABELS: u32 = 60;

/// Draws the map panel of `result` into `area`.
pub(super) fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    result: &RunResult,
) -> Result<(), String> {
    let title = format!("{}: trial 0, top-down (x east, y north)", result.scenario);
    let area = area.titled(&title, ("sans-serif", 22)).map_err(err)?;
    let trial = result.trials.first();
    let truth: Vec<Pose2> = trial.map(truth_path).unwrap_or_default();
    let world = &result.world;
    let (lo, hi) = world.bounds;
    let world_box = (lo != hi).then_some([lo, hi]);
    let extent = Bounds::enclosing(
        world_box
            .into_iter()
            .flatten()
            .chain(truth.iter().map(Pose2::position))
            .chain(world.landmarks.iter().map(|l| l.position)),
    )
    .unwrap_or(Bounds {
        min: Point2::new(-1.0, -1.0),
        max: Point2::new(1.0, 1.0),
    })
    .padded(0.04, 0.5);
    let (w, h) = area.dim_in_pixel();
    let plot_w = w.saturating_sub(2 * MARGIN + Y_LABELS).max(1);
    let plot_h = h.saturating_sub(2 * MARGIN + X_LABELS).max(1);
    let view = extent.with_aspect(f64::from(plot_w) / f64::from(plot_h));

    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .build_cartesian_2d(view.min.x..view.max.x, view.min.y..view.max.y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()
        .map_err(err)?;

    draw_obstacles(&mut chart, result)?;
    if !world.landmarks.is_empty() {
        let style = LANDMARK_COLOUR.stroke_width(1);
        chart
            .draw_series(
                world
                    .landmarks
                    .iter()
                    .map(|l| Cross::new((l.position.x, l.position.y), 4, style)),
            )
            .map_err(err)?
            .label("landmarks")
            .legend(move |(x, y)| Cross::new((x + 10, y), 4, style));
    }

    // Wider than the estimates, so that an exact estimate drawn on top leaves it visible.
    let truth_style = TRUTH_COLOUR.stroke_width(3);
    draw_path(&mut chart, &truth, &view, truth_style, "truth")?;
    if let Some(start) = truth.first() {
        chart
            .draw_series(std::iter::once(Circle::new(
                (start.x, start.y),
                5,
                TRUTH_COLOUR.filled(),
            )))
            .map_err(err)?;
    }
    if let Some(trial) = trial {
        for (i, id) in result.estimator_ids.iter().enumerate() {
            let path = estimator_path(trial, i);
            let style = estimator_colour(i).stroke_width(2);
            draw_path(&mut chart, &path, &view, style, id)?;
        }
        for i in 0..result.estimator_ids.len() {
            draw_final_map(&mut chart, trial, i, result.d_gate, &view)?;
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(err)?;
    Ok(())
}

type MapChart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The true path: the control track if kept, else the evaluation steps.
fn truth_path(t: &TrialRecord) -> Vec<Pose2> {
    if t.control_truth.is_empty() {
        t.eval_truth.clone()
    } else {
        t.control_truth.clone()
    }
}

/// Estimator `i`'s path: its control track if kept, else its estimates at the evaluation steps.
fn estimator_path(t: &TrialRecord, i: usize) -> Vec<Pose2> {
    let track = &t.estimators[i];
    if track.control.is_empty() {
        track.eval.iter().map(|e| e.pose).collect()
    } else {
        track.control.clone()
    }
}

/// Draws `path` as polylines clipped to `view` (a diverged estimator leaves the map instead of
/// squashing it), with a legend entry even when nothing is inside.
fn draw_path<DB: DrawingBackend>(
    chart: &mut MapChart<'_, DB>,
    path: &[Pose2],
    view: &Bounds,
    style: ShapeStyle,
    label: &str,
) -> Result<(), String> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in decimate(path, MAX_PATH_POINTS) {
        if p.is_finite() && view.contains(&p.position()) {
            if let Some(run) = runs.last_mut() {
                run.push((p.x, p.y));
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() > 1);
    chart
        .draw_series(runs.into_iter().map(|r| PathElement::new(r, style)))
        .map_err(err)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    Ok(())
}

/// Estimator `i`'s final map in `trial`: a ring per estimated landmark inside `view`, and a thin
/// line from it to the true landmark it is paired with (the association of the metrics).
fn draw_final_map<DB: DrawingBackend>(
    chart: &mut MapChart<'_, DB>,
    trial: &TrialRecord,
    i: usize,
    d_gate: f64,
    view: &Bounds,
) -> Result<(), String> {
    let map = &trial.estimators[i].landmarks;
    if map.is_empty() {
        return Ok(());
    }
    let colour = estimator_colour(i);
    let association = association_for(map, d_gate);
    let mut pairs = Vec::new();
    association.associate(&trial.seen_landmarks, map, &mut pairs);
    let inside = |p: &Point2| p.x.is_finite() && p.y.is_finite() && view.contains(p);
    chart
        .draw_series(pairs.iter().filter_map(|&(t, j)| {
            let (a, b) = (map[j].mean, trial.seen_landmarks[t].position);
            (inside(&a) && inside(&b))
                .then(|| PathElement::new(vec![(a.x, a.y), (b.x, b.y)], colour.stroke_width(1)))
        }))
        .map_err(err)?;
    chart
        .draw_series(
            map.iter()
                .filter(|l| inside(&l.mean))
                .map(|l| Circle::new((l.mean.x, l.mean.y), 5, colour.stroke_width(2))),
        )
        .map_err(err)?;
    Ok(())
}

/// Filled polygons for circles and boxes, lines for walls.
fn draw_obstacles<DB: DrawingBackend>(
    chart: &mut MapChart<'_, DB>,
    result: &RunResult,
) -> Result<(), String> {
    let mut filled = Vec::new();
    let mut lines = Vec::new();
    for o in &result.world.obstacles {
        match &o.shape {
            Primitive::Segment { a, b } => lines.push(vec![(a.x, a.y), (b.x, b.y)]),
            Primitive::Circle { center, radius } => {
                let ring: Vec<(f64, f64)> = (0..=36)
                    .map(|k| {
                        let a = f64::from(k) * std::f64::consts::TAU / 36.0;
                        (center.x + radius * a.cos(), center.y + radius * a.sin())
                    })
                    .collect();
                filled.push(ring.clone());
                lines.push(ring);
            }
            shape @ Primitive::Box { .. } => {
                if let Some(c) = shape.box_corners() {
                    let ring: Vec<(f64, f64)> =
                        c.iter().chain(&c[..1]).map(|p| (p.x, p.y)).collect();
                    filled.push(ring.clone());
                    lines.push(ring);
                }
            }
        }
    }
    chart
        .draw_series(
            filled
                .into_iter()
                .map(|r| Polygon::new(r, OBSTACLE_FILL.filled())),
        )
        .map_err(err)?;
    chart
        .draw_series(
            lines
                .into_iter()
                .map(|r| PathElement::new(r, OBSTACLE_EDGE.stroke_width(2))),
        )
        .map_err(err)?;
    Ok(())
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}
