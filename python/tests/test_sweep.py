"""sweep(): the Cartesian grid, early errors, and the Ray backend equal to the local one."""

from __future__ import annotations

import importlib.util

import pytest

import swarmslam
from swarmslam.sweep import grid_points
from test_run_scenario import assert_same

GRID = {"estimators.1.particles": [5, 15], "sensors.landmarks.sigma_r": [0.1, 0.3]}


def test_grid_points_are_the_cartesian_product_last_key_fastest():
    assert grid_points({"a": [1, 2], "b": ["x", "y", "z"]}) == [
        {"a": 1, "b": "x"},
        {"a": 1, "b": "y"},
        {"a": 1, "b": "z"},
        {"a": 2, "b": "x"},
        {"a": 2, "b": "y"},
        {"a": 2, "b": "z"},
    ]
    with pytest.raises(TypeError):
        grid_points({"a": "12"})
    with pytest.raises(swarmslam.InvalidArgument):
        grid_points({"a": []})


def test_local_sweep_runs_each_point_like_run_scenario(small_field):
    points = swarmslam.sweep(small_field, GRID, trials=2, seed=1)
    assert [p.overrides for p in points] == grid_points(GRID)
    for p in points:
        assert_same(p.summary, swarmslam.run_scenario(small_field, 2, 1, overrides=p.overrides))
    rmse = [p.summary["estimators"]["fastslam1"]["position_rmse_m"]["pooled"] for p in points]
    assert len(set(rmse)) == len(rmse), "the overrides must change the runs"


def test_a_bad_point_fails_before_anything_runs_with_on_error_raise(small_field):
    with pytest.raises(swarmslam.ScenarioError, match="bogus"):
        swarmslam.sweep(small_field, {"estimators.1.bogus": [1]}, trials=1, on_error="raise")
    with pytest.raises(swarmslam.InvalidArgument, match="backend"):
        swarmslam.sweep(small_field, GRID, backend="dask")
    with pytest.raises(swarmslam.InvalidArgument, match="on_error"):
        swarmslam.sweep(small_field, GRID, on_error="ignore")


def test_a_failing_point_fails_alone_with_its_message(small_field):
    grid = {"estimators.1.particles": [5, 0, 15]}
    points = swarmslam.sweep(small_field, grid, trials=1, seed=3)
    assert [p.ok for p in points] == [True, False, True]
    bad = points[1]
    assert bad.summary is None
    assert bad.error.startswith("ScenarioError: "), bad.error
    assert "particles" in bad.error, bad.error
    for p in (points[0], points[2]):
        assert p.error is None
        assert_same(p.summary, swarmslam.run_scenario(small_field, 1, 3, overrides=p.overrides))
    # An unknown key fails every point of its row, and the others still run.
    points = swarmslam.sweep(small_field, {"estimators.1.particles": [5], "x": [1]}, trials=1)
    assert [p.ok for p in points] == [False]
    assert "unknown field" in points[0].error, points[0].error


def ray_installed() -> bool:
    """True if Ray is importable (not just a stray ``ray/`` folder, e.g. Ray's own /tmp/ray)."""
    if importlib.util.find_spec("ray") is None:
        return False
    import ray

    return hasattr(ray, "remote")


@pytest.mark.skipif(
    not ray_installed(),
    reason="Ray is not installed (pip install 'swarmslam[ray]'); the Ray backend is untested",
)
def test_ray_backend_equals_local(small_field):
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = swarmslam.sweep(small_field, GRID, trials=2, seed=7, backend="ray")
    finally:
        ray.shutdown()
    local = swarmslam.sweep(small_field, GRID, trials=2, seed=7, backend="local")
    assert [p.overrides for p in remote] == [p.overrides for p in local]
    for r, loc in zip(remote, local, strict=True):
        assert_same(r.summary, loc.summary)


@pytest.mark.skipif(
    not ray_installed(),
    reason="Ray is not installed (pip install 'swarmslam[ray]'); the Ray backend is untested",
)
def test_ray_workers_get_the_scenario_path_made_absolute(small_field, tmp_path, monkeypatch):
    import ray

    # The driver names the scenario relative to its own working directory; the workers start in
    # another one (an empty runtime_env working_dir), where that relative path names nothing.
    monkeypatch.chdir(small_field.parent.parent)
    relative = f"{small_field.parent.name}/{small_field.name}"
    elsewhere = tmp_path / "worker_dir"
    elsewhere.mkdir()
    ray.init(
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        runtime_env={"working_dir": str(elsewhere)},
    )
    try:
        grid = {"estimators.1.particles": [5]}
        remote = swarmslam.sweep(relative, grid, trials=1, seed=3, backend="ray")
    finally:
        ray.shutdown()
    local = swarmslam.sweep(small_field, grid, trials=1, seed=3, backend="local")
    assert_same(remote[0].summary, local[0].summary)


@pytest.mark.skipif(not ray_installed(), reason="Ray is not installed")
def test_ray_backend_contains_a_failing_point(small_field):
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        grid = {"estimators.1.particles": [5, 0]}
        points = swarmslam.sweep(small_field, grid, trials=2, seed=7, backend="ray")
    finally:
        ray.shutdown()
    assert [p.ok for p in points] == [True, False]
    assert "particles" in points[1].error, points[1].error
    local = swarmslam.sweep(small_field, {"estimators.1.particles": [5]}, trials=2, seed=7)
    assert_same(points[0].summary, local[0].summary)
