"""Bad input raises a clear Python exception (issue 4 §5), never a crash or a Rust panic."""

from __future__ import annotations

import gymnasium
import gymnasium.error
import numpy as np
import pytest

import swarmslam
from conftest import make_raw

LANDMARK = "swarmslam/LandmarkField-v0"


@pytest.fixture
def env():
    e = make_raw(LANDMARK)
    e.reset(seed=0)
    return e


@pytest.mark.parametrize(
    "action",
    [[np.nan, 0.0], [0.0, np.inf], [1.5, 0.0], [0.0, -1.01], [-np.inf, np.nan]],
)
def test_nan_and_out_of_range_actions_are_value_errors(env, action):
    with pytest.raises(swarmslam.InvalidAction, match="action") as info:
        env.step(np.array(action))
    assert isinstance(info.value, ValueError)
    assert "panicked" not in str(info.value)
    env.step(np.array([1.0 + 1e-7, -1.0]))  # within the tolerance, and the env still works


@pytest.mark.parametrize("action", [[0.0], [0.0, 0.0, 0.0], [[0.0, 0.0]], 0.5, []])
def test_wrong_shapes_are_value_errors(env, action):
    with pytest.raises(ValueError, match="shape"):
        env.step(action)


@pytest.mark.parametrize("action", ["go", None, {"v": 1}, [0.0, "x"], np.array([True, False])])
def test_wrong_types_are_type_errors(env, action):
    with pytest.raises(TypeError, match="numeric"):
        env.step(action)


def test_lists_and_other_dtypes_are_accepted(env):
    env.step([0.5, -0.5])
    env.step(np.array([1, 0], dtype=np.int32))
    env.step(np.array([0.25, 0.25], dtype=np.float32))
    env.step(np.array([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]])[:, 1])  # non-contiguous view


def test_step_before_reset_raises_reset_needed():
    raw = make_raw(LANDMARK)
    with pytest.raises(swarmslam.ResetNeeded) as info:
        raw.step(np.zeros(2))
    assert isinstance(info.value, gymnasium.error.ResetNeeded)
    # Through gymnasium.make, Gymnasium's OrderEnforcing raises its own ResetNeeded first:
    # catching gymnasium.error.ResetNeeded covers both.
    with pytest.raises(gymnasium.error.ResetNeeded):
        gymnasium.make(LANDMARK).step(np.zeros(2))


def test_step_after_the_episode_ended_raises_reset_needed():
    raw = swarmslam.LandmarkFieldEnv(max_episode_steps=2)
    raw.reset(seed=0)
    raw.step(np.zeros(2))
    *_, truncated, _ = raw.step(np.zeros(2))
    assert truncated
    with pytest.raises(swarmslam.ResetNeeded):
        raw.step(np.zeros(2))


def test_unknown_scenario_key_through_make_kwargs():
    with pytest.raises(swarmslam.ScenarioError, match="lidar.bogus|bogus") as info:
        gymnasium.make(LANDMARK, overrides={"sensors.landmarks.bogus": 1})
    assert isinstance(info.value, ValueError)


def test_bad_scenario_value_through_make_kwargs():
    with pytest.raises(swarmslam.ScenarioError, match="sigma_r"):
        gymnasium.make(LANDMARK, overrides={"sensors.landmarks.sigma_r": -1.0})


def test_override_values_without_toml_form_are_type_errors():
    with pytest.raises(TypeError, match="sensors.landmarks.sigma_r"):
        gymnasium.make(LANDMARK, overrides={"sensors.landmarks.sigma_r": None})
    with pytest.raises(TypeError, match="mapping"):
        gymnasium.make(LANDMARK, overrides=[("a", 1)])


def test_missing_scenario_file(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(swarmslam.ScenarioNotFoundError) as info:
        gymnasium.make("swarmslam/Scenario-v0", scenario=missing)
    assert isinstance(info.value, FileNotFoundError)
    assert info.value.errno == 2 and info.value.filename == str(missing)
    with pytest.raises(FileNotFoundError):
        swarmslam.run_scenario(missing)


def test_unparsable_scenario_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("schema_version = 1\n[world\n")
    with pytest.raises(swarmslam.ScenarioError, match="bad.toml:2"):
        gymnasium.make("swarmslam/Scenario-v0", scenario=bad)


def test_other_bad_arguments():
    with pytest.raises(swarmslam.InvalidArgument, match="no estimator"):
        gymnasium.make(LANDMARK, estimator="kalman")
    with pytest.raises(swarmslam.InvalidArgument, match="parameter"):
        gymnasium.make(LANDMARK, params={"not_a_param": 1.0})
    with pytest.raises(TypeError):
        gymnasium.make(LANDMARK, scenario=42)
    with pytest.raises(ValueError, match="render_size"):
        gymnasium.make(LANDMARK, render_size=(0, 10))
    with pytest.raises(swarmslam.InvalidArgument, match="render_mode"):
        swarmslam.LandmarkFieldEnv(render_mode="ansi")
    env = make_raw(LANDMARK)
    with pytest.raises(swarmslam.InvalidArgument, match="seed"):
        env.reset(seed=2**64)
    with pytest.raises(TypeError, match="seed"):
        env.reset(seed=1.5)
    with pytest.raises(swarmslam.InvalidArgument, match="reset option `begin`"):
        env.reset(options={"begin": 1})
    with pytest.raises(TypeError, match="start"):
        env.reset(options={"start": 1})


def test_vector_env_bad_input():
    envs = gymnasium.make_vec(LANDMARK, num_envs=2, vectorization_mode="vector_entry_point")
    with pytest.raises(swarmslam.ResetNeeded):
        envs.step(np.zeros((2, 2)))
    envs.reset(seed=0)
    with pytest.raises(swarmslam.InvalidAction, match="sub-env 1"):
        envs.step(np.array([[0.0, 0.0], [0.0, np.nan]]))
    with pytest.raises(ValueError, match="shape"):
        envs.step(np.zeros((3, 2)))
    with pytest.raises(TypeError, match="numeric"):
        envs.step([["a", "b"], ["c", "d"]])
    with pytest.raises(swarmslam.InvalidArgument, match="num_envs"):
        gymnasium.make_vec(LANDMARK, num_envs=0, vectorization_mode="vector_entry_point")
    envs.step(np.zeros((2, 2)))  # still usable after the errors


def test_native_buffers_are_checked_too():
    native = swarmslam._swarmslam.Env("LandmarkField-v0")
    with pytest.raises(ValueError, match="elements"):
        native.reset_into(0, np.zeros(3, dtype=np.float32))
    obs = np.zeros(native.flat_len, dtype=np.float32)
    native.reset_into(0, obs)
    with pytest.raises(ValueError, match="shape"):
        native.step_into(np.zeros(3), obs)
    with pytest.raises(ValueError, match="contiguous"):
        native.step_into(np.zeros(2), np.zeros(2 * native.flat_len, dtype=np.float32)[::2])
    with pytest.raises(TypeError, match="float64 or float32"):
        native.step(np.zeros(2, dtype=np.int64))
    with pytest.raises(TypeError, match="float64 or float32"):
        native.step([0.0, 0.0])
    with pytest.raises(TypeError):
        native.step_into(np.zeros(2), np.zeros(native.flat_len, dtype=np.float64))
    # Strided float arrays are read where they lie: the same step as a contiguous action.
    twin = swarmslam._swarmslam.Env("LandmarkField-v0")
    native.reset_into(3, obs)
    twin.reset(3)
    strided = np.array([0.5, 9.0, -0.25, 9.0], dtype=np.float32)[::2]
    r1 = native.step_into(strided, obs)
    flat, r2, *_ = twin.step(np.array([0.5, -0.25]), flatten=True)
    np.testing.assert_array_equal(obs, flat)
    assert r1[0] == r2
    with pytest.raises(swarmslam.InvalidArgument, match="unknown task"):
        swarmslam._swarmslam.Env("CartPole-v1")


def test_task_parameters_as_keywords_or_params():
    a = gymnasium.make(LANDMARK, collision_penalty=3.0).unwrapped
    b = gymnasium.make(LANDMARK, params={"collision_penalty": 3.0}).unwrapped
    a.reset(seed=1)
    b.reset(seed=1)
    for _ in range(5):
        assert a.step(np.array([1.0, 0.3]))[1] == b.step(np.array([1.0, 0.3]))[1]
    with pytest.raises(TypeError, match="unexpected keyword argument 'colision_penalty'"):
        gymnasium.make(LANDMARK, colision_penalty=3.0)
    with pytest.raises(TypeError, match="both"):
        gymnasium.make(LANDMARK, params={"step_cost": 0.1}, step_cost=0.2)
    with pytest.raises(swarmslam.InvalidArgument, match="reach_radius"):
        gymnasium.make(LANDMARK, reach_radius=-1.0)
    envs = gymnasium.make_vec(
        LANDMARK, num_envs=2, vectorization_mode="vector_entry_point", step_cost=0.5
    )
    envs.reset(seed=0)
    _, rewards, *_ = envs.step(np.zeros((2, 2)))
    single = gymnasium.make(LANDMARK, step_cost=0.5).unwrapped
    single.reset(seed=0)
    assert rewards[0] == single.step(np.zeros(2))[1]


ALLOWED = (swarmslam.SwarmslamError, ValueError, TypeError, OverflowError)

WEIRD_VALUES = [
    None,
    -1,
    0,
    2**63,
    -(2**63) - 1,
    1e308,
    float("nan"),
    float("-inf"),
    "",
    "🙂",
    [],
    [[1, [2, [3]]]],
    {"a": {"b": [1.5, "x"]}},
    (1, 2),
    True,
    np.int64(7),
    np.float32(0.5),
    b"bytes",
    object(),
]

WEIRD_KEYS = [
    "sensors.landmarks.sigma_r",
    "robot.kind",
    "estimators.0.kind",
    "estimators.7.particles",
    "estimators[0]",
    "world.landmarks.0.1",
    "timing.dt_controls",
    "a..b",
    "",
    "[0]",
    "seed",
    "trials",
    "world",
]


def raises_cleanly(fn):
    """Call fn; it may succeed or raise an allowed exception, never anything else (a panic)."""
    try:
        fn()
    except ALLOWED:
        pass
    except BaseException as e:  # pyo3's PanicException derives from BaseException
        pytest.fail(f"{type(e).__module__}.{type(e).__name__}: {e}")


def test_no_override_makes_a_panic():
    for key in WEIRD_KEYS:
        for value in WEIRD_VALUES:
            overrides = {key: value}
            raises_cleanly(lambda o=overrides: gymnasium.make(LANDMARK, overrides=o).reset(seed=0))


def test_no_action_makes_a_panic(env):
    rng = np.random.default_rng(0)
    candidates = [
        *WEIRD_VALUES,
        np.array([5e-324, -0.0]),
        np.array([1.0 + 1e-6, -1.0 - 1e-6]),
        np.array([1.0 + 2e-6, 0.0]),
        np.full((2,), np.nan, dtype=np.float32),
        np.zeros((2, 1)),
        np.zeros((0,)),
        np.array(["1", "2"]),
        np.array([1 + 2j, 0]),
        np.array([object(), object()]),
        *(rng.normal(0, 3, 2) for _ in range(50)),
    ]
    for action in candidates:
        raises_cleanly(lambda a=action: env.step(a))
    env.reset(seed=0)
    env.step(np.zeros(2))
