"""run_scenario equals the CLI's summary.json; records round-trip into the same summary."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import swarmslam
from swarmslam import _swarmslam
from swarmslam.sweep import summary_from_json

#: Wall-clock timings differ between any two runs; every other value must be identical.
TIMING = "time_per_step_us"


def without_timing(summary):
    out = {k: v for k, v in summary.items() if k not in ("estimators", "records")}
    out["estimators"] = {
        est: {m: v for m, v in metrics.items() if m != TIMING}
        for est, metrics in summary["estimators"].items()
    }
    return out


def assert_same(a, b):
    """Equal summaries: exact floats, NaN == NaN, arrays element-wise, nested tables recursively."""
    assert_same_node(without_timing(a), without_timing(b), "summary")


def assert_same_node(a, b, path):
    """Recursive equality of two summary nodes (dicts, lists, arrays, numbers), NaN equal to NaN."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), path
        for key in a:
            assert_same_node(a[key], b[key], f"{path}.{key}")
    elif isinstance(a, np.ndarray):
        np.testing.assert_array_equal(a, b, err_msg=path)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_node(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and isinstance(b, float) and np.isnan(a) and np.isnan(b):
        pass
    else:
        assert a == b, (path, a, b)


def test_summary_structure(small_field):
    s = swarmslam.run_scenario(small_field, trials=2, seed=3)
    assert (s["scenario"], s["seed"], s["trials"]) == ("small_field", 3, 2)
    assert list(s["estimators"]) == ["dead_reckoning", "fastslam1"]
    pos = s["estimators"]["fastslam1"]["position_rmse_m"]
    assert isinstance(pos["per_trial"], np.ndarray) and pos["per_trial"].shape == (2,)
    assert pos["per_trial"].dtype == np.float64 and np.all(np.isfinite(pos["per_trial"]))
    assert np.isclose(pos["mean"], pos["per_trial"].mean())
    assert "landmark_rmse_m" in s["estimators"]["fastslam1"]
    assert "landmark_rmse_m" not in s["estimators"]["dead_reckoning"]


def test_run_scenario_equals_the_cli_summary_json(small_field, swarmslam_bin, tmp_path):
    out = tmp_path / "run"
    subprocess.run(
        [
            swarmslam_bin,
            "run",
            small_field,
            "--trials",
            "3",
            "--seed",
            "9",
            "--out",
            out,
            "--quiet",
        ],
        check=True,
        capture_output=True,
    )
    cli = summary_from_json((out / "summary.json").read_text())
    ours = swarmslam.run_scenario(small_field, trials=3, seed=9)
    assert_same(ours, cli)
    # The native text is the CLI's format itself (same keys in the same order).
    text, _, _ = _swarmslam.run_scenario(str(small_field), trials=3, seed=9)
    assert list(json.loads(text)) == list(json.loads((out / "summary.json").read_text()))


def test_results_do_not_depend_on_threads(small_field):
    one = swarmslam.run_scenario(small_field, trials=3, threads=1)
    two = swarmslam.run_scenario(small_field, trials=3, threads=2)
    assert_same(one, two)


def test_records_reproduce_the_summary_and_single_trials(small_field):
    full = swarmslam.run_scenario(small_field, trials=3, seed=4, records=True)
    records = full["records"]
    assert [r["trial"] for r in records] == [0, 1, 2]
    assert [r["seed"] for r in records] == [4, 5, 6]
    r0 = records[0]
    n = r0["eval_t"].shape[0]
    assert r0["eval_truth"].shape == (n, 3)
    fs = r0["estimators"]["fastslam1"]
    assert fs["eval_pose"].shape == (n, 3) and fs["eval_cov"].shape == (n, 3, 3)
    assert fs["landmark_means"].shape[1] == 2
    np.testing.assert_allclose(
        np.sqrt(np.mean(fs["position_error_m"] ** 2)),
        full["estimators"]["fastslam1"]["position_rmse_m"]["per_trial"][0],
        rtol=1e-12,
    )
    # Trial m alone (what a Ray task runs) is the same record, bit for bit.
    alone = _swarmslam.run_trial(str(small_field), 2, seed=4)
    for key in ("eval_t", "eval_truth", "seen_landmark_ids", "seen_landmark_positions"):
        np.testing.assert_array_equal(alone[key], records[2][key])
    for est in alone["estimators"]:
        for key, v in alone["estimators"][est].items():
            if key != "step_time_us":
                np.testing.assert_array_equal(v, records[2]["estimators"][est][key])
    # And the summary of gathered records equals the full run's.
    text = _swarmslam.summarize(str(small_field), list(reversed(records)), seed=4)
    assert_same(summary_from_json(text), full)


def test_summarize_rejects_incomplete_records(small_field):
    r = _swarmslam.run_trial(str(small_field), 1, seed=0)
    with pytest.raises(ValueError, match="trial 0"):
        _swarmslam.summarize(str(small_field), [r], seed=0)
    with pytest.raises(ValueError, match="no trial records"):
        _swarmslam.summarize(str(small_field), [], seed=0)


def test_run_scenario_bad_arguments(small_field):
    with pytest.raises(swarmslam.InvalidArgument, match="trials"):
        swarmslam.run_scenario(small_field, trials=0)
    with pytest.raises(swarmslam.InvalidArgument, match="threads"):
        swarmslam.run_scenario(small_field, threads=0)
    with pytest.raises(swarmslam.ScenarioError, match="particles"):
        swarmslam.run_scenario(small_field, overrides={"estimators.1.particles": 0})
    with pytest.raises(swarmslam.ScenarioError, match="bogus"):
        swarmslam.run_scenario(small_field, overrides={"estimators.1.bogus": 1})
