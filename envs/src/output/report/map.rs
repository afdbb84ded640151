//! The top-down panel: the world's static shapes ([`draw_world`]: bounds, obstacles, landmarks,
//! inspection points, leak source), the true path and every estimator's path and final map of
//! trial 0 (each estimated landmark a ring in the estimator's colour, joined to the true landmark
//! the metrics paired it with), with a legend. Colours are the shared [`DrawRole`] table.

use super::bounds::Bounds;
use super::chart_style::{draw_legend, draw_mesh, err};
use super::decimate::decimate;
use super::palette::colour;
use super::render::ReportInputs;
use crate::runner::TrialRecord;
use plotters::coord::Shift;
use plotters::prelude::*;
use swarmslam_core::{Point2, Pose2};
use swarmslam_estimators::metrics::association_for;
use swarmslam_sim::debug_draw::{DebugShape, DrawRole, draw_world};

/// Most points drawn per path.
const MAX_PATH_POINTS: usize = 4000;
/// Margin around the plot and sizes of the axis-label areas, pixels.
const MARGIN: u32 = 12;
const X_LABELS: u32 = 40;
const Y_LABELS: u32 = 60;

/// Draws the map panel of `inputs` into `area`.
pub(super) fn draw_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    inputs: &ReportInputs<'_>,
) -> Result<(), String> {
    let title = format!("{}: trial 0, top-down (x east, y north)", inputs.scenario);
    let area = area.titled(&title, ("sans-serif", 22)).map_err(err)?;
    let trial = inputs.first;
    let truth: Vec<Pose2> = trial.map(truth_path).unwrap_or_default();
    let world = inputs.world;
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
    draw_mesh(&mut chart, "x [m]", "y [m]")?;

    let mut shapes = Vec::new();
    draw_world(world, &mut shapes);
    if world_box.is_none() {
        // A result without a world (synthetic data) has no bounds to outline.
        shapes.retain(|s| s.role() != DrawRole::Bounds);
    }
    draw_outlines(&mut chart, &shapes)?;
    draw_markers(&mut chart, &shapes)?;

    // Wider than the estimates, so that an exact estimate drawn on top leaves it visible.
    let truth_colour = colour(DrawRole::Truth);
    let truth_style = truth_colour.stroke_width(3);
    draw_path(&mut chart, &truth, &view, truth_style, "truth")?;
    if let Some(start) = truth.first() {
        chart
            .draw_series(std::iter::once(Circle::new(
                (start.x, start.y),
                5,
                truth_colour.filled(),
            )))
            .map_err(err)?;
    }
    if let Some(trial) = trial {
        for (i, id) in inputs.estimator_ids.iter().enumerate() {
            let path = estimator_path(trial, i);
            let style = colour(DrawRole::Estimate(i)).stroke_width(2);
            draw_path(&mut chart, &path, &view, style, id)?;
        }
        for i in 0..inputs.estimator_ids.len() {
            draw_final_map(&mut chart, trial, i, inputs.d_gate, &view)?;
        }
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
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
    let colour = colour(DrawRole::Estimate(i));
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

/// Obstacles (closed ones filled with a tint of their colour) and the world's bounds.
fn draw_outlines<DB: DrawingBackend>(
    chart: &mut MapChart<'_, DB>,
    shapes: &[DebugShape],
) -> Result<(), String> {
    let mut filled = Vec::new();
    let mut lines = Vec::new();
    for shape in shapes {
        let role = shape.role();
        let ring: Vec<(f64, f64)> = match shape {
            DebugShape::Line { a, b, .. } => vec![(a.x, a.y), (b.x, b.y)],
            DebugShape::Circle { center, radius, .. } => (0..=36)
                .map(|k| {
                    let a = f64::from(k) * std::f64::consts::TAU / 36.0;
                    (center.x + radius * a.cos(), center.y + radius * a.sin())
                })
                .collect(),
            DebugShape::Polygon { points, .. } => points
                .iter()
                .chain(points.first())
                .map(|p| (p.x, p.y))
                .collect(),
            DebugShape::Ellipse { .. } | DebugShape::Point { .. } => continue,
        };
        let closed = !matches!(shape, DebugShape::Line { .. });
        if closed && role.is_obstacle() {
            filled.push((ring.clone(), role));
        }
        let width = if role.is_obstacle() { 2 } else { 1 };
        lines.push((ring, role, width));
    }
    chart
        .draw_series(
            filled
                .into_iter()
                .map(|(r, role)| Polygon::new(r, colour(role).mix(0.35).filled())),
        )
        .map_err(err)?;
    chart
        .draw_series(
            lines
                .into_iter()
                .map(|(r, role, w)| PathElement::new(r, colour(role).stroke_width(w))),
        )
        .map_err(err)?;
    Ok(())
}

/// The point markers, one legend entry per kind present: landmarks and key landmarks as crosses,
/// inspection points as rings, the leak source as a large cross.
fn draw_markers<DB: DrawingBackend>(
    chart: &mut MapChart<'_, DB>,
    shapes: &[DebugShape],
) -> Result<(), String> {
    let kinds = [
        (DrawRole::Landmark, "landmarks"),
        (DrawRole::KeyLandmark, "key landmarks"),
        (DrawRole::Inspection, "inspection points"),
        (DrawRole::LeakSource, "leak source"),
    ];
    for (role, label) in kinds {
        let points: Vec<(f64, f64)> = shapes
            .iter()
            .filter_map(|s| match s {
                DebugShape::Point { p, role: r } if *r == role => Some((p.x, p.y)),
                _ => None,
            })
            .collect();
        if points.is_empty() {
            continue;
        }
        let style = colour(role).stroke_width(if role == DrawRole::Landmark { 1 } else { 2 });
        let size = match role {
            DrawRole::Landmark => 4,
            DrawRole::LeakSource => 8,
            _ => 6,
        };
        if role == DrawRole::Inspection {
            chart
                .draw_series(points.into_iter().map(|p| Circle::new(p, size, style)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), size, style));
        } else {
            chart
                .draw_series(points.into_iter().map(|p| Cross::new(p, size, style)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| Cross::new((x + 10, y), size, style));
        }
    }
    Ok(())
}
