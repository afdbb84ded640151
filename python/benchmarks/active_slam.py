"""Steps per second of ``swarmslam/ActiveSLAM-v0`` with FastSLAM (20 particles) in the loop.

    python benchmarks/active_slam.py                     # 5 repeats of 3 s per figure
    python benchmarks/active_slam.py --repeats 7 --seconds 5

Issue 13's targets: at least 10 000 steps/s in a single env, and at least 1.5x that in the
native vector env of 16 (``gymnasium.make_vec(..., vectorization_mode="vector_entry_point")``).
Measured in the same run, on the same machine load, for comparison:

* ``ActiveSLAM-v0`` with ``estimator="dead_reckoning"``: the same task and observation without
  the SLAM filter, so the difference is FastSLAM's cost;
* the baseline ``PipelineDistrict-v0`` (dead reckoning, 360-beam lidar, Rapier physics), the
  figure the Gym core was first measured with.

Each figure is the median of ``--repeats`` runs (rates as in ``steps_per_second.py``: actions
drawn up front, episodes that end reset inside the timed loop). The first line reports how much
parallelism the machine gives right now (two GIL-free threads against one), which bounds every
vector figure on a shared machine. Build the extension in release first
(``maturin develop --release``): a debug build is several times slower.
"""

from __future__ import annotations

import argparse
import os
import statistics

import gymnasium
import numpy as np
from steps_per_second import parallel_capacity, timed_native_vector, timed_single, timed_vector

import swarmslam

#: (label, id, keyword arguments of gymnasium.make / make_vec)
CASES = [
    ("ActiveSLAM-v0 fastslam1 x20", "swarmslam/ActiveSLAM-v0", {}),
    ("ActiveSLAM-v0 dead reckoning", "swarmslam/ActiveSLAM-v0", {"estimator": "dead_reckoning"}),
    ("PipelineDistrict-v0 (baseline)", "swarmslam/PipelineDistrict-v0", {}),
]

#: Issue 13's targets for the first case.
SINGLE_TARGET = 10_000.0
VECTOR_FACTOR = 1.5


def measure(task_id: str, kwargs: dict, num_envs: int, repeats: int, seconds: float) -> dict:
    """Median rates of one case: single env (raw), make_vec vector env, its native step alone."""
    rng = np.random.default_rng(0)
    single_actions = rng.uniform(-1, 1, (4096, 2))
    vector_actions = rng.uniform(-1, 1, (256, num_envs, 2))
    raw = gymnasium.make(task_id, **kwargs).unwrapped
    envs = gymnasium.make_vec(
        task_id, num_envs=num_envs, vectorization_mode="vector_entry_point", **kwargs
    )
    rates: dict[str, list[float]] = {"single": [], "vector": [], "native": []}
    for _ in range(repeats):
        rates["single"].append(timed_single(raw, single_actions, seconds))
        rates["vector"].append(timed_vector(envs, vector_actions, seconds))
        rates["native"].append(timed_native_vector(envs.unwrapped, vector_actions, seconds))
    envs.close()
    raw.close()
    return {k: statistics.median(v) for k, v in rates.items()} | {"all": rates}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--num-envs", type=int, default=16)
    parser.add_argument("--seconds", type=float, default=3.0, help="per measurement")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    print(f"cores: {os.cpu_count()}, swarmslam {swarmslam.__version__}, numpy {np.__version__}")
    print(f"parallel capacity now: 2 threads = {parallel_capacity():.2f} x 1 thread")
    print(f"medians of {args.repeats} runs of {args.seconds} s; vector = {args.num_envs} envs")
    header = f"{'case':32} {'single':>10} {'vector':>10} {'vec native':>11} {'vec/single':>10}"
    print(header)
    results = {}
    for label, task_id, kwargs in CASES:
        med = measure(task_id, kwargs, args.num_envs, args.repeats, args.seconds)
        results[label] = med
        print(
            f"{label:32} {med['single']:>10,.0f} {med['vector']:>10,.0f} "
            f"{med['native']:>11,.0f} {med['vector'] / med['single']:>10.2f}",
            flush=True,
        )
    active = results[CASES[0][0]]
    single_ok = active["single"] >= SINGLE_TARGET
    vector_ok = active["vector"] >= VECTOR_FACTOR * active["single"]
    print(
        f"targets: single >= {SINGLE_TARGET:,.0f}/s: {'met' if single_ok else 'NOT met'}; "
        f"vector >= {VECTOR_FACTOR} x single: {'met' if vector_ok else 'NOT met'}"
    )


if __name__ == "__main__":
    main()
