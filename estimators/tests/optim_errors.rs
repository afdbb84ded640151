//! Invalid inputs are errors, never panics: bounds, population sizes, parameters, start
//! positions, names, API misuse; and the config structs parse strictly.

use swarmslam_core::stream_rng;
use swarmslam_estimators::optim::{
    ALGORITHMS, Bounds, FaAlpha, FaConfig, InertiaSchedule, IscsoConfig, MAX_POPULATION,
    OptimError, Optimiser, OptimiserConfig, Pso, PsoConfig, ScsoConfig, Start, WoaConfig, compare,
    render_table,
};

fn unit_box() -> Bounds {
    Bounds::uniform(2, -1.0, 1.0).unwrap()
}

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

#[test]
fn bad_bounds_are_errors() {
    assert!(Bounds::new(vec![f64::NAN, 0.0], vec![1.0, 1.0]).is_err());
    assert!(Bounds::new(vec![0.0, 0.0], vec![1.0, f64::INFINITY]).is_err());
    assert!(Bounds::new(vec![0.0, 1.0], vec![1.0, 1.0]).is_err());
    assert!(Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]).is_err());
    let mut pso = Pso::new(PsoConfig::default(), 3, unit_box()).unwrap();
    assert!(pso.set_bounds(&[0.0, 0.0], &[f64::NAN, 1.0]).is_err());
    assert!(pso.set_bounds(&[0.0], &[1.0]).is_err());
}

#[test]
fn zero_or_huge_populations_are_errors() {
    for name in ALGORITHMS {
        let cfg = OptimiserConfig::by_name(name).unwrap();
        let e = cfg.build(0, unit_box()).unwrap_err();
        assert!(e.to_string().contains("population"), "{name}: {e}");
        assert!(cfg.build(MAX_POPULATION + 1, unit_box()).is_err(), "{name}");
        assert!(cfg.build(1, unit_box()).is_ok(), "{name}");
    }
}

#[test]
fn bad_parameters_are_errors_naming_the_key() {
    let cases: Vec<(OptimiserConfig, &str)> = vec![
        (
            OptimiserConfig::Pso(PsoConfig {
                w: f64::NAN,
                ..Default::default()
            }),
            "pso.w",
        ),
        (
            OptimiserConfig::Pso(PsoConfig {
                c1: -1.0,
                ..Default::default()
            }),
            "pso.c1",
        ),
        (
            OptimiserConfig::Pso(PsoConfig {
                v_max_frac: 0.0,
                ..Default::default()
            }),
            "pso.v_max_frac",
        ),
        (
            OptimiserConfig::Pso(PsoConfig {
                w_schedule: InertiaSchedule::Linear {
                    start: 0.9,
                    end: f64::INFINITY,
                },
                ..Default::default()
            }),
            "pso.w_schedule.linear.end",
        ),
        (
            OptimiserConfig::Pso(PsoConfig {
                f_target: Some(f64::NAN),
                ..Default::default()
            }),
            "pso.f_target",
        ),
        (
            OptimiserConfig::Woa(WoaConfig {
                b: f64::INFINITY,
                ..Default::default()
            }),
            "woa.b",
        ),
        (
            OptimiserConfig::Scso(ScsoConfig {
                s_m: 0.0,
                ..Default::default()
            }),
            "scso.s_m",
        ),
        (
            OptimiserConfig::Iscso(IscsoConfig {
                s_m: -2.0,
                ..Default::default()
            }),
            "iscso.s_m",
        ),
        (
            OptimiserConfig::Iscso(IscsoConfig {
                cauchy_scale: -1.0,
                ..Default::default()
            }),
            "iscso.cauchy_scale",
        ),
        (
            OptimiserConfig::Fa(FaConfig {
                gamma: -1.0,
                ..Default::default()
            }),
            "fa.gamma",
        ),
        (
            OptimiserConfig::Fa(FaConfig {
                alpha: FaAlpha::Fixed(f64::NAN),
                ..Default::default()
            }),
            "fa.alpha.fixed",
        ),
        (
            OptimiserConfig::Fa(FaConfig {
                alpha_decay: 1.5,
                ..Default::default()
            }),
            "fa.alpha_decay",
        ),
    ];
    for (cfg, key) in cases {
        let e = cfg.build(5, unit_box()).unwrap_err();
        assert!(
            matches!(&e, OptimError::InvalidParameter { field, .. } if field == key),
            "expected {key}, got {e}"
        );
        assert_eq!(cfg.validate().unwrap_err(), e);
    }
}

#[test]
fn api_misuse_is_an_error() {
    for name in ALGORITHMS {
        let mut opt = OptimiserConfig::by_name(name)
            .unwrap()
            .build(4, unit_box())
            .unwrap();
        let mut f = sphere;
        let mut rng = stream_rng(0, name);
        assert!(!opt.is_finished());
        assert_eq!(opt.iterate(&mut f, &mut rng), Err(OptimError::NotStarted));
        // Bad start positions: wrong length, non-finite values.
        let e = opt
            .start(Start::Positions(&[0.0; 7]), 3, &mut f, &mut rng)
            .unwrap_err();
        assert!(
            matches!(
                e,
                OptimError::DimensionMismatch {
                    expected: 8,
                    found: 7,
                    ..
                }
            ),
            "{e}"
        );
        let mut p = [0.0; 8];
        p[5] = f64::NAN;
        let e = opt
            .start(Start::Positions(&p), 3, &mut f, &mut rng)
            .unwrap_err();
        assert!(e.to_string().contains("individual 2"), "{e}");
        // A horizon of 0 is finished right after the start.
        opt.start(Start::Uniform, 0, &mut f, &mut rng).unwrap();
        assert!(opt.is_finished());
        assert!(matches!(
            opt.iterate(&mut f, &mut rng),
            Err(OptimError::Finished { .. })
        ));
        // An absurd horizon cannot reserve its convergence curve: an error, not an abort.
        let e = opt
            .start(Start::Uniform, usize::MAX, &mut f, &mut rng)
            .unwrap_err();
        assert!(matches!(e, OptimError::Allocation { .. }), "{e}");
        // Changing the box requires a new start.
        opt.start(Start::Uniform, 5, &mut f, &mut rng).unwrap();
        opt.set_bounds(&[0.0, 0.0], &[1.0, 1.0]).unwrap();
        assert_eq!(opt.iterate(&mut f, &mut rng), Err(OptimError::NotStarted));
    }
}

#[test]
fn compare_rejects_bad_requests() {
    let e = compare("sphere", &["pso", "ga"], 10, 5, 2, 0).unwrap_err();
    assert!(matches!(e, OptimError::UnknownAlgorithm { .. }));
    for name in ALGORITHMS {
        assert!(e.to_string().contains(name), "{e}");
    }
    assert!(matches!(
        compare("spheres", &["pso"], 10, 5, 2, 0),
        Err(OptimError::UnknownFunction { .. })
    ));
    assert!(compare("sphere", &["pso"], 0, 5, 2, 0).is_err());
    assert!(compare("sphere", &["pso"], 10, 5, 0, 0).is_err());
    assert!(compare("sphere", &[], 10, 5, 1, 0).is_err());
}

#[test]
fn compare_is_reproducible_and_reports_p4_table_fields() {
    let a = compare("michalewicz", &["pso", "fa", "iscso"], 20, 40, 4, 9).unwrap();
    let b = compare("michalewicz", &["pso", "fa", "iscso"], 20, 40, 4, 9).unwrap();
    assert_eq!(a.len(), 3);
    for (ra, rb) in a.iter().zip(&b) {
        assert_eq!(
            (ra.best, ra.median, ra.mean, ra.std),
            (rb.best, rb.median, rb.mean, rb.std)
        );
        assert!(ra.best <= ra.median && ra.median <= ra.worst);
        assert!(
            ra.best >= ra.optimum.unwrap() - 1e-9,
            "below the known minimum: {}",
            ra.best
        );
        assert!(ra.mean_time_s > 0.0);
        assert_eq!(ra.runs, 4);
    }
    assert_eq!(a[0].evaluations_per_run, (20 * 41) as f64);
    assert_eq!(a[2].evaluations_per_run, (20 * 41 + 40) as f64);
    let table = render_table(&a);
    assert!(
        table.contains("michalewicz") && table.contains("iscso"),
        "{table}"
    );
    assert_eq!(table.lines().count(), 5, "{table}");
}

#[test]
fn configs_parse_strictly_from_toml() {
    let c: OptimiserConfig = toml::from_str(
        "kind = \"pso\"\nw = 0.6\nc1 = 2.8\nw_schedule = { linear = { start = 0.9, end = 0.4 } }\nboundary = \"clamp\"\nf_target = 1e-8",
    )
    .unwrap();
    let OptimiserConfig::Pso(p) = &c else {
        panic!("{c:?}")
    };
    assert_eq!((p.w, p.c1, p.c2), (0.6, 2.8, 1.4955));
    assert_eq!(
        p.w_schedule,
        InertiaSchedule::Linear {
            start: 0.9,
            end: 0.4
        }
    );
    let c: OptimiserConfig =
        toml::from_str("kind = \"fa\"\nalpha = { fixed = 0.2 }\ngamma = 1.0").unwrap();
    let OptimiserConfig::Fa(f) = &c else {
        panic!("{c:?}")
    };
    assert_eq!((f.alpha, f.gamma, f.beta0), (FaAlpha::Fixed(0.2), 1.0, 0.2));
    let c: OptimiserConfig =
        toml::from_str("kind = \"fa\"\nalpha = \"uniform\"\neval_policy = \"per_move\"").unwrap();
    assert!(c.validate().is_ok());
    let c: OptimiserConfig = toml::from_str(
        "kind = \"iscso\"\nsearch_partner = \"best\"\nelitism_replace = \"if_better\"",
    )
    .unwrap();
    assert!(c.build(5, unit_box()).is_ok());
    let c: OptimiserConfig =
        toml::from_str("kind = \"woa\"\nl_schedule = \"reference_code\"").unwrap();
    assert_eq!(c.name(), "woa");
    // Unknown keys at every level, unknown variants and kinds are rejected.
    for bad in [
        "kind = \"pso\"\ninertia = 0.6",
        "kind = \"pso\"\nw_schedule = { linear = { start = 0.9, end = 0.4, step = 1 } }",
        "kind = \"pso\"\nboundary = \"reflect\"",
        "kind = \"woa\"\nl_schedule = \"gaussian\"",
        "kind = \"scso\"\nangle = \"roulette\"",
        "kind = \"iscso\"\ns_max = 2.0",
        "kind = \"fa\"\nalpha = { fixed = 0.2, max = 1.0 }",
        "kind = \"ga\"",
    ] {
        assert!(
            toml::from_str::<OptimiserConfig>(bad).is_err(),
            "accepted: {bad}"
        );
    }
}
