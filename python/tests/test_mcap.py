"""The export's MCAP files, read back with the `mcap` package, against the native log.

Topics, schemas, frames and units: docs/log_format.md#mcap.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

import swarmslam
from conftest import REPO

mcap_reader = pytest.importorskip("mcap.reader")


def _messages(path: Path) -> tuple[dict[str, list[tuple[int, dict]]], dict[str, str]]:
    """Messages by topic as `(log time, decoded JSON)`, and each topic's schema name."""
    topics: dict[str, list[tuple[int, dict]]] = defaultdict(list)
    schemas: dict[str, str] = {}
    with path.open("rb") as f:
        reader = mcap_reader.make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            assert schema is not None and schema.encoding == "jsonschema"
            assert channel.message_encoding == "json"
            assert json.loads(schema.data)["$id"] == schema.name
            schemas[channel.topic] = schema.name
            topics[channel.topic].append((message.log_time, json.loads(message.data)))
    return topics, schemas


def _ns(t: float) -> int:
    return round(t * 1e9)


def _yaw(q: dict) -> float:
    assert q["x"] == 0.0 and q["y"] == 0.0
    return 2.0 * math.atan2(q["z"], q["w"])


def test_the_mcap_log_matches_the_native_log(tmp_path: Path) -> None:
    scenario = REPO / "scenarios" / "amcl_pipeline_district.toml"
    log = swarmslam.export(scenario, tmp_path / "d", trials=1, max_time=20.0)
    meta = log.meta
    assert meta["trials"][0]["mcap"] == "trial-000.mcap"
    trial = log.trial(0)
    topics, schemas = _messages(tmp_path / "d" / "trial-000.mcap")

    assert schemas == {
        "/truth/tf": "foxglove.FrameTransform",
        "/odometry/tf": "foxglove.FrameTransform",
        "/lidar/scan": "foxglove.LaserScan",
        "/landmarks/truth": "foxglove.SceneUpdate",
        "/landmarks/observations": "foxglove.SceneUpdate",
        "/methane": "swarmslam.MethaneSample",
    }
    steps = trial["step"].size
    counts = {t: len(m) for t, m in topics.items()}
    assert counts == {
        "/truth/tf": steps,
        "/odometry/tf": steps,
        "/lidar/scan": trial["scan_frame"].size,
        "/landmarks/truth": 1,
        "/landmarks/observations": trial["landmark_frames"].size,
        "/methane": trial["methane_frame"].size,
    }
    assert trial["scan_frame"].size > 0 and trial["methane_frame"].size > 0

    # The truth, at every step's simulated time.
    t, truth = trial["t"], trial["truth"]
    for k in (0, 10, steps - 1):
        ns, tf = topics["/truth/tf"][k]
        assert ns == _ns(t[k])
        assert tf["timestamp"]["sec"] * 10**9 + tf["timestamp"]["nsec"] == ns
        assert (tf["parent_frame_id"], tf["child_frame_id"]) == ("world", "base")
        assert tf["translation"]["x"] == truth[k, 0] and tf["translation"]["y"] == truth[k, 1]
        turn = math.remainder(_yaw(tf["rotation"]) - truth[k, 2], math.tau)
        assert turn == pytest.approx(0.0, abs=1e-12)
    # Odometry starts at the start pose an estimator is told, and drifts from the truth.
    odom = topics["/odometry/tf"]
    assert odom[0][1]["child_frame_id"] == "base_odom"
    x0, y0, _ = meta["robot"]["initial_pose"]
    first = odom[0][1]["translation"]
    assert math.hypot(first["x"] - x0, first["y"] - y0) < 1.0

    # The first scan: the archive's ranges, `inf` written as 0, posed at the mount.
    ns, scan = topics["/lidar/scan"][0]
    k = int(trial["scan_frame"][0])
    assert ns == _ns(t[k]) and scan["frame_id"] == "base"
    ranges = trial["scan_ranges"][0]
    assert np.array_equal(np.asarray(scan["ranges"]), np.where(np.isfinite(ranges), ranges, 0.0))
    lidar = meta["lidar"]
    assert scan["start_angle"] == lidar["angle_min"]
    last = lidar["angle_min"] + (lidar["beams"] - 1) * lidar["angle_increment"]
    assert scan["end_angle"] == pytest.approx(last)
    mx, my, mth = meta["robot"]["sensor_offset"]
    assert scan["pose"]["position"]["x"] == mx and scan["pose"]["position"]["y"] == my
    assert _yaw(scan["pose"]["orientation"]) == pytest.approx(mth, abs=1e-12)

    # The world's landmarks once, and each observation set in the robot frame.
    (ns, update), = topics["/landmarks/truth"]
    spheres = update["entities"][0]["spheres"]
    assert ns == 0 and len(spheres) == len(meta["landmarks"])
    assert [s["pose"]["position"]["x"] for s in spheres] == [lm["x"] for lm in meta["landmarks"]]
    for (ns, update), k in zip(topics["/landmarks/observations"], trial["landmark_frames"]):
        assert ns == _ns(t[k])
        assert len(update["entities"][0]["spheres"]) == np.sum(trial["landmark_frame"] == k)

    # Methane: the samples and their times.
    methane = topics["/methane"]
    assert [m["concentration"] for _, m in methane] == trial["methane"].tolist()
    assert [ns for ns, _ in methane] == [_ns(t[k]) for k in trial["methane_frame"]]


def test_the_same_seed_writes_the_same_mcap(tmp_path: Path) -> None:
    scenario = REPO / "scenarios" / "bailey_example.toml"
    swarmslam.export(scenario, tmp_path / "a", trials=1, max_time=5.0)
    swarmslam.export(scenario, tmp_path / "b", trials=1, max_time=5.0)
    a = (tmp_path / "a" / "trial-000.mcap").read_bytes()
    assert a == (tmp_path / "b" / "trial-000.mcap").read_bytes()
    topics, _ = _messages(tmp_path / "a" / "trial-000.mcap")
    assert "/lidar/scan" not in topics and "/methane" not in topics, "bailey has neither sensor"
