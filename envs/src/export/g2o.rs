//! [`write_g2o`]: a trial's landmark-SLAM factor graph in g2o's text format (docs/log_format.md#g2o),
//! in known-association mode: the graph the `smoother` solves
//! ([`swarmslam_estimators::smoother::GraphBuilder`]), in g2o's vocabulary.
//!
//! - **Poses.** `VERTEX_SE2` 0 is the start pose (fixed, `FIX 0`); then one vertex per step that
//!   carries an observation (the evaluation steps), numbered in time order. Their values are dead
//!   reckoning: the noise-free motion model applied to the odometry readings.
//! - **Odometry.** `EDGE_SE2` between consecutive pose vertices: the increment and covariance of
//!   the graph's odometry factor (dead reckoning from the identity over the steps between them,
//!   with the propagated covariance plus a small floor).
//! - **Landmarks.** `VERTEX_XY` `P + id` for landmark `id` (P pose vertices), initialised from its
//!   first observation. `EDGE_SE2_XY` per observation: the landmark in the robot frame, the sensor
//!   mount composed, with covariance `G_z R G_zᵀ`, `R = diag(σ_r², σ_b²)` (g2o has no range–bearing
//!   edge; the smoother uses the range–bearing form). Clutter is left out.
//! - **Information.** Every edge carries the upper triangle of its covariance's inverse, row by row,
//!   as g2o expects.

use crate::rounds::Round;
use nalgebra::{Matrix2, Matrix3};
use std::io::{self, Write};
use swarmslam_core::Pose2;
use swarmslam_core::range_bearing::inverse_mounted;
use swarmslam_estimators::smoother::GraphBuilder;

fn info3(cov: &Matrix3<f64>) -> [f64; 6] {
    let i = cov
        .try_inverse()
        .unwrap_or_else(|| Matrix3::from_diagonal_element(0.0));
    [
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)],
    ]
}

fn info2(cov: &Matrix2<f64>) -> [f64; 3] {
    let i = cov
        .try_inverse()
        .unwrap_or_else(|| Matrix2::from_diagonal_element(0.0));
    [i[(0, 0)], i[(0, 1)], i[(1, 1)]]
}

/// True if `round` has the landmark detector a graph is made of.
pub(crate) fn has_graph(round: &Round) -> bool {
    round.recorded_context().landmark_sensor.is_some()
}

/// Writes the factor graph of `round` into `out` (nothing if it has no landmark detector, see
/// [`has_graph`]).
///
/// # Errors
/// An I/O error of `out`.
pub(crate) fn write_g2o<W: Write>(out: &mut W, round: &Round) -> io::Result<()> {
    let ctx = round.recorded_context();
    let Some(sensor) = ctx.landmark_sensor else {
        return Ok(());
    };
    let r = Matrix2::new(sensor.sigma_r.powi(2), 0.0, 0.0, sensor.sigma_b.powi(2));
    let mut builder = GraphBuilder::new(ctx);
    for f in round.frames() {
        builder.step(f);
    }
    let graph = builder.into_graph();
    let poses = graph.poses.len();
    for (i, p) in graph.poses.iter().enumerate() {
        writeln!(out, "VERTEX_SE2 {i} {:?} {:?} {:?}", p.x, p.y, p.theta)?;
    }
    // Landmark vertices by id (the graph holds them in order of first sighting).
    let mut by_id: Vec<(u32, usize)> = graph
        .landmark_ids
        .iter()
        .enumerate()
        .map(|(l, &id)| (id, l))
        .collect();
    by_id.sort_unstable();
    for &(id, l) in &by_id {
        let m = graph.landmarks[l];
        writeln!(out, "VERTEX_XY {} {:?} {:?}", poses + id as usize, m.x, m.y)?;
    }
    writeln!(out, "FIX 0")?;
    for f in &graph.odometry {
        let d = f.delta;
        write!(
            out,
            "EDGE_SE2 {} {} {:?} {:?} {:?}",
            f.to - 1,
            f.to,
            d.x,
            d.y,
            d.theta
        )?;
        for x in info3(&f.cov) {
            write!(out, " {x:?}")?;
        }
        writeln!(out)?;
    }
    for f in &graph.observations {
        let (m, gz) = inverse_mounted(&Pose2::default(), &ctx.sensor_offset, &f.z);
        let info = info2(&(gz * r * gz.transpose()));
        let id = graph.landmark_ids[f.landmark] as usize;
        write!(
            out,
            "EDGE_SE2_XY {} {} {:?} {:?}",
            f.pose,
            poses + id,
            m.x,
            m.y
        )?;
        for x in info {
            write!(out, " {x:?}")?;
        }
        writeln!(out)?;
    }
    Ok(())
}
