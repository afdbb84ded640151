"""Spaces: every observation is inside its space; Dict and flat forms agree."""

from __future__ import annotations

import gymnasium
import numpy as np
from gymnasium import spaces

from conftest import make_raw


def test_every_observation_of_a_rollout_is_in_the_space(task_id):
    env = make_raw(task_id)
    env.action_space.seed(3)
    obs, info = env.reset(seed=3)
    assert obs in env.observation_space
    for _ in range(60):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs in env.observation_space, {k: (v.min(), v.max()) for k, v in obs.items()}
        assert all(v.dtype == np.float32 for v in obs.values())
        assert np.isfinite(reward)
        if terminated or truncated:
            obs, info = env.reset()


def test_spaces_have_the_documented_form(task_id):
    env = make_raw(task_id)
    assert env.action_space == spaces.Box(-1.0, 1.0, (2,), np.float32)
    assert isinstance(env.observation_space, spaces.Dict)
    names = list(env.observation_space.spaces)
    assert "odometry" in names
    assert [f.name for f in env._native.obs_fields] == names
    for box in env.observation_space.spaces.values():
        assert np.all(np.isfinite(box.low)) and np.all(np.isfinite(box.high))
    if "lidar" in names:
        assert env.observation_space["lidar"].low.min() == 0.0


def test_flat_observation_is_gymnasiums_flatten_of_the_dict(task_id):
    dict_env = make_raw(task_id)
    flat_env = make_raw(task_id, flatten=True)
    assert flat_env.observation_space == spaces.flatten_space(dict_env.observation_space)
    d, _ = dict_env.reset(seed=11)
    f, _ = flat_env.reset(seed=11)
    np.testing.assert_array_equal(f, spaces.flatten(dict_env.observation_space, d))
    a = np.array([0.4, -0.3])
    for _ in range(5):
        d, *_ = dict_env.step(a)
        f, *_ = flat_env.step(a)
    np.testing.assert_array_equal(f, spaces.flatten(dict_env.observation_space, d))


def test_info_carries_truth_estimate_and_errors():
    env = make_raw("swarmslam/LandmarkField-v0")
    _, info = env.reset(seed=2)
    for _ in range(30):
        _, _, _, _, info = env.step(np.array([1.0, 0.2]))
    assert info["true_pose"].shape == (3,)
    assert info["estimate"] is not None and info["estimate"].shape == (3,)
    expected = np.hypot(*(info["estimate"][:2] - info["true_pose"][:2]))
    assert np.isclose(info["position_error"], expected, rtol=0, atol=1e-9)
    assert 0.0 <= info["heading_error"] <= np.pi
    assert info["steps"] == 30 and np.isclose(info["t"], 3.0)
    assert isinstance(info["collisions"], int)


def test_estimator_none_removes_the_estimate_fields():
    env = gymnasium.make("swarmslam/LandmarkField-v0", estimator="none").unwrapped
    assert "estimate_pose" not in env.observation_space.spaces
    _, info = env.reset(seed=1)
    assert info["estimate"] is None and info["position_error"] is None
