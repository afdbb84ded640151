"""Overhead per callback of Python estimators in the loop, beyond the Python work itself.

    python benchmarks/estimator_overhead.py                  # bailey_example, 120 s trials
    python benchmarks/estimator_overhead.py --repeats 9 --max-time 60

Three runs of the same trials (same seed, so the same frames): the scenario alone, the scenario
with a do-nothing Python estimator, and the scenario with a counting one that gives the number
of callbacks (``predict``, ``update`` and ``estimate`` calls). The scenario's estimators are
replaced by dead reckoning alone (an override), so the simulation dominates the base time and
the difference is the estimator's.

It prints, as the median of ``--repeats`` alternating pairs of runs:

* ``per callback``: (time with the do-nothing estimator − time without) / callbacks: everything
  a callback costs, the Python function call included;
* ``python work``: what the same calls cost when made from Python (``timeit`` of the bound
  methods with arguments of the same types: a tuple and a float, a frame, nothing);
* ``overhead``: the difference, what the Rust side adds per callback (the target is ≤ 5 µs).
"""

from __future__ import annotations

import argparse
import statistics
import time
import timeit
from pathlib import Path

import swarmslam

REPO = Path(__file__).resolve().parents[2]


class Nothing(swarmslam.Estimator):
    def reset(self, context):
        self.pose = context.initial_pose

    def predict(self, control, dt):
        pass

    def update(self, frame):
        pass

    def estimate(self):
        return self.pose


class Counting(Nothing):
    def __init__(self):
        self.calls = {"predict": 0, "update": 0, "estimate": 0}
        self.frame = None

    def predict(self, control, dt):
        self.calls["predict"] += 1

    def update(self, frame):
        self.calls["update"] += 1
        self.frame = frame

    def estimate(self):
        self.calls["estimate"] += 1
        return self.pose


def timed(kwargs, estimators) -> float:
    start = time.perf_counter()
    swarmslam.run_scenario(**kwargs, estimators=estimators)
    return time.perf_counter() - start


def python_work(counting: Counting) -> float:
    """Seconds the counted calls take when made from Python on a do-nothing estimator."""
    est, n = Nothing(), 200_000
    est.pose = (0.0, 0.0, 0.0)
    predict, update, estimate = est.predict, est.update, est.estimate
    frame, control = counting.frame, (3.0, 0.1)
    per = {
        "predict": timeit.timeit(lambda: predict(control, 0.025), number=n) / n,
        "update": timeit.timeit(lambda: update(frame), number=n) / n,
        "estimate": timeit.timeit(estimate, number=n) / n,
    }
    # The lambdas add a call each; time an empty lambda and take it off.
    empty = timeit.timeit(lambda: None, number=n) / n
    return sum(counting.calls[k] * max(per[k] - empty, 0.0) for k in per)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenario", default=str(REPO / "scenarios" / "bailey_example.toml"))
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--max-time", type=float, default=120.0)
    p.add_argument("--repeats", type=int, default=7)
    args = p.parse_args()
    kwargs = dict(
        path=args.scenario,
        trials=args.trials,
        seed=1,
        max_time=args.max_time,
        threads=1,
        overrides={"estimators": [{"kind": "dead_reckoning"}]},
    )
    counting = Counting()
    swarmslam.run_scenario(**kwargs, estimators=[counting])
    calls = sum(counting.calls.values())
    timed(kwargs, None)  # warm up
    deltas = []
    for _ in range(args.repeats):
        base = timed(kwargs, None)
        with_py = timed(kwargs, [Nothing()])
        deltas.append(with_py - base)
    work = python_work(counting)
    per_call = statistics.median(deltas) / calls
    print(f"scenario {Path(args.scenario).name}, {args.trials} trials of {args.max_time} s: "
          f"{calls} callbacks {counting.calls}")
    print(f"base run {base:.3f} s; with a do-nothing estimator +{statistics.median(deltas):.3f} s "
          f"(median of {args.repeats}; min {min(deltas):.3f}, max {max(deltas):.3f})")
    print(f"per callback {per_call * 1e6:.2f} µs, python work {work / calls * 1e6:.2f} µs, "
          f"overhead {(per_call - work / calls) * 1e6:.2f} µs")


if __name__ == "__main__":
    main()
