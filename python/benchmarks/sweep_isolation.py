"""The cost of ``sweep(..., isolation="process")`` against ``isolation="none"``.

    python benchmarks/sweep_isolation.py                       # tests/data/small_field.toml
    python benchmarks/sweep_isolation.py --repeats 9 --points 40

Two kinds of sweep, of 1 and of ``--points`` grid points (FastSLAM particle counts), once per
isolation mode, alternating, ``--repeats`` times:

* ``round trip``: points that the run refuses at once (``threads=0``), so the time is the
  worker's start and each point's request and reply through its pipes, and nothing else;
* ``trials``: points of ``--trials`` real trials each.

With ``T(mode, n)`` the median time of a sweep of ``n`` points and ``ΔT = T(process) −
T(none)``, each kind prints ``per point`` = ``(ΔT(points) − ΔT(1)) / (points − 1)``, what
isolation adds to a point, and ``start`` = ``ΔT(1)``, the worker's start (a new interpreter
that imports swarmslam), paid once per sweep and again after each death.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import swarmslam

SMALL_FIELD = Path(__file__).resolve().parents[1] / "tests" / "data" / "small_field.toml"


def timed(path: Path, n: int, trials: int, threads: int | None, isolation: str) -> float:
    """Seconds of one sweep of ``n`` points (every point must fail iff ``threads == 0``)."""
    grid = {"estimators.1.particles": [5 + k for k in range(n)]}
    start = time.perf_counter()
    points = swarmslam.sweep(
        path, grid, trials=trials, seed=1, threads=threads, isolation=isolation
    )
    elapsed = time.perf_counter() - start
    assert all(p.ok == (threads != 0) for p in points), [p.error for p in points]
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", type=Path, default=SMALL_FIELD)
    parser.add_argument("--points", type=int, default=20)
    parser.add_argument("--trials", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    for kind, trials, threads in (("round trip", 1, 0), ("trials", args.trials, None)):
        times: dict[tuple[str, int], list[float]] = {}
        for _ in range(args.repeats):
            for n in (1, args.points):
                for mode in ("none", "process"):
                    t = timed(args.scenario, n, trials, threads, mode)
                    times.setdefault((mode, n), []).append(t)
        med = {key: statistics.median(v) for key, v in times.items()}
        for (mode, n), t in sorted(med.items()):
            print(f"{kind:10} isolation={mode!r:10} {n:4} points: {t * 1e3:8.1f} ms")
        one = med["process", 1] - med["none", 1]
        many = med["process", args.points] - med["none", args.points]
        per_point = (many - one) / (args.points - 1)
        print(f"{kind:10} per point: {per_point * 1e3:.2f} ms; start: {one * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
