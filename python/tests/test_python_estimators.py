"""Python estimators in the loop: run_scenario(..., estimators=[...]) (issue 12 §4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import swarmslam
from conftest import SMALL_FIELD


def wrap(a: float) -> float:
    """core::wrap_angle: [-π, π)."""
    if -math.pi <= a < math.pi:
        return a
    w = a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))
    return w - 2.0 * math.pi if w >= math.pi else w


class PyDeadReckoning(swarmslam.Estimator):
    """The built-in dead_reckoning's mean, in Python (bicycle model)."""

    def reset(self, context):
        self.pose = context.initial_pose
        self.wb = context.wheelbase

    def predict(self, control, dt):
        (v, g), (x, y, th) = control, self.pose
        a = g + th
        self.pose = (x + v * dt * math.cos(a), y + v * dt * math.sin(a),
                     wrap(th + v * dt * math.sin(g) / self.wb))

    def update(self, frame):
        pass

    def estimate(self):
        return self.pose


class Recorder(PyDeadReckoning):
    """Dead reckoning that records every call."""

    def __init__(self):
        self.contexts, self.predicts, self.frames, self.estimates = [], [], [], 0

    def reset(self, context):
        super().reset(context)
        self.contexts.append(context)
        self.predicts.append(0)
        self.frames.append([])

    def predict(self, control, dt):
        super().predict(control, dt)
        self.predicts[-1] += 1

    def update(self, frame):
        self.frames[-1].append(frame)

    def estimate(self):
        self.estimates += 1
        return super().estimate()


def rmse(summary, id_):
    return summary["estimators"][id_]["position_rmse_m"]["per_trial"]


def test_python_dead_reckoning_matches_the_built_in_on_the_same_frames():
    base = swarmslam.run_scenario(SMALL_FIELD, trials=2, seed=3)
    both = swarmslam.run_scenario(SMALL_FIELD, trials=2, seed=3, estimators=[PyDeadReckoning()])
    assert list(both["estimators"]) == ["dead_reckoning", "fastslam1", "py_dead_reckoning"]
    # Same frames (common random numbers): the built-in rows are unchanged and the Python copy
    # of dead reckoning reproduces the built-in's errors.
    for id_ in ("dead_reckoning", "fastslam1"):
        np.testing.assert_array_equal(rmse(both, id_), rmse(base, id_))
    np.testing.assert_allclose(
        rmse(both, "py_dead_reckoning"), rmse(both, "dead_reckoning"), rtol=1e-9
    )
    assert np.all(rmse(both, "dead_reckoning") > 0.1)


def test_callbacks_and_context():
    rec = Recorder()
    summary = swarmslam.run_scenario(SMALL_FIELD, trials=2, seed=7, estimators=[rec],
                                     records=True)
    assert [c.trial for c in rec.contexts] == [0, 1]
    assert [c.seed for c in rec.contexts] == [7, 8]
    c = rec.contexts[0]
    assert c.id == "recorder"
    assert c.initial_pose == (0.0, 0.0, 0.0)
    assert c.dt == pytest.approx(0.1)
    assert (c.motion_model, c.wheelbase) == ("bicycle", 4.0)
    assert c.control_noise["sigma_v"] == 0.3 and c.control_noise["sigma_w"] == 0.0524
    assert c.landmark_sensor["max_range"] == 30.0
    assert c.landmark_sensor["sigma_b"] == pytest.approx(math.radians(1.0))
    assert c.lidar is None and c.sensor_offset == (0.0, 0.0, 0.0)
    assert not hasattr(c, "truth")
    for trial, record in enumerate(summary["records"]):
        frames = rec.frames[trial]
        assert rec.predicts[trial] == record["steps"] > 100
        # Observations every 0.2 s at dt 0.1: every other step, starting with step 1.
        assert [f.step for f in frames] == list(range(1, rec.predicts[trial], 2))
        assert len(frames) == len(record["eval_t"])
        f = frames[0]
        assert f.landmark_ranges.dtype == np.float64 and f.landmark_ids.dtype == np.int64
        assert f.landmark_ranges.shape == f.landmark_bearings.shape == f.landmark_ids.shape
        assert np.all(f.landmark_ranges <= 30.0) and np.all(np.diff(f.landmark_ids) > 0)
        assert f.lidar_ranges is None and f.methane is None
        assert f.t == pytest.approx(0.1 * (f.step + 1))
    # estimate() is asked at most once per step (trial 0 keeps control tracks: every step).
    assert rec.estimates <= sum(rec.predicts) + 2 + 2


def test_ids_rows_and_files(tmp_path):
    a, b = PyDeadReckoning(), PyDeadReckoning()
    b.id = "second"
    out = tmp_path / "run"
    summary = swarmslam.run_scenario(SMALL_FIELD, trials=2, estimators=[a, b], out=out)
    assert list(summary["estimators"])[-2:] == ["py_dead_reckoning", "second"]
    for trial in ("trial-000", "trial-001"):
        for id_ in ("truth", "dead_reckoning", "fastslam1", "py_dead_reckoning", "second"):
            assert (out / trial / f"{id_}.tum").is_file(), (trial, id_)
    py = (out / "trial-001" / "py_dead_reckoning.tum").read_text()
    assert py == (out / "trial-001" / "second.tum").read_text()
    assert "py_dead_reckoning" in (out / "summary.json").read_text()
    assert "second" in (out / "errors.csv").read_text()


def test_protocol_objects_without_the_base_class():
    class Plain:
        id = "plain"

        def reset(self, context):
            self.p = np.array(context.initial_pose)

        def predict(self, control, dt):
            pass

        def update(self, frame):
            pass

        def estimate(self):
            return swarmslam.Estimate(self.p, np.eye(3), np.array([[3, 1.0, 2.0]]))

    obj = Plain()
    assert isinstance(obj, swarmslam.EstimatorProtocol)
    s = swarmslam.run_scenario(SMALL_FIELD, trials=1, estimators=[obj], records=True)
    assert "plain" in s["estimators"]
    track = s["records"][0]["estimators"]["plain"]
    np.testing.assert_array_equal(track["eval_cov"][-1], np.eye(3))
    np.testing.assert_array_equal(track["landmark_ids"], [3])
    np.testing.assert_array_equal(track["landmark_means"], [[1.0, 2.0]])


def test_ids_are_checked_before_the_run():
    with pytest.raises(swarmslam.InvalidArgument, match="used twice"):
        swarmslam.run_scenario(SMALL_FIELD, estimators=[PyDeadReckoning(), PyDeadReckoning()])
    clash = PyDeadReckoning()
    clash.id = "fastslam1"
    with pytest.raises(swarmslam.InvalidArgument, match='"fastslam1" is used twice'):
        swarmslam.run_scenario(SMALL_FIELD, estimators=[clash])
    bad = PyDeadReckoning()
    bad.id = "a/b"
    with pytest.raises(swarmslam.InvalidArgument, match="file names"):
        swarmslam.run_scenario(SMALL_FIELD, estimators=[bad])
    truth = PyDeadReckoning()
    truth.id = "truth"
    with pytest.raises(swarmslam.InvalidArgument, match="reserved"):
        swarmslam.run_scenario(SMALL_FIELD, estimators=[truth])
    with pytest.raises(TypeError, match="is not an estimator"):
        swarmslam.run_scenario(SMALL_FIELD, estimators=[object()])
