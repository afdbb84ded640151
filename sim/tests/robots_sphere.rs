//! The oil-immersed sphere: steady speed loss against docs/models.md#sphere-in-oil, and confinement in the tank under
//! random commands.

use rand::Rng;
use swarmslam_core::{Control, stream_rng};
use swarmslam_sim::config::SimConfig;
use swarmslam_sim::{Drive, Simulation};

fn tank_sim(truth: &str, current_sigma: f64, max_time: f64) -> Simulation {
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
        [world]
        kind = "transformer_tank"
        oil = {{ current_sigma = {current_sigma} }}
        [route]
        kind = "external"
        "#
    ))
    .unwrap();
    Simulation::new(&cfg, 4).unwrap()
}

/// docs/models.md#sphere-in-oil's steady speed: the root of `k_q v² + v/τ_v = u/τ_v`.
fn steady_speed(kq: f64, tau: f64, u: f64) -> f64 {
    (-1.0 / tau + (1.0 / (tau * tau) + 4.0 * kq * u / tau).sqrt()) / (2.0 * kq)
}

/// Mean speed along the 0.5 m-inset lane of the tank over t ∈ [4 s, 14 s] at `u_v = 0.2 m/s`.
fn cruise_speed(truth: &str, current_sigma: f64) -> (f64, f64) {
    let mut s = tank_sim(truth, current_sigma, 14.0);
    let Drive::Sphere(sphere) = s.robot().drive().clone() else {
        panic!()
    };
    let expected = steady_speed(sphere.drag_per_mass(), sphere.tau_v, 0.2);
    let mut xs = vec![];
    while !s.step(Some(Control::new(0.2, 0.0))).is_terminal() {
        xs.push(s.truth().x);
    }
    let (k0, k1) = (80, xs.len() - 1);
    ((xs[k1] - xs[k0]) / ((k1 - k0) as f64 * 0.05), expected)
}

/// Band asserted for the steady speed at `u_v = 0.2 m/s` in the default oil: 0.15–0.19 m/s
/// around docs/models.md#sphere-in-oil's "about 0.17 m/s, a 14 % loss" (drag-free it would be 0.20 m/s); the band
/// leaves room for the oil current (σ_c = 0.01 m/s, τ_c = 10 s), which the kinematic truth adds
/// in full to the motion. Without the current both forms must come within 2 % of the exact fixed
/// point of docs/models.md#sphere-in-oil's speed equation for the default sphere and oil (≈ 0.1745 m/s).
#[test]
fn sphere_loses_about_fourteen_percent_of_its_speed_to_oil_drag() {
    for truth in ["physics", "kinematic"] {
        let (v, expected) = cruise_speed(truth, 0.01);
        assert!((0.1740..0.1750).contains(&expected), "{expected}");
        assert!((0.15..0.19).contains(&v), "{truth}: {v}");
        let (v, expected) = cruise_speed(truth, 0.0);
        assert!(
            (v / expected - 1.0).abs() < 0.02,
            "{truth}: {v} vs {expected}"
        );
    }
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
