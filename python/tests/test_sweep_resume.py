"""sweep(out=...): finished points stored as they end, an interrupted sweep resumed with the
same results, and a folder of another sweep refused."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import swarmslam
from swarmslam.sweep import grid_points

GRID = {"estimators.1.particles": [5, 10, 15, 20]}


def stored(out: Path) -> list[str]:
    return sorted(p.name for p in out.glob("point-*.json"))


def same_points(a: list[swarmslam.SweepPoint], b: list[swarmslam.SweepPoint]) -> None:
    """Equal overrides, errors and summaries (wall-clock timings aside)."""
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert x.overrides == y.overrides and x.error == y.error
        for s in (x.summary, y.summary):
            for e in s["estimators"].values():
                e.pop("time_per_step_us")
        assert json.dumps(x.summary, default=list) == json.dumps(y.summary, default=list)


def test_points_are_stored_as_they_end_and_a_resume_runs_none_again(small_field, tmp_path):
    out = tmp_path / "sweep"
    first = swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out)
    assert stored(out) == [f"point-{i:04d}.json" for i in range(4)]
    identity = json.loads((out / "sweep.json").read_text())
    assert identity["points"] == grid_points(GRID)
    calls = []
    again = swarmslam.sweep(
        small_field, GRID, trials=1, seed=3, out=out, resume=True, progress=lambda d, t: calls.append(d)
    )
    assert calls == [], "every point was stored: nothing ran"
    # Stored points come back bit for bit, their timings included.
    for x, y in zip(first, again, strict=True):
        assert json.dumps(x.summary, default=list) == json.dumps(y.summary, default=list)


def test_an_interrupted_sweep_keeps_its_finished_points_and_resumes_to_the_same_results(
    small_field, tmp_path
):
    out = tmp_path / "sweep"

    def stop_after_two(done: int, total: int) -> None:
        if done >= 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out, progress=stop_after_two)
    assert stored(out) == ["point-0000.json", "point-0001.json"]
    ran = []
    resumed = swarmslam.sweep(
        small_field, GRID, trials=1, seed=3, out=out, resume=True, progress=lambda d, t: ran.append(d)
    )
    assert ran == [3, 4], "only points 2 and 3 ran"
    same_points(resumed, swarmslam.sweep(small_field, GRID, trials=1, seed=3))


def test_sigint_to_a_sweeping_process_keeps_the_finished_points(small_field, tmp_path):
    out = tmp_path / "sweep"
    # Python keeps SIGINT ignored when its parent started it so (a shell's background job, as a
    # CI runner may be): restore the KeyboardInterrupt handler an interactive session has.
    script = (
        "import signal, swarmslam\n"
        "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
        f"swarmslam.sweep({str(small_field)!r}, {{'estimators.1.particles': list(range(5, 45))}}, "
        f"trials=2, seed=3, out={str(out)!r})\n"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    child = subprocess.Popen(
        [sys.executable, "-c", script], env=env, stderr=subprocess.PIPE, stdout=subprocess.PIPE
    )
    deadline = time.monotonic() + 60
    while len(stored(out)) < 2 and time.monotonic() < deadline and child.poll() is None:
        time.sleep(0.02)
    assert child.poll() is None, "the sweep ended before it was interrupted"
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=60)
    err = err.decode()
    assert child.returncode != 0
    assert "KeyboardInterrupt" in err and "resume=True) continues it" in err, err
    kept = stored(out)
    assert 2 <= len(kept) < 40
    grid = {"estimators.1.particles": list(range(5, 45))}
    resumed = swarmslam.sweep(small_field, grid, trials=2, seed=3, out=out, resume=True)
    assert len(stored(out)) == 40
    head = {"estimators.1.particles": list(range(5, 9))}
    same_points(resumed[:4], swarmslam.sweep(small_field, head, trials=2, seed=3))


def test_a_folder_of_another_sweep_is_refused_unless_forced(small_field, tmp_path):
    out = tmp_path / "sweep"
    swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out)
    for kwargs in ({}, {"resume": True}):
        with pytest.raises(swarmslam.InvalidArgument, match="another sweep's points .4 stored."):
            swarmslam.sweep(small_field, GRID, trials=1, seed=4, out=out, **kwargs)
    # The same sweep again starts afresh; force replaces another's points.
    swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out)
    other = swarmslam.sweep(small_field, {"estimators.1.particles": [7]}, trials=1, seed=4, out=out, force=True)
    assert other[0].ok and stored(out) == ["point-0000.json"]
    with pytest.raises(swarmslam.InvalidArgument, match="out is None"):
        swarmslam.sweep(small_field, GRID, resume=True)
    with pytest.raises(swarmslam.InvalidArgument, match="exclude each other"):
        swarmslam.sweep(small_field, GRID, out=out, resume=True, force=True)
    with pytest.raises(swarmslam.InvalidArgument, match="not JSON"):
        swarmslam.sweep(small_field, {"estimators.1.particles": [object()]}, out=out)


def test_a_damaged_point_file_is_a_clear_error(small_field, tmp_path):
    out = tmp_path / "sweep"
    swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out)
    (out / "point-0002.json").write_text('{"index": 2, "summ')
    with pytest.raises(swarmslam.InvalidArgument, match="point-0002.json cannot be read"):
        swarmslam.sweep(small_field, GRID, trials=1, seed=3, out=out, resume=True)
