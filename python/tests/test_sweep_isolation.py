"""sweep(isolation="process"): a point whose worker process dies fails alone, the others equal
the in-process sweep's; the default mode equals isolation="none" for healthy sweeps.

The deaths are real: a point with a million FastSLAM particles (the scenario limit) under a
400 MiB address-space cap makes Rust's allocator abort its worker ("memory allocation of N bytes
failed", SIGABRT), and a worker SIGKILLed from here (as the out-of-memory killer would) dies
mid-point or between points.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from pathlib import Path

import pytest

import swarmslam
from swarmslam.sweep import grid_points
from test_run_scenario import assert_same

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux"),
    reason="the worker's RLIMIT_AS cap and the /proc scan of the tests are Linux's",
)

#: Particles that cannot fit in CAP_MB: the scenario's limit, about 4 GB of filter state.
HUGE = 1_000_000
#: The healthy points of a small sweep need well under this (the worker itself about 160 MiB).
CAP_MB = 400
GRID = {"estimators.1.particles": [10, HUGE, 15]}
HEALTHY = {"estimators.1.particles": [10, 15]}


def workers() -> list[int]:
    """The pids of this process's live sweep worker processes (children running our boot code)."""
    me, found = os.getpid(), []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            cmdline = (entry / "cmdline").read_bytes()
        except OSError:  # it exited meanwhile
            continue
        state, ppid = stat.rsplit(")", 1)[1].split()[:2]
        if int(ppid) == me and state != "Z" and b"swarmslam._local_backend" in cmdline:
            found.append(int(entry.name))
    return found


def wait_dead(pid: int) -> None:
    """Return once the child ``pid`` has exited, every thread of it, leaving it to be reaped."""
    os.waitid(os.P_PID, pid, os.WEXITED | os.WNOWAIT)


def test_a_point_that_aborts_its_worker_fails_alone(small_field, capsys):
    calls = []
    points = swarmslam.sweep(
        small_field,
        GRID,
        trials=2,
        seed=3,
        threads=2,
        memory_limit_mb=CAP_MB,
        progress=lambda done, total: calls.append((done, total, os.getpid())),
    )
    assert [p.overrides for p in points] == grid_points(GRID)
    assert [p.ok for p in points] == [True, False, True]
    bad = points[1]
    assert bad.summary is None
    assert bad.error.startswith(
        "WorkerDied: the worker process running this point died of SIGABRT"
    ), bad.error
    assert "memory allocation of" in bad.error and "failed" in bad.error, bad.error
    assert f"memory_limit_mb={CAP_MB}" in bad.error, bad.error
    assert "memory allocation of" in capsys.readouterr().err, "the worker's stderr is copied here"
    # The other points, the last one in a new worker, equal an in-process sweep bit for bit.
    reference = swarmslam.sweep(small_field, HEALTHY, trials=2, seed=3, isolation="none")
    for p, ref in zip((points[0], points[2]), reference, strict=True):
        assert p.overrides == ref.overrides and p.error is None
        assert_same(p.summary, ref.summary)
    # Progress after every point, in this process.
    assert calls == [(2, 6, os.getpid()), (4, 6, os.getpid()), (6, 6, os.getpid())]
    assert workers() == [], "the sweep left a worker process behind"


def test_on_error_raise_raises_the_dead_workers_error(small_field):
    calls = []
    with pytest.raises(swarmslam.WorkerDied, match="died of SIGABRT") as info:
        swarmslam.sweep(
            small_field,
            GRID,
            trials=1,
            seed=3,
            threads=2,
            memory_limit_mb=CAP_MB,
            on_error="raise",
            progress=lambda done, total: calls.append(done),
        )
    assert isinstance(info.value, swarmslam.RunError)
    assert info.value.returncode == -signal.SIGABRT
    assert calls == [1], "the sweep must stop at the failed point"
    assert workers() == []


def test_a_worker_killed_mid_point_fails_that_point_only(small_field):
    # Point 1 (20 000 particles, one thread) runs for seconds; it is killed 0.3 s in, as the
    # out-of-memory killer would kill it. Point 2 then runs in a new worker.
    grid = {"estimators.1.particles": [10, 20_000, 15]}
    killed: list[int] = []
    killers: list[threading.Thread] = []

    def kill_soon() -> None:
        time.sleep(0.3)
        for pid in workers():
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    def progress(done: int, total: int) -> None:
        if done == 1:  # point 0 is done; point 1 is being sent to the worker
            killers.append(threading.Thread(target=kill_soon))
            killers[0].start()

    points = swarmslam.sweep(small_field, grid, trials=1, seed=4, threads=1, progress=progress)
    for thread in killers:
        thread.join()
    assert len(killed) == 1, killed
    assert [p.ok for p in points] == [True, False, True]
    assert points[1].error.startswith(
        "WorkerDied: the worker process running this point died of SIGKILL"
    ), points[1].error
    reference = swarmslam.sweep(small_field, HEALTHY, trials=1, seed=4, isolation="none")
    for p, ref in zip((points[0], points[2]), reference, strict=True):
        assert_same(p.summary, ref.summary)


def test_a_worker_killed_between_points_is_replaced_and_nothing_fails(small_field):
    killed: list[int] = []

    def progress(done: int, total: int) -> None:
        if done == 1:  # the worker is idle, waiting for point 1
            (pid,) = workers()
            os.kill(pid, signal.SIGKILL)
            wait_dead(pid)
            killed.append(pid)

    points = swarmslam.sweep(small_field, HEALTHY, trials=1, seed=2, progress=progress)
    assert len(killed) == 1
    assert [p.error for p in points] == [None, None]
    reference = swarmslam.sweep(small_field, HEALTHY, trials=1, seed=2, isolation="none")
    for p, ref in zip(points, reference, strict=True):
        assert_same(p.summary, ref.summary)


def test_the_default_isolation_equals_in_process_for_healthy_and_failing_points(small_field):
    grid = {"estimators.1.particles": [5, 0, 15], "sensors.landmarks.sigma_r": [0.1, 0.3]}
    default = swarmslam.sweep(small_field, grid, trials=2, seed=1)
    in_process = swarmslam.sweep(small_field, grid, trials=2, seed=1, isolation="none")
    assert [p.overrides for p in default] == [p.overrides for p in in_process]
    assert [p.error for p in default] == [p.error for p in in_process]
    assert [p.ok for p in default] == [True, True, False, False, True, True]
    for d, n in zip(default, in_process, strict=True):
        if d.ok:
            assert_same(d.summary, n.summary)
            assert_same(d.summary, swarmslam.run_scenario(small_field, 2, 1, overrides=d.overrides))


def test_an_error_raised_in_the_worker_comes_back_as_in_process(small_field):
    # threads=0 passes the scenario check and is refused by the run itself, in the worker.
    kwargs = {"trials": 1, "threads": 0}
    for isolation in ("process", "none"):
        (point,) = swarmslam.sweep(
            small_field, {"estimators.1.particles": [5]}, isolation=isolation, **kwargs
        )
        assert point.error == "InvalidArgument: threads: must be at least 1", point.error
        with pytest.raises(swarmslam.InvalidArgument, match="threads: must be at least 1"):
            swarmslam.sweep(small_field, HEALTHY, isolation=isolation, on_error="raise", **kwargs)


class Sigma:
    """A value the scenario takes through ``__float__``; importable, so it pickles."""

    def __float__(self) -> float:
        return 0.2


def test_overrides_travel_to_the_worker_or_fail_their_point_with_why(small_field):
    class Local(Sigma):  # defined in a function: it cannot be pickled
        pass

    grid = {"sensors.landmarks.sigma_r": [Sigma(), Local(), 0.2]}
    points = swarmslam.sweep(small_field, grid, trials=1, seed=6)
    assert [p.ok for p in points] == [True, False, True]
    assert points[1].error.startswith(
        "InvalidArgument: the overrides of this point cannot be sent to the worker process"
    ), points[1].error
    assert 'isolation="none"' in points[1].error
    in_process = swarmslam.sweep(small_field, grid, trials=1, seed=6, isolation="none")
    assert all(p.ok for p in in_process)
    for p in (points[0], points[2], in_process[1]):
        assert_same(p.summary, in_process[2].summary)


def test_bad_isolation_arguments_are_refused(small_field):
    with pytest.raises(swarmslam.InvalidArgument, match="isolation"):
        swarmslam.sweep(small_field, HEALTHY, isolation="thread")
    with pytest.raises(swarmslam.InvalidArgument, match="positive"):
        swarmslam.sweep(small_field, HEALTHY, memory_limit_mb=0)
    with pytest.raises(TypeError, match="memory_limit_mb"):
        swarmslam.sweep(small_field, HEALTHY, memory_limit_mb=1.5)
    with pytest.raises(swarmslam.InvalidArgument, match='isolation="process"'):
        swarmslam.sweep(small_field, HEALTHY, isolation="none", memory_limit_mb=CAP_MB)
    with pytest.raises(swarmslam.InvalidArgument, match='backend="local"'):
        swarmslam.sweep(small_field, HEALTHY, backend="ray", memory_limit_mb=CAP_MB)
