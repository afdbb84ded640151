"""Steps per second of every registered id: single env from Python, and the native vector env.

    python benchmarks/steps_per_second.py                 # every id, 16-env vector
    python benchmarks/steps_per_second.py --seconds 5 --ids swarmslam/TransformerTank-v0

For each id it prints the lidar beam count and four rates (median of --repeats runs):

* ``single raw``: ``env.unwrapped.step`` in a Python loop (the env itself, no wrappers);
* ``single make``: through ``gymnasium.make``'s wrappers (TimeLimit, OrderEnforcing, checker);
* ``vector``: ``gymnasium.make_vec(..., vectorization_mode="vector_entry_point")``, env steps/s
  (batch steps × num_envs), native parallel stepping on every core;
* ``vec native``: the native ``VecEnv.step`` alone into the preallocated buffers (no Dict
  split, no infos), to separate the Python wrapper's cost from the native batch's;
* the vector/single-raw ratio.

Actions are drawn up front (uniform in [-1, 1]²) so sampling is not timed; episodes that end are
reset inside the timed loop, as a training loop would. The first line measures how much
parallelism the machine gives right now (two threads of SHA-256, which release the GIL, against
one): on a shared machine the vector figures are bounded by it. ``RAYON_NUM_THREADS`` sets the
vector env's worker threads (default: one per core). Ids without a lidar get
``--lidar-preset`` (default generic360: 360 beams) unless ``--no-add-lidar`` is given, so every
figure is "with a 360-beam lidar".
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import threading
import time

import gymnasium
import numpy as np

import swarmslam


def timed_single(env, actions: np.ndarray, seconds: float) -> float:
    env.reset(seed=0)
    n, i, start = len(actions), 0, time.perf_counter()
    deadline = start + seconds
    steps = 0
    while True:
        for _ in range(256):
            _, _, terminated, truncated, _ = env.step(actions[i])
            i = (i + 1) % n
            if terminated or truncated:
                env.reset()
        steps += 256
        now = time.perf_counter()
        if now >= deadline:
            return steps / (now - start)


def timed_native_vector(envs, actions: np.ndarray, seconds: float) -> float:
    envs.reset(seed=0)
    native = envs._native
    buffers = (envs._obs, envs._rewards, envs._terminated, envs._truncated)
    n, i, start = len(actions), 0, time.perf_counter()
    deadline = start + seconds
    steps = 0
    while True:
        for _ in range(16):
            native.step(actions[i], *buffers)
            i = (i + 1) % n
        steps += 16
        now = time.perf_counter()
        if now >= deadline:
            return steps * envs.num_envs / (now - start)


def timed_vector(envs, actions: np.ndarray, seconds: float) -> float:
    envs.reset(seed=0)
    n, i, start = len(actions), 0, time.perf_counter()
    deadline = start + seconds
    steps = 0
    while True:
        for _ in range(16):
            envs.step(actions[i])
            i = (i + 1) % n
        steps += 16
        now = time.perf_counter()
        if now >= deadline:
            return steps * envs.num_envs / (now - start)


def parallel_capacity(threads: int = 2, megabytes: int = 32) -> float:
    """Throughput of ``threads`` GIL-free threads relative to one (2.0: two idle cores)."""
    data = b"x" * (megabytes << 20)

    def rate(k: int) -> float:
        workers = [threading.Thread(target=hashlib.sha256, args=(data,)) for _ in range(k)]
        start = time.perf_counter()
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        return k / (time.perf_counter() - start)

    return statistics.median(rate(threads) / rate(1) for _ in range(3))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ids", nargs="*", default=[t.id for t in swarmslam.registered_tasks()])
    parser.add_argument("--num-envs", type=int, default=16)
    parser.add_argument("--seconds", type=float, default=3.0, help="per measurement")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--lidar-preset", default="generic360")
    parser.add_argument("--no-add-lidar", action="store_true")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    single_actions = rng.uniform(-1, 1, (4096, 2))
    vector_actions = rng.uniform(-1, 1, (256, args.num_envs, 2))
    print(f"cores: {os.cpu_count()}, swarmslam {swarmslam.__version__}, numpy {np.__version__}")
    print(f"parallel capacity now: 2 threads = {parallel_capacity():.2f} x 1 thread")
    header = (
        f"{'id':34} {'beams':>5} {'single raw':>12} {'single make':>12} {'vector':>12}"
        f" {'vec native':>12} {'ratio':>6}"
    )
    print(header)
    for task_id in args.ids:
        probe = gymnasium.make(task_id).unwrapped
        overrides = {}
        if "lidar" not in probe.observation_space.spaces and not args.no_add_lidar:
            overrides = {"sensors.lidar.preset": args.lidar_preset}
        raw = gymnasium.make(task_id, overrides=overrides).unwrapped
        made = gymnasium.make(task_id, overrides=overrides)
        envs = gymnasium.make_vec(
            task_id,
            num_envs=args.num_envs,
            vectorization_mode="vector_entry_point",
            overrides=overrides,
        )
        space = raw.observation_space.spaces
        beams = space["lidar"].shape[0] if "lidar" in space else 0
        rates: dict[str, list[float]] = {"raw": [], "make": [], "vector": [], "native": []}
        for _ in range(args.repeats):
            rates["raw"].append(timed_single(raw, single_actions, args.seconds))
            rates["make"].append(timed_single(made, single_actions, args.seconds))
            rates["vector"].append(timed_vector(envs, vector_actions, args.seconds))
            rates["native"].append(
                timed_native_vector(envs.unwrapped, vector_actions, args.seconds)
            )
        med = {k: statistics.median(v) for k, v in rates.items()}
        print(
            f"{task_id:34} {beams:>5} {med['raw']:>12,.0f} {med['make']:>12,.0f} "
            f"{med['vector']:>12,.0f} {med['native']:>12,.0f} "
            f"{med['vector'] / med['raw']:>6.2f}",
            flush=True,
        )
        envs.close()


if __name__ == "__main__":
    main()
