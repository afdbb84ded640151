"""Reset seeds as Gymnasium draws them: the first unseeded reset takes its seed from OS entropy.

The native environments default to the scenario's fixed ``seed`` (a Rust user gets a
reproducible run without asking). Gymnasium's convention is different: an environment that is
never seeded draws its first seed from the operating system, so that copies built the same way
(``SyncVectorEnv``, SB3's ``make_vec_env`` without a seed) see different noise. These helpers
give the Python classes that convention while keeping the native RNG and ``np_random`` on the
same seed.
"""

from __future__ import annotations

import secrets
from collections.abc import Sequence
from typing import Any

import numpy as np

from swarmslam._spaces import check_seed
from swarmslam.errors import InvalidArgument

_U64_MASK = (1 << 64) - 1
#: Entropy seeds stay below 2**63 so that ``info["episode_seed"]`` fits the int64 arrays
#: Gymnasium's own vector envs batch infos into (1.1.0 overflows on larger ints).
_ENTROPY_LIMIT = 1 << 63


def entropy_seed(span: int = 1) -> int:
    """A fresh seed ``s`` from the operating system's entropy source, with ``s + span - 1``
    still below 2**63 (``span``: the number of sub-envs seeded ``s + i``)."""
    return secrets.randbelow(_ENTROPY_LIMIT - span + 1)


def first_seed(np_random_seed: int | None) -> int:
    """The seed of a never-seeded environment's first reset.

    Args:
        np_random_seed: ``env.np_random_seed`` if ``np_random`` was already drawn lazily from
            entropy before the first reset (then the native seed is derived from it, so the two
            still agree), else ``None``.
    """
    if np_random_seed is None or np_random_seed < 0:
        return entropy_seed()
    return int(np_random_seed) % _ENTROPY_LIMIT


def vector_seeds(
    seed: int | Sequence[int | None] | None, num_envs: int, seeded: np.ndarray
) -> tuple[list[int | None], int | None]:
    """The per-sub-env seeds of a vector reset, and the seed of the vector env's ``np_random``.

    ``seed=None`` continues every sub-env's stream, except that sub-envs never seeded so far
    (``seeded[i]`` false) get ``base + i`` for one entropy draw ``base`` (the native per-env
    offsets); an int ``s`` gives ``s + i``; a list gives each sub-env its own entry (any values,
    ``None`` entries as for ``seed=None``). ``seeded`` is updated in place.

    Raises:
        TypeError: a seed is not an int or ``None``.
        InvalidArgument: a seed is outside ``[0, 2**64)`` or the list has the wrong length.
    """
    if seed is None or isinstance(seed, (int, np.integer)):
        base = check_seed(seed)
        seeds: list[int | None] = (
            [None] * num_envs
            if base is None
            else [(base + i) & _U64_MASK for i in range(num_envs)]
        )
    else:
        seeds = [check_seed(s) for s in _as_list(seed)]
        if len(seeds) != num_envs:
            raise InvalidArgument(f"reset(seed=[...]) needs {num_envs} seeds, got {len(seeds)}")
    vector_seed = seeds[0]
    if not seeded.all() and any(s is None for s in seeds):
        base = entropy_seed(num_envs)
        for i, s in enumerate(seeds):
            if s is None and not seeded[i]:
                seeds[i] = (base + i) & _U64_MASK
        vector_seed = vector_seed if vector_seed is not None else seeds[0]
    seeded |= np.array([s is not None for s in seeds], dtype=np.bool_)
    return seeds, vector_seed


def _as_list(seed: Any) -> list[Any]:
    if isinstance(seed, (str, bytes)) or not isinstance(seed, Sequence | np.ndarray):
        raise TypeError(f"seed must be an int, a list of ints or None, got {type(seed).__name__}")
    return list(seed)
