"""Batch runs from Python: :func:`run_scenario` and :func:`sweep`.

:func:`run_scenario` is ``swarmslam run``; :func:`sweep` runs a grid of scenario overrides, on
this machine or as Ray tasks on a cluster.

Both return the CLI's ``summary.json`` structure as a dict, with every ``per_trial`` list as a
float64 NumPy array (``null`` → NaN). Every metric is a pure function of the scenario, the
overrides and the seed, so the two sweep backends give identical summaries; the one exception is
``time_per_step_us``, wall-clock time that depends on the machine and its load.
"""

from __future__ import annotations

import itertools
import json
import os
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from swarmslam import _local_backend, _swarmslam
from swarmslam._local_backend import contained, failure
from swarmslam._spaces import check_seed
from swarmslam._sweep_store import SweepStore, sweep_identity
from swarmslam.errors import EstimatorFailed, InvalidArgument
from swarmslam.estimator import estimator_ids

__all__ = ["SweepPoint", "grid_points", "run_scenario", "summary_from_json", "sweep"]

PathLike = str | os.PathLike[str]


def summary_from_json(text: str) -> dict[str, Any]:
    """A ``summary.json`` text as a dict, ``per_trial`` lists as float64 arrays (null → NaN)."""
    return _arrays(json.loads(text))


def _arrays(node: Any) -> Any:
    if isinstance(node, dict):
        return {
            k: (
                np.array([np.nan if x is None else x for x in v], dtype=np.float64)
                if k == "per_trial" and isinstance(v, list)
                else _arrays(v)
            )
            for k, v in node.items()
        }
    return node


def run_scenario(
    path: PathLike,
    trials: int | None = None,
    seed: int | None = None,
    *,
    max_time: float | None = None,
    overrides: Mapping[str, Any] | None = None,
    threads: int | None = None,
    records: bool = False,
    estimators: Sequence[Any] | None = None,
    out: PathLike | None = None,
) -> dict[str, Any]:
    """Run every trial of a scenario, as ``swarmslam run`` does, and return its summary.

    Args:
        path: The scenario TOML file.
        trials: Number of trials instead of the file's ``trials``.
        seed: Base seed instead of the file's ``seed``; trial ``m`` uses ``seed + m``.
        max_time: Time limit of each trial in seconds instead of ``timing.max_time``.
        overrides: Dotted scenario keys and values applied to the text before parsing
            (``{"estimators.0.particles": 50}``); unknown keys raise ``ScenarioError``.
        threads: Worker threads (``None``: all cores; the result does not depend on it).
        records: Also return each trial's record (truth and estimates at the evaluation steps,
            errors, final maps) under the key ``"records"``: a list of dicts of NumPy arrays.
        estimators: Python estimators (:class:`swarmslam.Estimator` or any object with its
            four methods) run beside the scenario's own on the same frames, with the same
            metrics and files; their rows follow the scenario's. The same objects serve every
            trial (``reset(context)`` starts each), so the trials then run one after the other
            on this thread, holding the GIL, whatever ``threads`` says.
        out: Write the files of ``swarmslam run --out`` (``summary.json``, ``errors.csv``,
            ``report.svg``, ``trial-NNN/<id>.tum``...) into this folder.

    Returns:
        The ``summary.json`` structure (``scenario``, ``seed``, ``trials``, ``estimators`` →
        ``{id: {metric: {pooled, mean, std, per_trial}}}``) with ``per_trial`` as NumPy arrays.

    Raises:
        swarmslam.ScenarioNotFoundError: the file does not exist.
        swarmslam.ScenarioError: the scenario (with its overrides) is invalid.
        swarmslam.InvalidArgument: ``trials`` or ``threads`` is out of range, or an
            estimator id is invalid or used twice.
        TypeError: an estimator lacks one of the four methods.
        swarmslam.EstimatorFailed: a Python estimator raised or returned an unusable value;
            raised after the run, once the other estimators' results (and files) are complete.
    """
    pairs = estimator_ids(list(estimators)) if estimators is not None else None
    text, recs, failures = _swarmslam.run_scenario(
        os.fspath(path),
        trials=trials,
        seed=check_seed(seed),
        max_time=max_time,
        overrides=overrides,
        threads=threads,
        records=records,
        estimators=pairs,
        out=None if out is None else os.fspath(out),
    )
    summary = summary_from_json(text)
    if records:
        summary["records"] = recs
    if failures:
        raise EstimatorFailed(failures, summary)
    return summary


@dataclass(frozen=True)
class SweepPoint:
    """One grid point of a :func:`sweep`: its run summary, or why the point failed."""

    #: The overrides of this point, ``{dotted key: value}``, in grid order.
    overrides: dict[str, Any]
    #: The run summary, as returned by :func:`run_scenario`; ``None`` if the point failed.
    summary: dict[str, Any] | None = field(repr=False)
    #: Why the point failed (``"ScenarioError: ..."``, the exception's class and message), or
    #: ``None`` if it ran.
    error: str | None = None

    @property
    def ok(self) -> bool:
        """True if the point ran (its :attr:`summary` is set)."""
        return self.error is None


def grid_points(grid: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """The Cartesian product of ``grid`` as override dicts, the last key varying fastest.

    Raises:
        TypeError: a key is not a str, or a value list is a str or not a sequence.
        InvalidArgument: a value list is empty.
    """
    keys = list(grid)
    values = []
    for k in keys:
        if not isinstance(k, str):
            raise TypeError(f"grid keys must be dotted scenario keys (str), got {k!r}")
        v = grid[k]
        if isinstance(v, (str, bytes)) or not isinstance(v, Sequence):
            raise TypeError(f"grid[{k!r}] must be a list of values, got {type(v).__name__}")
        if len(v) == 0:
            raise InvalidArgument(f"grid[{k!r}] is empty")
        values.append(list(v))
    return [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*values)]


def sweep(
    path: PathLike,
    grid: Mapping[str, Sequence[Any]],
    *,
    trials: int | None = None,
    seed: int | None = None,
    backend: Literal["local", "ray"] = "local",
    threads: int | None = None,
    on_error: Literal["keep", "raise"] = "keep",
    address: str | None = None,
    working_dir: PathLike | None = None,
    progress: Callable[[int, int], None] | None = None,
    isolation: Literal["process", "none"] = "process",
    memory_limit_mb: int | None = None,
    out: PathLike | None = None,
    resume: bool = False,
    force: bool = False,
) -> list[SweepPoint]:
    """Run a scenario at every point of a grid of overrides.

    A point that fails (its overrides make the scenario invalid, an estimator cannot be built,
    a trial fails, and with ``isolation="process"`` a trial that takes its process down) fails
    alone: its :class:`SweepPoint` carries the message in ``error`` and no summary, and the other
    points still run and return their summaries.

    Args:
        path: The scenario TOML file.
        grid: Dotted scenario key → list of values, e.g.
            ``{"estimators.0.particles": [10, 50, 100], "sensors.lidar.beams": [90, 360]}``;
            every combination is run (``itertools.product`` order, last key fastest).
        trials: Trials per point instead of the file's ``trials``.
        seed: Base seed of every point instead of the file's (common random numbers: point
            ``p`` trial ``m`` uses seed ``seed + m`` for every ``p``).
        backend: ``"local"`` runs each point's trials on this machine's cores (rayon);
            ``"ray"`` submits one Ray task per (point, trial) to the Ray cluster that
            ``ray.init()`` connected to (or to ``address``; a new local Ray if neither),
            needs ``pip install swarmslam[ray]``, and gathers the records into the same
            summaries. Tasks lost with a dead worker or node are re-run by Ray.
        threads: Threads of the local backend that run a point's trials (``None``: all cores);
            with ``isolation="process"``, the worker process's threads (the points run one
            after the other, in one worker at a time, so the parallelism is the same).
        on_error: ``"keep"`` (default) returns failed points with their ``error``;
            ``"raise"`` raises the first point's error instead, before any trial runs when
            it is a bad scenario.
        address: The Ray backend's cluster, e.g. ``"10.0.0.5:6379"`` or ``"auto"`` (``None``:
            ``RAY_ADDRESS``, else a new local Ray); ignored if ``ray.init`` was called already.
        working_dir: The Ray backend's job folder: Ray ships it to every node, and the tasks
            get the scenario path relative to it, so the scenario and the data files it names
            travel with the job (the scenario must lie inside). ``None``: the tasks get the
            absolute path, which every node must be able to read.
        progress: Called as ``progress(done, total)`` in this process as trials finish (the
            local backend: after each point, ``total`` counting every point's trials).
        isolation: Where the local backend runs the points. ``"process"`` (default): in a
            worker process (a fresh interpreter, not a fork), so a point whose trial aborts or
            kills the process (Rust's "memory allocation of N bytes failed" abort, a stack
            overflow, the out-of-memory killer) fails alone with a
            :class:`~swarmslam.WorkerDied` error naming the signal and the worker's first
            stderr lines, and a new worker runs the next points. The summaries are bit for bit
            those of ``"none"``; the override values must pickle (plain values do; a point
            whose values do not fails with ``InvalidArgument``). Its cost (``benchmarks/sweep_isolation.py``, a loaded 2-core
            machine): the worker's start, 0.4-0.75 s (a new interpreter importing swarmslam),
            once per sweep and again after each death, and under 1 ms per point for its
            request and reply (within the measurement's noise). The default: that price is
            small next to a sweep's trials, and losing the session (and every finished point)
            to one point is not. ``"none"``: in this process, as before (no start; a native
            abort ends the session). The Ray backend ignores it: its tasks run in Ray's
            worker processes.
        memory_limit_mb: With ``isolation="process"``, cap the worker's address space at this
            many MiB (``RLIMIT_AS``; POSIX), so a point that would take the machine's memory
            fails alone instead (an allocation beyond the cap aborts the worker). The cap
            counts virtual memory: the worker's interpreter and libraries take about 160 MiB
            of it before a point runs, and each thread may reserve more. ``None``: no cap.
        out: A folder where each point's summary is stored the moment the point is done
            (``point-NNNN.json``, written atomically, beside ``sweep.json`` naming the sweep:
            the scenario file's SHA-256, the grid, ``trials`` and ``seed``), so an interrupted
            sweep (Ctrl-C, SIGTERM, a lost session) keeps its finished points. The Ray backend
            stores its points when the sweep's tasks are gathered, at the end. A folder holding
            another sweep's points is refused unless ``force`` or ``resume``; the same sweep
            again starts afresh. The grid's values must be JSON (plain values are).
        resume: With ``out``, continue the sweep stored there: its stored points are not run
            again and come back as they were stored (bit for bit, their ``time_per_step_us``
            included); it must be the same sweep. The points that failed run again.
        force: With ``out``, replace the points of another sweep stored there.

    Returns:
        One :class:`SweepPoint` per grid point, in grid order.

    Raises:
        swarmslam.InvalidArgument: a bad ``backend``, ``on_error``, ``isolation``,
            ``memory_limit_mb`` (not positive, or without a local worker process), seed or empty
            grid list.
        TypeError: ``memory_limit_mb`` is not an int.
        swarmslam.ScenarioError: with ``on_error="raise"``, a point's overrides make the
            scenario invalid (every point is checked before any trial runs).
        swarmslam.RunError: with ``on_error="raise"``, a point failed while running: the
            exception the point raised (in a worker, rebuilt here: a Rust panic there becomes a
            ``RunError`` with its message), or :class:`~swarmslam.WorkerDied` if its worker
            process died; also, whatever ``on_error`` says, a worker process cannot be started.
        ImportError: ``backend="ray"`` without Ray installed.
        KeyboardInterrupt: the sweep was interrupted; with ``out``, the finished points are
            stored there and a line on stderr says how to resume.
    """
    points = grid_points(grid)
    seed = check_seed(seed)
    path = os.fspath(path)
    if out is None and (resume or force):
        raise InvalidArgument("resume and force apply to a sweep stored with out=; out is None")
    if resume and force:
        raise InvalidArgument("resume=True and force=True exclude each other")
    if backend not in ("local", "ray"):
        raise InvalidArgument(f'backend must be "local" or "ray", got {backend!r}')
    if on_error not in ("keep", "raise"):
        raise InvalidArgument(f'on_error must be "keep" or "raise", got {on_error!r}')
    _check_isolation(backend, isolation, memory_limit_mb)
    store = None
    if out is not None:
        identity = sweep_identity(path, points, trials, seed)
        store = SweepStore(os.fspath(out), identity, resume=resume, force=force)
    try:
        return _run_sweep(
            path,
            points,
            trials=trials,
            seed=seed,
            backend=backend,
            threads=threads,
            on_error=on_error,
            address=address,
            working_dir=working_dir,
            progress=progress,
            isolation=isolation,
            memory_limit_mb=memory_limit_mb,
            store=store,
        )
    except KeyboardInterrupt:
        if store is not None:
            stored = len(store.stored_points())
            print(
                f"swarmslam.sweep interrupted: {stored} of {len(points)} points are stored in "
                f"{store.out}; sweep(..., out={store.out!r}, resume=True) continues it",
                file=sys.stderr,
            )
        raise
    finally:
        if store is not None:
            store.close()


def _run_sweep(
    path: str,
    points: list[dict[str, Any]],
    *,
    trials: int | None,
    seed: int | None,
    backend: str,
    threads: int | None,
    on_error: str,
    address: str | None,
    working_dir: PathLike | None,
    progress: Callable[[int, int], None] | None,
    isolation: str,
    memory_limit_mb: int | None,
    store: SweepStore | None,
) -> list[SweepPoint]:
    """The body of :func:`sweep` once its arguments are checked (and its folder, if any, held)."""
    finished = {} if store is None else {i: t for i, t in store.done.items() if i < len(points)}

    def keep(i: int, text: str) -> None:
        if store is not None:
            store.store(i, points[i], text)

    # Check every point before running any, so a bad point fails fast.
    counts: list[int | None] = []
    errors: list[str | None] = []
    for p in points:
        try:
            info = _swarmslam.scenario_info(path, trials=trials, seed=seed, overrides=p)
        except BaseException as e:
            if on_error == "raise" or not contained(e):
                raise
            counts.append(None)
            errors.append(failure(e))
        else:
            counts.append(info["trials"])
            errors.append(None)
    if backend == "local":
        local = _local_backend.run_points(
            path,
            points,
            counts,
            errors,
            trials=trials,
            seed=seed,
            threads=threads,
            isolation=isolation,
            memory_limit_mb=memory_limit_mb,
            raise_first=on_error == "raise",
            progress=progress,
            finished=finished,
            on_point=keep,
        )
        return [
            SweepPoint(p, None if text is None else summary_from_json(text), err)
            for p, (text, err) in zip(points, local, strict=True)
        ]
    from swarmslam import _ray_backend

    results = _ray_backend.run_points(
        path,
        points,
        [None if i in finished else n for i, n in enumerate(counts)],
        seed=seed,
        address=address,
        working_dir=None if working_dir is None else os.fspath(working_dir),
        progress=progress,
    )
    out = []
    for i, (p, err, result) in enumerate(zip(points, errors, results, strict=True)):
        if i in finished:
            out.append(SweepPoint(p, summary_from_json(finished[i])))
        elif isinstance(result, BaseException):
            if on_error == "raise":
                raise result
            out.append(SweepPoint(p, None, failure(result)))
        elif result is None:
            out.append(SweepPoint(p, None, err))
        else:
            keep(i, result)
            out.append(SweepPoint(p, summary_from_json(result)))
    return out


def _check_isolation(backend: str, isolation: str, memory_limit_mb: int | None) -> None:
    """Raise ``InvalidArgument`` (``TypeError``) for a bad ``isolation`` or ``memory_limit_mb``."""
    if isolation not in ("process", "none"):
        raise InvalidArgument(f'isolation must be "process" or "none", got {isolation!r}')
    if memory_limit_mb is None:
        return
    if isinstance(memory_limit_mb, bool) or not isinstance(memory_limit_mb, int):
        raise TypeError(f"memory_limit_mb must be an int, got {type(memory_limit_mb).__name__}")
    if memory_limit_mb <= 0:
        raise InvalidArgument(f"memory_limit_mb must be positive, got {memory_limit_mb}")
    if backend != "local" or isolation != "process":
        raise InvalidArgument(
            'memory_limit_mb caps the local backend\'s worker process: it needs backend="local" '
            f'and isolation="process" (got backend={backend!r}, isolation={isolation!r})'
        )
