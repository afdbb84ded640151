//! Rewards and termination: driving at the leak reports it; visiting every inspection point or
//! waypoint ends the episode with success; touching a wall costs the collision penalty; route
//! progress sums to about the route's length.

use swarmslam_core::{Point2, Pose2, wrap_angle};
use swarmslam_envs::gym::{Env, EnvOptions, Info, StepOutcome, TaskKind};

/// Steers a unicycle-type robot at `goal` from its true pose: full speed when facing it.
fn pursue(pose: &Pose2, goal: Point2) -> [f64; 2] {
    let e = wrap_angle((goal.y - pose.y).atan2(goal.x - pose.x) - pose.theta);
    [e.cos().max(0.0), (2.0 * e).clamp(-1.0, 1.0)]
}

/// Drives through `goals` (each dropped once within `switch` m) until the episode ends.
fn drive_through(
    env: &mut Env,
    goals: &[Point2],
    switch: f64,
    steer: fn(&Pose2, Point2) -> [f64; 2],
) -> (Vec<StepOutcome>, Info) {
    let mut outs = Vec::new();
    let mut k = 0;
    loop {
        let pose = env.info().true_pose;
        while k + 1 < goals.len() && (goals[k] - pose.position()).norm() < switch {
            k += 1;
        }
        let out = env.step(steer(&pose, goals[k])).unwrap();
        outs.push(out);
        if out.terminated || out.truncated {
            return (outs, env.info());
        }
    }
}

#[test]
fn driving_straight_at_the_leak_reports_it() {
    // Start 3.25 m downwind of the leak at regulator box #2 (6.25, 8.0), on the plume's centre
    // line, facing it; drive straight until 0.85 m from the source, then wait there.
    let leak = Point2::new(6.25, 8.0);
    let opts = EnvOptions::default()
        .with_override("start.position", toml_edit::Value::from_iter([9.5, 8.0]))
        .with_override("start.heading_deg", 180.0);
    let mut env = Env::new(TaskKind::PipelineDistrict, opts).unwrap();
    env.reset(Some(0)).unwrap();
    let mut approach = 0.0;
    for k in 0..200 {
        let near = (env.info().true_pose.position() - leak).norm() < 0.85;
        let out = env
            .step(if near { [0.0, 0.0] } else { [1.0, 0.0] })
            .unwrap();
        if !near {
            // Walking up the plume towards the source pays.
            approach += out.reward;
        }
        if out.terminated {
            let info = env.info();
            assert!(info.success && !out.truncated);
            assert!(out.reward > 9.0, "success bonus: {}", out.reward);
            assert!(k < 100, "took {k} steps");
            assert!((info.true_pose.position() - leak).norm() <= 1.0);
            assert_eq!(info.collisions, 0);
            assert!(approach > 1.5, "shaping while approaching: {approach}");
            return;
        }
    }
    panic!("never reported the leak: {:?}", env.info());
}

#[test]
fn standing_still_far_from_the_leak_never_succeeds() {
    let mut env = Env::new(
        TaskKind::PipelineDistrict,
        EnvOptions {
            max_episode_steps: Some(50),
            ..EnvOptions::default()
        },
    )
    .unwrap();
    env.reset(Some(0)).unwrap();
    let methane = env.obs_spec().range("methane").unwrap();
    let mut obs = vec![0.0f32; env.obs_spec().flat_len()];
    let reading = |env: &Env, obs: &mut Vec<f32>| {
        env.write_obs(obs);
        f64::from(obs[methane.start])
    };
    let first = reading(&env, &mut obs);
    for k in 0..50 {
        let out = env.step([0.0, 0.0]).unwrap();
        assert!(!out.terminated);
        assert_eq!(out.truncated, k == 49);
    }
    // Standing still earns only the telescoped change of the (noisy) sensed reading, minus the
    // step costs: nothing for being near the leak, nothing for the true distance.
    let shaping = reading(&env, &mut obs).ln_1p() - first.ln_1p();
    let want = shaping - 50.0 * 0.005;
    let got = env.info().episode_return;
    assert!((got - want).abs() < 1e-4, "return {got}, want {want}");
}

/// Drives the robot into a wall with every reward term but the collision penalty switched off.
fn wall_run(task: TaskKind, start: [f64; 2], heading_deg: f64, zero: &[&str]) {
    let mut opts = EnvOptions::default()
        .with_override("start.position", toml_edit::Value::from_iter(start))
        .with_override("start.heading_deg", heading_deg)
        .with_param("collision_penalty", 2.5);
    for p in zero {
        opts = opts.with_param(p, 0.0);
    }
    opts.max_episode_steps = Some(150);
    let mut env = Env::new(task, opts).unwrap();
    env.reset(Some(0)).unwrap();
    let mut hits = 0;
    for _ in 0..150 {
        let out = env.step([1.0, 0.0]).unwrap();
        let info = env.info();
        if info.collisions_step > 0 {
            hits += 1;
            assert_eq!(out.reward, -2.5, "{task:?}");
        } else {
            assert_eq!(out.reward, 0.0, "{task:?}");
        }
        if out.terminated || out.truncated {
            break;
        }
    }
    assert!(
        hits > 5,
        "{task:?}: the robot should be pushing against the wall, {hits} hits"
    );
    assert!(env.info().collisions >= hits);
}

#[test]
fn touching_a_wall_costs_the_collision_penalty() {
    wall_run(
        TaskKind::PipelineDistrict,
        [18.5, 10.0],
        0.0,
        &["step_cost", "distance_weight", "concentration_weight"],
    );
    wall_run(
        TaskKind::TransformerTank,
        [0.5, 0.5],
        180.0,
        &["step_cost", "distance_weight", "visit_bonus"],
    );
}

#[test]
fn visiting_every_inspection_point_ends_the_tank_episode() {
    let mut env = Env::new(TaskKind::TransformerTank, EnvOptions::default()).unwrap();
    env.reset(Some(2)).unwrap();
    let p = |x, y| Point2::new(x, y);
    // In front of the three windings, then round the last clamp to the tap-changer.
    let goals = [
        p(1.2, 0.75),
        p(2.0, 0.75),
        p(2.8, 0.75),
        p(3.5, 0.7),
        p(3.6, 1.25),
    ];
    let (outs, info) = drive_through(&mut env, &goals, 0.08, pursue);
    let last = outs.last().unwrap();
    assert!(last.terminated && info.success, "{info:?}");
    let total: f64 = outs.iter().map(|o| o.reward).sum();
    // 4 visits + completion bonus + shaping − step costs. Each leg's shaping is 0.5/m times the
    // distance from where the previous point was visited (within 0.15 m of it) to the next
    // nearest point, less at most 0.5 · 0.15 at the end: the legs measure 0.74, 0.8, 0.8 and
    // 0.94 m between the points.
    let legs = 0.74 + 0.8 + 0.8 + 0.943;
    let shaping = total - 9.0 + 0.001 * outs.len() as f64;
    assert!(
        (0.5 * (legs - 0.6) - 0.3..=0.5 * (legs + 0.6)).contains(&shaping),
        "{total}: shaping {shaping}"
    );
    assert_eq!(info.collisions, 0);
}

/// Steers Bailey's car at `goal`: steering angle proportional to the bearing, full speed.
fn steer_car(pose: &Pose2, goal: Point2) -> [f64; 2] {
    let e = wrap_angle((goal.y - pose.y).atan2(goal.x - pose.x) - pose.theta);
    [1.0, (e / 30f64.to_radians()).clamp(-1.0, 1.0)]
}

#[test]
fn reaching_every_waypoint_ends_the_field_episode() {
    let mut env = Env::new(TaskKind::LandmarkField, EnvOptions::default()).unwrap();
    env.reset(Some(4)).unwrap();
    let goals =
        [[20.0, 10.0], [45.0, -12.0], [70.0, 8.0], [85.0, -10.0]].map(|[x, y]| Point2::new(x, y));
    let (outs, info) = drive_through(&mut env, &goals, 1.5, steer_car);
    assert!(outs.last().unwrap().terminated && info.success, "{info:?}");
    let bonuses = outs.iter().filter(|o| o.reward > 0.5).count();
    assert_eq!(bonuses, 4, "one bonus step per waypoint");
}

#[test]
fn route_progress_sums_to_the_route_length() {
    let mut env = Env::new(TaskKind::Scenario, EnvOptions::default()).unwrap();
    env.reset(Some(4)).unwrap();
    let pts = [
        [0.0, 0.0],
        [20.0, 10.0],
        [45.0, -12.0],
        [70.0, 8.0],
        [85.0, -10.0],
    ]
    .map(|[x, y]| Point2::new(x, y));
    let length: f64 = pts.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    let (outs, info) = drive_through(&mut env, &pts[1..], 1.5, steer_car);
    assert!(outs.last().unwrap().terminated && info.success, "{info:?}");
    let total: f64 = outs.iter().map(|o| o.reward).sum();
    assert!(
        total <= length && total > 0.9 * (length - 1.0),
        "{total} vs {length}"
    );
    assert!(outs.iter().all(|o| o.reward >= 0.0));
}
