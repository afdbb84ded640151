#!/usr/bin/env python3
"""Soak of the Gym envs (issue 14 §3): random actions with resets, checking that no observation
holds a NaN or an infinity, no step raises, and resident memory stops growing after warm-up.

    python scripts/soak_env.py single [STEPS]          # one env, default 1 000 000 steps
    python scripts/soak_env.py vector [STEPS] [N]      # N sub-envs (default 16), STEPS each (100 000)

The task is ``swarmslam/LandmarkField-v0`` unless ``SWARMSLAM_SOAK_TASK`` names another id (e.g.
``swarmslam/ActiveSLAM-v0``, FastSLAM in the loop).

Prints the steps per second and the resident set size (RSS, from /proc/self/statm) after the
warm-up (the first tenth of the steps) and at the end; exits 1 if the RSS grew by 5 MB or more
after warm-up, or an observation was not finite. Needs the `swarmslam` package (maturin develop).
"""

from __future__ import annotations

import os
import sys
import time

import gymnasium
import numpy as np

import swarmslam  # noqa: F401  (registers the tasks)

TASK = os.environ.get("SWARMSLAM_SOAK_TASK", "swarmslam/LandmarkField-v0")
LIMIT_MB = 5.0


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def finite(obs) -> bool:
    if isinstance(obs, dict):
        return all(finite(v) for v in obs.values())
    return bool(np.all(np.isfinite(obs)))


def soak_single(steps: int) -> int:
    env = gymnasium.make(TASK)
    rng = np.random.default_rng(14)
    obs, _ = env.reset(seed=0)
    warm = max(1, steps // 10)
    base = None
    episodes = 0
    t0 = time.perf_counter()
    for k in range(steps):
        if k == warm:
            base = rss_mb()
        obs, _, terminated, truncated, _ = env.step(rng.uniform(-1.0, 1.0, 2))
        if not finite(obs):
            print(f"step {k}: non-finite observation", file=sys.stderr)
            return 1
        if terminated or truncated:
            episodes += 1
            obs, _ = env.reset()
    return report(steps, 1, episodes, base, time.perf_counter() - t0)


def soak_vector(steps: int, n: int) -> int:
    envs = gymnasium.make_vec(TASK, num_envs=n, vectorization_mode="vector_entry_point")
    rng = np.random.default_rng(14)
    obs, _ = envs.reset(seed=0)
    warm = max(1, steps // 10)
    base = None
    episodes = 0
    t0 = time.perf_counter()
    for k in range(steps):
        if k == warm:
            base = rss_mb()
        obs, _, terminated, truncated, _ = envs.step(rng.uniform(-1.0, 1.0, (n, 2)))
        if not finite(obs):
            print(f"step {k}: non-finite observation", file=sys.stderr)
            return 1
        episodes += int(np.sum(terminated | truncated))
    return report(steps, n, episodes, base, time.perf_counter() - t0)


def report(steps: int, n: int, episodes: int, base: float | None, seconds: float) -> int:
    end = rss_mb()
    growth = end - (base if base is not None else end)
    print(
        f"{TASK}: {n} env(s) x {steps} steps, {episodes} episodes ended, {seconds:.1f} s "
        f"({n * steps / seconds:.0f} steps/s); RSS after warm-up {base:.1f} MB, at the end "
        f"{end:.1f} MB (growth {growth:+.2f} MB, limit {LIMIT_MB} MB)"
    )
    return 0 if growth < LIMIT_MB else 1


def main() -> int:
    mode = sys.argv[1] if len(sys.argv) > 1 else "single"
    if mode == "single":
        return soak_single(int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000)
    if mode == "vector":
        steps = int(sys.argv[2]) if len(sys.argv) > 2 else 100_000
        return soak_vector(steps, int(sys.argv[3]) if len(sys.argv) > 3 else 16)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
