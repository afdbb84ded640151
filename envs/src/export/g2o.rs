//! [`write_g2o`]: a trial's landmark-SLAM factor graph in g2o's text format (docs/log_format.md#g2o),
//! in known-association mode.
//!
//! - **Poses.** `VERTEX_SE2` 0 is the start pose (fixed, `FIX 0`); then one vertex per step that
//!   carries a landmark observation set, numbered in time order. Their values are dead reckoning:
//!   the noise-free motion model applied to the odometry readings.
//! - **Odometry.** `EDGE_SE2` between consecutive pose vertices: `dead_reckoning` run over the
//!   steps between them from the identity, so the increment and its covariance are in the frame
//!   of the first pose. The covariance is its first-order propagation
//!   `P ← G_x P G_xᵀ + G_u Q(u) G_uᵀ` with the scenario's odometry noise `Q(u) = diag(σ_v², σ_w²)`,
//!   plus a floor of `diag(1e-9 m², 1e-9 m², 1e-12 rad²)`: one control step has only two noise
//!   inputs, so its covariance alone is singular.
//! - **Landmarks.** `VERTEX_XY` `P + id` for landmark `id` (P pose vertices), initialised from its
//!   first observation. `EDGE_SE2_XY` per observation: the landmark in the robot frame, the sensor
//!   mount composed, with covariance `G_z R G_zᵀ`, `R = diag(σ_r², σ_b²)`. Clutter is left out.
//! - **Information.** Every edge carries the upper triangle of its covariance's inverse, row by row,
//!   as g2o expects.

use crate::rounds::Round;
use nalgebra::{Matrix2, Matrix3};
use std::io::{self, Write};
use swarmslam_core::range_bearing::inverse_mounted;
use swarmslam_core::{Pose2, PoseEstimate, RangeBearing, SensorFrame, TrueIds};
use swarmslam_estimators::{DeadReckoning, Estimator};

/// The floor added to an odometry edge's covariance (x, y in m², θ in rad²).
const ODOMETRY_FLOOR: [f64; 3] = [1e-9, 1e-9, 1e-12];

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

/// `(pose vertex, landmark id, observation)` of every observation that is not clutter, in time
/// order; pose vertex `v + 1` stands at `steps[v]`.
fn true_observations<'a>(
    frames: &'a [SensorFrame],
    steps: &'a [usize],
) -> impl Iterator<Item = (usize, usize, &'a RangeBearing)> + 'a {
    steps.iter().enumerate().flat_map(move |(v, &k)| {
        frames[k].landmarks.iter().flat_map(move |obs| {
            obs.z
                .iter()
                .zip(obs.ids.for_known_association())
                .filter(|(_, id)| **id != TrueIds::CLUTTER)
                .map(move |(z, &id)| (v + 1, id as usize, z))
        })
    })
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
    // Each interval is dead reckoning from the identity: its pose is the increment and its
    // covariance is in the frame of the interval's first pose.
    let mut from_identity = ctx.clone();
    from_identity.initial_pose = Pose2::default();
    let frames = round.frames();
    let observation_steps: Vec<usize> = frames
        .iter()
        .enumerate()
        .filter_map(|(i, f)| f.landmarks.as_ref().map(|_| i))
        .collect();
    let poses = observation_steps.len() + 1;

    // Pose vertices by dead reckoning, and the odometry edges between them.
    let mut vertex = vec![ctx.initial_pose];
    let mut edges = Vec::with_capacity(observation_steps.len());
    let mut from = 0;
    for &k in &observation_steps {
        let mut odometry = DeadReckoning::new(&from_identity);
        for f in &frames[from..=k] {
            odometry.step(f);
        }
        let PoseEstimate { pose: rel, mut cov } = odometry.pose();
        for (d, floor) in ODOMETRY_FLOOR.iter().enumerate() {
            cov[(d, d)] += floor;
        }
        let last = *vertex.last().unwrap_or(&ctx.initial_pose);
        vertex.push(last.compose(&rel));
        edges.push((rel, info3(&cov)));
        from = k + 1;
    }

    for (i, p) in vertex.iter().enumerate() {
        writeln!(out, "VERTEX_SE2 {i} {:?} {:?} {:?}", p.x, p.y, p.theta)?;
    }
    // Landmarks, initialised from their first observation.
    let mut first_seen: Vec<Option<(f64, f64)>> = Vec::new();
    for (v, id, z) in true_observations(frames, &observation_steps) {
        if first_seen.len() <= id {
            first_seen.resize(id + 1, None);
        }
        if first_seen[id].is_none() {
            let (m, _) = inverse_mounted(&vertex[v], &ctx.sensor_offset, z);
            first_seen[id] = Some((m.x, m.y));
        }
    }
    for (id, seen) in first_seen.iter().enumerate() {
        if let Some((x, y)) = seen {
            writeln!(out, "VERTEX_XY {} {x:?} {y:?}", poses + id)?;
        }
    }
    writeln!(out, "FIX 0")?;
    for (i, (rel, info)) in edges.iter().enumerate() {
        write!(
            out,
            "EDGE_SE2 {i} {} {:?} {:?} {:?}",
            i + 1,
            rel.x,
            rel.y,
            rel.theta
        )?;
        for x in info {
            write!(out, " {x:?}")?;
        }
        writeln!(out)?;
    }
    for (v, id, z) in true_observations(frames, &observation_steps) {
        let (m, gz) = inverse_mounted(&Pose2::default(), &ctx.sensor_offset, z);
        let info = info2(&(gz * r * gz.transpose()));
        write!(out, "EDGE_SE2_XY {v} {} {:?} {:?}", poses + id, m.x, m.y)?;
        for x in info {
            write!(out, " {x:?}")?;
        }
        writeln!(out)?;
    }
    Ok(())
}
