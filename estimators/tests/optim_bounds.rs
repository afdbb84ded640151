//! Property test: every individual (and every personal best and the best) is inside the box
//! after the start and after every iteration, for random boxes, seeds, objectives and
//! algorithms — including objectives whose optimum lies outside the box.

mod proptest_seed;

use proptest::prelude::*;
use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{
    ALGORITHMS, AgentFitness, Bounds, Optimiser, OptimiserConfig, PerAgent, Population, Start,
};

fn assert_inside(p: &Population, when: &str) -> Result<(), TestCaseError> {
    let b = p.bounds();
    for i in 0..p.len() {
        prop_assert!(
            b.contains(p.position(i)),
            "{when}: agent {i} at {:?}",
            p.position(i)
        );
        prop_assert!(b.contains(p.personal_best(i)), "{when}: pbest {i}");
    }
    prop_assert!(b.contains(p.best_position()), "{when}: best");
    Ok(())
}

fn check<F: AgentFitness>(
    algorithm: usize,
    bounds: Bounds,
    n: usize,
    iterations: usize,
    seed: u64,
    fitness: &mut F,
) -> Result<(), TestCaseError> {
    let name = ALGORITHMS[algorithm];
    let mut opt = OptimiserConfig::by_name(name)
        .unwrap()
        .build(n, bounds)
        .unwrap();
    let mut rng = stream_rng(seed, name);
    opt.start(Start::Uniform, iterations, fitness, &mut rng)
        .unwrap();
    assert_inside(opt.population(), "start")?;
    while !opt.is_finished() {
        opt.iterate(fitness, &mut rng).unwrap();
        let when = format!("{name} iteration {}", opt.population().iteration());
        assert_inside(opt.population(), &when)?;
    }
    Ok(())
}

fn boxes() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    prop::collection::vec((-1e3f64..1e3, 1e-3f64..1e3), 1..4)
        .prop_map(|v| v.into_iter().map(|(lo, w)| (lo, lo + w)).unzip())
}

proptest! {
    #![proptest_config(proptest_seed::config(96))]

    #[test]
    fn every_agent_stays_in_the_box(
        algorithm in 0..ALGORITHMS.len(),
        (lo, hi) in boxes(),
        n in 1usize..12,
        iterations in 0usize..25,
        seed in any::<u64>(),
        centre_scale in -3.0f64..3.0,
    ) {
        // A shifted sphere centred up to 3 box-widths away from the box: often outside it.
        let centre: Vec<f64> = lo.iter().zip(&hi).map(|(l, h)| l + centre_scale * (h - l)).collect();
        let mut f = |x: &[f64]| x.iter().zip(&centre).map(|(a, c)| (a - c) * (a - c)).sum::<f64>();
        check(algorithm, Bounds::new(lo, hi).unwrap(), n, iterations, seed, &mut f)?;
    }

    #[test]
    fn every_agent_stays_in_the_box_with_per_agent_costs(
        algorithm in 0..ALGORITHMS.len(),
        (lo, hi) in boxes(),
        n in 1usize..12,
        seed in any::<u64>(),
    ) {
        // Each individual chases its own target, some outside the box.
        let width: Vec<f64> = lo.iter().zip(&hi).map(|(l, h)| h - l).collect();
        let lo2 = lo.clone();
        let mut f = PerAgent(move |i: usize, x: &[f64]| {
            x.iter().enumerate()
                .map(|(d, v)| (v - lo2[d] - (i as f64 - 2.0) * width[d]).powi(2))
                .sum::<f64>()
        });
        check(algorithm, Bounds::new(lo, hi).unwrap(), n, 20, seed, &mut f)?;
    }
}

/// Huge boxes make the moves overflow to ±∞ or NaN; the clamp must still keep everyone inside.
#[test]
fn enormous_boxes_stay_inside() {
    let bounds = Bounds::uniform(2, -1e307, 1e307).unwrap();
    for name in ALGORITHMS {
        let mut f = |x: &[f64]| x.iter().map(|v| (v / 1e300).powi(2)).sum::<f64>();
        let mut opt = OptimiserConfig::by_name(name)
            .unwrap()
            .build(10, bounds.clone())
            .unwrap();
        let mut rng = stream_rng(1, name);
        opt.start(Start::Uniform, 30, &mut f, &mut rng).unwrap();
        while !opt.is_finished() {
            opt.iterate(&mut f, &mut rng).unwrap();
            assert_inside(opt.population(), name).unwrap();
        }
    }
}
