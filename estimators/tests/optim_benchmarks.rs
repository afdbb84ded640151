//! The benchmark functions: documented minima evaluate to their documented values, minimisers
//! lie in the domains and are (numerically) global minima, and lookups fail cleanly.

use swarmslam_estimators::optim::{BENCHMARKS, Benchmark, BenchmarkFunction, Bounds, OptimError};

/// The lowest value on a regular `k × k` grid over a 2-D domain.
fn grid_min(b: &mut Benchmark, k: usize) -> f64 {
    let (lo, hi) = (b.bounds().lo().to_vec(), b.bounds().hi().to_vec());
    let mut best = f64::INFINITY;
    for i in 0..=k {
        for j in 0..=k {
            let x = [
                lo[0] + (hi[0] - lo[0]) * i as f64 / k as f64,
                lo[1] + (hi[1] - lo[1]) * j as f64 / k as f64,
            ];
            best = best.min(b.value(&x));
        }
    }
    best
}

#[test]
fn documented_minima_evaluate_to_their_values_inside_the_domain() {
    for name in BENCHMARKS {
        let mut b = Benchmark::by_name(name, 2).unwrap();
        assert_eq!(b.name(), name);
        let opt = b
            .optimum()
            .unwrap_or_else(|| panic!("{name}: no optimum in 2-D"))
            .clone();
        assert!(b.bounds().contains(&opt.minimiser), "{name}");
        let v = b.value(&opt.minimiser);
        assert!(
            (v - opt.value).abs() <= 1e-12,
            "{name}: f(x*) = {v}, documented {}",
            opt.value
        );
        // No grid point is lower (global), and small steps go up (local minimum).
        let g = grid_min(&mut b, 400);
        assert!(
            g >= opt.value - 1e-12,
            "{name}: grid value {g} below documented {}",
            opt.value
        );
        for (dx, dy) in [(1e-4, 0.0), (-1e-4, 0.0), (0.0, 1e-4), (0.0, -1e-4)] {
            let mut x = opt.minimiser.clone();
            x[0] += dx;
            x[1] += dy;
            if b.bounds().contains(&x) {
                assert!(b.value(&x) >= opt.value, "{name}: lower value next to x*");
            }
        }
    }
}

#[test]
fn published_values_are_reproduced() {
    // docs/estimators.md#benchmark-functions: Michalewicz ≈ −1.9880 at (8.009, 1.571) on [0, 10]² and ≈ −1.8013 at
    // (2.203, 1.571) on [0, π]²; Matyas with 0.26 at (1, 1) is 0.04; Schaffer N.2 at (0, 1).
    let mut m = Benchmark::by_name("michalewicz", 2).unwrap();
    assert!((m.value(&[8.009, 1.571]) + 1.9880).abs() < 1e-4);
    let mut ms = Benchmark::by_name("michalewicz_standard", 2).unwrap();
    assert!((ms.value(&[2.203, 1.571]) + 1.8013).abs() < 1e-4);
    assert_eq!(ms.bounds().hi(), &[std::f64::consts::PI; 2]);
    let mut ma = Benchmark::by_name("matyas", 2).unwrap();
    assert!((ma.value(&[1.0, 1.0]) - 0.04).abs() < 1e-15);
    let mut ma6 = Benchmark::by_name("matyas_p4", 2).unwrap();
    assert!((ma6.value(&[1.0, 1.0]) - 0.72).abs() < 1e-15);
    let mut s = Benchmark::by_name("schaffer_n2", 2).unwrap();
    let expected = 0.5 + (1f64.sin().powi(2) - 0.5) / 1.001f64.powi(2);
    assert!((s.value(&[0.0, 1.0]) - expected).abs() < 1e-15);
    let mut r = Benchmark::by_name("rastrigin", 2).unwrap();
    assert!((r.value(&[1.0, 1.0]) - 2.0).abs() < 1e-12);
    let mut rb = Benchmark::by_name("rosenbrock", 3).unwrap();
    assert_eq!(rb.value(&[0.0, 0.0, 0.0]), 2.0);
}

#[test]
fn higher_dimensions_and_domains() {
    for (name, lo, hi) in [
        ("sphere", -5.12, 5.12),
        ("rastrigin", -5.12, 5.12),
        ("ackley", -32.768, 32.768),
        ("rosenbrock", -5.0, 10.0),
    ] {
        let mut b = Benchmark::by_name(name, 5).unwrap();
        assert_eq!(b.bounds(), &Bounds::uniform(5, lo, hi).unwrap());
        let opt = b.optimum().unwrap().clone();
        assert!(b.value(&opt.minimiser).abs() < 1e-12, "{name}");
    }
    assert!(
        Benchmark::by_name("michalewicz", 3)
            .unwrap()
            .optimum()
            .is_none()
    );
}

#[test]
fn shifted_benchmarks_move_the_minimiser() {
    let mut b = Benchmark::by_name("rastrigin", 2)
        .unwrap()
        .with_shift(vec![1.0, -2.0])
        .unwrap();
    let opt = b.optimum().unwrap().clone();
    assert_eq!(opt.minimiser, vec![1.0, -2.0]);
    assert!(b.value(&opt.minimiser).abs() < 1e-12);
    assert!(b.value(&[0.0, 0.0]) > 1.0);
    let e = Benchmark::by_name("sphere", 2)
        .unwrap()
        .with_shift(vec![6.0, 0.0])
        .unwrap_err();
    assert!(matches!(e, OptimError::InvalidParameter { .. }), "{e}");
    assert!(
        Benchmark::by_name("sphere", 2)
            .unwrap()
            .with_shift(vec![1.0])
            .is_err()
    );
    assert!(
        Benchmark::by_name("sphere", 2)
            .unwrap()
            .with_shift(vec![f64::NAN, 0.0])
            .is_err()
    );
}

#[test]
fn invalid_lookups_are_errors() {
    let e = Benchmark::by_name("griewank", 2).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, OptimError::UnknownFunction { .. }));
    for name in BENCHMARKS {
        assert!(msg.contains(name), "{msg}");
    }
    assert!(Benchmark::by_name("matyas", 3).is_err());
    assert!(Benchmark::by_name("schaffer_n2", 1).is_err());
    assert!(Benchmark::by_name("rosenbrock", 1).is_err());
    assert!(Benchmark::by_name("sphere", 0).is_err());
    let b = Bounds::uniform(2, -1.0, 1.0).unwrap();
    assert!(Benchmark::custom(BenchmarkFunction::Matyas { a: 0.2 }, b.clone()).is_err());
    assert!(Benchmark::custom(BenchmarkFunction::Matyas { a: f64::NAN }, b.clone()).is_err());
    assert!(
        Benchmark::custom(
            BenchmarkFunction::Rosenbrock,
            Bounds::uniform(1, 0.0, 1.0).unwrap()
        )
        .is_err()
    );
    let mut c = Benchmark::custom(BenchmarkFunction::Matyas { a: 0.6 }, b).unwrap();
    assert!(c.optimum().is_none());
    // A wrong length is NaN, not a panic.
    assert!(c.value(&[1.0]).is_nan());
}
