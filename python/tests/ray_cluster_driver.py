"""The driver of test_ray_cluster.py, run as its own process (as a user's script would be): Ray's
token-auth state is per process, so a cluster driver must not share the pytest process with the
tests that start a local Ray.

    python ray_cluster_driver.py ADDRESS RAYLET_PID JOB_DIR SCENARIO_IN_JOB OUT_JSON

Connects to the cluster at ADDRESS, waits for two live nodes, runs a 200-trial sweep of the
scenario with the job folder as Ray's working_dir, SIGKILLs RAYLET_PID (the second node's raylet)
a quarter of the way through, waits for Ray to report the node dead, and checks that every
point's summary equals the local backend's. Writes what it saw to OUT_JSON; exits non-zero (an
assertion's traceback) on any difference.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from pathlib import Path

import ray

import swarmslam
from test_run_scenario import assert_same

#: 4 points x 50 trials: 200 Ray tasks.
GRID = {"estimators.1.particles": [5, 10], "sensors.landmarks.sigma_r": [0.1, 0.3]}
TRIALS = 50
SEED = 11


def alive_nodes() -> list[bool]:
    return sorted(bool(n["Alive"]) for n in ray.nodes())


def main() -> None:
    address, raylet, job, scenario, out = sys.argv[1:]
    raylet_pid = int(raylet)
    ray.init(address=address, log_to_driver=False)
    deadline = time.monotonic() + 180
    while alive_nodes() != [True, True]:
        assert time.monotonic() < deadline, f"the second node never joined: {alive_nodes()}"
        time.sleep(0.5)
    ray.shutdown()

    killed_at: list[int] = []
    seen: list[tuple[int, int]] = []

    def progress(done: int, total: int) -> None:
        seen.append((done, total))
        if not killed_at and done >= total // 4:
            os.kill(raylet_pid, signal.SIGKILL)
            killed_at.append(done)

    start = time.monotonic()
    points = swarmslam.sweep(
        Path(job) / scenario, GRID, trials=TRIALS, seed=SEED, backend="ray",
        address=address, working_dir=job, progress=progress,
    )
    sweep_s = time.monotonic() - start
    deadline = time.monotonic() + 120
    while alive_nodes() != [False, True]:
        assert time.monotonic() < deadline, f"Ray never reported the node dead: {alive_nodes()}"
        time.sleep(1.0)
    total = len(points) * TRIALS
    assert killed_at and killed_at[0] < total, "the node must die part-way through the sweep"
    assert [d for d, _ in seen] == list(range(1, total + 1)) and seen[-1] == (total, total)
    assert all(p.ok for p in points), [p.error for p in points]
    local = swarmslam.sweep(Path(job) / scenario, GRID, trials=TRIALS, seed=SEED)
    for r, loc in zip(points, local, strict=True):
        assert r.overrides == loc.overrides
        assert_same(r.summary, loc.summary)
    Path(out).write_text(json.dumps({
        "trials": total, "killed_at": killed_at[0], "sweep_s": sweep_s, "nodes": alive_nodes(),
    }))


if __name__ == "__main__":
    main()
