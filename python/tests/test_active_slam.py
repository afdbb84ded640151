"""swarmslam/ActiveSLAM-v0 from Python: the Dict observation's belief fields and masks, the native
vector env, and the reward from the belief (what the estimator switch changes)."""

from __future__ import annotations

import gymnasium
import numpy as np

from conftest import make_raw

ACTIVE = "swarmslam/ActiveSLAM-v0"

BELIEF_KEYS = [
    "odometry",
    "estimate_pose",
    "estimate_cov",
    "landmark_range",
    "landmark_bearing",
    "landmark_mask",
    "map_size",
    "map_landmarks",
    "map_landmark_cov",
    "map_mask",
]


def check_masks(obs, m=16, k=8):
    mask = obs["landmark_mask"]
    n = int(mask.sum())
    assert mask.shape == (m,) and (mask[:n] == 1).all() and (mask[n:] == 0).all()
    assert (obs["landmark_range"][n:] == 0).all() and (obs["landmark_bearing"][n:] == 0).all()
    size = int(obs["map_size"][0])
    rows = int(obs["map_mask"].sum())
    assert rows == min(size, k)
    assert obs["map_landmarks"].shape == (k, 2) and obs["map_landmark_cov"].shape == (k, 3)
    assert (obs["map_landmarks"][rows:] == 0).all() and (obs["map_landmark_cov"][rows:] == 0).all()
    return n, size


def test_observation_holds_the_belief_with_masks():
    env = make_raw(ACTIVE)
    assert list(env.observation_space.spaces) == BELIEF_KEYS
    obs, info = env.reset(seed=2)
    assert check_masks(obs) == (0, 0)
    seen = 0
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(np.array([1.0, 0.1]))
        assert env.observation_space.contains(obs) and np.isfinite(reward)
        seen = max(seen, check_masks(obs)[0])
    assert seen > 0 and check_masks(obs)[1] >= 5
    assert info["is_success"] == info["success"]


def test_param_sizes_and_the_estimator_switch():
    env = make_raw(ACTIVE, max_observations=4, nearest_landmarks=2, estimator="ekf_slam")
    assert env.observation_space["landmark_range"].shape == (4,)
    assert env.observation_space["map_landmarks"].shape == (2, 2)
    env.reset(seed=1)
    for _ in range(30):
        obs, *_ = env.step(np.array([1.0, 0.0]))
    check_masks(obs, 4, 2)
    assert obs["map_size"][0] > 0
    blind = make_raw(ACTIVE, estimator="dead_reckoning")
    blind.reset(seed=1)
    for _ in range(30):
        obs, *_ = blind.step(np.array([1.0, 0.0]))
    assert obs["map_size"][0] == 0, "dead reckoning maps nothing"


def test_native_vector_env_smoke():
    envs = gymnasium.make_vec(ACTIVE, num_envs=4, vectorization_mode="vector_entry_point")
    assert type(envs.unwrapped).__name__ == "ActiveSLAMVectorEnv"
    obs, infos = envs.reset(seed=7)
    assert obs["map_landmarks"].shape == (4, 8, 2)
    single = make_raw(ACTIVE)
    single_obs, _ = single.reset(seed=9)
    actions = np.tile([0.8, 0.2], (4, 1))
    for _ in range(25):
        obs, rewards, terminated, truncated, infos = envs.step(actions)
        single_obs, r, *_ = single.step(actions[2])
        assert np.isfinite(rewards).all()
        assert rewards[2] == r
    for key in BELIEF_KEYS:
        np.testing.assert_array_equal(obs[key][2], single_obs[key])
    assert (obs["map_size"][:, 0] > 0).all()
    envs.close()
