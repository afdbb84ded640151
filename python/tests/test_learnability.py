"""A cheap learner beats the random policy: cross-entropy search over a linear policy (numpy).

The criterion is fixed before running, not tuned to a result: the learned policy's mean return
on fresh episode seeds must exceed the random policy's mean return on the same seeds by more
than three standard deviations of the random policy's returns.
"""

from __future__ import annotations

import numpy as np

from conftest import make_raw

TASK = "swarmslam/LandmarkField-v0"
HORIZON = 60  # control steps per episode
POPULATION, ELITE, ITERATIONS = 10, 3, 6  # 3 600 training steps
EVAL_SEEDS = range(1000, 1006)


def features(obs: dict[str, np.ndarray], space) -> np.ndarray:
    """Every field but the lidar and the covariance, scaled by its bound, plus a bias."""
    parts = [
        (obs[k] / np.maximum(np.abs(space[k].high), 1e-9)).ravel()
        for k in obs
        if k not in ("lidar", "estimate_cov")
    ]
    return np.concatenate([*parts, [1.0]])


def episode_return(env, policy, seed: int) -> float:
    obs, _ = env.reset(seed=seed)
    total = 0.0
    for _ in range(HORIZON):
        action = policy(obs)
        obs, reward, terminated, truncated, _ = env.step(action)
        total += reward
        if terminated or truncated:
            break
    return total


def linear(theta: np.ndarray, space):
    def act(obs):
        return np.tanh(theta @ features(obs, space))

    return act


def test_cross_entropy_beats_the_random_policy():
    env = make_raw(TASK)
    space = env.observation_space
    obs, _ = env.reset(seed=0)
    dim = features(obs, space).size
    rng = np.random.default_rng(7)
    mean, std = np.zeros((2, dim)), np.ones((2, dim))
    for it in range(ITERATIONS):
        thetas = mean + std * rng.standard_normal((POPULATION, 2, dim))
        returns = [episode_return(env, linear(t, space), seed=it) for t in thetas]
        elite = thetas[np.argsort(returns)[-ELITE:]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.05
    learned = [episode_return(env, linear(mean, space), s) for s in EVAL_SEEDS]
    action_rng = np.random.default_rng(11)
    random = [
        episode_return(env, lambda _obs: action_rng.uniform(-1, 1, 2), s) for s in EVAL_SEEDS
    ]
    margin = 3 * np.std(random)
    assert np.mean(learned) > np.mean(random) + margin, (learned, random)
