"""Gymnasium's own conformance check on every registered id, with warnings as errors."""

from __future__ import annotations

import warnings

import gymnasium
from gymnasium.utils.env_checker import check_env


def test_check_env_passes_without_warnings(task_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gymnasium.make(task_id)
        check_env(env.unwrapped)
        env.close()


def test_check_env_passes_with_flat_observations(task_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gymnasium.make(task_id, flatten=True)
        assert isinstance(env.observation_space, gymnasium.spaces.Box)
        check_env(env.unwrapped)
