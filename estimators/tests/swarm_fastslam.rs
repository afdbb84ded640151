//! Swarm-refined FastSLAM (`pso_fastslam`, `woa_fastslam`, `scso_fastslam`, `iscso_fastslam`;
//! docs/estimators.md#swarm-refined-fastslam) on synthetic Bailey-style runs.

mod fastslam_support;

use fastslam_support::*;
use swarmslam_core::PoseEstimate;
use swarmslam_estimators::optim::Iscso;
use swarmslam_estimators::swarm_slam::{SwarmFastSlam, SwarmFastSlamConfig, SwarmVariant};
use swarmslam_estimators::{Estimator, EstimatorConfig, EstimatorKind};

const VARIANTS: [SwarmVariant; 4] = [
    SwarmVariant::Pso,
    SwarmVariant::Woa,
    SwarmVariant::Scso,
    SwarmVariant::Iscso,
];

fn config(src: &str) -> SwarmFastSlamConfig {
    let cfg: EstimatorConfig = toml::from_str(src).unwrap();
    match cfg.kind {
        EstimatorKind::PsoFastslam(c)
        | EstimatorKind::WoaFastslam(c)
        | EstimatorKind::ScsoFastslam(c)
        | EstimatorKind::IscsoFastslam(c) => c,
        other => panic!("not a swarm kind: {}", other.name()),
    }
}

fn build(v: SwarmVariant, extra: &str, p: &BaileyParams, seed: u64) -> SwarmFastSlam {
    let src = format!("kind = \"{}\"\n{extra}", v.kind_name());
    SwarmFastSlam::new(&config(&src), v, &p.context(seed, v.kind_name())).unwrap()
}

fn short_run(steps: usize, seed: u64) -> (BaileyParams, Run) {
    let p = BaileyParams {
        max_steps: Some(steps),
        ..Default::default()
    };
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), seed);
    (p, run)
}

#[test]
fn every_variant_stays_finite_normalised_and_is_deterministic() {
    let (p, run) = short_run(480, 3);
    for v in VARIANTS {
        let mut a = build(v, "filter = { particles = 10 }", &p, 3);
        let mut b = build(v, "filter = { particles = 10 }", &p, 3);
        let mut c = build(v, "filter = { particles = 10 }", &p, 4);
        let mut buf = Vec::new();
        let mut differs = false;
        let mut ran = 0;
        for f in &run.frames {
            a.step(f);
            b.step(f);
            c.step(f);
            let (ea, eb): (PoseEstimate, PoseEstimate) = (a.pose(), b.pose());
            assert_eq!(
                ea,
                eb,
                "{}: same seed must give identical estimates",
                v.kind_name()
            );
            assert!(ea.pose.x.is_finite() && ea.pose.y.is_finite() && ea.pose.theta.is_finite());
            assert!(ea.cov.iter().all(|x| x.is_finite()));
            differs |= ea != c.pose();
            buf.clear();
            a.particles(&mut buf);
            assert_eq!(buf.len(), 10);
            let s: f64 = buf.iter().map(|(_, w)| w).sum();
            assert!(
                (s - 1.0).abs() < 1e-9,
                "{}: weights sum to {s}",
                v.kind_name()
            );
            assert!(buf.iter().all(|(q, w)| q.x.is_finite() && *w >= 0.0));
            ran += usize::from(a.last_swarm_step().ran && f.landmarks.is_some());
        }
        assert!(differs, "{}: another seed must differ", v.kind_name());
        assert!(
            ran > 40,
            "{}: the swarm ran on {ran} observation steps",
            v.kind_name()
        );
        let err = run.truth.last().unwrap().distance(&a.pose().pose);
        assert!(err < 2.0, "{}: final position error {err} m", v.kind_name());
    }
}

/// docs/estimators.md#swarm-refined-fastslam decision 6: each particle's written-back personal best is never worse than its start.
#[test]
fn pbest_write_back_never_worsens_an_individual() {
    let (p, run) = short_run(400, 8);
    for v in VARIANTS {
        let mut est = build(v, "filter = { particles = 12 }", &p, 8);
        let mut improved = 0usize;
        for f in &run.frames {
            est.step(f);
            let r = est.last_swarm_step();
            if f.landmarks.is_none() || !r.ran {
                continue;
            }
            assert_eq!(r.start_costs.len(), 12);
            for (s, e) in r.start_costs.iter().zip(&r.final_costs) {
                assert!(e <= s, "{}: cost rose from {s} to {e}", v.kind_name());
                improved += usize::from(e < s);
            }
        }
        assert!(
            improved > 0,
            "{}: the swarm never improved anyone",
            v.kind_name()
        );
    }
}

/// Without the write-back of personal bests, WOA's and SCSO's final positions do sometimes end
/// worse than where they started, so the previous test is not vacuous.
#[test]
fn final_position_write_back_can_worsen_an_individual() {
    let (p, run) = short_run(400, 8);
    for v in [SwarmVariant::Woa, SwarmVariant::Scso] {
        let mut est = build(
            v,
            "filter = { particles = 12 }\nswarm = { pbest_write_back = false }",
            &p,
            8,
        );
        let mut worse = 0usize;
        for f in &run.frames {
            est.step(f);
            let r = est.last_swarm_step();
            if r.ran && f.landmarks.is_some() {
                worse += r
                    .start_costs
                    .iter()
                    .zip(&r.final_costs)
                    .filter(|(s, e)| e > s)
                    .count();
            }
        }
        assert!(worse > 0, "{}", v.kind_name());
    }
}

/// Evaluations per observation step: `N (T + 1)` for PSO (early stop off), WOA and SCSO;
/// `N (T + 1) + Σ_t (1 + S_t)` for ISCSO; 0 on prediction-only steps.
#[test]
fn evaluation_counts_match_the_documented_formula() {
    let (p, run) = short_run(240, 5);
    let (n, t) = (9usize, 6usize);
    for v in VARIANTS {
        let extra = format!(
            "filter = {{ particles = {n} }}\nswarm = {{ iterations = {t}, early_stop = false }}"
        );
        let mut est = build(v, &extra, &p, 5);
        let expected = (n * (t + 1)) as u64
            + if v == SwarmVariant::Iscso {
                (1..=t)
                    .map(|k| 1 + Iscso::elitism_size(n, k, t) as u64)
                    .sum()
            } else {
                0
            };
        let mut checked = 0;
        for f in &run.frames {
            est.step(f);
            let d = est.diagnostics();
            if f.landmarks.is_none() {
                assert_eq!(d.evaluations, 0);
            } else if est.last_swarm_step().ran {
                assert_eq!(d.evaluations, expected, "{}", v.kind_name());
                assert_eq!(est.last_swarm_step().iterations, t);
                checked += 1;
            }
        }
        assert!(checked > 20, "{}: {checked}", v.kind_name());
    }
}

/// PSO's early stop (docs/estimators.md#pso_fastslam) never runs more than T iterations and never costs more evaluations.
#[test]
fn pso_early_stop_bounds_iterations_and_evaluations() {
    let (p, run) = short_run(240, 6);
    let mut est = build(SwarmVariant::Pso, "filter = { particles = 10 }", &p, 6);
    let mut stopped = 0;
    for f in &run.frames {
        est.step(f);
        let r = est.last_swarm_step();
        if f.landmarks.is_some() && r.ran {
            assert!((3..=10).contains(&r.iterations), "{}", r.iterations);
            assert_eq!(r.evaluations, 10 * (r.iterations as u64 + 1));
            stopped += usize::from(r.iterations < 10);
        }
    }
    assert!(stopped > 0, "the early stop never fired");
}

/// ISCSO-FastSLAM replaces resampling by LWPO: whenever it runs, exactly the `N − n_H`
/// lowest-weight particles move (`n_H = max(1, floor(N_eff))`) and the weights become uniform.
/// (With the default `N_th = 0.75 N` LWPO rarely fires on this run, because the swarm step
/// already evens the weights out; `"always"` exercises it at every observation step.)
#[test]
fn iscso_lwpo_moves_exactly_the_low_weight_particles() {
    let (p, run) = short_run(480, 9);
    let n = 16;
    let mut est = build(
        SwarmVariant::Iscso,
        &format!("filter = {{ particles = {n}, neff_threshold = \"always\" }}"),
        &p,
        9,
    );
    let mut after = Vec::new();
    let mut lwpo_steps = 0;
    for f in &run.frames {
        est.step(f);
        let r = est.last_swarm_step();
        if f.landmarks.is_none() || r.lwpo_moved.is_empty() {
            continue;
        }
        lwpo_steps += 1;
        let neff = est.diagnostics().neff.unwrap();
        let n_h = (neff.floor() as usize).max(1);
        assert_eq!(r.lwpo_moved.len(), n - n_h);
        after.clear();
        est.particles(&mut after);
        assert!(
            after
                .iter()
                .all(|(_, w)| (w - 1.0 / n as f64).abs() < 1e-12)
        );
    }
    assert!(lwpo_steps > 5, "LWPO ran on {lwpo_steps} steps");
}

/// With noiseless data, known association and a filter that still perturbs its particles, PSO
/// pulls the particles back to the observations and the estimate follows the true path.
#[test]
fn pso_fastslam_on_noiseless_data_follows_the_truth() {
    let p = BaileyParams {
        loops: 1,
        max_steps: Some(1600),
        ..Default::default()
    }
    .noiseless();
    let run = simulate(&p, &bailey_waypoints(), &bailey_landmarks(), 2);
    let filter = "filter = { particles = 10, q_sigma_v = 0.1, q_sigma_w = 0.01, \
                  r_sigma_r = 0.05, r_sigma_b_deg = 0.5 }";
    let mut est = build(SwarmVariant::Pso, filter, &p, 2);
    let mut worst: f64 = 0.0;
    for (f, t) in run.frames.iter().zip(&run.truth) {
        est.step(f);
        worst = worst.max(t.distance(&est.pose().pose));
    }
    assert!(worst < 0.5, "worst position error {worst} m");
    for l in est.landmarks() {
        let id = l.id.unwrap() as usize;
        let e = (l.mean - run.landmarks[id]).norm();
        assert!(e < 0.5, "landmark {id}: {e} m");
    }
}

#[test]
fn config_rejects_foreign_tables_unknown_keys_and_bad_values() {
    let ok: EstimatorConfig =
        toml::from_str("kind = \"iscso_fastslam\"\nlwpo = { copy_map = true }").unwrap();
    assert!(ok.validate().is_ok());
    assert_eq!(ok.id(), "iscso_fastslam");
    let bad = |src: &str, field: &str| {
        let c: EstimatorConfig = toml::from_str(src).unwrap();
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(field), "{src}: {e}");
    };
    bad("kind = \"pso_fastslam\"\nwoa = {}", "woa");
    bad(
        "kind = \"pso_fastslam\"\nswarm = { proposal = \"laplace\" }",
        "swarm.proposal",
    );
    bad(
        "kind = \"pso_fastslam\"\nswarm = { proposal = \"laplace\", fitness_prior = true, \
         base = \"fastslam2\" }",
        "swarm.proposal",
    );
    bad("kind = \"woa_fastslam\"\nlwpo = {}", "lwpo");
    bad(
        "kind = \"scso_fastslam\"\nswarm = { iterations = 0 }",
        "swarm.iterations",
    );
    bad(
        "kind = \"pso_fastslam\"\nswarm = { k_b = -1.0 }",
        "swarm.k_b",
    );
    bad(
        "kind = \"pso_fastslam\"\nswarm = { b_min = [0.1, 0.1, 0.5] }",
        "swarm.b_max",
    );
    bad("kind = \"pso_fastslam\"\npso = { w = nan }", "pso.w");
    bad(
        "kind = \"woa_fastslam\"\nfilter = { particles = 0 }",
        "particles",
    );
    for src in [
        "kind = \"pso_fastslam\"\nswarm = { iteration = 3 }",
        "kind = \"pso_fastslam\"\nparticles = 3",
        "kind = \"iscso_fastslam\"\nlwpo = { copy = true }",
    ] {
        let e = toml::from_str::<EstimatorConfig>(src).unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{src}: {e}");
    }
    let cat = EstimatorKind::catalogue();
    for v in VARIANTS {
        assert!(cat.iter().any(|(k, _)| *k == v.kind_name()));
    }
}

/// With `swarm.box_centre = "particle"` every individual searches around its own particle, so the
/// swarm step cannot gather the set onto one pose (the shared box does, docs/estimators.md#particle-set-health).
#[test]
fn per_particle_boxes_keep_every_particle_its_own_pose() {
    let (p, run) = short_run(480, 5);
    let mut est = build(
        SwarmVariant::Pso,
        "filter = { particles = 20 }\nswarm = { box_centre = \"particle\" }",
        &p,
        5,
    );
    let mut refined = 0;
    for f in &run.frames {
        est.step(f);
        if f.landmarks.is_some() && est.last_swarm_step().ran {
            refined += 1;
            let d = est.diagnostics();
            assert_eq!(d.distinct_poses, Some(20), "step {}", f.step);
            assert!(d.on_box_face.is_some_and(|n| n <= 20));
        }
    }
    assert!(refined > 10, "{refined} refinements");
}

/// The motion-prior fitness and the Laplace proposal (docs/estimators.md#particle-set-health):
/// every particle draws its own pose around its mode, so the set keeps N distinct poses; the
/// weights stay normalised and finite, the run is deterministic, and it tracks the truth at
/// least as well as dead reckoning's metre-scale drift would allow.
#[test]
fn the_laplace_proposal_keeps_the_set_distinct_and_weighted() {
    let (p, run) = short_run(960, 6);
    let src =
        "filter = { particles = 20 }\nswarm = { fitness_prior = true, proposal = \"laplace\" }";
    let mut a = build(SwarmVariant::Pso, src, &p, 6);
    let mut b = build(SwarmVariant::Pso, src, &p, 6);
    let mut mode_only = build(
        SwarmVariant::Pso,
        "filter = { particles = 20 }\nswarm = { fitness_prior = true }",
        &p,
        6,
    );
    let (mut refined, mut err2, mut buf) = (0, 0.0, Vec::new());
    for (f, truth) in run.frames.iter().zip(&run.truth) {
        a.step(f);
        b.step(f);
        mode_only.step(f);
        assert_eq!(a.pose(), b.pose(), "same seed, same estimate");
        if f.landmarks.is_some() && a.last_swarm_step().ran {
            refined += 1;
            assert_eq!(a.diagnostics().distinct_poses, Some(20), "step {}", f.step);
            buf.clear();
            a.particles(&mut buf);
            let s: f64 = buf.iter().map(|(_, w)| w).sum();
            assert!((s - 1.0).abs() < 1e-9 && buf.iter().all(|(_, w)| w.is_finite()));
        }
        let e = a.pose().pose;
        err2 += (e.x - truth.x).powi(2) + (e.y - truth.y).powi(2);
        assert!(mode_only.pose().pose.x.is_finite());
    }
    assert!(refined > 20, "{refined} refinements");
    let rmse = (err2 / run.frames.len() as f64).sqrt();
    assert!(rmse < 2.0, "position RMSE {rmse} m");
    // The prior-weighted fitness alone changes the swarm's result.
    assert_ne!(a.pose(), mode_only.pose());
}
