"""Spaces, observation layout and argument checks shared by the single and the vector env.

The bounds come from the native observation spec (``Env.obs_fields``), so they exist in one
place, the Rust ``ObsSpec``. The flat observation is the fields concatenated in
spec order; the ``Dict`` space keeps that order (``sort_keys`` is not applied to a sequence), so
``gymnasium.spaces.flatten(dict_space, obs)`` equals the ``flatten=True`` observation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces

from swarmslam._swarmslam import ObsField
from swarmslam.errors import InvalidArgument

_U64_LIMIT = 1 << 64


def action_space() -> spaces.Box:
    """The action space of every task: ``Box(-1, 1, (2,), float32)``."""
    return spaces.Box(low=-1.0, high=1.0, shape=(2,), dtype=np.float32)


def field_box(field: ObsField) -> spaces.Box:
    """The ``Box`` of one observation field (float32, bounds from the native spec)."""
    return spaces.Box(low=field.low, high=field.high, shape=tuple(field.shape), dtype=np.float32)


def observation_space(fields: Sequence[ObsField], flatten: bool) -> spaces.Space[Any]:
    """The observation space: a ``Dict`` in spec order, or its flat ``Box`` when ``flatten``."""
    if not flatten:
        return spaces.Dict([(f.name, field_box(f)) for f in fields])
    lows = [np.full(math.prod(f.shape), f.low, dtype=np.float32) for f in fields]
    highs = [np.full(math.prod(f.shape), f.high, dtype=np.float32) for f in fields]
    return spaces.Box(low=np.concatenate(lows), high=np.concatenate(highs), dtype=np.float32)


def field_slices(fields: Sequence[ObsField]) -> list[tuple[str, slice, tuple[int, ...]]]:
    """(name, slice of the flat vector, shape) of each field, in spec order."""
    out = []
    start = 0
    for f in fields:
        size = math.prod(f.shape)
        out.append((f.name, slice(start, start + size), tuple(f.shape)))
        start += size
    return out


def split_batch(
    batch: np.ndarray, layout: Sequence[tuple[str, slice, tuple[int, ...]]]
) -> dict[str, np.ndarray]:
    """The batched ``Dict`` observation of an ``(n, flat_len)`` batch (contiguous copies)."""
    n = batch.shape[0]
    return {
        name: np.ascontiguousarray(batch[:, sl]).reshape((n, *shape)) for name, sl, shape in layout
    }


def as_actions(actions: Any, shape: tuple[int, ...]) -> np.ndarray:
    """Check an action (or a batch of them) and return it as a C-contiguous float64 array.

    Raises:
        TypeError: ``actions`` is not numeric (a string, ``None``, a dict, a bool array...).
        ValueError: the shape is not ``shape``.

    NaN and out-of-range values pass through: the native side rejects them with
    :class:`swarmslam.InvalidAction`, so the check exists once.
    """
    arr = actions if type(actions) is np.ndarray else np.asarray(actions)
    if arr.dtype.kind not in "iuf":
        raise TypeError(
            f"an action must be a numeric array of shape {shape}, got dtype {arr.dtype} "
            f"({type(actions).__name__})"
        )
    if arr.shape != shape:
        raise ValueError(f"an action must have shape {shape}, got shape {arr.shape}")
    if arr.dtype != np.float64 or not arr.flags.c_contiguous:
        arr = np.ascontiguousarray(arr, dtype=np.float64)
    return arr


def check_seed(seed: Any) -> int | None:
    """A reset seed as the native side takes it: ``None`` or an int in ``[0, 2**64)``.

    Raises:
        TypeError: the seed is not an int (``bool`` counts as not an int).
        InvalidArgument: the int is negative or does not fit 64 bits.
    """
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an int or None, got {type(seed).__name__}")
    seed = int(seed)
    if not 0 <= seed < _U64_LIMIT:
        raise InvalidArgument(f"seed must be in [0, 2**64), got {seed}")
    return seed


def check_flag(value: Any, name: str = "clip_actions") -> bool:
    """A boolean constructor option.

    Raises:
        TypeError: ``value`` is not a ``bool`` (or NumPy bool).
    """
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a bool, got {type(value).__name__}")
    return bool(value)
