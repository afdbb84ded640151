"""The local backend of :func:`swarmslam.sweep`: the grid points one after the other on this
machine, each point's trials on ``threads`` threads, in this process or in a worker process.

``isolation="none"`` runs every point in this process. ``isolation="process"`` runs them in a
worker process, so a point that takes its process down (Rust's "memory allocation of N bytes
failed" abort, a stack overflow, a segfault, SIGKILL from the out-of-memory killer) fails alone:

* **The worker** is a fresh interpreter, ``sys.executable -c _BOOT`` started by
  :class:`subprocess.Popen`. Not ``fork`` (unsafe once the native runtime has threads), and not
  ``multiprocessing``'s ``spawn`` or ``forkserver`` either: those re-import the caller's
  ``__main__`` script in the worker, so a script calling ``sweep`` without an
  ``if __name__ == "__main__":`` guard would run its top level again there and break the pool.
  The worker takes this process's ``sys.path`` (so it imports this same swarmslam), caps its
  address space if asked (``RLIMIT_AS``), answers ``ready``, and serves points until its stdin
  closes. Requests and replies are pickles on its stdin and stdout.
* **A point** runs in the worker through the same call as in this process
  (:func:`run_point`) and its summary JSON text comes back, so the summary is bit for bit the
  in-process one. Its request travels as a pickle inside a pickle, so overrides that cannot
  be rebuilt there (an instance of a class only the caller's ``__main__`` defines) fail the
  point with :class:`InvalidArgument` instead of the worker. A failure comes back as its one-line description and, if it pickles, the
  exception itself (for ``on_error="raise"``; otherwise a :class:`RunError` with that line).
* **A death** (no reply) fails the point with :class:`WorkerDied`, naming the signal or exit
  status and the first lines the worker wrote to stderr for that point; the next point starts a
  new worker. A worker that dies before it takes a point (killed while idle between points) is
  replaced and the point sent again, once, without failing anything.
* **Its stderr** goes to a temporary file, copied to this process's ``sys.stderr`` after each
  point (late, but not lost). Its stdout is redirected there as well: fd 1 carries the replies.
* **Ctrl-C.** The worker ignores SIGINT; KeyboardInterrupt is raised here, and the worker is
  killed on the way out of the sweep, as on any other exception. If this process is killed
  outright, the worker ends once its point is done (its reply has nowhere to go).
"""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import tempfile
from collections.abc import Callable, Mapping, Sequence
from typing import IO, Any

from swarmslam import _swarmslam
from swarmslam.errors import InvalidArgument, RunError, WorkerDied

#: What a worker runs: take the parent's ``sys.path``, then serve with the parent's settings.
_BOOT = (
    "import pickle, sys\n"
    "sys.path[:] = pickle.load(sys.stdin.buffer)\n"
    "from swarmslam._local_backend import serve\n"
    "serve(pickle.load(sys.stdin.buffer))\n"
)
#: How many of the worker's stderr lines for a point a death message quotes, and their width.
_QUOTED_LINES, _LINE_WIDTH = 3, 300
#: Seconds a worker whose stdin was closed gets to exit before it is killed.
_EXIT_WAIT = 5.0
#: The failure of a point whose overrides do not pickle here, or do not unpickle in the worker.
_UNSENDABLE = (
    "the overrides of this point cannot be {} the worker process ({}: {}); use plain values "
    '(numbers, strings, lists) or isolation="none", which runs the points in this process'
)

#: One point's request: ``(path, overrides, trials, seed, threads)``.
Request = tuple[str, dict[str, Any], int | None, int | None, int | None]
#: One point's outcome: ``(summary JSON text, None, None)`` or ``(None, failure line, exception)``.
Outcome = tuple[str | None, str | None, BaseException | None]


def failure(e: BaseException) -> str:
    """The one-line description of a failed point: the exception's class and message."""
    cause = getattr(e, "cause", None) or e  # a Ray task's error wraps the task's exception
    return f"{type(cause).__name__}: {cause}"


def contained(e: BaseException) -> bool:
    """True for an exception that fails one point only: any ``Exception``, or a Rust panic
    (pyo3's ``PanicException``, a ``BaseException``); not ``KeyboardInterrupt``, ``SystemExit``."""
    return isinstance(e, Exception) or type(e).__name__ == "PanicException"


def run_point(request: Request) -> str:
    """Every trial of one point, as :func:`swarmslam.run_scenario` runs them: the summary JSON."""
    path, overrides, trials, seed, threads = request
    text, _, _ = _swarmslam.run_scenario(
        path, trials=trials, seed=seed, overrides=overrides, threads=threads
    )
    return text


def attempt(request: Request) -> Outcome:
    """:func:`run_point` with its failure as the outcome, unless it is not :func:`contained`."""
    try:
        return run_point(request), None, None
    except BaseException as e:
        if not contained(e):
            raise
        return None, failure(e), e


def run_points(
    path: str,
    points: Sequence[dict[str, Any]],
    counts: Sequence[int | None],
    errors: Sequence[str | None],
    *,
    trials: int | None,
    seed: int | None,
    threads: int | None,
    isolation: str,
    memory_limit_mb: int | None,
    raise_first: bool,
    progress: Callable[[int, int], None] | None,
    finished: Mapping[int, str] | None = None,
    on_point: Callable[[int, str], None] | None = None,
) -> list[tuple[str | None, str | None]]:
    """Per point, ``(summary JSON text, None)`` or ``(None, failure line)``, in grid order.

    A point with an error already (``errors``) is not run, nor one in ``finished`` (index →
    summary JSON text of a resumed sweep: returned as it is). ``counts`` are the points' trial
    counts, for ``progress(done, total)``, called after each point. ``on_point(index, text)`` is
    called as each point that ran succeeds (to store it). ``raise_first`` raises the first failure
    instead (the exception itself; from a worker, as described in the module).
    """
    finished = finished or {}
    worker = Worker(memory_limit_mb) if isolation == "process" else None
    total = sum(n or 0 for n in counts)
    done = sum(counts[i] or 0 for i in finished if i < len(counts))
    out: list[tuple[str | None, str | None]] = []
    try:
        for i, (p, err, n) in enumerate(zip(points, errors, counts, strict=True)):
            if err is not None:
                out.append((None, err))
                continue
            if i in finished:
                out.append((finished[i], None))
                continue
            request: Request = (path, p, trials, seed, threads)
            text, line, exc = attempt(request) if worker is None else worker.run(request)
            if exc is not None and raise_first:
                raise exc
            out.append((text, line))
            if text is not None and on_point is not None:
                on_point(i, text)
            done += n or 0
            if progress is not None:
                progress(done, total)
    finally:
        if worker is not None:
            worker.close()
    return out


class Worker:
    """A worker process serving points (started on the first, replaced after a death)."""

    def __init__(self, memory_limit_mb: int | None) -> None:
        self._limit = memory_limit_mb
        self._proc: subprocess.Popen[bytes] | None = None
        self._log: IO[bytes] | None = None  # the worker's stderr
        self._seen = 0  # bytes of the log already copied to sys.stderr
        self._busy = False  # a request is out and not answered

    def run(self, request: Request) -> Outcome:
        """Run one point in the worker; its death is the point's failure (:class:`WorkerDied`).

        A worker that had served earlier points and dies before it takes this one (killed while
        idle) is replaced and the point sent again, once: that death is not the point's.
        """
        try:
            payload = pickle.dumps(request, protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as e:  # a value of a local class, say: only this process knows it
            unsendable = InvalidArgument(_UNSENDABLE.format("sent to", type(e).__name__, e))
            return None, failure(unsendable), unsendable
        while True:
            fresh, began = self._proc is None, False
            stage = "the worker process {how} while starting"
            try:
                if self._proc is None:
                    self._start()
                assert self._proc is not None and self._proc.stdin and self._proc.stdout
                stage = "the worker process {how} before it began this point"
                self._busy = True
                _send(self._proc.stdin, payload)
                pickle.load(self._proc.stdout)  # "begun": it has the request
                began, stage = True, "the worker process running this point {how}"
                text, line, blob = pickle.load(self._proc.stdout)
                self._busy = False
                break
            except (OSError, EOFError, pickle.UnpicklingError):
                died = self._died(stage)
                if began or fresh:
                    return None, failure(died), died
        self._stderr()
        if line is None:
            return text, None, None
        try:
            exc = pickle.loads(blob) if blob is not None else RunError(line)
        except Exception:  # an exception class this process cannot rebuild
            exc = RunError(line)
        return None, line, exc

    def close(self) -> None:
        """Stop the worker: let an idle one exit (closing its stdin), kill a busy one."""
        if self._proc is not None:
            if self._busy:
                self._proc.kill()
            elif self._proc.stdin is not None:
                try:
                    self._proc.stdin.close()
                except OSError:
                    pass
            self._wait()
            self._discard()

    def _start(self) -> None:
        self._log = tempfile.TemporaryFile(buffering=0)
        self._seen = 0
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-c", _BOOT],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=self._log,
            )
        except OSError as e:
            self._discard()
            raise RunError(
                f"cannot start a sweep worker process ({sys.executable!r}): {e}; "
                'isolation="none" runs the points in this process'
            ) from e
        assert self._proc.stdin is not None and self._proc.stdout is not None
        _send(self._proc.stdin, list(sys.path))
        _send(self._proc.stdin, self._limit)
        pickle.load(self._proc.stdout)  # "ready", once swarmslam is imported and the cap set

    def _died(self, stage: str) -> WorkerDied:
        """The exception for a worker that gave no reply (killed if it still runs); discards it.
        ``stage`` is the message's start, with ``{how}`` where the way it ended goes."""
        assert self._proc is not None
        returncode = self._wait()
        # Each distinct line once, in order: parallel trials often fail with the same message.
        lines = list(dict.fromkeys(ln.strip() for ln in self._stderr().splitlines() if ln.strip()))
        message = stage.format(how=_how(returncode))
        if self._limit is not None:
            message += f" (its address space was capped at memory_limit_mb={self._limit})"
        if lines:
            quoted = " / ".join(ln[:_LINE_WIDTH] for ln in lines[:_QUOTED_LINES])
            more = len(lines) - _QUOTED_LINES
            message += f"; its stderr: {quoted}" + (f" (+{more} more lines)" if more > 0 else "")
        else:
            message += "; it wrote nothing to stderr"
        self._discard()
        return WorkerDied(message, returncode)

    def _wait(self) -> int:
        """The worker's exit status, once it has exited (killed if it does not, in time)."""
        assert self._proc is not None
        try:
            return self._proc.wait(timeout=_EXIT_WAIT)
        except subprocess.TimeoutExpired:  # alive but not answering: end it
            self._proc.kill()
            return self._proc.wait()

    def _stderr(self) -> str:
        """What the worker wrote to stderr since the last call, also copied to ``sys.stderr``."""
        if self._log is None:
            return ""
        end = os.fstat(self._log.fileno()).st_size
        if end <= self._seen:
            return ""
        # pread leaves the offset the worker shares with this file (its fd 2) where it is.
        data = os.pread(self._log.fileno(), end - self._seen, self._seen)
        self._seen += len(data)
        text = data.decode(errors="replace")
        if sys.stderr is not None:  # None under pythonw
            sys.stderr.write(text)
        return text

    def _discard(self) -> None:
        """Forget the worker (it has exited or is killed): close its pipes and log."""
        if self._proc is not None:
            if self._proc.poll() is None:
                self._proc.kill()
                self._proc.wait()
            for pipe in (self._proc.stdin, self._proc.stdout):
                if pipe is not None:
                    try:
                        pipe.close()
                    except OSError:
                        pass
        self._stderr()
        if self._log is not None:
            self._log.close()
        self._proc, self._log, self._busy = None, None, False


def _how(returncode: int) -> str:
    """``died of SIGABRT (Aborted)`` or ``exited with status 1``: how a worker ended."""
    if returncode < 0:
        try:
            name = signal.Signals(-returncode).name
        except ValueError:
            name = f"signal {-returncode}"
        description = signal.strsignal(-returncode)
        return f"died of {name}" + (f" ({description})" if description else "")
    return f"exited with status {returncode} without a result"


def _send(pipe: IO[bytes], obj: Any) -> None:
    pickle.dump(obj, pipe, protocol=pickle.HIGHEST_PROTOCOL)
    pipe.flush()


def serve(memory_limit_mb: int | None) -> None:
    """The worker process's loop (see the module): answer ``ready``, then for each request
    ``begun`` and its reply, ``(text, None, None)`` or ``(None, failure line, pickled exception
    or None)``, until EOF."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # anything printed goes to stderr, not into the replies
    if memory_limit_mb is not None:
        import resource

        cap = memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    requests = sys.stdin.buffer
    _send(replies, "ready")
    while True:
        try:
            payload = pickle.load(requests)  # the request, pickled again: bytes always load
        except EOFError:
            return
        _send(replies, "begun")
        outcome: Outcome
        try:
            request = pickle.loads(payload)
        except Exception as e:  # a class of the caller's __main__ script, say
            bad = InvalidArgument(_UNSENDABLE.format("rebuilt in", type(e).__name__, e))
            outcome = None, failure(bad), bad
        else:
            outcome = attempt(request)
        text, line, exc = outcome
        blob = None
        if exc is not None:
            try:
                blob = pickle.dumps(exc, protocol=pickle.HIGHEST_PROTOCOL)
                pickle.loads(blob)  # it must also rebuild (a custom __init__ may refuse)
            except Exception:
                blob = None
        _send(replies, (text, line, blob))
