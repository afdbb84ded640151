"""Python estimators that raise or return junk: reported with id, step and traceback, the
others' results still written, the run's failure signalled (issue 12 §4, "Bad input")."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

import swarmslam
from conftest import SMALL_FIELD
from test_python_estimators import PyDeadReckoning


class RaisesInUpdate(PyDeadReckoning):
    def update(self, frame):
        if frame.step == 5:
            raise ZeroDivisionError("boom in update")


class Returns(PyDeadReckoning):
    """estimate() returns `value` from step 3 on."""

    def __init__(self, value):
        self.value = value
        self.steps = 0

    def predict(self, control, dt):
        super().predict(control, dt)
        self.steps += 1

    def estimate(self):
        return self.value if self.steps >= 4 else super().estimate()


def run_failing(tmp_path, bad, trials=2):
    out = tmp_path / "run"
    with pytest.raises(swarmslam.EstimatorFailed) as info:
        swarmslam.run_scenario(SMALL_FIELD, trials=trials, out=out,
                               estimators=[PyDeadReckoning(), bad])
    return info.value, out


def test_a_raising_estimator_is_reported_and_the_others_are_written(tmp_path):
    err, out = run_failing(tmp_path, RaisesInUpdate())
    assert isinstance(err, swarmslam.RunError)
    [f] = err.failures
    assert (f["id"], f["trial"], f["step"], f["callback"]) == (
        "raises_in_update", 0, 5, "update")
    assert "ZeroDivisionError: boom in update" in f["traceback"]
    assert "in update" in f["traceback"] and "test_python_estimator_failures.py" in f["traceback"]
    text = str(err)
    assert 'estimator "raises_in_update": trial 0, step 5, update()' in text
    assert "Traceback" in text
    # The other estimators ran every trial; their rows and files are complete.
    assert list(err.summary["estimators"]) == ["dead_reckoning", "fastslam1", "py_dead_reckoning"]
    summary = json.loads((out / "summary.json").read_text())
    assert "raises_in_update" not in summary["estimators"]
    for trial in ("trial-000", "trial-001"):
        assert (out / trial / "py_dead_reckoning.tum").is_file()
        assert not (out / trial / "raises_in_update.tum").exists()
    assert np.isfinite(err.summary["estimators"]["py_dead_reckoning"]["position_rmse_m"]["mean"])


def test_raising_in_reset_and_predict(tmp_path):
    class InReset(PyDeadReckoning):
        def reset(self, context):
            raise RuntimeError("no reset today")

    class InPredict(PyDeadReckoning):
        def predict(self, control, dt):
            raise KeyError("k")

    err, _ = run_failing(tmp_path, InReset())
    [f] = err.failures
    assert (f["callback"], f["step"], f["trial"]) == ("reset", None, 0)
    assert "RuntimeError: no reset today" in f["traceback"]
    assert "before the first step, reset()" in str(err)
    err, _ = run_failing(tmp_path, InPredict())
    assert (err.failures[0]["callback"], err.failures[0]["step"]) == ("predict", 0)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ((1.0, 2.0), r"the pose has shape \[2\]; expected \[3\]"),
        (np.zeros((3, 3)), r"the pose has shape \[3, 3\]; expected \[3\]"),
        ((1.0, np.nan, 0.0), "is not finite"),
        (np.array([np.inf, 0.0, 0.0]), "is not finite"),
        ("abc", "the pose is not an array of numbers"),
        (None, r"the pose has shape \[\]; expected \[3\]"),
        (swarmslam.Estimate((0.0, 0.0, 0.0), covariance=np.eye(2)),
         r"covariance has shape \[2, 2\]; expected \[3, 3\]"),
        (swarmslam.Estimate((0.0, 0.0, 0.0), covariance=np.full((3, 3), np.nan)),
         "covariance contains NaN"),
    ],
)
def test_wrong_shapes_and_nan_name_the_estimator_and_the_step(tmp_path, value, message):
    err, out = run_failing(tmp_path, Returns(value), trials=1)
    [f] = err.failures
    assert f["id"] == "returns" and f["callback"] == "estimate" and f["traceback"] is None
    # Trial 0 keeps control tracks: estimate() is asked after every step, so the first bad
    # value is the one after step 3 (the fourth predict).
    assert (f["trial"], f["step"]) == (0, 3)
    assert re.search(message, f["message"]), f["message"]
    assert 'estimator "returns": trial 0, step 3, estimate()' in str(err)
    assert (out / "trial-000" / "py_dead_reckoning.tum").is_file()


def test_a_bad_final_map_is_reported(tmp_path):
    class BadMap(PyDeadReckoning):
        def estimate(self):
            return swarmslam.Estimate(self.pose, landmarks=np.zeros((2, 4)))

    err, _ = run_failing(tmp_path, BadMap(), trials=1)
    [f] = err.failures
    assert f["callback"] == "estimate (final map)"
    assert "landmarks has shape [2, 4]; expected (k, 3)" in f["message"]


def test_the_interpreter_survives_and_runs_again():
    class Boom(PyDeadReckoning):
        def estimate(self):
            raise MemoryError("pretend")

    with pytest.raises(swarmslam.EstimatorFailed):
        swarmslam.run_scenario(SMALL_FIELD, trials=1, estimators=[Boom()])
    s = swarmslam.run_scenario(SMALL_FIELD, trials=1, estimators=[PyDeadReckoning()])
    assert "py_dead_reckoning" in s["estimators"]
