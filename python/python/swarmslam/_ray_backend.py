"""The Ray backend of :func:`swarmslam.sweep`: one Ray task per (grid point, trial).

Each task runs one trial natively (``_swarmslam.run_trial``, single-threaded, GIL released) and
returns its record, a dict of NumPy arrays; the driver gathers a point's records and computes
the summary with the same Rust code as a local run (``_swarmslam.summarize``). Trial ``m`` of a
run with base seed ``s`` depends only on ``s + m``, so the summaries equal the local backend's
(timings aside), whichever node ran a trial and however often.

**Paths.** Without ``working_dir`` the scenario path is made absolute against the driver's
working directory, since a Ray worker's working directory need not be the driver's; every node
must then read the scenario (and the data files it names) at that path, e.g. on a shared
filesystem. With ``working_dir`` (a folder holding the scenario and its data files), the job is
started with ``runtime_env={"working_dir": working_dir}``, Ray ships the folder to every node,
and the tasks get the scenario path relative to it, which each worker resolves inside its own
copy.

**Failures.** A task whose worker process or node dies is re-run elsewhere by Ray
(``max_retries``); an object lost with its node is rebuilt from its task the same way. An
exception raised by the trial itself (a bad estimator, say) is not retried: it would fail again,
and it fails its point.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import Any

from swarmslam import _swarmslam
from swarmslam.errors import InvalidArgument

_NEEDS_RAY = 'swarmslam.sweep(..., backend="ray") needs Ray: pip install "swarmslam[ray]"'
try:
    import ray
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(_NEEDS_RAY) from e
if not hasattr(ray, "remote"):  # a stray `ray/` folder on sys.path, not the package
    raise ImportError(_NEEDS_RAY)

#: Re-runs of a task after its worker or node died (Ray's default for tasks, stated here).
MAX_RETRIES = 3


@ray.remote(num_cpus=1, max_retries=MAX_RETRIES, retry_exceptions=False)
def _trial(path: str, trial: int, seed: int | None, overrides: dict[str, Any]) -> dict[str, Any]:
    return _swarmslam.run_trial(path, trial, seed=seed, overrides=overrides)


def task_path(path: str, working_dir: str | None) -> str:
    """The scenario path the tasks get: absolute, or relative to ``working_dir``.

    Raises:
        InvalidArgument: the scenario is not inside ``working_dir``.
    """
    path = os.path.abspath(path)
    if working_dir is None:
        return path
    root = os.path.abspath(working_dir)
    if os.path.commonpath([root, path]) != root:
        raise InvalidArgument(
            f"the scenario {path} is not inside working_dir {root}: Ray ships only that folder "
            "to the workers"
        )
    return os.path.relpath(path, root)


def connect(address: str | None, working_dir: str | None) -> None:
    """``ray.init`` unless Ray is initialised already: to the cluster at ``address`` (``None``:
    ``RAY_ADDRESS`` or a new local instance), with ``working_dir`` as the job's runtime env."""
    if ray.is_initialized():
        return
    runtime_env = None if working_dir is None else {"working_dir": os.path.abspath(working_dir)}
    ray.init(address=address, runtime_env=runtime_env, log_to_driver=False)


def run_points(
    path: str,
    points: Sequence[dict[str, Any]],
    trial_counts: Sequence[int | None],
    *,
    seed: int | None,
    address: str | None = None,
    working_dir: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[str | BaseException | None]:
    """Per point, its summary JSON text, or the exception that failed one of its trials (the
    other points still run); ``None`` for a point without a trial count (already failed).
    Every (point, trial) runs as one Ray task; ``progress(done, total)`` is called in the
    driver each time one finishes.
    """
    remote_path = task_path(path, working_dir)
    local_path = os.path.abspath(path)
    connect(address, working_dir)
    pending = [
        None if n is None else [_trial.remote(remote_path, m, seed, p) for m in range(n)]
        for p, n in zip(points, trial_counts, strict=True)
    ]
    if progress is not None:
        waiting = [r for refs in pending if refs is not None for r in refs]
        total = len(waiting)
        while waiting:
            ready, waiting = ray.wait(waiting, num_returns=1)
            progress(total - len(waiting), total)
    results: list[str | BaseException | None] = []
    for p, refs in zip(points, pending, strict=True):
        if refs is None:
            results.append(None)
            continue
        try:
            records = ray.get(refs)
            results.append(_swarmslam.summarize(local_path, records, seed=seed, overrides=p))
        except Exception as e:  # a failed task: its point fails, the others go on
            results.append(e)
    return results
