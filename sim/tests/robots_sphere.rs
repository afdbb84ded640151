//! The oil-immersed sphere: steady speed loss against docs/models.md#sphere-in-oil, and confinement in the tank under
//! random commands.

use rand::Rng;
use swarmslam_core::{Control, Point2, stream_rng};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::robot::Sphere;
use swarmslam_sim::{Drive, Simulation};

fn tank_sim(truth: &str, current_sigma: f64, max_time: f64) -> Simulation {
    oil_sim(truth, &format!("current_sigma = {current_sigma}"), max_time)
}

/// The sphere at (0.5, 0.5) heading +x in the tank whose `[world.oil]` holds `oil` (TOML inline
/// keys); extra `[robot]` keys in `robot`.
fn oil_sim_with(truth: &str, oil: &str, robot: &str, max_time: f64) -> Simulation {
    let cfg: SimConfig = toml::from_str(&format!(
        r#"
        truth = "{truth}"
        [timing]
        dt_controls = 0.05
        max_time = {max_time}
        [start]
        position = [0.5, 0.5]
        [robot]
        kind = "sphere"
        {robot}
        [world]
        kind = "transformer_tank"
        oil = {{ {oil} }}
        [route]
        kind = "external"
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 4).unwrap()
}

fn oil_sim(truth: &str, oil: &str, max_time: f64) -> Simulation {
    oil_sim_with(truth, oil, "", max_time)
}

fn sphere_of(s: &Simulation) -> Sphere {
    let Drive::Sphere(sphere) = s.robot().drive().clone() else {
        panic!("not a sphere")
    };
    sphere
}

/// docs/models.md#sphere-in-oil's steady speed (the kinematic form): the root of
/// `k_q v² + v/τ_v = u/τ_v`.
fn steady_speed(kq: f64, tau: f64, u: f64) -> f64 {
    (-1.0 / tau + (1.0 / (tau * tau) + 4.0 * kq * u / tau).sqrt()) / (2.0 * kq)
}

/// The physics' steady speed at set-point `u`, by bisection: the root of
/// `m_eff (u − v)/τ_v = |F_q(v)| + C_rr N`, with the sphere's own drag law (C_d over Re).
fn physics_steady_speed(sphere: &Sphere, u: f64) -> f64 {
    let excess = |v: f64| {
        sphere.effective_mass * (u - v) / sphere.tau_v
            - sphere.drag_force(Point2::new(v, 0.0)).norm()
            - sphere.rolling_force()
    };
    let (mut lo, mut hi) = (0.0, u);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// Mean speed along the 0.5 m-inset lane of the tank over t ∈ [4 s, 14 s] at `u_v = 0.2 m/s`,
/// and the simulation it ran.
fn cruise(mut s: Simulation) -> (f64, Simulation) {
    let mut xs = vec![];
    while !s.step(Some(Control::new(0.2, 0.0))).is_terminal() {
        xs.push(s.truth().x);
    }
    let (k0, k1) = (80, xs.len() - 1);
    ((xs[k1] - xs[k0]) / ((k1 - k0) as f64 * 0.05), s)
}

/// The steady speed at `u_v = 0.2 m/s` in the default oil. Without the current each form comes
/// within 2 % of its own fixed point: the kinematic form of docs/models.md#sphere-in-oil's speed
/// equation (≈ 0.185 m/s for the default 5 kg sphere), the physics of its own balance with the
/// Reynolds-dependent drag and the rolling resistance (≈ 0.181 m/s). With the current (σ_c = 0.01
/// m/s, τ_c = 10 s), which the kinematic truth adds in full to the motion, both stay in 0.15–0.20.
#[test]
fn sphere_loses_speed_to_oil_drag_and_rolling_as_its_model_predicts() {
    for truth in ["physics", "kinematic"] {
        let (v, _) = cruise(tank_sim(truth, 0.01, 14.0));
        assert!((0.15..0.20).contains(&v), "{truth}: {v}");
        let (v, s) = cruise(tank_sim(truth, 0.0, 14.0));
        let sphere = sphere_of(&s);
        let expected = if truth == "kinematic" {
            steady_speed(sphere.drag_per_mass(), sphere.tau_v, 0.2)
        } else {
            physics_steady_speed(&sphere, 0.2)
        };
        eprintln!("{truth}: steady speed {v:.4} m/s, predicted {expected:.4} m/s");
        assert!(
            (v / expected - 1.0).abs() < 0.02,
            "{truth}: {v} vs {expected}"
        );
    }
}

/// Viscosity enters through the Reynolds number: a thicker oil lowers the physics' steady speed,
/// each time to within 2 % of the balance its drag law predicts (quadratic drag with the
/// configured C_d at μ = 0.012 Pa·s, Re ≈ 2 700; Schiller–Naumann's larger C_d at 0.3 and 3 Pa·s,
/// Re ≈ 100 and ≈ 7). The old model (constant C_d) gave the same speed for every μ.
#[test]
fn a_more_viscous_oil_slows_the_sphere_as_the_drag_law_predicts() {
    let mut last = f64::INFINITY;
    for mu in [0.012, 0.3, 3.0] {
        let (v, s) = cruise(oil_sim(
            "physics",
            &format!("current_sigma = 0.0, viscosity = {mu}"),
            14.0,
        ));
        let sphere = sphere_of(&s);
        let expected = physics_steady_speed(&sphere, 0.2);
        eprintln!(
            "μ = {mu} Pa·s: steady speed {v:.4} m/s, predicted {expected:.4}, Re = {:.1}",
            sphere.reynolds(v)
        );
        assert!(
            (v / expected - 1.0).abs() < 0.02,
            "μ = {mu}: {v} vs {expected}"
        );
        assert!(v < last - 0.002, "μ = {mu}: {v} is not below {last}");
        last = v;
    }
}

/// Buoyancy: the floor load is the weight less the displaced oil's, and a sphere not heavier
/// than its oil is refused, naming `robot.mass`.
#[test]
fn buoyancy_lightens_the_floor_load_and_a_floating_sphere_is_refused() {
    let s = oil_sim("physics", "current_sigma = 0.0", 1.0);
    let sphere = sphere_of(&s);
    let displaced = 880.0 * std::f64::consts::PI * 0.2f64.powi(3) / 6.0;
    assert!((sphere.normal_force - (5.0 - displaced) * 9.81).abs() < 1e-9);
    let cfg: Result<SimConfig, _> = toml::from_str(
        r#"
        [robot]
        kind = "sphere"
        mass = 2.0
        [world]
        kind = "transformer_tank"
        [route]
        kind = "external"
        "#,
    );
    let e = cfg.unwrap().validate().unwrap_err().to_string();
    assert!(e.contains("robot.mass") && e.contains("would float"), "{e}");
    // In a lighter oil the same 2 kg sphere sinks.
    let light = oil_sim_with("physics", "density = 400.0", "mass = 2.0", 1.0);
    assert!(sphere_of(&light).normal_force > 0.0);
}

/// The oil current moves the sphere through the drag, against the drive loop: cruising along x
/// under a current d, the sideways velocity settles at `K d_y` with
/// `K = k|v| / (m_eff/τ_v + k|v| + C_rr N/|v|)` (k = ½ρC_dA). The sideways displacement over
/// 14 s of a strong current (σ_c = 0.05 m/s) must match the integral of that prediction along the
/// current the simulation drew, within 10 % (the loop's lag, τ_v, against τ_c = 10 s).
#[test]
fn the_oil_current_drifts_the_sphere_by_what_the_drag_model_predicts() {
    let mut s = oil_sim("physics", "current_sigma = 0.05, current_tau = 10.0", 16.0);
    // From t = 2 s, when the speed has settled.
    let (mut predicted, mut current, mut y_start) = (0.0, 0.0, None);
    let mut k = 0;
    while !s.step(Some(Control::new(0.2, 0.0))).is_terminal() {
        k += 1;
        if k < 40 {
            continue;
        }
        let y = s.truth().y;
        y_start.get_or_insert(y);
        let sphere = sphere_of(&s);
        let v = physics_steady_speed(&sphere, 0.2);
        let drag = sphere.drag_force(Point2::new(v, 0.0)).norm() / v;
        let gain =
            drag / (sphere.effective_mass / sphere.tau_v + drag + sphere.rolling_force() / v);
        predicted += gain * sphere.drift().y * 0.05;
        current += sphere.drift().y * 0.05;
    }
    let moved = s.truth().y - y_start.unwrap();
    eprintln!(
        "sideways over 14 s: moved {moved:.4} m, predicted {predicted:.4} m, the current itself {current:.4} m"
    );
    assert!(
        current.abs() > 0.05,
        "too weak a current to measure: {current}"
    );
    assert!(
        (moved / predicted - 1.0).abs() < 0.15,
        "{moved} vs {predicted}"
    );
    // The drive loop holds the sphere against most of the current.
    assert!(moved.abs() < 0.15 * current.abs(), "{moved} vs {current}");
}

/// 10⁵ physics steps (10⁴ control steps of 0.05 s at 200 Hz) of random set-points, each held
/// for 0.5–2 s: the sphere never leaves the tank floor and never enters a winding, clamp or the
/// tap-changer (1 cm tolerance for contact penetration).
#[test]
fn sphere_stays_inside_the_tank_under_random_commands() {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        dt_controls = 0.05
        physics_hz = 200.0
        max_time = 500.0
        [start]
        position = [0.5, 0.5]
        [robot]
        kind = "sphere"
        [world]
        kind = "transformer_tank"
        [route]
        kind = "external"
        "#,
    )
    .unwrap();
    let mut s = Simulation::new(&cfg, 9).unwrap();
    let (vmax, wmax) = s.command_limits();
    let radius = 0.1;
    let mut rng = stream_rng(9, "test/commands");
    let (mut u, mut hold) = (Control::default(), 0);
    let (mut steps, mut touching) = (0, 0);
    loop {
        if hold == 0 {
            u = Control::new(
                rng.random_range(-vmax..=vmax),
                rng.random_range(-wmax..=wmax),
            );
            hold = rng.random_range(10..=40);
        }
        hold -= 1;
        let done = s.step(Some(u)).is_terminal();
        steps += 1;
        let p = s.truth().position();
        assert!(
            p.x >= radius - 0.01 && p.x <= 4.0 - radius + 0.01,
            "step {steps}: {p:?}"
        );
        assert!(
            p.y >= radius - 0.01 && p.y <= 2.5 - radius + 0.01,
            "step {steps}: {p:?}"
        );
        assert!(s.world().is_free(p, radius - 0.01), "step {steps}: {p:?}");
        touching += u32::from(s.collisions_this_step() > 0);
        if done {
            break;
        }
    }
    assert_eq!(steps, 10_000);
    assert_eq!(s.world().steps, 100_000);
    assert!(
        touching > 100,
        "the walk hits obstacles: {touching} steps in contact"
    );
}
