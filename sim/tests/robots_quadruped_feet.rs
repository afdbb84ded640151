//! The physical quadruped's feet (docs/models.md#quadruped): tracked in the world, anchored where
//! the gait planner placed them, dragged when they slip; the truth is the body pose itself.

mod trot;

use swarmslam_core::Point2;
use swarmslam_sim::Simulation;
use swarmslam_sim::config::SimConfig;
use trot::{drive, quadruped};

/// Stance pairs by phase parity: {front-left, rear-right}, then {front-right, rear-left}.
const PAIRS: [[usize; 2]; 2] = [[0, 3], [1, 2]];

/// Without placement error, on a straight trot at 0.5 m/s (one physics step per control step):
/// each stance foot stays exactly where it touched down for its whole stance, and it touched down
/// at its Raibert spot, half the commanded stride (`v T_s / 2` = 6.25 cm) ahead of its hip's
/// position at touchdown, within 1 cm along the heading and 7 cm across it (the splayed foothold).
#[test]
fn stance_feet_are_anchored_at_the_planned_spot() {
    let mut s = drive("physics", 1, (0.5, 0.0), 6.0, 0.01, "stride_noise = 0.0");
    let (stance_steps, half_stride) = (25, 0.5 * 0.5 * 0.25);
    let mut at_touchdown = [Point2::zeros(); 2];
    let mut checked = 0;
    while !s.step(None).is_terminal() {
        // After k physics steps the (k+1)-th step's forces have not been computed yet: the feet
        // are those of step k, in phase (k − 1) / 25.
        let k = s.step_index();
        let phase = ((k - 1) / stance_steps) as usize;
        let pair = PAIRS[phase % 2];
        let feet = *quadruped(&s).feet();
        if k < 200 {
            continue;
        }
        if (k - 1).is_multiple_of(stance_steps) {
            // First step of a stance: the body has moved one physics step since touchdown.
            let body = s.robot().pose(s.world());
            let (sn, c) = body.theta.sin_cos();
            let hips = [[0.3, 0.15], [0.3, -0.15], [-0.3, 0.15], [-0.3, -0.15]];
            for (j, &i) in pair.iter().enumerate() {
                let [hx, hy] = hips[i];
                let hip = Point2::new(body.x + c * hx - sn * hy, body.y + sn * hx + c * hy);
                let d = feet[i] - hip;
                let along = c * d.x + sn * d.y + 0.5 * 0.01;
                let across = -sn * d.x + c * d.y;
                assert!(
                    (along - half_stride).abs() < 0.01,
                    "foot {i} {along} m ahead"
                );
                assert!(across.abs() < 0.07, "foot {i} {across} m across");
                at_touchdown[j] = feet[i];
            }
            checked += 1;
        } else if checked > 0 {
            for (j, &i) in pair.iter().enumerate() {
                assert_eq!(
                    feet[i], at_touchdown[j],
                    "stance foot {i} moved at step {k}"
                );
            }
        }
    }
    assert!(checked >= 15, "{checked} touchdowns");
    assert_eq!(quadruped(&s).slip_steps(), 0);
}

/// Pushed against a wall, the stance legs' forces exceed the feet's μN and the feet slip: their
/// anchors are dragged along (they move during their stance), the slipping steps are counted,
/// and the base stays at the wall.
#[test]
fn a_slipping_foot_is_dragged() {
    let cfg: SimConfig = toml::from_str(
        r#"
        [timing]
        max_time = 6.0
        dt_controls = 0.01
        [world]
        kind = "landmark_field"
        objects = [{ shape = "segment", a = [1.0, -5.0], b = [1.0, 5.0] }]
        [route]
        kind = "script"
        segments = [{ duration = 6.0, v = 0.5, w = 0.0 }]
        [robot]
        kind = "quadruped"
        "#,
    )
    .unwrap();
    let mut s = Simulation::new(&cfg, 2).unwrap();
    let (mut dragged, mut last) = (0.0_f64, None);
    while !s.step(None).is_terminal() {
        let k = s.step_index();
        let phase = (k - 1) / 25;
        let pair = PAIRS[(phase % 2) as usize];
        let feet = *quadruped(&s).feet();
        if k > 300
            && let Some((p, f)) = last
            && p == phase
        {
            let f: [Point2; 4] = f;
            for i in pair {
                dragged += (feet[i] - f[i]).norm();
            }
        }
        last = Some((phase, feet));
    }
    let slips = quadruped(&s).slip_steps();
    assert!(slips > 100, "{slips} slipping steps");
    assert!(dragged > 0.2, "feet dragged {dragged} m");
    assert!(s.truth().x < 1.0 - 0.25, "body at {}", s.truth().x);
}

/// The truth is the body's own motion: with physics truth the sensor (ground-truth) pose is the
/// base's pose at every step, nothing added; the kinematic truth still adds its sway and wobble.
#[test]
fn physics_truth_is_the_body_pose() {
    let mut s = drive("physics", 3, (0.5, 0.2), 3.0, 0.1, "");
    while !s.step(None).is_terminal() {
        assert_eq!(s.truth(), s.robot().pose(s.world()));
    }
    let mut k = drive("kinematic", 3, (0.5, 0.2), 3.0, 0.1, "");
    let mut differs = 0;
    while !k.step(None).is_terminal() {
        differs += usize::from(k.truth() != k.robot().pose(k.world()));
    }
    assert!(differs > 20, "{differs}");
}
