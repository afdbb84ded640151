"""``swarmslam.replay``: estimators on an exported log give what the live run gives."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import swarmslam
from conftest import REPO, SMALL_FIELD
from test_python_estimator_failures import RaisesInUpdate
from test_python_estimators import PyDeadReckoning

BAILEY = REPO / "scenarios" / "bailey_example.toml"


def _without_timings(summary: dict) -> dict:
    return {
        eid: {k: v for k, v in metrics.items() if k != "time_per_step_us"}
        for eid, metrics in summary["estimators"].items()
    }


def test_a_replay_of_an_export_matches_the_live_run(tmp_path: Path) -> None:
    swarmslam.export(BAILEY, tmp_path / "log", trials=2, max_time=10.0)
    live = swarmslam.run_scenario(BAILEY, trials=2, max_time=10.0, records=True)
    replayed = swarmslam.replay(tmp_path / "log", out=tmp_path / "out", records=True)
    assert replayed.keys() == live.keys()
    assert replayed["trials"] == live["trials"] == 2
    a, b = _without_timings(live), _without_timings(replayed)
    assert a.keys() == b.keys() and len(a) == 6  # bailey_example: five filters and the smoother
    # Every metric of every estimator, nested dicts and per-trial arrays alike.
    np.testing.assert_equal(a, b)
    for r_live, r_replay in zip(live["records"], replayed["records"], strict=True):
        for key, value in r_live.items():
            if isinstance(value, np.ndarray):
                np.testing.assert_array_equal(value, r_replay[key], err_msg=key)
    # The outputs of `swarmslam run` are written.
    assert (tmp_path / "out" / "summary.json").is_file()
    assert (tmp_path / "out" / "trial-001" / "ekf_slam.tum").is_file()


def test_other_estimators_run_on_the_log(tmp_path: Path) -> None:
    swarmslam.export(BAILEY, tmp_path / "log", trials=1, max_time=5.0)
    other = tmp_path / "dr.toml"
    other.write_text(
        'schema_version = 1\n[world]\nkind = "landmark_field"\nlandmarks = [[1.0, 1.0]]\n'
        '[robot]\nkind = "bicycle"\n[route]\nkind = "waypoints"\npoints = [[5.0, 0.0]]\n'
        '[[estimators]]\nid = "just_dr"\nkind = "dead_reckoning"\n'
    )
    summary = swarmslam.replay(tmp_path / "log", scenario=other)
    assert list(summary["estimators"]) == ["just_dr"]
    assert summary["estimators"]["just_dr"]["position_rmse_m"]["pooled"] > 0.0


def test_a_missing_log_is_a_run_error(tmp_path: Path) -> None:
    with pytest.raises(swarmslam.RunError, match="log.json"):
        swarmslam.replay(tmp_path / "nothing")


def test_python_estimators_run_on_the_log_as_in_the_live_run(tmp_path: Path) -> None:
    swarmslam.export(SMALL_FIELD, tmp_path / "log", trials=2)
    live = swarmslam.run_scenario(SMALL_FIELD, trials=2, estimators=[PyDeadReckoning()])
    replayed = swarmslam.replay(tmp_path / "log", estimators=[PyDeadReckoning()],
                                out=tmp_path / "out")
    assert list(replayed["estimators"]) == list(live["estimators"])
    assert list(replayed["estimators"])[-1] == "py_dead_reckoning"
    np.testing.assert_equal(_without_timings(live), _without_timings(replayed))
    # The Python dead reckoning integrates the logged controls as the built-in one does.
    py = replayed["estimators"]["py_dead_reckoning"]["position_rmse_m"]["per_trial"]
    dr = replayed["estimators"]["dead_reckoning"]["position_rmse_m"]["per_trial"]
    np.testing.assert_allclose(py, dr, rtol=1e-9)
    assert (tmp_path / "out" / "trial-001" / "py_dead_reckoning.tum").is_file()


def test_a_failing_python_estimator_on_a_log_is_reported_and_the_others_kept(
    tmp_path: Path,
) -> None:
    swarmslam.export(SMALL_FIELD, tmp_path / "log", trials=2)
    with pytest.raises(swarmslam.EstimatorFailed) as info:
        swarmslam.replay(tmp_path / "log", estimators=[RaisesInUpdate()], out=tmp_path / "out")
    [failure] = info.value.failures
    assert (failure["id"], failure["trial"], failure["step"]) == ("raises_in_update", 0, 5)
    assert "raises_in_update" not in info.value.summary["estimators"]
    assert "dead_reckoning" in info.value.summary["estimators"]
    assert (tmp_path / "out" / "trial-001" / "dead_reckoning.tum").is_file()
    assert not (tmp_path / "out" / "trial-001" / "raises_in_update.tum").exists()
