"""The Ray backend of sweep() on a real two-node Ray cluster on loopback, a node killed part-way.

The head (``ray start --head``) and a second node (``ray start --address ... --block``) run as
separate processes with their own temp dirs, one CPU each. The driver (``ray_cluster_driver.py``,
its own process, started from another directory) runs a 200-trial sweep with the scenario in
the job's ``working_dir``, and a quarter of the way through SIGKILLs the second node's raylet, by
the process id of the raylet that node's ``ray start`` spawned. Ray re-runs the lost tasks on the
head; every point must complete with summaries equal to the local backend's.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

import swarmslam
from test_sweep import GRID, ray_installed

pytestmark = pytest.mark.skipif(
    not ray_installed(),
    reason="Ray is not installed (pip install 'swarmslam[ray]'); the cluster test needs it",
)

DRIVER = Path(__file__).with_name("ray_cluster_driver.py")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def children(pid: int) -> list[tuple[int, str]]:
    """(pid, command line) of the live processes whose parent is ``pid``."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid == pid:
                with open(f"/proc/{entry}/cmdline", "rb") as f:
                    cmd = f.read().replace(b"\0", b" ").decode().strip()
                # A zombie or a process that is exiting has an empty command line: not live.
                if cmd:
                    out.append((int(entry), cmd))
        except (OSError, ValueError, IndexError):
            continue
    return out


@pytest.fixture
def cluster():
    """A head and a second node on 127.0.0.1; yields (address, the second node's `ray start`
    process, the environment a driver needs)."""
    ray_cli = str(Path(sys.executable).parent / "ray")
    # Short temp dirs: Ray puts unix sockets under them (path length limit).
    tmp = Path(tempfile.mkdtemp(prefix="ss-ray-", dir="/tmp"))
    token = tmp / "auth_token"  # recent Ray refuses a cluster without a token by default
    token.write_text(secrets.token_hex(32))
    env = os.environ | {"RAY_AUTH_TOKEN_PATH": str(token), "RAY_USAGE_STATS_ENABLED": "0"}
    port = free_port()
    address = f"127.0.0.1:{port}"
    common = ["--node-ip-address=127.0.0.1", "--num-cpus=1", "--disable-usage-stats"]
    node = None
    try:
        subprocess.run(
            [ray_cli, "start", "--head", f"--port={port}", f"--temp-dir={tmp / 'head'}",
             "--include-dashboard=false", *common],
            env=env, check=True, capture_output=True, timeout=180,
        )
        node = subprocess.Popen(
            [ray_cli, "start", f"--address={address}", f"--temp-dir={tmp / 'node'}", "--block",
             *common],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )
        yield address, node, env
    finally:
        if node is not None:
            node.kill()
            node.wait(timeout=60)
        subprocess.run([ray_cli, "stop", "--force"], env=env, capture_output=True, timeout=180)
        shutil.rmtree(tmp, ignore_errors=True)


def raylet_of(node: subprocess.Popen) -> int:
    """The pid of the raylet the node's `ray start --block` spawned (waits for it to appear)."""
    import time

    deadline = time.monotonic() + 120
    while True:
        raylets = [p for p, cmd in children(node.pid) if cmd.split()[0].endswith("/raylet")]
        if raylets:
            assert len(raylets) == 1, children(node.pid)
            return raylets[0]
        assert node.poll() is None, "the second node's `ray start` exited"
        assert time.monotonic() < deadline, "the second node started no raylet"
        time.sleep(0.5)


def test_a_sweep_survives_a_dead_worker_node(cluster, small_field, tmp_path):
    address, node, env = cluster
    job = tmp_path / "job"
    job.mkdir()
    shutil.copy(small_field, job / small_field.name)
    driver_dir = tmp_path / "driver"  # the driver runs from another directory than the job's
    driver_dir.mkdir()
    out = tmp_path / "seen.json"
    tests = str(DRIVER.parent)
    env = env | {"PYTHONPATH": os.pathsep.join(filter(None, [tests, env.get("PYTHONPATH")]))}
    r = subprocess.run(
        [sys.executable, str(DRIVER), address, str(raylet_of(node)), str(job), small_field.name,
         str(out)],
        cwd=driver_dir, env=env, capture_output=True, text=True, timeout=900,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    seen = json.loads(out.read_text())
    assert seen["trials"] >= 200 and 0 < seen["killed_at"] < seen["trials"]
    assert seen["nodes"] == [False, True]
    print(f"\nRay cluster sweep: {seen}")


def test_working_dir_must_hold_the_scenario(small_field, tmp_path):
    with pytest.raises(swarmslam.InvalidArgument, match="not inside working_dir"):
        swarmslam.sweep(small_field, GRID, trials=1, backend="ray", working_dir=tmp_path)


def test_the_local_backend_reports_progress(small_field):
    seen: list[tuple[int, int]] = []
    swarmslam.sweep(small_field, GRID, trials=2, progress=lambda d, t: seen.append((d, t)))
    assert seen == [(2, 8), (4, 8), (6, 8), (8, 8)]
