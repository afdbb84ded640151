"""The exceptions raised by swarmslam.

Every error swarmslam raises on purpose derives from :class:`SwarmslamError`. Where Python
convention names a built-in exception, the swarmslam class derives from that too, so both
``except swarmslam.SwarmslamError`` and the conventional ``except ValueError`` (or
``FileNotFoundError``, or ``gymnasium.error.ResetNeeded``) catch it::

    SwarmslamError(Exception)
    ├── ScenarioError(SwarmslamError, ValueError)         bad scenario file, unknown key, bad value
    │   └── ScenarioNotFoundError(FileNotFoundError, ScenarioError)   missing scenario file
    ├── InvalidAction(SwarmslamError, ValueError)         NaN or out-of-range action
    ├── InvalidArgument(SwarmslamError, ValueError)       a bad argument (num_envs=0, a bad seed)
    ├── ResetNeeded(SwarmslamError, gymnasium.error.ResetNeeded)   step() before reset()
    └── RunError(SwarmslamError)                          a trial failed while running
        ├── EstimatorFailed(RunError)                     a Python estimator raised or returned junk
        └── WorkerDied(RunError)                          a sweep point's worker process died

Plain argument-type problems (an action that is not numeric, a scenario path that is not a
string) raise the built-in ``TypeError``; a wrongly shaped action raises the built-in
``ValueError``. The native module raises these classes (``python/src/errors.rs`` maps the Rust
error variants onto them), so a Rust panic never reaches Python as a normal error path.
"""

from __future__ import annotations

from typing import Any

import gymnasium.error

__all__ = [
    "EstimatorFailed",
    "InvalidAction",
    "InvalidArgument",
    "ResetNeeded",
    "RunError",
    "ScenarioError",
    "ScenarioNotFoundError",
    "SwarmslamError",
    "WorkerDied",
]


class SwarmslamError(Exception):
    """Base class of every exception swarmslam raises on purpose."""


class ScenarioError(SwarmslamError, ValueError):
    """A scenario cannot be used: a parse error, an unknown key, or a value out of range.

    The message names the file and, where known, the line, column and dotted key (for
    overrides passed through ``gymnasium.make(..., overrides={...})``, the override's key).
    """


class ScenarioNotFoundError(FileNotFoundError, ScenarioError):
    """The scenario file does not exist (a missing data file it names is a :class:`ScenarioError`
    naming the scenario key).

    A :class:`FileNotFoundError`, so ``errno`` and ``filename`` are set as for ``open()``.
    """


class InvalidAction(SwarmslamError, ValueError):
    """An action contains NaN or infinity, or lies outside the action space ``[-1, 1]²``."""


class InvalidArgument(SwarmslamError, ValueError):
    """An argument has the right type but an unusable value (``num_envs=0``, a negative seed...)."""


class ResetNeeded(SwarmslamError, gymnasium.error.ResetNeeded):
    """``step()`` was called before the first ``reset()``.

    Also a :class:`gymnasium.error.ResetNeeded`, the exception Gymnasium's own
    ``OrderEnforcing`` wrapper raises for the same mistake, so code written against
    Gymnasium's convention catches it unchanged.
    """


class RunError(SwarmslamError):
    """A scenario run failed after it started (for example an estimator diverged fatally)."""


class EstimatorFailed(RunError):
    """One or more Python estimators of :func:`swarmslam.run_scenario` raised, or returned a
    value of the wrong shape or with NaN or infinity.

    Raised after the run: the other estimators ran to the end, and the summary (and the files,
    with ``out=``) hold their results without the failed ones. The message lists, per failed
    estimator, its id, the trial, the control step, the callback and the traceback.

    Attributes:
        failures: One dict per failed estimator: ``id``, ``trial``, ``step`` (``None`` in
            ``reset`` or before the first step), ``callback``, ``message``, ``traceback``
            (``None`` when the value was refused rather than raised) and ``summary``.
        summary: The run's summary without the failed estimators, as ``run_scenario`` returns.
    """

    def __init__(self, failures: list[dict[str, Any]], summary: dict[str, Any]) -> None:
        parts = []
        for f in failures:
            part = f["summary"]
            if f["traceback"]:
                part += "\n" + f["traceback"].rstrip()
            parts.append(part)
        super().__init__(
            f"{len(failures)} Python estimator(s) failed; the others' results were kept:\n"
            + "\n".join(parts)
        )
        self.failures = failures
        self.summary = summary


class WorkerDied(RunError):
    """The worker process running a point of ``sweep(..., isolation="process")`` died: killed by a
    signal (SIGABRT from Rust's "memory allocation of N bytes failed" abort or a stack overflow,
    SIGSEGV, SIGKILL from the out-of-memory killer...) or exited without returning a result.

    The point fails (its ``SweepPoint.error`` is ``"WorkerDied: "`` and this message, which names
    the signal or exit status and the worker's first lines on stderr for that point); the sweep
    starts a new worker for the next point. With ``on_error="raise"`` this is raised.

    Attributes:
        returncode: The worker's exit status as :attr:`subprocess.Popen.returncode` gives it
            (``-6`` for SIGABRT), or ``None`` if unknown.
    """

    def __init__(self, message: str, returncode: int | None = None) -> None:
        super().__init__(message)
        self.returncode = returncode

    def __reduce__(self) -> tuple[type[WorkerDied], tuple[str, int | None]]:
        return (type(self), (str(self), self.returncode))
