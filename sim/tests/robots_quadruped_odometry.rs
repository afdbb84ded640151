//! The quadruped's leg odometry (the base's motion relative to its stance feet, as the joint
//! encoders give it) and the feet's friction: a low-friction floor makes the feet slip, which the
//! odometry cannot see (docs/models.md#quadruped).

mod trot;

use trot::{drive, final_drift, quadruped, trace};

/// On a straight 30 s trot at 0.5 m/s without odometry noise, the leg odometry follows the truth
/// (within 10 cm; measured 5 cm) although the truth under-travels the command by ≥ 20 cm
/// (measured 46 cm, start-up included): the reported speed is the speed the legs achieved, not the command.
#[test]
fn leg_odometry_follows_the_under_travelling_base() {
    let mut s = drive("physics", 7, (0.5, 0.0), 30.0, 0.1, "");
    let t = trace(&mut s);
    let end = t.truth.last().unwrap();
    let commanded = 0.5 * 30.0;
    assert!(commanded - end.x > 0.2, "truth at {} m", end.x);
    let drift = final_drift(&t);
    assert!(drift < 0.1, "odometry {drift} m off the truth");
    assert!(quadruped(&s).slip_steps() <= 2);
}

/// Kinematic truth keeps the commanded strides as its odometry: every step reports exactly the
/// (limited) command.
#[test]
fn kinematic_truth_reports_the_commanded_strides() {
    let mut s = drive("kinematic", 8, (0.5, 0.2), 5.0, 0.1, "");
    while !s.step(None).is_terminal() {
        assert_eq!(s.robot().reported(), s.robot().last_command());
    }
}

/// Slip steps and final odometry drift (m) of a 20 s turn (0.5 m/s, 0.2 rad/s) at friction `mu`,
/// summed and averaged over 4 seeds.
fn turn_on(mu: f64) -> (u64, f64) {
    let (mut slips, mut drift) = (0, 0.0);
    for seed in 0..4 {
        let mut s = drive(
            "physics",
            seed,
            (0.5, 0.2),
            20.0,
            0.1,
            &format!("friction = {mu}"),
        );
        drift += final_drift(&trace(&mut s)) / 4.0;
        slips += quadruped(&s).slip_steps();
    }
    (slips, drift)
}

/// On a low-friction floor (μ = 0.2) the struts' push at the ends of each stance exceeds μN: the
/// feet slip hundreds of times per run, where at the default μ = 0.5 and at μ = 0.8 they almost
/// never do, and the slip, invisible to the leg odometry, leaves it metres off the truth
/// (measured over 4 seeds: 443 slipping steps and 6.7 m at μ = 0.2; 0 and 0.14 m at μ = 0.5 and at
/// μ = 0.8).
#[test]
fn low_friction_slips_more_and_the_odometry_cannot_see_it() {
    let (slips_low, drift_low) = turn_on(0.2);
    let (slips_mid, drift_mid) = turn_on(0.5);
    let (slips_high, drift_high) = turn_on(0.8);
    assert!(slips_low > 200, "μ = 0.2: {slips_low} slipping steps");
    assert!(
        slips_mid <= 20 && slips_high <= 20,
        "{slips_mid}, {slips_high}"
    );
    assert!(drift_low > 1.0, "μ = 0.2: odometry {drift_low} m off");
    assert!(
        drift_low > 5.0 * drift_mid && drift_mid < 0.3 && drift_high < 0.3,
        "{drift_low} vs {drift_mid}, {drift_high}"
    );
}
