"""A sweep's output folder (:func:`swarmslam.sweep` with ``out=``): each finished point's
summary stored the moment it is done, so an interrupted sweep loses only the points in flight
and ``resume=True`` continues it.

The folder holds:

* ``sweep.json``: which sweep it belongs to (the scenario file's SHA-256, the grid points,
  ``trials`` and ``seed``); resuming needs the same;
* ``point-NNNN.json``: point ``NNNN`` (its index in grid order), its overrides and its summary
  as the exact JSON text the run produced (so a resumed sweep returns the same numbers, bit for
  bit). Only points that ran are stored: a failed point runs again on resume;
* ``sweep.lock``: held (``flock``) while a sweep writes the folder, so a second one is refused.

Every file is written under a temporary name and renamed into place (``os.replace``): a kill at
any moment leaves either the old file or the whole new one.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import tempfile
from collections.abc import Sequence
from typing import IO, Any

from swarmslam.errors import InvalidArgument

SWEEP_JSON = "sweep.json"
SWEEP_LOCK = "sweep.lock"
_POINT = "point-{:04d}.json"
#: The prefix of the temporary files a write leaves behind if killed; removed on opening.
_TEMP_PREFIX = ".swarmslam-tmp-"


def _write_atomically(path: str, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder, then rename."""
    folder = os.path.dirname(path) or "."
    fd, temp = tempfile.mkstemp(prefix=_TEMP_PREFIX, dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(temp, 0o644)
        os.replace(temp, path)
    except BaseException:
        if os.path.exists(temp):
            os.remove(temp)
        raise


def sweep_identity(
    path: str, points: Sequence[dict[str, Any]], trials: int | None, seed: int | None
) -> dict[str, Any]:
    """What identifies a sweep: the scenario file's bytes (SHA-256), the grid, trials and seed.

    Raises:
        swarmslam.InvalidArgument: a grid value JSON cannot hold (a stored sweep must be
            comparable with the one resuming it).
    """
    with open(path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    identity = {"scenario_sha256": digest, "points": list(points), "trials": trials, "seed": seed}
    try:
        # Round-tripped, so that it compares equal with what is read back from sweep.json.
        return json.loads(json.dumps(identity))
    except (TypeError, ValueError) as e:
        raise InvalidArgument(
            f"out= stores the grid in sweep.json, and a grid value is not JSON ({e}); "
            "use plain values (numbers, strings, lists) or leave out out="
        ) from None


class SweepStore:
    """An output folder held by one sweep: the lock, ``sweep.json`` and the stored points."""

    def __init__(self, out: str, identity: dict[str, Any], *, resume: bool, force: bool) -> None:
        """Take ``out`` (created if needed) for the sweep ``identity``.

        A folder holding another sweep's points is refused unless ``force`` (its points are
        removed) or ``resume`` (it must be the same sweep); the same sweep without ``resume``
        starts afresh.

        Raises:
            swarmslam.InvalidArgument: the folder is in use by another sweep, holds another
                sweep's points, or cannot be read.
        """
        self.out = out
        os.makedirs(out, exist_ok=True)
        self._lock: IO[str] | None = open(os.path.join(out, SWEEP_LOCK), "a")  # noqa: SIM115
        try:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self.close()
            raise InvalidArgument(f"{out} is in use by another sweep (its {SWEEP_LOCK} is held)") from None
        for name in os.listdir(out):
            if name.startswith(_TEMP_PREFIX):
                os.remove(os.path.join(out, name))
        stored = self._stored_identity()
        points = self._point_files()
        self.done: dict[int, str] = {}
        if points and not force and stored != identity:
            self.close()
            what = "another sweep's points" if stored is not None else f"points but no {SWEEP_JSON}"
            raise InvalidArgument(
                f"{out} holds {what} ({len(points)} stored): pass force=True to replace them"
                + (", or the same scenario, grid, trials and seed to resume" if resume else "")
            )
        if resume and not force:
            self.done = {i: self._read_point(i) for i in points}
        else:
            for i in points:
                os.remove(os.path.join(out, _POINT.format(i)))
        _write_atomically(os.path.join(out, SWEEP_JSON), json.dumps(identity, indent=1) + "\n")

    def store(self, index: int, overrides: dict[str, Any], summary_json: str) -> None:
        """Store point ``index`` (its summary's JSON text) atomically."""
        record = {"index": index, "overrides": overrides, "summary_json": summary_json}
        _write_atomically(os.path.join(self.out, _POINT.format(index)), json.dumps(record) + "\n")

    def stored_points(self) -> list[int]:
        """The indices of the points stored in the folder, in order."""
        return self._point_files()

    def close(self) -> None:
        """Release the lock."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def _stored_identity(self) -> dict[str, Any] | None:
        try:
            with open(os.path.join(self.out, SWEEP_JSON), encoding="utf-8") as f:
                return json.load(f)
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as e:
            self.close()
            raise InvalidArgument(f"{self.out}/{SWEEP_JSON} cannot be read: {e}") from None

    def _point_files(self) -> list[int]:
        found = []
        for name in os.listdir(self.out):
            if name.startswith("point-") and name.endswith(".json"):
                number = name[len("point-") : -len(".json")]
                if number.isdigit():
                    found.append(int(number))
        return sorted(found)

    def _read_point(self, index: int) -> str:
        path = os.path.join(self.out, _POINT.format(index))
        try:
            with open(path, encoding="utf-8") as f:
                record = json.load(f)
            if record["index"] != index or not isinstance(record["summary_json"], str):
                raise ValueError("it does not hold this point's summary")
            return record["summary_json"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            self.close()
            raise InvalidArgument(f"{path} cannot be read: {e}; pass force=True to start afresh") from None
