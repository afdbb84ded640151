"""The Stable-Baselines3 VecEnv adapter (swarmslam.sb3) against SB3's own reference VecEnv.

SB3's ``check_env`` takes a single ``gymnasium.Env`` only, so it runs on the single env; the
adapter itself is held to ``DummyVecEnv`` over single envs (SB3's in-process reference
implementation of the VecEnv contract): the same observations, rewards, dones, infos,
``terminal_observation`` and ``reset_infos`` step for step, across truncations and terminations.
Every test but the first two skips without SB3 (CI does not install it).
"""

from __future__ import annotations

import subprocess
import sys
import warnings

import gymnasium
import numpy as np
import pytest

from conftest import PYTHON_DIR

FIELD = "swarmslam/LandmarkField-v0"
LIMIT = 5


@pytest.fixture
def sb3():
    return pytest.importorskip("stable_baselines3")


def run_python(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        env={"PYTHONPATH": str(PYTHON_DIR / "python"), "PATH": ""},
    )


def test_import_swarmslam_does_not_import_sb3_or_torch():
    done = run_python(
        "import sys, swarmslam; "
        "print(sorted(m for m in ('stable_baselines3', 'torch', 'swarmslam.sb3') "
        "if m in sys.modules))"
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_the_adapter_without_sb3_says_how_to_install_it():
    # sys.modules[name] = None makes `import name` raise ImportError, as if it were absent.
    done = run_python(
        "import sys; sys.modules['stable_baselines3'] = None\n"
        "try:\n    import swarmslam.sb3\nexcept ImportError as e:\n    print(e)\n"
    )
    assert done.returncode == 0, done.stderr
    assert "pip install 'swarmslam[sb3]'" in done.stdout


def make_pair(task: str, n: int, **kwargs):
    """The adapter and SB3's DummyVecEnv over ``n`` single envs, with the same arguments."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from swarmslam.sb3 import make_sb3_vec_env

    ours = make_sb3_vec_env(task, n, **kwargs)
    ref = DummyVecEnv([lambda: gymnasium.make(task, **kwargs) for _ in range(n)])
    return ours, ref


def assert_obs_equal(a, b):
    if isinstance(a, dict):
        assert list(a) == list(b)
        for k in a:
            assert a[k].dtype == b[k].dtype, k
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
    else:
        assert a.dtype == b.dtype
        np.testing.assert_array_equal(a, b)


def assert_info_equal(a: dict, b: dict):
    assert sorted(a) == sorted(b)
    for k in a:
        if k == "terminal_observation":
            assert_obs_equal(a[k], b[k])
        elif isinstance(a[k], np.ndarray):
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
        else:
            assert type(a[k]) is type(b[k]) and a[k] == b[k], (k, a[k], b[k])


def compare(ours, ref, actions) -> tuple[int, int]:
    """Step both with the same actions; the counts of truncations and terminations seen."""
    truncations = terminations = 0
    for act in actions:
        got, want = ours.step(act), ref.step(act)
        assert_obs_equal(got[0], want[0])
        for g, w in zip(got[1:3], want[1:3], strict=True):
            assert g.dtype == w.dtype and g.shape == w.shape
            np.testing.assert_array_equal(g, w)
        for i in range(ours.num_envs):
            assert_info_equal(got[3][i], want[3][i])
            assert_info_equal(ours.reset_infos[i], ref.reset_infos[i])
            if got[2][i]:
                truncated = got[3][i]["TimeLimit.truncated"]
                truncations += truncated
                terminations += not truncated
    return truncations, terminations


def test_sb3_check_env_passes_on_the_single_env(sb3, task_id):
    from stable_baselines3.common.env_checker import check_env

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gymnasium.make(task_id)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, warn=True)
    env.close()
    # Its only advice: matrix-shaped fields (estimate_cov, targets) are not 1-D vectors, which
    # MultiInputPolicy handles (its extractor flattens every field).
    for w in caught:
        assert "unconventional shape" in str(w.message), w.message


@pytest.mark.parametrize("flatten", [False, True])
def test_the_adapter_equals_dummy_vec_env_across_truncations(sb3, task_id, flatten):
    ours, ref = make_pair(task_id, 3, max_episode_steps=LIMIT, flatten=flatten)
    assert ours.observation_space == ref.observation_space
    assert ours.action_space == ref.action_space
    assert ours.seed(21) == ref.seed(21) == [21, 22, 23]
    assert_obs_equal(ours.reset(), ref.reset())
    for i in range(3):
        assert_info_equal(ours.reset_infos[i], ref.reset_infos[i])
    actions = np.random.default_rng(0).uniform(-1, 1, (3 * LIMIT + 2, 3, 2)).astype(np.float32)
    truncations, terminations = compare(ours, ref, actions)
    assert truncations == 3 * 3 and terminations == 0
    ours.close()
    ref.close()


def test_terminations_report_the_terminal_observation_and_no_time_limit(sb3):
    # A reach radius covering the whole field ends every episode on its first step (success).
    ours, ref = make_pair(FIELD, 2, reach_radius=1e4)
    ours.seed(3)
    ref.seed(3)
    assert_obs_equal(ours.reset(), ref.reset())
    act = np.zeros((2, 2), dtype=np.float32)
    obs, rewards, dones, infos = ours.step(act)
    ref.step(act)
    assert dones.all()
    for i in range(2):
        assert infos[i]["success"] is True and infos[i]["TimeLimit.truncated"] is False
        terminal = infos[i]["terminal_observation"]
        assert ours.observation_space.contains(terminal)
        # The returned observation is the next episode's first one.
        assert (obs["targets"][i][:, 2] == 0).all() and (terminal["targets"][:, 2] == 1).all()
        assert ours.reset_infos[i]["steps"] == 0
    ours.reset()
    ref.reset()
    assert compare(ours, ref, [act] * 3) == (0, 2 * 3)


def test_shapes_dtypes_and_spaces(sb3):
    from swarmslam.sb3 import make_sb3_vec_env

    n = 4
    venv = make_sb3_vec_env(FIELD, n)
    obs = venv.reset()
    space = venv.observation_space
    assert isinstance(space, gymnasium.spaces.Dict)
    assert list(obs) == list(space.spaces)
    for k, sub in space.spaces.items():
        assert obs[k].shape == (n, *sub.shape) and obs[k].dtype == np.float32
        assert all(sub.contains(row) for row in obs[k])
    obs, rewards, dones, infos = venv.step(np.zeros((n, 2), dtype=np.float32))
    assert rewards.shape == (n,) and rewards.dtype == np.float32
    assert dones.shape == (n,) and dones.dtype == np.bool_
    assert isinstance(infos, list) and len(infos) == n
    assert all(isinstance(i["TimeLimit.truncated"], bool) for i in infos)
    assert venv.get_attr("observation_space") == [space] * n
    assert venv.get_attr("action_space", indices=[1]) == [venv.action_space]
    venv.close()


def test_seeding_is_deterministic_and_each_seed_is_used_once(sb3):
    from swarmslam.sb3 import make_sb3_vec_env

    actions = np.random.default_rng(5).uniform(-1, 1, (30, 2, 2)).astype(np.float32)

    def rollout(seed):
        venv = make_sb3_vec_env(FIELD, 2, max_episode_steps=12)
        if seed is not None:
            venv.seed(seed)
        first = venv.reset()
        out = [first["estimate_pose"]]
        out += [venv.step(a)[0]["estimate_pose"] for a in actions]
        again = venv.reset()["estimate_pose"]  # no seed(): each sub-env continues its stream
        venv.close()
        return np.stack(out), again, first["estimate_pose"]

    a, a_again, _ = rollout(7)
    b, b_again, _ = rollout(7)
    c, _, _ = rollout(8)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a_again, b_again)
    assert not np.array_equal(a, c)
    # Unseeded adapters draw from entropy: two of them differ.
    d, _, _ = rollout(None)
    e, _, _ = rollout(None)
    assert not np.array_equal(d, e)


def test_per_env_options_match_dummy_vec_env(sb3):
    ours, ref = make_pair(FIELD, 3, max_episode_steps=LIMIT)
    options = [{"randomize": True}, {}, {"start": [5.0, 5.0, 90.0]}]
    for venv in (ours, ref):
        venv.seed(11)
        venv.set_options(options)
    assert_obs_equal(ours.reset(), ref.reset())
    for i in range(3):
        assert_info_equal(ours.reset_infos[i], ref.reset_infos[i])
    assert ours.reset_infos[0]["true_pose"][:2].tolist() != [0.0, 0.0]
    assert ours.reset_infos[2]["true_pose"][:2].tolist() == [5.0, 5.0]
    # Options, like seeds, apply to one reset only.
    for venv in (ours, ref):
        venv.seed(11)
    assert_obs_equal(ours.reset(), ref.reset())
    assert ours.reset_infos[2]["true_pose"][:2].tolist() == [0.0, 0.0]
    # The same options for all: one native reset.
    for venv in (ours, ref):
        venv.set_options({"randomize": True})
    assert_obs_equal(ours.reset(), ref.reset())
    compare(ours, ref, np.zeros((LIMIT + 1, 3, 2), dtype=np.float32))


def test_vec_check_nan_and_vec_monitor_wrap_the_adapter(sb3):
    from stable_baselines3.common.vec_env import VecCheckNan, VecMonitor

    from swarmslam.sb3 import make_sb3_vec_env

    venv = VecMonitor(VecCheckNan(make_sb3_vec_env(FIELD, 2, max_episode_steps=LIMIT)))
    venv.seed(0)
    venv.reset()
    rng = np.random.default_rng(1)
    episodes = []
    for _ in range(LIMIT):
        *_, dones, infos = venv.step(rng.uniform(-1, 1, (2, 2)).astype(np.float32))
        episodes += [info["episode"] for info in infos if "episode" in info]
    assert dones.all() and len(episodes) == 2
    assert all(ep["l"] == LIMIT for ep in episodes)
    venv.close()


def test_the_adapter_refuses_other_autoreset_modes():
    pytest.importorskip("stable_baselines3")
    from swarmslam.sb3 import SB3VecEnv

    envs = gymnasium.make_vec(FIELD, num_envs=2, vectorization_mode="vector_entry_point")
    with pytest.raises(ValueError, match="SAME_STEP"):
        SB3VecEnv(envs)
    with pytest.raises(TypeError, match="VectorEnv"):
        SB3VecEnv(gymnasium.make(FIELD))
    envs.close()


def test_attributes_methods_and_wrappers(sb3):
    from stable_baselines3.common.monitor import Monitor

    from swarmslam.sb3 import make_sb3_vec_env

    venv = make_sb3_vec_env(FIELD, 3)
    assert venv.get_attr("task") == [FIELD.split("/")[1]] * 3
    assert venv.get_attr("num_envs", indices=2) == [3]
    assert venv.has_attr("task") and not venv.has_attr("no_such_attribute")
    with pytest.raises(IndexError):
        venv.get_attr("task", indices=[3])
    venv.set_attr("copy", False)
    assert venv.get_attr("copy") == [False] * 3
    with pytest.raises(ValueError, match="indices=None"):
        venv.set_attr("copy", True, indices=[0])
    assert venv.env_is_wrapped(Monitor) == [False] * 3
    assert venv.env_method("__repr__", indices=[0, 1]) == [repr(venv.venv)] * 2
    with pytest.raises(RuntimeError, match="step_async"):
        venv.step_wait()
    venv.close()


def test_render_tiles_one_frame_per_sub_env(sb3):
    from swarmslam.sb3 import make_sb3_vec_env

    venv = make_sb3_vec_env(FIELD, 2, render_mode="rgb_array", render_size=(64, 48))
    assert venv.render_mode == "rgb_array"
    venv.reset()
    frames = venv.get_images()
    assert len(frames) == 2 and all(f.shape == (48, 64, 3) for f in frames)
    assert venv.render().shape == (2 * 48, 64, 3)  # SB3 tiles them in a 2 × 1 grid
    venv.close()
    plain = make_sb3_vec_env(FIELD, 2)
    assert plain.render_mode is None and plain.get_images() == [None, None]
    plain.close()


def test_ppo_learns_for_a_few_hundred_steps(sb3):
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor

    from swarmslam.sb3 import make_sb3_vec_env

    torch.set_num_threads(1)
    venv = VecMonitor(make_sb3_vec_env(FIELD, 4, max_episode_steps=50))
    model = PPO("MultiInputPolicy", venv, n_steps=64, batch_size=64, n_epochs=2, seed=0)
    model.learn(total_timesteps=512)
    assert model.num_timesteps == 512
    # Rollouts crossed episode ends (50-step episodes) and VecMonitor reported them to PPO.
    assert len(model.ep_info_buffer) >= 4
    obs = venv.reset()
    actions, _ = model.predict(obs, deterministic=True)
    assert actions.shape == (4, 2) and venv.action_space.contains(actions[0])
    venv.close()
