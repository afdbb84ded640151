"""The native vector env's autoreset modes, masked resets, arbitrary seed lists, unseeded
resets and its worker threads (shared between vector envs, joined on close)."""

from __future__ import annotations

import os
import subprocess
import sys

import gymnasium
import numpy as np
import pytest
from gymnasium.envs.registration import load_env_creator
from gymnasium.vector import AutoresetMode

import swarmslam

FIELD = "swarmslam/LandmarkField-v0"
LIMIT = 4


def make_vec(n, **kwargs):
    return gymnasium.make_vec(
        FIELD,
        num_envs=n,
        vectorization_mode="vector_entry_point",
        max_episode_steps=LIMIT,
        **kwargs,
    )


def single(**kwargs):
    return load_env_creator(gymnasium.spec(FIELD).entry_point)(max_episode_steps=LIMIT, **kwargs)


def rows(obs, i):
    return {k: v[i] for k, v in obs.items()}


def assert_obs_equal(a, b):
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])


@pytest.mark.parametrize("mode", [AutoresetMode.SAME_STEP, "SAME_STEP", "SameStep"])
def test_same_step_resets_within_the_step_and_reports_the_final_obs(mode):
    envs = make_vec(2, autoreset_mode=mode)
    assert envs.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    ref = [single(), single()]
    envs.reset(seed=[40, 9])
    for env, s in zip(ref, [40, 9], strict=True):
        env.reset(seed=s)
    action = np.array([[0.5, 0.1], [0.2, -0.3]])
    for k in range(LIMIT):
        obs, rewards, terminated, truncated, infos = envs.step(action)
        outs = [env.step(action[i]) for i, env in enumerate(ref)]
        for i, (o, r, term, trunc, _) in enumerate(outs):
            assert rewards[i] == r and terminated[i] == term and truncated[i] == trunc
        if k < LIMIT - 1:
            assert "final_obs" not in infos
            for i, out in enumerate(outs):
                assert_obs_equal(rows(obs, i), out[0])
    # The last step truncated both episodes: final_obs holds the truncated observations, the
    # returned obs the reset ones (each sub-env continuing its own seed stream).
    assert truncated.all() and infos["_final_obs"].all() and infos["_final_info"].all()
    for i, out in enumerate(outs):
        assert_obs_equal(rows(infos["final_obs"], i), out[0])
        assert infos["final_info"]["steps"][i] == LIMIT
        first, info = ref[i].reset()
        assert_obs_equal(rows(obs, i), first)
        assert infos["episode_seed"][i] == info["episode_seed"]
    envs.close()


def test_disabled_needs_a_masked_reset():
    envs = make_vec(3, autoreset_mode=AutoresetMode.DISABLED)
    obs0, _ = envs.reset(seed=[7, 100, 3])
    act = np.zeros((3, 2))
    for _ in range(LIMIT):
        obs, _, _, truncated, _ = envs.step(act)
    assert truncated.all()
    with pytest.raises(swarmslam.ResetNeeded):
        envs.step(act)
    mask = np.array([True, False, True])
    last = obs
    obs, infos = envs.reset(seed=[7, None, 3], options={"reset_mask": mask})
    assert_obs_equal(rows(obs, 0), rows(obs0, 0))
    assert_obs_equal(rows(obs, 2), rows(obs0, 2))
    assert_obs_equal(rows(obs, 1), rows(last, 1))  # left as it was
    assert infos["steps"].tolist() == [0, LIMIT, 0]
    with pytest.raises(swarmslam.ResetNeeded):
        envs.step(act)  # sub-env 1 still ended
    envs.reset(options={"reset_mask": ~mask})
    envs.step(act)
    for bad, err in [
        (np.array([True, False]), ValueError),
        (np.zeros(3, dtype=bool), ValueError),
        (np.array([1, 0, 1]), TypeError),
        ([True, False, True], TypeError),
    ]:
        with pytest.raises(err):
            envs.reset(options={"reset_mask": bad})
    with pytest.raises(swarmslam.InvalidArgument, match="begin"):
        envs.reset(options={"reset_mask": mask, "begin": 1})
    envs.close()


def test_arbitrary_seed_lists_match_single_envs():
    seeds = [12, 5, 2**64 - 1]
    envs = make_vec(3)
    obs, infos = envs.reset(seed=seeds)
    assert infos["episode_seed"].tolist() == seeds
    for i, s in enumerate(seeds):
        first, _ = single().reset(seed=s)
        assert_obs_equal(rows(obs, i), first)
    with pytest.raises(swarmslam.InvalidArgument, match="3 seeds"):
        envs.reset(seed=[1, 2])
    with pytest.raises(TypeError):
        envs.reset(seed=[1, "2", 3])
    envs.close()


def test_unseeded_vector_reset_draws_entropy_with_per_env_offsets():
    a, b = make_vec(3), make_vec(3)
    _, ia = a.reset()
    _, ib = b.reset()
    sa, sb = ia["episode_seed"].tolist(), ib["episode_seed"].tolist()
    assert sa[0] != sb[0]
    assert sa == [(sa[0] + i) % 2**64 for i in range(3)]
    assert a.unwrapped.np_random_seed == sa[0]
    # Later unseeded resets continue each sub-env's stream.
    _, again = a.reset()
    ref = single()
    ref.reset(seed=sa[1])
    assert again["episode_seed"][1] == ref.reset()[1]["episode_seed"]
    a.close()
    b.close()


#: Run in a fresh interpreter, so that no vector env of another test holds the workers.
THREADS_SCRIPT = """
import os
from pathlib import Path

import numpy as np

import swarmslam


def pool_threads():
    tasks = Path("/proc/self/task")
    return sum(1 for t in tasks.iterdir() if (t / "comm").read_text().startswith("swarmslam-vec"))


assert pool_threads() == 0
first = swarmslam.LandmarkFieldVectorEnv(num_envs=4)
alone = pool_threads()
if (os.cpu_count() or 1) >= 2:
    assert alone >= 1, "a 4-env vector env on a multi-core machine has workers"
more = [swarmslam.LandmarkFieldVectorEnv(num_envs=4) for _ in range(2)]
for e in (first, *more):
    e.reset(seed=0)
    e.step(np.zeros((4, 2)))
assert pool_threads() == alone, ("three vector envs, one set of workers", pool_threads(), alone)
first.close()
more[0].close()
assert pool_threads() == alone, "another vector env still uses the workers"
more[1].close()
assert pool_threads() == 0, "closing the last vector env joins the workers"
more[1].step(np.zeros((4, 2)))  # a closed env still steps, on the calling thread
assert pool_threads() == 0
print("ok", alone)
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="counts threads in /proc")
def test_vector_envs_share_one_set_of_workers_and_close_joins_them():
    env = {k: v for k, v in os.environ.items() if k != "RAYON_NUM_THREADS"}
    done = subprocess.run(
        [sys.executable, "-c", THREADS_SCRIPT], capture_output=True, text=True, env=env, timeout=300
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.startswith("ok")
