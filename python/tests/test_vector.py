"""The native vector env: make_vec, batched spaces, NEXT_STEP autoreset, vector ≡ singles."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.envs.registration import load_env_creator
from gymnasium.vector import AutoresetMode

import swarmslam


def make_vec(task_id, n, **kwargs):
    return gymnasium.make_vec(
        task_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs
    )


def single(task_id, **kwargs):
    """The raw single env of ``task_id`` (no TimeLimit wrapper: the native limit applies)."""
    return load_env_creator(gymnasium.spec(task_id).entry_point)(**kwargs)


def test_make_vec_uses_the_native_vector_env(task_id):
    envs = make_vec(task_id, 3)
    assert isinstance(envs.unwrapped, swarmslam.SwarmslamVectorEnv)
    assert envs.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    assert envs.num_envs == 3
    assert envs.action_space.shape == (3, 2)
    obs, infos = envs.reset(seed=0)
    assert obs in envs.observation_space
    assert infos["true_pose"].shape == (3, 3) and infos["_true_pose"].all()
    obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
    assert obs in envs.observation_space
    assert rewards.dtype == np.float64 and terminated.dtype == np.bool_
    envs.close()


@pytest.mark.parametrize("flatten", [True, False])
def test_vector_equals_singles_step_for_step_across_autoresets(task_id, flatten):
    n, steps, limit = 3, 14, 5
    # make_vec passes the registered max_episode_steps; a short one crosses autoresets.
    envs = make_vec(task_id, n, flatten=flatten, max_episode_steps=limit)
    singles = [single(task_id, flatten=flatten, max_episode_steps=limit) for _ in range(n)]
    seed = 100
    obs, _ = envs.reset(seed=seed)
    single_obs = [s.reset(seed=seed + i)[0] for i, s in enumerate(singles)]
    for i, o in enumerate(single_obs):
        got = obs[i] if flatten else {k: v[i] for k, v in obs.items()}
        if flatten:
            np.testing.assert_array_equal(got, o)
        else:
            for k in o:
                np.testing.assert_array_equal(got[k], o[k])
    rng = np.random.default_rng(0)
    ended = [False] * n
    autoresets = 0
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (n, 2))
        obs, rewards, terminated, truncated, infos = envs.step(actions)
        for i, s in enumerate(singles):
            if ended[i]:  # NEXT_STEP: this step resets sub-env i and ignores its action
                o, info = s.reset()
                r, te, tr = 0.0, False, False
                ended[i] = False
                autoresets += 1
            else:
                o, r, te, tr, info = s.step(actions[i])
                ended[i] = te or tr
            got = obs[i] if flatten else {k: v[i] for k, v in obs.items()}
            want = o
            if flatten:
                np.testing.assert_array_equal(got, want)
            else:
                for k in want:
                    np.testing.assert_array_equal(got[k], want[k])
            assert (rewards[i], terminated[i], truncated[i]) == (r, te, tr)
            np.testing.assert_array_equal(infos["true_pose"][i], info["true_pose"])
            assert infos["episode_seed"][i] == info["episode_seed"]
    assert autoresets >= n, "the test must cross at least one autoreset per sub-env"


def test_seed_lists(task_id):
    envs = make_vec(task_id, 2)
    a, _ = envs.reset(seed=[4, 5])
    b, _ = envs.reset(seed=4)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
    _, infos = envs.reset(seed=[4, 9])  # any list (test_vector_modes.py checks the values)
    assert infos["episode_seed"].tolist() == [4, 9]
    with pytest.raises(swarmslam.InvalidArgument, match="2 seeds"):
        envs.reset(seed=[4])


def test_returned_arrays_are_fresh_unless_copy_is_false():
    envs = swarmslam.SwarmslamVectorEnv("LandmarkField-v0", 2, flatten=True)
    o1, _ = envs.reset(seed=0)
    o2, r2, *_ = envs.step(np.zeros((2, 2)))
    assert not np.shares_memory(o1, o2)
    fast = swarmslam.SwarmslamVectorEnv("LandmarkField-v0", 2, flatten=True, copy=False)
    p1, _ = fast.reset(seed=0)
    p2, *_ = fast.step(np.zeros((2, 2)))
    assert p1 is p2
    np.testing.assert_array_equal(p2, o2)


def test_info_values_are_fresh_and_masks_read_only():
    envs = swarmslam.SwarmslamVectorEnv("LandmarkField-v0", 3)
    _, first = envs.reset(seed=0)
    _, _, _, _, second = envs.step(np.zeros((3, 2)))
    assert set(first) == set(second)
    for key, value in second.items():
        if key.startswith("_"):
            assert value.dtype == np.bool_ and not value.flags.writeable, key
            assert value.all(), key
        else:
            assert value.shape[0] == 3 and not np.shares_memory(value, first[key]), key
    assert (second["steps"] == 1).all()
