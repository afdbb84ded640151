//! Low-weight particle optimisation (LWPO, docs/estimators.md#woa_fastslam-scso_fastslam-iscso_fastslam; P1): ISCSO-FastSLAM's
//! replacement for resampling.

use rand::Rng;
use swarmslam_core::{Pose2, Real, SimRng, wrap_angle};

/// Moves the low-weight particles towards random high-weight ones, in place.
///
/// ```text
/// sort by normalised weight, descending (ties by index)
/// n_H = max(1, floor(N_eff));  H = the first n_H;  L = the rest
/// for i in L (in index order): a = H[randint(n_H)], α ~ U(0,1)
///     (x, y)_i ← (x, y)_i + α ((x, y)_a − (x, y)_i);  θ_i ← wrap(θ_i + α wrap(θ_a − θ_i))
/// ```
///
/// `n_H` is clamped to `[1, N]`. Two draws per low particle (`randint`, then `α`), in increasing
/// particle index. `order` receives the particles sorted by weight (the first `n_H` are `H`);
/// `partner[i]` is `Some(a)` for every moved particle and `None` for `H`. The weights are not
/// touched: the caller resets them to uniform. Buffers are reused; nothing is allocated once they
/// have reached length N. Returns `n_H`.
///
/// ```
/// use swarmslam_core::{Pose2, stream_rng};
/// use swarmslam_estimators::swarm_slam::lwpo;
/// let mut poses = vec![Pose2::new(0.0, 0.0, 0.0), Pose2::new(1.0, 0.0, 0.0)];
/// let (mut order, mut partner) = (Vec::new(), Vec::new());
/// let n_h = lwpo(&mut poses, &[0.9, 0.1], 1.2, &mut stream_rng(1, "t"), &mut order, &mut partner);
/// assert_eq!(n_h, 1);
/// assert_eq!(poses[0], Pose2::new(0.0, 0.0, 0.0)); // the high-weight particle stays
/// assert!(poses[1].x >= 0.0 && poses[1].x <= 1.0); // the other moved towards it
/// ```
pub fn lwpo(
    poses: &mut [Pose2],
    weights: &[Real],
    neff: Real,
    rng: &mut SimRng,
    order: &mut Vec<usize>,
    partner: &mut Vec<Option<usize>>,
) -> usize {
    let n = poses.len().min(weights.len());
    order.clear();
    order.extend(0..n);
    partner.clear();
    partner.resize(n, None);
    if n == 0 {
        return 0;
    }
    order.sort_unstable_by(|&a, &b| weights[b].total_cmp(&weights[a]).then(a.cmp(&b)));
    let n_h = if neff.is_finite() {
        (neff.floor().max(1.0) as usize).min(n)
    } else {
        1
    };
    for k in n_h..n {
        partner[order[k]] = Some(usize::MAX);
    }
    for i in 0..n {
        if partner[i].is_none() {
            continue;
        }
        let a = order[rng.random_range(0..n_h)];
        let alpha: Real = rng.random();
        let (pa, pi) = (poses[a], poses[i]);
        poses[i] = Pose2::new(
            pi.x + alpha * (pa.x - pi.x),
            pi.y + alpha * (pa.y - pi.y),
            wrap_angle(pi.theta + alpha * wrap_angle(pa.theta - pi.theta)),
        );
        partner[i] = Some(a);
    }
    n_h
}
