"""The exported measurement log, read back with numpy alone (docs/log_format.md)."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

import swarmslam
from conftest import REPO

SCENARIOS = sorted((REPO / "scenarios").glob("*.toml"))


def _check_shapes(meta: dict, z: np.lib.npyio.NpzFile) -> None:
    """Every array of a trial file has the dtype and the shape `log.json` describes."""
    steps = z["step"].shape[0]
    beams = meta["lidar"]["beams"] if meta["lidar"] else 0
    for spec in meta["arrays"]:
        name = spec["name"]
        if name not in z.files:
            assert name in ("reference_pose", "reference_ranges", "occupancy"), name
            continue
        a = z[name]
        assert a.dtype == np.dtype(spec["dtype"]), name
        assert a.ndim == spec["shape"].count(",") + (0 if spec["shape"].endswith(",)") else 1), name
        if spec["shape"].startswith("(S"):
            assert a.shape[0] == steps, name
    assert np.array_equal(z["step"], np.arange(steps, dtype=np.uint64))
    assert z["scan_ranges"].shape == (z["scan_frame"].shape[0], beams)
    for frame in ("landmark_frame", "scan_frame", "methane_frame", "landmark_frames"):
        assert np.all(z[frame] < steps), frame
    # Each observation's step is an observation step.
    assert np.all(np.isin(z["landmark_frame"], z["landmark_frames"]))


def test_numpy_reads_the_log_without_the_package(tmp_path: Path) -> None:
    out = tmp_path / "bailey"
    log = swarmslam.export(REPO / "scenarios" / "bailey_example.toml", out, trials=2, max_time=30.0)
    # Nothing of swarmslam is needed to read it.
    meta = json.loads((out / "log.json").read_text())
    assert meta["format"] == "swarmslam-log" and meta["version"] == 2
    assert [t["file"] for t in meta["trials"]] == ["trial-000.npz", "trial-001.npz"]
    with np.load(out / "trial-000.npz", allow_pickle=False) as z:
        _check_shapes(meta, z)
        assert z["t"][-1] == pytest.approx(30.0, abs=0.05)
        assert z["landmark_range"].size > 100
        ids = z["landmark_id"]
        assert ids.min() >= 0 and ids.max() < len(meta["landmarks"])
        assert np.all(z["landmark_range"] <= meta["landmark_sensor"]["max_range"])
        # The noisy odometry is not the truth's motion, and the truth starts at the start pose.
        assert np.allclose(z["truth_initial"], meta["robot"]["initial_pose"])
        steps = z["step"].shape[0]
        assert meta["trials"][0]["steps"] == steps
    # The reader gives the same arrays and per-step views.
    trial = log.trial(0)
    k = int(trial["landmark_frames"][3])
    seen = trial.landmarks_at(k)
    assert seen is not None and seen["range"].size == np.sum(trial["landmark_frame"] == k)
    assert trial.landmarks_at(int(trial["landmark_frames"][0]) - 1) is None
    assert len(log) == 2 and log.meta["seed"] == 1


def test_the_same_seed_gives_the_same_files_and_another_seed_other_noise(tmp_path: Path) -> None:
    scenario = REPO / "scenarios" / "bailey_example.toml"
    swarmslam.export(scenario, tmp_path / "a", trials=1, max_time=5.0)
    swarmslam.export(scenario, tmp_path / "b", trials=1, max_time=5.0)
    swarmslam.export(scenario, tmp_path / "c", trials=1, max_time=5.0, seed=7)
    a = (tmp_path / "a" / "trial-000.npz").read_bytes()
    assert a == (tmp_path / "b" / "trial-000.npz").read_bytes()
    with np.load(tmp_path / "a" / "trial-000.npz") as x, np.load(tmp_path / "c" / "trial-000.npz") as y:
        assert not np.array_equal(x["control"], y["control"])


def test_lidar_occupancy_and_reference_scans(tmp_path: Path) -> None:
    log = swarmslam.export(REPO / "scenarios" / "amcl_transformer_tank.toml", tmp_path / "t", trials=1, max_time=5.0)
    occ = log.meta["occupancy"]
    trial = log.trial(0)
    assert trial["occupancy"].shape == (occ["height"], occ["width"])
    assert set(np.unique(trial["occupancy"])) <= {0, 1, 2}
    assert trial["scan_ranges"].shape[1] == log.meta["lidar"]["beams"]
    k = int(trial["scan_frame"][0])
    assert np.array_equal(trial.scan_at(k), trial["scan_ranges"][0], equal_nan=True)
    valid = trial["scan_ranges"][np.isfinite(trial["scan_ranges"])]
    assert valid.size and np.all(valid <= log.meta["lidar"]["range_max"])

    # Past its kidnap at 30 s: a time limit before a scripted event is refused.
    p3 = swarmslam.export(REPO / "scenarios" / "district_kidnap.toml", tmp_path / "p3", trials=1, max_time=31.0)
    t = p3.trial(0)
    assert p3.meta["trials"][0]["reference_db"] is True
    assert t["reference_pose"].shape == (t["reference_ranges"].shape[0], 3)
    assert t["reference_ranges"].shape[1] == p3.meta["lidar"]["beams"]


@pytest.mark.parametrize("scenario", SCENARIOS, ids=[s.stem for s in SCENARIOS])
def test_every_shipped_scenario_exports(tmp_path: Path, scenario: Path) -> None:
    events = tomllib.loads(scenario.read_text()).get("events", [])
    max_time = max([1.0] + [e["t"] + 0.5 for e in events if "t" in e])
    log = swarmslam.export(scenario, tmp_path, trials=1, max_time=max_time)
    with np.load(tmp_path / "trial-000.npz", allow_pickle=False) as z:
        _check_shapes(dict(log.meta), z)
        assert z["step"].size == log.meta["trials"][0]["steps"] > 0


def test_bad_input_is_a_clear_error(tmp_path: Path) -> None:
    scenario = REPO / "scenarios" / "bailey_example.toml"
    with pytest.raises(swarmslam.InvalidArgument, match="trials"):
        swarmslam.export(scenario, tmp_path / "x", trials=0)
    with pytest.raises(swarmslam.ScenarioError, match="no_such_key"):
        swarmslam.export(scenario, tmp_path / "x", overrides={"no_such_key": 1})
    with pytest.raises(FileNotFoundError):
        swarmslam.export(tmp_path / "missing.toml", tmp_path / "x")
    with pytest.raises(FileNotFoundError):
        swarmslam.read_log(tmp_path / "nothing-here")
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "log.json").write_text(json.dumps({"format": "swarmslam-log", "version": 99}))
    with pytest.raises(ValueError, match="version 99"):
        swarmslam.read_log(tmp_path / "other")
