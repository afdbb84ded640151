//! The trotting quadruped's test drive: a scripted run in an empty landmark field, traced at every
//! control step, and the figures the docs/models.md#quadruped bands are stated in.

#![allow(dead_code)]

use swarmslam_core::{MotionModel, Pose2, wrap_angle};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::robot::Quadruped;
use swarmslam_sim::{Drive, Simulation};

/// A run of `duration` s under constant `(v, w)` from the origin (heading 0) in an empty landmark
/// field, with control step `dt` (0.01 s: one physics step per control step), noiseless odometry
/// unless `extra` sets it, and `extra` TOML appended to `[robot]` (it may open later tables).
pub fn drive(
    truth: &str,
    seed: u64,
    (v, w): (f64, f64),
    duration: f64,
    dt: f64,
    extra: &str,
) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        max_time = {duration}
        dt_controls = {dt}
        [sensors.odometry]
        sigma_v = 0.0
        sigma_w = 0.0
        [world]
        kind = "landmark_field"
        [route]
        kind = "script"
        segments = [{{ duration = {duration}, v = {v}, w = {w} }}]
        [robot]
        kind = "quadruped"
        {extra}
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, seed).unwrap()
}

/// The poses of a run at every control step from the start: the truth, and the odometry integrated
/// with the midpoint unicycle from the initial pose.
pub struct Trace {
    /// True (sensor) pose after each step, the initial pose first.
    pub truth: Vec<Pose2>,
    /// Odometry dead reckoning after each step, the initial pose first.
    pub odometry: Vec<Pose2>,
    /// Control step, seconds.
    pub dt: f64,
}

/// Runs `s` to its end.
pub fn trace(s: &mut Simulation) -> Trace {
    let mut dr = s.initial_pose();
    let (mut truth, mut odometry) = (vec![s.truth()], vec![dr]);
    loop {
        let done = s.step(None).is_terminal();
        let f = s.frame();
        dr = MotionModel::Unicycle.predict(&dr, &f.control, f.dt);
        truth.push(s.truth());
        odometry.push(dr);
        if done {
            break;
        }
    }
    Trace {
        truth,
        odometry,
        dt: s.dt(),
    }
}

/// The quadruped of a simulation.
pub fn quadruped(s: &Simulation) -> &Quadruped {
    match s.robot().drive() {
        Drive::Quadruped(q) => q,
        _ => panic!("not a quadruped"),
    }
}

/// Mean and standard deviation.
pub fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    (
        m,
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n).sqrt(),
    )
}

/// The slip model's per-step figures of a run commanded `(v, w)`, over the windows of `window`
/// samples starting at sample `from`: the forward slip factor `s` (travel along the window's
/// starting heading over the commanded travel), the lateral velocity and the yaw-rate error,
/// one value per window.
pub fn step_figures(t: &Trace, (v, w): (f64, f64), from: usize, window: usize) -> Vec<[f64; 3]> {
    let span = t.dt * window as f64;
    (from..t.truth.len() - window)
        .step_by(window)
        .map(|k| {
            let (a, b) = (t.truth[k], t.truth[k + window]);
            let d = b.position() - a.position();
            let (s, c) = a.theta.sin_cos();
            [
                (c * d.x + s * d.y) / (v * span),
                (-s * d.x + c * d.y) / span,
                wrap_angle(b.theta - a.theta) / span - w,
            ]
        })
        .collect()
}

/// Gait-oscillation amplitudes of a straight run sampled every `dt`: the lateral offset and the
/// heading of each pose from their centred moving average over one gait period `period`
/// (seconds), as `√2 ×` RMS (the amplitude of a sinusoid), over samples `from..`.
pub fn oscillation(t: &Trace, period: f64, from: usize) -> (f64, f64) {
    let half = (0.5 * period / t.dt).round() as usize;
    let n = 2 * half;
    let (mut lat, mut yaw) = (Vec::new(), Vec::new());
    for k in from.max(half)..t.truth.len() - half {
        let win = &t.truth[k - half..k + half];
        let (x, y, th) = win.iter().fold((0.0, 0.0, 0.0), |(x, y, th), p| {
            (
                x + p.x / n as f64,
                y + p.y / n as f64,
                th + p.theta / n as f64,
            )
        });
        let (s, c) = th.sin_cos();
        let p = t.truth[k];
        lat.push(-s * (p.x - x) + c * (p.y - y));
        yaw.push(p.theta - th);
    }
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    (2f64.sqrt() * rms(&lat), 2f64.sqrt() * rms(&yaw))
}

/// Final distance between the odometry dead reckoning and the truth.
pub fn final_drift(t: &Trace) -> f64 {
    (t.odometry.last().unwrap().position() - t.truth.last().unwrap().position()).norm()
}
