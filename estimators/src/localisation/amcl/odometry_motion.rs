//! `sample_motion_model_odometry` (*Probabilistic Robotics* Table 5.6): a particle moves by the
//! odometry increment decomposed into a rotation, a translation and a second rotation, each
//! perturbed with noise whose variance grows with the motion (`odom_alpha1…4`).

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use swarmslam_core::{Pose2, Real, wrap_angle};

/// The odometry increment between two odometry poses as `(δrot1, δtrans, δrot2)`.
///
/// Below 1 cm of translation `δrot1 = 0` (the direction of travel is undefined; ROS does the
/// same), so a turn on the spot is all `δrot2`.
pub fn decompose(from: &Pose2, to: &Pose2) -> (Real, Real, Real) {
    let (dx, dy) = (to.x - from.x, to.y - from.y);
    let trans = dx.hypot(dy);
    let rot1 = if trans < 0.01 {
        0.0
    } else {
        wrap_angle(dy.atan2(dx) - from.theta)
    };
    let rot2 = wrap_angle(to.theta - from.theta - rot1);
    (rot1, trans, rot2)
}

/// Noise σ of the three parts, `σ_rot1 = √(α1 δrot1² + α2 δtrans²)`,
/// `σ_trans = √(α3 δtrans² + α4 (δrot1² + δrot2²))`, `σ_rot2 = √(α1 δrot2² + α2 δtrans²)`.
///
/// As ROS, the rotations enter the noise as the smaller of `|δrot|` and `π − |δrot|`, so
/// driving backwards is not mistaken for two half turns.
pub fn noise_sigmas(alpha: [Real; 4], rot1: Real, trans: Real, rot2: Real) -> [Real; 3] {
    let fold = |r: Real| r.abs().min(std::f64::consts::PI - r.abs());
    let (r1, r2) = (fold(rot1), fold(rot2));
    let [a1, a2, a3, a4] = alpha;
    [
        (a1 * r1 * r1 + a2 * trans * trans).sqrt(),
        (a3 * trans * trans + a4 * (r1 * r1 + r2 * r2)).sqrt(),
        (a1 * r2 * r2 + a2 * trans * trans).sqrt(),
    ]
}

/// Moves `pose` by the increment `(rot1, trans, rot2)` with fresh noise of σ `sigma`.
#[inline]
pub fn sample<R: Rng + ?Sized>(
    pose: &Pose2,
    (rot1, trans, rot2): (Real, Real, Real),
    sigma: [Real; 3],
    rng: &mut R,
) -> Pose2 {
    let mut n = || -> Real { StandardNormal.sample(rng) };
    let r1 = rot1 - sigma[0] * n();
    let t = trans - sigma[1] * n();
    let r2 = rot2 - sigma[2] * n();
    let heading = pose.theta + r1;
    Pose2 {
        x: pose.x + t * heading.cos(),
        y: pose.y + t * heading.sin(),
        theta: wrap_angle(heading + r2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmslam_core::stream_rng;

    #[test]
    fn the_noise_free_model_reproduces_the_increment() {
        let a = Pose2::new(1.0, 2.0, 0.3);
        let b = Pose2::new(2.5, 2.8, 1.1);
        let d = decompose(&a, &b);
        let mut rng = stream_rng(1, "t");
        let c = sample(&a, d, [0.0; 3], &mut rng);
        assert!((c.x - b.x).abs() < 1e-12 && (c.y - b.y).abs() < 1e-12);
        assert!((wrap_angle(c.theta - b.theta)).abs() < 1e-12);
        // The same increment from another pose is the same relative motion.
        let p = Pose2::new(-4.0, 0.0, -2.0);
        let q = sample(&p, d, [0.0; 3], &mut rng);
        let d2 = decompose(&p, &q);
        assert!((d2.0 - d.0).abs() < 1e-12 && (d2.1 - d.1).abs() < 1e-12);
    }

    #[test]
    fn the_spread_grows_with_the_alphas_and_the_motion() {
        let s = noise_sigmas([0.2; 4], 0.0, 1.0, 0.0);
        assert!((s[1] - 0.2_f64.sqrt()).abs() < 1e-12);
        assert!((s[0] - 0.2_f64.sqrt()).abs() < 1e-12);
        assert_eq!(noise_sigmas([0.2; 4], 0.0, 0.0, 0.0), [0.0; 3]);
        let back = noise_sigmas([0.2, 0.0, 0.0, 0.0], std::f64::consts::PI, 1.0, 0.0);
        assert!(back[0] < 1e-12, "driving backwards is not a half turn");
        let from = Pose2::new(0.0, 0.0, 0.0);
        let d = (0.0, 1.0, 0.0);
        let sig = noise_sigmas([0.0, 0.0, 0.01, 0.0], d.0, d.1, d.2);
        let mut rng = stream_rng(2, "t");
        let xs: Vec<f64> = (0..20_000)
            .map(|_| sample(&from, d, sig, &mut rng).x)
            .collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!((mean - 1.0).abs() < 0.005, "{mean}");
        assert!((var.sqrt() - 0.1).abs() < 0.005, "{}", var.sqrt());
    }
}
