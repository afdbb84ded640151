//! Accuracy, evaluation counts and determinism of the optimisers (docs/estimators.md#numerics-truth-separation-and-timing unit checks).

use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{
    ALGORITHMS, AnyOptimiser, Benchmark, Bounds, FaConfig, FaEvalPolicy, Iscso, Optimiser,
    OptimiserConfig, PerAgent, Pso, PsoConfig, Start,
};

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

fn build(name: &str, n: usize, bounds: Bounds) -> AnyOptimiser {
    OptimiserConfig::by_name(name)
        .unwrap()
        .build(n, bounds)
        .unwrap()
}

fn p4_box() -> Bounds {
    Bounds::uniform(2, -5.12, 5.12).unwrap()
}

/// docs/estimators.md#numerics-truth-separation-and-timing: on the 2-D sphere with 30 agents and 500 iterations PSO, WOA, SCSO and ISCSO reach
/// f < 1e-6 and FA (non-decaying α) f < 1e-2 — for every one of several seeds.
#[test]
fn every_optimiser_reaches_the_section_4_sphere_thresholds() {
    for name in ALGORITHMS {
        let threshold = if name == "fa" { 1e-2 } else { 1e-6 };
        for seed in 0..4 {
            let mut opt = build(name, 30, p4_box());
            let mut f = sphere;
            let best = opt.run(500, &mut f, &mut stream_rng(seed, name)).unwrap();
            assert!(best < threshold, "{name} seed {seed}: f = {best:e}");
            // The reported best is a real evaluation at the reported position.
            assert_eq!(sphere(opt.population().best_position()), best, "{name}");
        }
    }
}

/// FA stalls (docs/estimators.md#numerics-truth-separation-and-timing: about 1e-5 to 1e-3) while PSO goes far below: P4's asymmetry, without tuning
/// towards any number — only the ordering is asserted.
#[test]
fn pso_beats_fa_on_the_sphere() {
    let mut pso = build("pso", 30, p4_box());
    let mut fa = build("fa", 30, p4_box());
    let mut f = sphere;
    let p = pso.run(500, &mut f, &mut stream_rng(3, "pso")).unwrap();
    let a = fa.run(500, &mut f, &mut stream_rng(3, "fa")).unwrap();
    assert!(p < a, "pso {p:e} vs fa {a:e}");
    assert!(
        a > 1e-12,
        "FA with a non-decaying α should not reach machine precision: {a:e}"
    );
}

/// The origin-biased algorithms still make real progress on a shifted sphere, where their bias
/// does not help (docs/estimators.md#scso): from an average start value of about 17 to below 1e-2.
#[test]
fn optimisers_converge_on_a_shifted_sphere() {
    let shifted = Benchmark::by_name("sphere", 2)
        .unwrap()
        .with_shift(vec![2.5, -1.5])
        .unwrap();
    for name in ALGORITHMS {
        let mut opt = build(name, 30, shifted.bounds().clone());
        let mut f = shifted.clone();
        let best = opt.run(500, &mut f, &mut stream_rng(11, name)).unwrap();
        assert!(best < 1e-2, "{name}: f = {best:e}");
        let x = opt.population().best_position();
        assert!(
            (x[0] - 2.5).abs() < 0.1 && (x[1] + 1.5).abs() < 0.1,
            "{name}: {x:?}"
        );
    }
}

/// Evaluation counts are exact: n (K + 1) for PSO, WOA, SCSO and FA (per generation),
/// n (K + 1) + K for ISCSO on a shared objective, plus Σ S_t with a per-individual objective.
#[test]
fn evaluation_counts_are_exact() {
    let (n, k) = (30usize, 50usize);
    for name in ALGORITHMS {
        let mut calls = 0u64;
        let mut f = |x: &[f64]| {
            calls += 1;
            sphere(x)
        };
        let mut opt = build(name, n, p4_box());
        opt.run(k, &mut f, &mut stream_rng(1, name)).unwrap();
        let expected = (n * (k + 1) + if name == "iscso" { k } else { 0 }) as u64;
        assert_eq!(calls, expected, "{name}");
        assert_eq!(opt.population().evaluations(), expected, "{name}");
        assert_eq!(opt.population().convergence().len(), k + 1, "{name}");
    }
    // ISCSO with a per-individual objective re-evaluates every copied elite.
    let mut calls = 0u64;
    let mut f = PerAgent(|i: usize, x: &[f64]| {
        calls += 1;
        (x[0] - 0.1 * i as f64).powi(2) + x[1] * x[1]
    });
    let mut opt = build("iscso", n, p4_box());
    opt.run(k, &mut f, &mut stream_rng(1, "iscso")).unwrap();
    let elites: usize = (1..=k).map(|t| Iscso::elitism_size(n, t, k)).sum();
    assert_eq!(calls, (n * (k + 1) + k + elites) as u64);
    assert_eq!(opt.population().evaluations(), calls);
}

#[test]
fn elitism_size_follows_p1() {
    // S_t = ceil((N − 1) sin(t π / (2T))): N = 20, T = 10.
    assert_eq!(Iscso::elitism_size(20, 1, 10), 3); // ceil(19 · 0.1564) = ceil(2.97)
    assert_eq!(Iscso::elitism_size(20, 5, 10), 14); // ceil(19 · 0.7071) = ceil(13.43)
    assert_eq!(Iscso::elitism_size(20, 10, 10), 19);
    assert_eq!(Iscso::elitism_size(1, 10, 10), 0);
}

/// FA's per-move policy evaluates after every move: the count matches the objective calls and
/// is above the per-generation count.
#[test]
fn fa_per_move_counts_every_move() {
    let cfg = FaConfig {
        eval_policy: FaEvalPolicy::PerMove,
        ..FaConfig::default()
    };
    let mut calls = 0u64;
    let mut f = |x: &[f64]| {
        calls += 1;
        sphere(x)
    };
    let mut fa = OptimiserConfig::Fa(cfg).build(20, p4_box()).unwrap();
    let best = fa.run(50, &mut f, &mut stream_rng(2, "fa")).unwrap();
    assert_eq!(fa.population().evaluations(), calls);
    assert!(calls > 20 * 51, "{calls}");
    assert!(best < 1.0, "{best}");
}

/// Same seed ⇒ bit-identical populations; a fresh object and a restarted one agree; the
/// step-wise loop equals `run`; a different seed differs.
#[test]
fn same_seed_gives_identical_results() {
    let mut rastrigin = Benchmark::by_name("rastrigin", 2).unwrap();
    for name in ALGORITHMS {
        let mut a = build(name, 25, rastrigin.bounds().clone());
        a.run(60, &mut rastrigin, &mut stream_rng(5, name)).unwrap();
        // Restart the same object (state must be fully reset) and step it by hand.
        let mut b = build(name, 25, rastrigin.bounds().clone());
        b.run(13, &mut rastrigin, &mut stream_rng(99, name))
            .unwrap();
        let mut rng = stream_rng(5, name);
        b.start(Start::Uniform, 60, &mut rastrigin, &mut rng)
            .unwrap();
        while !b.is_finished() {
            b.iterate(&mut rastrigin, &mut rng).unwrap();
        }
        let (pa, pb) = (a.population(), b.population());
        assert_eq!(pa.positions(), pb.positions(), "{name}");
        assert_eq!(pa.personal_bests(), pb.personal_bests(), "{name}");
        assert_eq!(pa.convergence(), pb.convergence(), "{name}");
        assert_eq!(pa.best_cost().to_bits(), pb.best_cost().to_bits(), "{name}");
        let mut c = build(name, 25, rastrigin.bounds().clone());
        c.run(60, &mut rastrigin, &mut stream_rng(6, name)).unwrap();
        assert_ne!(pa.positions(), c.population().positions(), "{name}");
    }
}

/// Invariants after every iteration: costs belong to positions, personal bests never get worse
/// and are never above the current cost, the best is the minimum of the personal bests, and the
/// convergence curve is non-increasing.
#[test]
fn population_invariants_hold_after_every_iteration() {
    let mut ackley = Benchmark::by_name("ackley", 3).unwrap();
    for name in ALGORITHMS {
        let mut opt = build(name, 15, ackley.bounds().clone());
        let mut rng = stream_rng(8, name);
        opt.start(Start::Uniform, 40, &mut ackley, &mut rng)
            .unwrap();
        let mut previous_pbest = opt.population().personal_best_costs().to_vec();
        while !opt.is_finished() {
            opt.iterate(&mut ackley, &mut rng).unwrap();
            let p = opt.population();
            for (i, &before) in previous_pbest.iter().enumerate() {
                assert_eq!(ackley.value(p.position(i)), p.costs()[i], "{name} cost {i}");
                let pb = p.personal_best_costs()[i];
                assert_eq!(ackley.value(p.personal_best(i)), pb, "{name} pbest {i}");
                assert!(pb <= p.costs()[i] && pb <= before, "{name} pbest {i}");
            }
            let min_pbest = p
                .personal_best_costs()
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            assert_eq!(p.best_cost(), min_pbest, "{name}");
            assert_eq!(ackley.value(p.best_position()), p.best_cost(), "{name}");
            previous_pbest.copy_from_slice(p.personal_best_costs());
        }
        let curve = opt.population().convergence();
        assert!(curve.windows(2).all(|w| w[1] <= w[0]), "{name}");
    }
}

/// PSO specifics (D14): zero initial velocity, |v_d| ≤ 0.2 (ub_d − lb_d), and a particle on the
/// boundary has a zero velocity component there (the optimum lies outside the box, so particles
/// pile up on the boundary).
#[test]
fn pso_velocity_clamp_and_boundary_rule() {
    let bounds = Bounds::new(vec![0.0, -1.0], vec![4.0, 1.0]).unwrap();
    let mut pso = Pso::new(PsoConfig::default(), 20, bounds).unwrap();
    let mut f = |x: &[f64]| (x[0] - 6.0).powi(2) + (x[1] + 3.0).powi(2);
    let mut rng = stream_rng(4, "pso");
    pso.start(Start::Uniform, 100, &mut f, &mut rng).unwrap();
    assert!(pso.velocities().iter().all(|&v| v == 0.0));
    let v_max = [0.8, 0.4];
    let mut on_boundary = 0;
    while !pso.is_finished() {
        pso.iterate(&mut f, &mut rng).unwrap();
        let p = pso.population();
        for (k, (&x, &v)) in p.positions().iter().zip(pso.velocities()).enumerate() {
            let d = k % 2;
            assert!(v.abs() <= v_max[d] + 1e-15, "v = {v} in dimension {d}");
            if x == p.bounds().lo()[d] || x == p.bounds().hi()[d] {
                assert_eq!(v, 0.0, "clamped particle keeps velocity");
                on_boundary += 1;
            }
        }
    }
    assert!(on_boundary > 0);
    assert_eq!(pso.population().best_position(), &[4.0, -1.0]);
}

/// PSO's optional `f_target` stops the run early.
#[test]
fn pso_target_stops_early() {
    let cfg = PsoConfig {
        f_target: Some(1e-4),
        ..PsoConfig::default()
    };
    let mut pso = Pso::new(cfg, 30, p4_box()).unwrap();
    let mut f = sphere;
    let best = pso.run(500, &mut f, &mut stream_rng(1, "pso")).unwrap();
    let p = pso.population();
    assert!(best <= 1e-4);
    assert!(p.iteration() < 500, "{}", p.iteration());
    assert_eq!(p.evaluations(), 30 * (p.iteration() as u64 + 1));
    assert!(pso.is_finished());
}

/// Starting from given positions draws no random numbers, clamps into the box, and keeps the
/// start as the personal best unless improved (the docs/estimators.md#swarm-refined-fastslam write-back guarantee).
#[test]
fn start_from_positions_clamps_and_seeds_the_personal_bests() {
    let bounds = Bounds::symmetric(&[1.0, 1.0]).unwrap();
    let start = [0.5, 0.5, 3.0, -3.0, -0.2, 0.1];
    for name in ALGORITHMS {
        let mut opt = build(name, 3, bounds.clone());
        let mut f = sphere;
        let mut rng = stream_rng(1, name);
        opt.start(Start::Positions(&start), 5, &mut f, &mut rng)
            .unwrap();
        let p = opt.population();
        assert_eq!(p.positions(), &[0.5, 0.5, 1.0, -1.0, -0.2, 0.1]);
        assert_eq!(p.personal_bests(), p.positions());
        assert_eq!(p.best_agent(), 2);
        let start_costs = p.costs().to_vec();
        while !opt.is_finished() {
            opt.iterate(&mut f, &mut rng).unwrap();
        }
        let p = opt.population();
        for (i, &c) in start_costs.iter().enumerate() {
            assert!(p.personal_best_costs()[i] <= c, "{name}");
        }
    }
}

/// NaN costs count as +∞: they never become the best.
#[test]
fn nan_costs_never_become_the_best() {
    for name in ALGORITHMS {
        let mut f = |x: &[f64]| if x[0] > 0.0 { f64::NAN } else { sphere(x) };
        let mut opt = build(name, 20, p4_box());
        let best = opt.run(30, &mut f, &mut stream_rng(3, name)).unwrap();
        assert!(best.is_finite(), "{name}");
        assert!(opt.population().best_position()[0] <= 0.0, "{name}");
        assert!(
            opt.population().costs().iter().all(|c| !c.is_nan()),
            "{name}"
        );
    }
}
