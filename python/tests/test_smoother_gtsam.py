"""The smoother against GTSAM: the same graph, built from the exported log, optimised by both.

The graph is the one `kind = "smoother"` solves (docs/estimators.md#smoother): pose nodes at the
observation steps with the odometry factors of the trial's `.g2o` file (GTSAM's
`BetweenFactorPose2`, whose default chart is g2o's error), and one `BearingRangeFactor2D` per
range-bearing observation of the `.npz` with the sensor's noise. Node 0 is held by a tight prior
(the smoother fixes it). Our solution must sit at GTSAM's optimum: the same cost under GTSAM's own
error function and the same poses and landmarks (the figures measured are by the assertions).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import swarmslam
from conftest import REPO

gtsam = pytest.importorskip("gtsam")

SCENARIO = REPO / "scenarios" / "bailey_example.toml"
MAX_TIME = 150.0


def _read_g2o(path: Path) -> tuple[dict[int, np.ndarray], dict[int, np.ndarray], list]:
    poses, points, odometry = {}, {}, []
    for line in path.read_text().splitlines():
        f = line.split()
        if f[0] == "VERTEX_SE2":
            poses[int(f[1])] = np.array([float(v) for v in f[2:5]])
        elif f[0] == "VERTEX_XY":
            points[int(f[1])] = np.array([float(v) for v in f[2:4]])
        elif f[0] == "EDGE_SE2":
            i, j = int(f[1]), int(f[2])
            d = [float(v) for v in f[3:6]]
            u = [float(v) for v in f[6:12]]
            info = np.array([[u[0], u[1], u[2]], [u[1], u[3], u[4]], [u[2], u[4], u[5]]])
            odometry.append((i, j, d, info))
    return poses, points, odometry


def test_the_smoother_reaches_gtsams_optimum(tmp_path: Path) -> None:
    out = tmp_path / "log"
    log = swarmslam.export(SCENARIO, out, trials=1, max_time=MAX_TIME)
    meta = json.loads((out / "log.json").read_text())
    assert meta["robot"]["sensor_offset"] == [0.0, 0.0, 0.0]
    sigma_r = meta["landmark_sensor"]["sigma_r"]
    sigma_b = meta["landmark_sensor"]["sigma_b"]
    poses, points, odometry = _read_g2o(out / "trial-000.g2o")
    trial = log.trial(0)
    n_poses = len(poses)
    # Pose node k + 1 stands at the k-th observation step (this scenario has no lidar).
    assert n_poses == trial["landmark_frames"].shape[0] + 1

    X = lambda i: gtsam.symbol("x", i)  # noqa: E731
    L = lambda i: gtsam.symbol("l", i)  # noqa: E731
    graph = gtsam.NonlinearFactorGraph()
    initial = gtsam.Values()
    for i, p in poses.items():
        initial.insert(X(i), gtsam.Pose2(*p))
    for v, m in points.items():
        initial.insert(L(v - n_poses), gtsam.Point2(*m))
    graph.add(
        gtsam.PriorFactorPose2(
            X(0), gtsam.Pose2(*poses[0]), gtsam.noiseModel.Diagonal.Sigmas([1e-6, 1e-6, 1e-8])
        )
    )
    for i, j, d, info in odometry:
        noise = gtsam.noiseModel.Gaussian.Information(info)
        graph.add(gtsam.BetweenFactorPose2(X(i), X(j), gtsam.Pose2(*d), noise))
    rb_noise = gtsam.noiseModel.Diagonal.Sigmas([sigma_b, sigma_r])
    node = 1 + np.searchsorted(trial["landmark_frames"], trial["landmark_frame"])
    keep = trial["landmark_id"] >= 0
    for k, r, b, lid in zip(
        node[keep], trial["landmark_range"][keep], trial["landmark_bearing"][keep],
        trial["landmark_id"][keep],
    ):
        graph.add(gtsam.BearingRangeFactor2D(X(int(k)), L(int(lid)), gtsam.Rot2(b), r, rb_noise))
    params = gtsam.LevenbergMarquardtParams()
    params.setRelativeErrorTol(1e-15)
    params.setAbsoluteErrorTol(1e-15)
    params.setMaxIterations(500)
    result = gtsam.LevenbergMarquardtOptimizer(graph, initial, params).optimize()

    # Ours: the smoother's estimates of the same trial (same scenario, seed and time limit).
    run = swarmslam.run_scenario(SCENARIO, trials=1, max_time=MAX_TIME, records=True)
    est = run["records"][0]["estimators"]["smoother"]
    ours = gtsam.Values()
    ours.insert(X(0), gtsam.Pose2(*poses[0]))
    assert est["eval_pose"].shape == (n_poses - 1, 3)
    for i, p in enumerate(est["eval_pose"], start=1):
        ours.insert(X(i), gtsam.Pose2(*p))
    for lid, m in zip(est["landmark_ids"], est["landmark_means"]):
        ours.insert(L(int(lid)), gtsam.Point2(*m))

    cost_gtsam, cost_ours = graph.error(result), graph.error(ours)
    dp = max(
        np.hypot(*(result.atPose2(X(i)).translation() - ours.atPose2(X(i)).translation()))
        for i in range(n_poses)
    )
    dth = max(
        abs(result.atPose2(X(i)).rotation().between(ours.atPose2(X(i)).rotation()).theta())
        for i in range(n_poses)
    )
    dl = max(
        np.hypot(*(result.atPoint2(L(int(lid))) - ours.atPoint2(L(int(lid)))))
        for lid in est["landmark_ids"]
    )
    print(
        f"\n{n_poses} poses, {len(est['landmark_ids'])} landmarks, {graph.size()} factors: "
        f"cost GTSAM {cost_gtsam:.9f} (initial {graph.error(initial):.3f}), ours {cost_ours:.9f}; "
        f"max |Δp| {dp:.2e} m, |Δθ| {dth:.2e} rad, landmarks {dl:.2e} m"
    )
    # Measured (GTSAM 4.3.0 from PyPI): 751 poses, 24 landmarks, 2 457 factors; both costs
    # 1677.491779845 (initial 25 511.9); max differences 8.4e-7 m, 2.8e-8 rad, 7.6e-7 m, which
    # is the size of node 0's prior and of GTSAM's stopping point on a flat optimum.
    assert cost_ours == pytest.approx(cost_gtsam, rel=1e-9)
    assert dp < 1e-5 and dth < 1e-7 and dl < 1e-5
