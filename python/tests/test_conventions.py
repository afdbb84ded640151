"""Gymnasium's and Stable-Baselines3's conventions for the single env: the Gymnasium floor,
unseeded resets, action clipping, ``is_success``, ``reward_threshold``, pickling and the
``async`` vectorisation."""

from __future__ import annotations

import copy
import pickle
import re
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import swarmslam
from conftest import make_raw

FIELD = "swarmslam/LandmarkField-v0"


def test_the_installed_gymnasium_is_at_least_the_declared_floor():
    pyproject = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    floor = re.search(r'"gymnasium>=([0-9.]+),', pyproject).group(1)
    have = tuple(int(x) for x in gymnasium.__version__.split(".")[:2])
    assert have >= tuple(int(x) for x in floor.split(".")), (gymnasium.__version__, floor)
    # What the package needs of that floor (the vector env's autoreset modes).
    from gymnasium.vector import AutoresetMode

    assert {m.name for m in AutoresetMode} >= {"NEXT_STEP", "SAME_STEP", "DISABLED"}


def test_first_unseeded_reset_draws_from_entropy_and_agrees_with_np_random(task_id):
    a, b = make_raw(task_id), make_raw(task_id)
    _, info_a = a.reset()
    _, info_b = b.reset()
    assert info_a["episode_seed"] != info_b["episode_seed"], "two fresh envs share a seed"
    assert a.np_random_seed == info_a["episode_seed"]
    assert b.np_random_seed == info_b["episode_seed"]
    # np_random is seeded with the same seed as the native stream.
    probe = make_raw(task_id)
    probe.reset(seed=info_a["episode_seed"])
    assert probe.np_random.random() == a.np_random.random()
    # The following unseeded resets continue the stream reproducibly.
    _, again = a.reset()
    _, again_probe = probe.reset()
    assert again["episode_seed"] == again_probe["episode_seed"] != info_a["episode_seed"]


def test_a_lazily_drawn_np_random_seeds_the_native_stream_too():
    env = make_raw(FIELD)
    env.np_random.random()  # np_random is created from entropy before any reset
    _, info = env.reset()
    assert env.np_random_seed == info["episode_seed"]


def test_sync_vector_env_without_a_seed_gives_each_copy_its_own_noise():
    envs = gymnasium.make_vec(FIELD, num_envs=3, vectorization_mode="sync")
    _, infos = envs.reset()
    assert len(set(infos["episode_seed"].tolist())) == 3
    envs.close()


def test_clip_actions_clips_and_the_default_still_rejects():
    strict = make_raw(FIELD)
    clipped = make_raw(FIELD, clip_actions=True)
    reference = make_raw(FIELD)
    for env in (strict, clipped, reference):
        env.reset(seed=3)
    with pytest.raises(swarmslam.InvalidAction, match="clip_actions"):
        strict.step(np.array([1.5, 0.0]))
    got = clipped.step(np.array([4.0, -2.5]))
    want = reference.step(np.array([1.0, -1.0]))
    for k in got[0]:
        np.testing.assert_array_equal(got[0][k], want[0][k])
    assert got[1:4] == want[1:4]
    with pytest.raises(swarmslam.InvalidAction):
        clipped.step(np.array([np.nan, 0.0]))
    with pytest.raises(TypeError, match="clip_actions"):
        make_raw(FIELD, clip_actions="yes")


def test_clip_actions_in_the_vector_env():
    envs = swarmslam.LandmarkFieldVectorEnv(num_envs=2, clip_actions=True)
    envs.reset(seed=0)
    envs.step(np.array([[3.0, 0.0], [-7.0, 1.0]]))
    strict = swarmslam.LandmarkFieldVectorEnv(num_envs=2)
    strict.reset(seed=0)
    with pytest.raises(swarmslam.InvalidAction):
        strict.step(np.array([[3.0, 0.0], [0.0, 0.0]]))
    envs.close()
    strict.close()


def test_is_success_mirrors_success(task_id):
    env = make_raw(task_id)
    _, info = env.reset(seed=0)
    assert info["is_success"] is info["success"] is False
    *_, info = env.step(env.action_space.sample())
    assert info["is_success"] == info["success"]
    envs = gymnasium.make_vec(task_id, num_envs=2, vectorization_mode="vector_entry_point")
    _, infos = envs.reset(seed=0)
    np.testing.assert_array_equal(infos["is_success"], infos["success"])
    assert infos["_is_success"].all()
    envs.close()


def test_reward_thresholds_are_registered_where_the_task_defines_one():
    for task in swarmslam.registered_tasks():
        spec = gymnasium.spec(task.id)
        assert spec.reward_threshold == task.reward_threshold
        # Scenario-v0: any scenario; the active-SLAM tasks: the return depends on the
        # uncertainty reached, so no solved figure exists.
        if task.id in ("swarmslam/Scenario-v0", "swarmslam/ActiveSLAM-v0",
                       "swarmslam/ActiveSLAMDistrict-v0"):
            assert spec.reward_threshold is None
        else:
            assert spec.reward_threshold is not None and spec.reward_threshold > 0


def rollout(env, actions):
    out = []
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append((obs, r, term, trunc, info["true_pose"].tolist(), info["episode_seed"]))
        if term or trunc:
            break
    return out


def assert_same_rollouts(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        for k in x[0]:
            np.testing.assert_array_equal(x[0][k], y[0][k])
        assert x[1:] == y[1:]


@pytest.mark.parametrize("how", ["pickle", "deepcopy"])
def test_pickled_and_copied_envs_continue_bit_for_bit(task_id, how):
    env = gymnasium.make(task_id, clip_actions=True)
    env.reset(seed=11)
    rng = np.random.default_rng(0)
    rollout(env, rng.uniform(-1.2, 1.2, (7, 2)))
    clone = pickle.loads(pickle.dumps(env)) if how == "pickle" else copy.deepcopy(env)
    assert clone.unwrapped is not env.unwrapped
    assert clone.unwrapped.np_random_seed == env.unwrapped.np_random_seed
    assert clone.unwrapped.np_random.random() == env.unwrapped.np_random.random()
    ahead = rng.uniform(-1, 1, (10, 2))
    assert_same_rollouts(rollout(clone, ahead), rollout(env, ahead))
    # The seed stream goes on identically: the next unseeded episodes match.
    assert clone.reset()[1]["episode_seed"] == env.reset()[1]["episode_seed"]


def test_an_unreset_env_pickles_and_keeps_its_entropy_rule():
    env = make_raw(FIELD)
    clone = pickle.loads(pickle.dumps(env))
    _, a = env.reset()
    _, b = clone.reset()
    assert a["episode_seed"] != b["episode_seed"]


def test_make_vec_async_steps_in_subprocesses():
    envs = gymnasium.make_vec(FIELD, num_envs=2, vectorization_mode="async")
    try:
        obs, infos = envs.reset(seed=5)
        assert obs in envs.observation_space
        assert infos["episode_seed"].tolist() == [5, 6]
        obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
        assert obs in envs.observation_space
        assert rewards.shape == (2,) and infos["steps"].tolist() == [1, 1]
    finally:
        envs.close()


def test_a_failed_first_reset_keeps_the_entropy_rule():
    envs = [make_raw(FIELD) for _ in range(2)]
    for env in envs:
        with pytest.raises(swarmslam.InvalidArgument):
            env.reset(options={"start": (1e6, 0.0, 0.0)})
    seeds = [env.reset()[1]["episode_seed"] for env in envs]
    assert seeds[0] != seeds[1]
    assert [env.np_random_seed for env in envs] == seeds
