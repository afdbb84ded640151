//! Speed of the batch-optimal reference (target: Bailey's map with two loops, about 3 500 pose
//! nodes at the observation steps and 35 landmarks, solved in under 1 s).
//!
//! The frames are recorded once from trial 0 of `scenarios/bailey_example.toml` (the simulation
//! is not timed); then:
//! - `smoother/solve/bailey_2_loops`: Levenberg–Marquardt to convergence from dead reckoning;
//! - `smoother/finish/bailey_2_loops`: what a run pays after its last step: the solve plus the
//!   marginal covariance of every pose and landmark (selected inversion).
//!
//! Run: `cargo bench -p swarmslam_envs --bench smoother`.

use criterion::{Criterion, criterion_main};
use std::hint::black_box;
use swarmslam_core::trial_seed;
use swarmslam_envs::rounds::Round;
use swarmslam_envs::scenario::Scenario;
use swarmslam_estimators::Estimator;
use swarmslam_estimators::smoother::{
    GraphBuilder, ObservationModel, Smoother, SmootherConfig, SolveSettings, solve,
};

fn smoother(c: &mut Criterion) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/bailey_example.toml"
    );
    let scenario = Scenario::load(path).expect("the shipped scenario loads");
    let round = Round::record(&scenario.sim_config(), trial_seed(scenario.seed(), 0))
        .expect("the shipped scenario simulates");
    let mut ctx = round.recorded_context().clone();
    ctx.id = "smoother".into();
    let sensor = ctx
        .landmark_sensor
        .expect("bailey_example has a landmark detector");
    let mut builder = GraphBuilder::new(&ctx);
    for f in round.frames() {
        builder.step(f);
    }
    let graph = builder.into_graph();
    let model = ObservationModel {
        sigma_r: sensor.sigma_r,
        sigma_b: sensor.sigma_b,
        mount: ctx.sensor_offset,
    };
    let solution = solve(&graph, &model, &SolveSettings::default()).expect("it solves");
    eprintln!(
        "bailey_example trial 0: {} pose nodes, {} landmarks, {} observations; cost {:.1} → {:.3} in {} iterations",
        graph.poses.len(),
        graph.landmarks.len(),
        graph.observations.len(),
        solution.initial_cost,
        solution.final_cost,
        solution.iterations
    );
    let mut group = c.benchmark_group("smoother");
    group.sample_size(10);
    group.bench_function("solve/bailey_2_loops", |b| {
        b.iter(|| black_box(solve(&graph, &model, &SolveSettings::default())))
    });
    let mut stepped = Smoother::new(&SmootherConfig::default(), &ctx).expect("it builds");
    for f in round.frames() {
        stepped.step(f);
    }
    group.bench_function("finish/bailey_2_loops", |b| {
        b.iter_batched(
            || stepped.clone(),
            |mut s| black_box(s.finish()),
            criterion::BatchSize::LargeInput,
        )
    });
    group.finish();
}

fn benches() {
    let mut c = Criterion::default().configure_from_args();
    smoother(&mut c);
}

criterion_main!(benches);
