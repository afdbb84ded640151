//! `ActiveSLAM-v0`: drive so that the estimator in the loop maps the landmarks and stays sure of
//! its pose, rewarded from the estimator's belief only (see `active_slam.md`).

use super::{StepContext, TaskSetup, TaskStep};
use crate::gym::belief::{Belief, landmark_entropy};
use crate::gym::obs_slam::MAX_ROWS;
use crate::gym::registry::TaskParams;
use crate::gym::{EnvError, TaskInfo, TaskKind, TaskParam};

/// The parameters of the active-SLAM tasks.
#[rustfmt::skip]
pub(crate) const PARAMS: &[TaskParam] = &[
    TaskParam::new("pose_weight", 0.1, 0.0, 1e6, false, "1/nat",
        "w_p: weight of the pose entropy in the potential"),
    TaskParam::new("map_weight", 0.1, 0.0, 1e6, false, "1/nat",
        "w_m: weight of the mapped landmarks' entropy reduction in the potential"),
    TaskParam::new("new_landmark_bonus", 1.0, 0.0, 1e6, false, "",
        "reward for each landmark that enters the map for the first time in the episode"),
    TaskParam::new("step_cost", 0.001, 0.0, 1e6, false, "1/step",
        "subtracted on every step"),
    TaskParam::new("collision_penalty", 1.0, 0.0, 1e6, false, "1/step",
        "subtracted on every step with a contact"),
    TaskParam::new("success_map_size", 20.0, 1.0, 1e6, true, "",
        "success needs at least this many landmarks in the map"),
    TaskParam::new("success_position_std", 0.5, 0.0, 1e6, false, "m",
        "success needs sqrt(var x + var y) of the pose estimate at most this"),
    TaskParam::new("completion_bonus", 5.0, 0.0, 1e6, false, "",
        "reward on the step that succeeds"),
    TaskParam::new("max_observations", 16.0, 1.0, MAX_ROWS as f64, true, "",
        "M: rows of the landmark_* observation fields"),
    TaskParam::new("nearest_landmarks", 8.0, 1.0, MAX_ROWS as f64, true, "",
        "K: rows of the map_* observation fields"),
];

/// The registry entry of `ActiveSLAM-v0`.
pub(crate) const INFO: TaskInfo = TaskInfo {
    kind: TaskKind::ActiveSlam,
    id: "swarmslam/ActiveSLAM-v0",
    default_scenario: "gym_active_slam.toml",
    max_episode_steps: 1500,
    doc: include_str!("active_slam.md"),
    params: PARAMS,
    // The return depends on the uncertainty the estimator ends with: no fixed solved figure.
    reward_threshold: None,
};

/// The registry entry of `ActiveSLAMDistrict-v0`: the same task in the pipeline district.
pub(crate) const DISTRICT_INFO: TaskInfo = TaskInfo {
    kind: TaskKind::ActiveSlamDistrict,
    id: "swarmslam/ActiveSLAMDistrict-v0",
    default_scenario: "gym_active_slam_district.toml",
    max_episode_steps: 1200,
    doc: include_str!("active_slam_district.md"),
    params: PARAMS,
    reward_threshold: None,
};

/// Per-episode state of the active-SLAM task: the potential's last value and the entropy every
/// landmark had when it entered the map.
#[derive(Clone, Debug)]
pub(crate) struct ActiveSlam {
    w_p: f64,
    w_m: f64,
    new_bonus: f64,
    step_cost: f64,
    collision_penalty: f64,
    success_map_size: usize,
    success_std: f64,
    completion_bonus: f64,
    /// Entropy of each landmark (by key, see [`landmark_key`]) when first mapped; NaN: never.
    first_entropy: Vec<f64>,
    /// `Φ` of the previous step's belief.
    potential: f64,
}

/// The key a landmark's first entropy is kept under: its id (known association), else its
/// position in the estimator's map list.
fn landmark_key(index: usize, id: Option<u32>) -> usize {
    id.map_or(index, |id| id as usize)
}

impl ActiveSlam {
    /// The task at the start of an episode.
    ///
    /// # Errors
    /// [`EnvError::InvalidArgument`] without an estimator in the loop.
    pub(crate) fn new(params: &TaskParams, setup: &TaskSetup<'_>) -> Result<Self, EnvError> {
        let Some(belief) = setup.belief else {
            return Err(EnvError::argument(
                "ActiveSLAM needs an estimator in the loop (estimator = \"none\" is not allowed)",
            ));
        };
        let capacity = setup.sim.world().layout.landmarks.len() + 1;
        let mut s = Self {
            w_p: params.get("pose_weight"),
            w_m: params.get("map_weight"),
            new_bonus: params.get("new_landmark_bonus"),
            step_cost: params.get("step_cost"),
            collision_penalty: params.get("collision_penalty"),
            success_map_size: params.get("success_map_size") as usize,
            success_std: params.get("success_position_std"),
            completion_bonus: params.get("completion_bonus"),
            first_entropy: Vec::with_capacity(capacity),
            potential: 0.0,
        };
        (s.potential, _) = s.potential_of(belief);
        Ok(s)
    }

    /// `Φ(b) = −w_p·H_pose − w_m·Σ_l (H_l − H_l⁰)` and the number of landmarks mapped for the
    /// first time (whose `H_l⁰` this records).
    fn potential_of(&mut self, b: &Belief) -> (f64, u32) {
        let mut map = 0.0;
        let mut new = 0;
        for (i, l) in b.map.iter().enumerate() {
            let key = landmark_key(i, l.id);
            if key >= self.first_entropy.len() {
                self.first_entropy.resize(key + 1, f64::NAN);
            }
            let h = landmark_entropy(l);
            let h0 = &mut self.first_entropy[key];
            if h0.is_nan() {
                *h0 = h;
                new += 1;
            }
            map += h - *h0;
        }
        (-self.w_p * b.pose_entropy() - self.w_m * map, new)
    }

    /// Scores one step from the belief and the contact count only (see the docstring's
    /// Rewards): the truth in `ctx` is not read.
    pub(crate) fn step(&mut self, ctx: &StepContext<'_>) -> TaskStep {
        let Some(b) = ctx.belief else {
            return TaskStep::default();
        };
        let (phi, new) = self.potential_of(b);
        let mut reward = phi - self.potential + self.new_bonus * f64::from(new) - self.step_cost;
        self.potential = phi;
        if ctx.collisions > 0 {
            reward -= self.collision_penalty;
        }
        let c = &b.pose.cov;
        let std = (c[(0, 0)] + c[(1, 1)]).sqrt();
        let success = b.map.len() >= self.success_map_size && std <= self.success_std;
        if success {
            reward += self.completion_bonus;
        }
        TaskStep {
            reward,
            terminated: success,
            success,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gym::tasks::StepContext;
    use nalgebra::{Matrix2, Matrix3};
    use swarmslam_core::{LandmarkEstimate, Point2, Pose2, PoseEstimate};

    fn task() -> ActiveSlam {
        let params = TaskParams::resolve(TaskKind::ActiveSlam, PARAMS, &[]).unwrap();
        ActiveSlam {
            w_p: params.get("pose_weight"),
            w_m: params.get("map_weight"),
            new_bonus: params.get("new_landmark_bonus"),
            step_cost: params.get("step_cost"),
            collision_penalty: params.get("collision_penalty"),
            success_map_size: 3,
            success_std: 0.5,
            completion_bonus: params.get("completion_bonus"),
            first_entropy: Vec::new(),
            potential: 0.0,
        }
    }

    /// A belief trajectory: the pose variance shrinking and landmarks entering the map.
    fn beliefs() -> Vec<Belief> {
        (0..6)
            .map(|k| Belief {
                pose: PoseEstimate {
                    pose: Pose2::new(f64::from(k), 0.0, 0.1),
                    cov: Matrix3::from_diagonal_element(1.0 / f64::from(k + 1)),
                },
                map: (0..k.min(4))
                    .map(|j| LandmarkEstimate {
                        id: Some(j as u32),
                        mean: Point2::new(f64::from(j), 1.0),
                        cov: Matrix2::from_diagonal_element(1.0 / f64::from(k - j + 1)),
                    })
                    .collect(),
                observations: Vec::new(),
            })
            .collect()
    }

    fn rewards(truths: impl Fn(usize) -> Pose2) -> Vec<TaskStep> {
        let bs = beliefs();
        let mut t = task();
        (t.potential, _) = t.potential_of(&bs[0]);
        bs[1..]
            .iter()
            .enumerate()
            .map(|(k, b)| {
                t.step(&StepContext {
                    truth: truths(k),
                    estimate: Some(&b.pose),
                    collisions: 0,
                    methane: 0.0,
                    belief: Some(b),
                })
            })
            .collect()
    }

    #[test]
    fn equal_beliefs_give_equal_rewards_whatever_the_truth() {
        let a = rewards(|_| Pose2::new(0.0, 0.0, 0.0));
        let b = rewards(|k| Pose2::new(100.0 * k as f64, -7.0, 2.0));
        assert_eq!(a, b);
        assert!(a.iter().all(|s| s.reward.is_finite()));
    }

    #[test]
    fn reward_is_the_potential_difference_plus_bonuses() {
        let r = rewards(|_| Pose2::new(0.0, 0.0, 0.0));
        let bs = beliefs();
        let mut fresh = task();
        let phi: Vec<(f64, u32)> = bs.iter().map(|b| fresh.potential_of(b)).collect();
        for (k, s) in r.iter().enumerate() {
            let (p0, p1, new) = (phi[k].0, phi[k + 1].0, phi[k + 1].1);
            let want = p1 - p0 + f64::from(new) - 0.001;
            assert!(
                (s.reward - want).abs() < 1e-12,
                "step {k}: {} vs {want}",
                s.reward
            );
            // The position std sqrt(2 / (k + 2)) stays above 0.5: no success yet.
            assert!(!s.success && !s.terminated);
        }
        // Landmarks 0..3 enter one per step: one bonus each, none twice.
        let news: u32 = phi.iter().map(|p| p.1).sum();
        assert_eq!(news, 4);
        // The uncertainty shrinks, so the shaping part is positive on every step.
        for w in phi.windows(2) {
            assert!(w[1].0 > w[0].0);
        }
    }

    #[test]
    fn success_needs_a_large_map_and_a_sure_pose() {
        let bs = beliefs();
        let mut t = task();
        t.success_std = 0.8;
        let verdicts: Vec<_> = bs[1..]
            .iter()
            .map(|b| {
                t.step(&StepContext {
                    truth: Pose2::new(0.0, 0.0, 0.0),
                    estimate: None,
                    collisions: 1,
                    methane: 0.0,
                    belief: Some(b),
                })
            })
            .collect();
        // Beliefs 3, 4, 5 have >= 3 landmarks; their position std sqrt(2/4), sqrt(2/5), sqrt(2/6)
        // are all <= 0.8.
        let success: Vec<_> = verdicts.iter().map(|v| v.success).collect();
        assert_eq!(success, [false, false, true, true, true]);
        assert!(verdicts.iter().all(|v| v.terminated == v.success));
        let mut alone = task();
        let b = &bs[3];
        (alone.potential, _) = alone.potential_of(b);
        let s = alone.step(&StepContext {
            truth: Pose2::new(0.0, 0.0, 0.0),
            estimate: None,
            collisions: 1,
            methane: 0.0,
            belief: Some(b),
        });
        // The same belief again: no shaping, no new landmark, only the costs (std sqrt(0.5) >
        // 0.5: no success at the default threshold).
        assert_eq!(s.reward, -0.001 - 1.0);
        assert!(!s.success);
    }
}
