"""Exported measurement logs: :func:`export` writes one, :func:`read_log` reads it with numpy alone.

An export folder holds ``log.json`` (format, scenario, robot and sensor metadata, the world's
landmarks, the trials, the description of every array) and one ``trial-NNN.npz`` per trial,
with ``trial-NNN.mcap`` beside it: the same trial as JSON messages Foxglove opens and the
``mcap`` package reads. ``docs/log_format.md`` in the repository documents every field with its
unit. The files need nothing of this package to read: ``numpy.load("trial-000.npz")`` and
``json.load`` suffice; :func:`read_log` only adds the checks and the per-step views.

Arrays marked TRUTH in ``log.json`` (``truth``, ``truth_initial``, and the landmark map in
``meta["landmarks"]``) are for evaluation; an estimator that reads them is no longer comparable.
``landmark_id`` is for known-association estimators only.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarmslam import _swarmslam
from swarmslam.errors import EstimatorFailed
from swarmslam.estimator import estimator_ids
from swarmslam.sweep import summary_from_json

#: The format name and the versions this reader understands.
LOG_FORMAT = "swarmslam-log"
LOG_VERSIONS = (1, 2)


def export(
    path: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    trials: int | None = None,
    seed: int | None = None,
    max_time: float | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> Log:
    """Record the scenario's trials and write their logs into ``out`` (``swarmslam export``).

    Trial ``m`` is the simulation ``swarmslam run`` drives for that trial and seed, so the data is
    exactly what the built-in estimators see.

    Args:
        path: The scenario file.
        out: The output folder (created if needed).
        trials: Number of trials (default: the scenario's).
        seed: Base seed (default: the scenario's).
        max_time: Time limit per trial, seconds (default: the scenario's).
        overrides: ``{"dotted.key": value}`` written into the scenario before it is parsed.

    Returns:
        The export, read back with :func:`read_log`.

    Raises:
        swarmslam.ScenarioError: A bad scenario or override.
        swarmslam.InvalidArgument: A bad trial count or time limit.
        swarmslam.RunError: A file could not be written.
    """
    _swarmslam.export(
        os.fspath(path),
        os.fspath(out),
        trials=trials,
        seed=seed,
        max_time=max_time,
        overrides=dict(overrides) if overrides is not None else None,
    )
    return read_log(out)


def replay(
    log_dir: str | os.PathLike[str],
    scenario: str | os.PathLike[str] | None = None,
    out: str | os.PathLike[str] | None = None,
    *,
    threads: int | None = None,
    records: bool = False,
    estimators: Sequence[Any] | None = None,
) -> dict[str, Any]:
    """Run estimators on an exported log instead of the simulator (``swarmslam replay``).

    The estimators see the frames and context of the live run, bit for bit, so the result is the
    one :func:`swarmslam.run_scenario` returns for the exported scenario and seed (timings aside).

    Args:
        log_dir: The export folder (written by :func:`export` or ``swarmslam export``).
        scenario: A scenario file whose ``[[estimators]]`` and ``[evaluation]`` replace the log's
            own; the rest of the file is ignored (the log fixes world, robot, sensors, trials).
        out: Write the files ``swarmslam run`` writes (summary, TUM, CSV, SVG) into this folder.
        threads: Worker threads (``None``: all cores; the result does not depend on it).
        records: Also return each trial's record under ``"records"``, as :func:`run_scenario`.
        estimators: Python estimators (:class:`swarmslam.Estimator` or any object with its four
            methods) run beside the log's (or ``scenario``'s) estimators on the logged frames, as
            in :func:`run_scenario`: the trials then run one after the other on this thread.

    Returns:
        The ``summary.json`` structure, as :func:`swarmslam.run_scenario` returns it.

    Raises:
        swarmslam.RunError: The log is missing, of another version, or malformed.
        swarmslam.ScenarioError: ``scenario`` is invalid, or an estimator needs what the log lacks
            (a lidar, a reference-scan database).
        swarmslam.InvalidArgument: a Python estimator's id is invalid or clashes with another.
        TypeError: a Python estimator lacks one of the four methods.
        swarmslam.EstimatorFailed: a Python estimator raised or returned an unusable value;
            raised after the replay, once the other estimators' results (and files) are complete.
    """
    pairs = estimator_ids(list(estimators)) if estimators is not None else None
    text, recs, failures = _swarmslam.replay(
        os.fspath(log_dir),
        scenario=os.fspath(scenario) if scenario is not None else None,
        out=os.fspath(out) if out is not None else None,
        threads=threads,
        records=records,
        estimators=pairs,
    )
    summary = summary_from_json(text)
    if records:
        summary["records"] = recs
    if failures:
        raise EstimatorFailed(failures, summary)
    return summary


@dataclass(frozen=True)
class Trial(Mapping[str, np.ndarray]):
    """One trial's arrays (a read-only mapping name -> numpy array) and its ``log.json`` entry."""

    arrays: Mapping[str, np.ndarray]
    info: Mapping[str, Any]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.arrays)

    def __len__(self) -> int:
        return len(self.arrays)

    def landmarks_at(self, step: int) -> dict[str, np.ndarray] | None:
        """The landmark observations of control step ``step``: ``{"range", "bearing", "id"}``
        arrays, or ``None`` if the step carries no observation set."""
        frames = self.arrays["landmark_frames"]
        if not np.any(frames == step):
            return None
        sel = self.arrays["landmark_frame"] == step
        return {
            "range": self.arrays["landmark_range"][sel],
            "bearing": self.arrays["landmark_bearing"][sel],
            "id": self.arrays["landmark_id"][sel],
        }

    def scan_at(self, step: int) -> np.ndarray | None:
        """The lidar ranges of control step ``step`` (``inf`` = no return), or ``None``."""
        hits = np.flatnonzero(self.arrays["scan_frame"] == step)
        return self.arrays["scan_ranges"][hits[0]] if hits.size else None


@dataclass(frozen=True)
class Log:
    """An export folder: ``meta`` is ``log.json``; ``trials`` are read when first asked for."""

    path: Path
    meta: Mapping[str, Any]

    def __len__(self) -> int:
        return len(self.meta["trials"])

    def trial(self, m: int) -> Trial:
        """Trial ``m``'s arrays, loaded into memory."""
        info = self.meta["trials"][m]
        with np.load(self.path / info["file"], allow_pickle=False) as z:
            arrays = {name: z[name] for name in z.files}
        return Trial(arrays=arrays, info=info)

    def __iter__(self) -> Iterator[Trial]:
        return (self.trial(m) for m in range(len(self)))


def read_log(path: str | os.PathLike[str]) -> Log:
    """Read an export folder's ``log.json`` (trials load on demand).

    Raises:
        FileNotFoundError: No ``log.json`` in ``path``.
        ValueError: Not a swarmslam log, or a version this reader does not know.
    """
    root = Path(path)
    with open(root / "log.json", encoding="utf-8") as f:
        meta = json.load(f)
    if meta.get("format") != LOG_FORMAT:
        raise ValueError(f"{root}: not a swarmslam log (format {meta.get('format')!r})")
    if meta.get("version") not in LOG_VERSIONS:
        raise ValueError(
            f"{root}: log version {meta.get('version')!r}; this reader knows {LOG_VERSIONS}"
        )
    return Log(path=root, meta=meta)
