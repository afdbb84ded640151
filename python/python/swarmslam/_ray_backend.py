"""The Ray backend of :func:`swarmslam.sweep`: one Ray task per (grid point, trial).

Each task runs one trial natively (``_swarmslam.run_trial``, single-threaded, GIL released) and
returns its record, a dict of NumPy arrays; the driver gathers a point's records and computes
the summary with the same Rust code as a local run (``_swarmslam.summarize``). Trial ``m`` of a
run with base seed ``s`` depends only on ``s + m``, so the summaries equal the local backend's
(timings aside).

The scenario path is made absolute (against the driver's working directory) before it is sent,
since a Ray worker's working directory need not be the driver's. On a multi-node cluster the
scenario file and any data file it names must be readable at the
same path on every node (a shared filesystem, or Ray's ``runtime_env={"working_dir": ...}``).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

from swarmslam import _swarmslam

_NEEDS_RAY = 'swarmslam.sweep(..., backend="ray") needs Ray: pip install "swarmslam[ray]"'
try:
    import ray
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(_NEEDS_RAY) from e
if not hasattr(ray, "remote"):  # a stray `ray/` folder on sys.path, not the package
    raise ImportError(_NEEDS_RAY)


@ray.remote(num_cpus=1)
def _trial(path: str, trial: int, seed: int | None, overrides: dict[str, Any]) -> dict[str, Any]:
    return _swarmslam.run_trial(path, trial, seed=seed, overrides=overrides)


def run_points(
    path: str,
    points: Sequence[dict[str, Any]],
    trial_counts: Sequence[int | None],
    *,
    seed: int | None,
) -> list[str | BaseException | None]:
    """Per point, its summary JSON text, or the exception that failed one of its trials (the
    other points still run); ``None`` for a point without a trial count (already failed).
    Every (point, trial) runs as one Ray task.

    Connects with ``ray.init()`` (a local Ray instance) unless Ray is already initialised.
    ``path`` is resolved against this process's working directory first.
    """
    path = os.path.abspath(path)
    if not ray.is_initialized():
        ray.init()
    pending = [
        None if n is None else [_trial.remote(path, m, seed, p) for m in range(n)]
        for p, n in zip(points, trial_counts, strict=True)
    ]
    results: list[str | BaseException | None] = []
    for p, refs in zip(points, pending, strict=True):
        if refs is None:
            results.append(None)
            continue
        try:
            results.append(_swarmslam.summarize(path, ray.get(refs), seed=seed, overrides=p))
        except Exception as e:  # a failed task: its point fails, the others go on
            results.append(e)
    return results
