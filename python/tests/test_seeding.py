"""Seeding: Gymnasium's rule (reset(seed) reseeds, reset() continues) and determinism."""

from __future__ import annotations

import numpy as np

from conftest import make_raw


def rollout(env, seed, steps=25, action_seed=0):
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    frames = [obs]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2))
        frames.append((obs, reward, terminated, truncated, info["true_pose"]))
        if terminated or truncated:
            break
    return frames


def same(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def test_same_seed_same_episode_bit_for_bit(task_id):
    env = make_raw(task_id)
    first = rollout(env, seed=42)
    other = make_raw(task_id)
    rollout(other, seed=7)  # an unrelated episode first must not matter
    assert same(first, rollout(other, seed=42))


def test_different_seeds_differ(task_id):
    env = make_raw(task_id)
    a, b = rollout(env, seed=1), rollout(env, seed=2)
    assert not same(a, b)


def test_unseeded_reset_continues_the_stream_reproducibly(task_id):
    env = make_raw(task_id)
    env.reset(seed=5)
    _, info_a = env.reset()
    _, info_b = env.reset()
    other = make_raw(task_id)
    other.reset(seed=5)
    _, info_c = other.reset()
    _, info_d = other.reset()
    seeds = [info_a["episode_seed"], info_b["episode_seed"]]
    assert seeds == [info_c["episode_seed"], info_d["episode_seed"]]
    assert len({5, *seeds}) == 3, "each unseeded episode gets a new seed"


def test_reset_seed_also_seeds_np_random(task_id):
    env = make_raw(task_id)
    env.reset(seed=9)
    x = env.np_random.random()
    env.reset(seed=9)
    assert env.np_random.random() == x
