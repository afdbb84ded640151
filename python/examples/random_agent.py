"""Start here: a random agent in a swarmslam Gymnasium environment.

    python examples/random_agent.py                         # LandmarkField-v0, 2 episodes
    python examples/random_agent.py --id swarmslam/PipelineDistrict-v0 --steps 300
    python examples/random_agent.py --render frame.npy      # save the last rgb_array frame

Prints one line per episode: steps, return, and the estimator's final position error.
"""

from __future__ import annotations

import argparse

import gymnasium
import numpy as np

import swarmslam  # noqa: F401  (registers the swarmslam/* ids)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--id", default="swarmslam/LandmarkField-v0")
    parser.add_argument("--episodes", type=int, default=2)
    parser.add_argument("--steps", type=int, default=200, help="step limit per episode")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--render", metavar="FILE.npy", help="save the last frame here")
    args = parser.parse_args()

    env = gymnasium.make(
        args.id,
        max_episode_steps=args.steps,
        render_mode="rgb_array" if args.render else None,
    )
    print(f"{args.id}: observation fields {list(env.observation_space.spaces)}")
    print(f"action: {env.unwrapped.action_meaning}")
    env.action_space.seed(args.seed)
    obs, info = env.reset(seed=args.seed)
    for episode in range(args.episodes):
        total, steps, done = 0.0, 0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += float(reward)
            steps += 1
            done = terminated or truncated
        error = info["position_error"]
        error_text = "no estimator" if error is None else f"{error:.2f} m"
        print(f"episode {episode}: {steps} steps, return {total:.2f}, position error {error_text}")
        if args.render:
            np.save(args.render, env.render())
        obs, info = env.reset()  # continues the seed stream: a new, reproducible episode
    env.close()


if __name__ == "__main__":
    main()
