"""reset(options={...}): start, leak, wind, targets, the landmark layout and randomize, checked like
scenario values;
PipelineDistrict's default reward from the sensed methane, its true-distance term off."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import swarmslam
from conftest import make_raw

FIELD = "swarmslam/LandmarkField-v0"
DISTRICT = "swarmslam/PipelineDistrict-v0"
TANK = "swarmslam/TransformerTank-v0"
ACTIVE = "swarmslam/ActiveSLAM-v0"


def same_obs(a, b):
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def run(env, seed, options=None, steps=5):
    obs, info = env.reset(seed=seed, options=options)
    trace = [(obs, info["true_pose"].tolist())]
    for _ in range(steps):
        obs, r, *_, info = env.step(np.array([0.4, 0.2]))
        trace.append((obs, r, info["true_pose"].tolist()))
    return trace


def same_trace(a, b):
    return len(a) == len(b) and all(
        same_obs(x[0], y[0]) and x[1:] == y[1:] for x, y in zip(a, b, strict=True)
    )


@pytest.mark.parametrize(
    ("task", "options", "overrides"),
    [
        (
            DISTRICT,
            {"start": (12.0, 10.0, 90.0)},
            {"start.position": [12.0, 10.0], "start.heading_deg": 90.0},
        ),
        (DISTRICT, {"leak_source": [10.0, 8.0]}, {"world.leak.source": [10.0, 8.0]}),
        (
            DISTRICT,
            {"wind": np.array([1.5, 45.0])},
            {"world.leak.wind_speed": 1.5, "world.leak.wind_direction_deg": 45.0},
        ),
        (
            FIELD,
            {"targets": [(15.0, 5.0), (40.0, -10.0), (60.0, 5.0), (80.0, -5.0)]},
            {"route.points": [[15.0, 5.0], [40.0, -10.0], [60.0, 5.0], [80.0, -5.0]]},
        ),
        (
            TANK,
            {"start": (0.6, 0.5, 30.0)},
            {"start.position": [0.6, 0.5], "start.heading_deg": 30.0},
        ),
        (
            ACTIVE,
            {"start": (30.0, -5.0, 45.0)},
            {"start.position": [30.0, -5.0], "start.heading_deg": 45.0},
        ),
        (
            TANK,
            {"targets": [(0.6, 2.0), (1.5, 2.0), (2.5, 2.0), (3.4, 2.0)]},
            {"world.inspection_points": [[0.6, 2.0], [1.5, 2.0], [2.5, 2.0], [3.4, 2.0]]},
        ),
        (
            ACTIVE,
            {"landmarks": np.array([[5.0, 3.0], [8.0, -4.0], [12.0, 6.0]])},
            {"world.landmarks": [[5.0, 3.0], [8.0, -4.0], [12.0, 6.0]]},
        ),
    ],
)
def test_an_option_equals_the_same_change_in_the_scenario(task, options, overrides):
    env = make_raw(task)
    changed = run(env, 4, options)
    assert same_trace(changed, run(make_raw(task, overrides=overrides), 4))
    assert not same_trace(changed, run(make_raw(task), 4)), "the option must change the episode"
    # The next reset without options is the default scenario again.
    assert same_trace(run(env, 4), run(make_raw(task), 4))


@pytest.mark.parametrize(
    ("task", "options", "error", "match"),
    [
        (DISTRICT, {"start": (500.0, 10.0, 0.0)}, swarmslam.InvalidArgument, "start"),
        (DISTRICT, {"start": (math.nan, 10.0, 0.0)}, swarmslam.InvalidArgument, "start"),
        (DISTRICT, {"start": (12.0, 10.0)}, swarmslam.InvalidArgument, "3 numbers"),
        (DISTRICT, {"start": "here"}, TypeError, "start"),
        (DISTRICT, {"wind": (-1.0, 0.0)}, swarmslam.InvalidArgument, "wind"),
        (DISTRICT, {"leak_source": (1e4, 0.0)}, swarmslam.InvalidArgument, "leak"),
        (DISTRICT, {"targets": [(1.0, 1.0)]}, swarmslam.InvalidArgument, "targets"),
        (DISTRICT, {"randomize": 1}, TypeError, "randomize"),
        (FIELD, {"wind": (1.0, 0.0)}, swarmslam.InvalidArgument, "leak"),
        (FIELD, {"targets": [(1.0, 1.0)]}, swarmslam.InvalidArgument, "4 points"),
        (FIELD, {"tragets": []}, swarmslam.InvalidArgument, "tragets"),
        (ACTIVE, {"targets": [(1.0, 1.0)]}, swarmslam.InvalidArgument, "targets"),
        (TANK, {"targets": [(0.6, 2.0)]}, swarmslam.InvalidArgument, "4 points"),
        (
            TANK,
            {"targets": [(2.0, 1.25), (1.5, 2.0), (2.5, 2.0), (3.4, 2.0)]},
            swarmslam.InvalidArgument,
            r"targets\[0\]`: \(2, 1\.25\) is inside the winding",
        ),
        (ACTIVE, {"leak_source": (1.0, 1.0)}, swarmslam.InvalidArgument, "leak"),
        (ACTIVE, {"landmarks": []}, swarmslam.InvalidArgument, "landmarks"),
        (ACTIVE, {"landmarks": [(1e4, 0.0)]}, swarmslam.InvalidArgument, "outside the world"),
        (ACTIVE, {"landmarks": [(1.0, 2.0, 3.0)]}, swarmslam.InvalidArgument, "2 numbers"),
        (ACTIVE, {"landmarks": 3}, TypeError, "landmarks"),
        (ACTIVE, {"landmark_seed": -1}, swarmslam.InvalidArgument, "landmark_seed"),
        (ACTIVE, {"landmark_seed": 2**64}, swarmslam.InvalidArgument, "landmark_seed"),
        (ACTIVE, {"landmark_seed": 1.5}, TypeError, "landmark_seed"),
        (ACTIVE, {"landmark_seed": True}, TypeError, "landmark_seed"),
        (
            ACTIVE,
            {"landmark_seed": 1, "landmarks": [(1.0, 1.0)]},
            swarmslam.InvalidArgument,
            "exclude each other",
        ),
        (DISTRICT, {"landmark_seed": 1}, swarmslam.InvalidArgument, "landmark_field"),
    ],
)
def test_bad_options_raise_value_errors_that_name_them(task, options, error, match):
    env = make_raw(task)
    env.reset(seed=1)
    with pytest.raises(error, match=match):
        env.reset(seed=2, options=options)
    if error is swarmslam.InvalidArgument:
        assert issubclass(error, ValueError)


def test_a_landmark_seed_gives_one_field_for_every_episode_seed():
    env = make_raw(ACTIVE)
    env.reset(seed=1)
    scenario = env.true_landmarks()
    assert scenario.shape == (26, 2)
    env.reset(seed=1, options={"landmark_seed": 11})
    field = env.true_landmarks()
    env.reset(seed=2, options={"landmark_seed": 11})
    assert np.array_equal(env.true_landmarks(), field)
    env.reset(seed=1, options={"landmark_seed": 12})
    assert not np.array_equal(env.true_landmarks(), field)
    assert field.shape == scenario.shape and not np.array_equal(field, scenario)
    gaps = np.linalg.norm(field[:, None, :] - field[None, :, :], axis=-1)
    assert gaps[~np.eye(len(field), dtype=bool)].min() >= 1.0
    # A copy continues on the same field.
    env.reset(seed=5, options={"landmark_seed": 11})
    env.step(np.array([0.3, 0.1]))
    copy = pickle.loads(pickle.dumps(env))
    assert np.array_equal(copy.true_landmarks(), field)


def test_randomize_draws_a_landmark_field_per_episode_seed():
    a, b = make_raw(ACTIVE), make_raw(ACTIVE)
    a.reset(seed=3, options={"randomize": True})
    b.reset(seed=3, options={"randomize": True})
    assert np.array_equal(a.true_landmarks(), b.true_landmarks())
    b.reset(seed=4, options={"randomize": True})
    assert not np.array_equal(a.true_landmarks(), b.true_landmarks())


def test_a_rejected_option_leaves_the_seed_stream_alone():
    a, b = make_raw(FIELD), make_raw(FIELD)
    a.reset(seed=3)
    b.reset(seed=3)
    with pytest.raises(swarmslam.InvalidArgument):
        a.reset(options={"start": (1e6, 0.0, 0.0)})
    assert a.reset()[1]["episode_seed"] == b.reset()[1]["episode_seed"]


def test_randomize_keeps_the_options_given():
    env = make_raw(DISTRICT)
    _, a = env.reset(seed=1, options={"randomize": True, "start": (12.0, 10.0, 90.0)})
    _, b = env.reset(seed=2, options={"randomize": True, "start": (12.0, 10.0, 90.0)})
    np.testing.assert_array_equal(a["true_pose"], b["true_pose"])


@pytest.mark.parametrize("task", [DISTRICT, FIELD, TANK, ACTIVE])
def test_randomize_draws_from_the_episode_seed(task):
    env = make_raw(task)
    starts = [env.reset(seed=s, options={"randomize": True})[1]["true_pose"] for s in (1, 2, 1)]
    default = make_raw(task).reset(seed=1)[1]["true_pose"]
    np.testing.assert_array_equal(starts[0], starts[2])
    assert not np.array_equal(starts[0], starts[1])
    assert not np.array_equal(starts[0], default)


def test_constructor_reset_options_apply_to_every_episode_and_autoreset():
    env = make_raw(DISTRICT, reset_options={"randomize": True})
    a = env.reset(seed=1)[1]["true_pose"]
    b = env.reset()[1]["true_pose"]
    assert not np.array_equal(a, b)
    clone = pickle.loads(pickle.dumps(env))
    assert clone.reset()[1]["true_pose"].tolist() == env.reset()[1]["true_pose"].tolist()
    envs = swarmslam.PipelineDistrictVectorEnv(
        num_envs=2, reset_options={"randomize": True}, max_episode_steps=2
    )
    _, infos = envs.reset(seed=[8, 8])
    np.testing.assert_array_equal(infos["true_pose"][0], infos["true_pose"][1])
    for _ in range(3):  # the NEXT_STEP autoreset of step 3 uses the constructor's options
        _, _, _, _, infos = envs.step(np.zeros((2, 2)))
    assert infos["steps"].tolist() == [0, 0]
    fixed = make_raw(DISTRICT).reset(seed=0)[1]["true_pose"]
    assert not np.array_equal(infos["true_pose"][0], fixed)
    # Options given to a vector reset apply to that reset only.
    _, infos = envs.reset(seed=[8, 9], options={"start": (12.0, 10.0, 90.0)})
    # The physical base starts on the asked heading; the tolerance would also admit
    # the kinematic truth's gait wobble.
    np.testing.assert_allclose(infos["true_pose"][:, 2], math.radians(90.0), atol=0.05)
    envs.close()


def test_district_rewards_the_sensed_concentration_without_the_true_distance():
    task = next(t for t in swarmslam.registered_tasks() if t.id == DISTRICT)
    params = {p.name: p.default for p in task.params}
    assert params["distance_weight"] == 0.0
    env = make_raw(DISTRICT, params={"collision_penalty": 0.0})
    obs, _ = env.reset(seed=2)
    prev = float(obs["methane"][0])
    seen_gas = False
    for _ in range(40):
        obs, reward, terminated, truncated, _ = env.step(np.array([1.0, 0.0]))
        m = float(obs["methane"][0])
        seen_gas |= m > 0
        want = math.log1p(m) - math.log1p(prev) - params["step_cost"]
        assert reward == pytest.approx(want, rel=1e-5, abs=1e-6)
        prev = m
        if terminated or truncated:
            break
    assert seen_gas, "the robot must walk through gas for this test to mean anything"
