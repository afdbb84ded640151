"""The native vector environment: N sub-environments stepped in Rust, in parallel.

    python examples/vector_env.py --num-envs 16 --steps 500

Shows Gymnasium's NEXT_STEP autoreset: a sub-environment that ends on one step is reset on the
next one (its action ignored), so episodes are counted from the termination flags.
"""

from __future__ import annotations

import argparse
import time

import gymnasium
import numpy as np

import swarmslam  # noqa: F401  (registers the swarmslam/* ids)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--id", default="swarmslam/TransformerTank-v0")
    parser.add_argument("--num-envs", type=int, default=8)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    envs = gymnasium.make_vec(
        args.id, num_envs=args.num_envs, vectorization_mode="vector_entry_point"
    )
    print(f"{args.id} x {envs.num_envs}, autoreset {envs.metadata['autoreset_mode']}")
    envs.action_space.seed(args.seed)
    obs, infos = envs.reset(seed=args.seed)  # sub-env i gets seed + i
    returns = np.zeros(envs.num_envs)
    finished = []
    start = time.perf_counter()
    for _ in range(args.steps):
        obs, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
        returns += rewards
        for i in np.flatnonzero(terminated | truncated):
            finished.append(returns[i])
            returns[i] = 0.0
    elapsed = time.perf_counter() - start
    rate = args.steps * envs.num_envs / elapsed
    print(f"{args.steps * envs.num_envs} env steps in {elapsed:.2f} s ({rate:,.0f} steps/s)")
    collisions = infos["collisions"].mean()
    print(f"episodes finished: {len(finished)}; mean collisions now {collisions:.1f}")
    if finished:
        print(f"mean return of finished episodes: {np.mean(finished):.2f}")
    envs.close()


if __name__ == "__main__":
    main()
