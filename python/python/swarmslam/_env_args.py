"""The constructor arguments :class:`SwarmslamEnv` and :class:`SwarmslamVectorEnv` share.

Both classes take the same task, scenario and rendering keywords and hand them to their native
object (``_swarmslam.Env`` / ``_swarmslam.VecEnv``), which converts and checks the values
themselves. :func:`native_args` is the one place that resolves the task, merges the task
parameters given as keywords into ``params`` and checks ``render_mode`` before that.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any, ClassVar, Protocol

from swarmslam import _swarmslam
from swarmslam.errors import InvalidArgument


class EnvClass(Protocol):
    """What :func:`native_args` reads of the environment being built."""

    #: The task the class is fixed to (``None``: chosen by the ``task`` argument).
    task_name: ClassVar[str | None]
    #: Gymnasium metadata, with the supported ``"render_modes"``.
    metadata: dict[str, Any]


def native_args(
    env: EnvClass,
    task: str | None,
    *,
    scenario: str | os.PathLike[str] | None,
    overrides: Mapping[str, Any] | None,
    estimator: str | None,
    params: Mapping[str, float] | None,
    task_params: Mapping[str, float],
    render_mode: str | None,
    render_size: tuple[int, int] | None,
    max_episode_steps: int | None,
) -> tuple[str, dict[str, Any]]:
    """The task and the keyword arguments of the native constructor.

    Args:
        env: The environment being built (its class's ``task_name`` and render modes).
        task: The ``task`` argument of the constructor.
        scenario: Passed on unchanged.
        overrides: Passed on unchanged.
        estimator: Passed on unchanged.
        params: Task parameters by name.
        task_params: The task parameters given as keywords.
        render_mode: ``None`` or one of the class's render modes.
        render_size: Passed on unchanged.
        max_episode_steps: Passed on unchanged.

    Returns:
        ``(task, kwargs)`` for ``_swarmslam.Env(task, **kwargs)`` (and ``VecEnv``).

    Raises:
        TypeError: ``task`` is not a str, or a task-parameter keyword is not a parameter of
            the task or is also in ``params``.
        swarmslam.InvalidArgument: no task, a task other than the fixed one, or an unsupported
            ``render_mode``.
    """
    task = _resolve_task(type(env).__name__, task, env.task_name)
    merged = merge_task_params(task, params, task_params)
    render_modes = env.metadata["render_modes"]
    if render_mode is not None and render_mode not in render_modes:
        raise InvalidArgument(
            f"render_mode must be None or one of {render_modes}, got {render_mode!r}"
        )
    return task, {
        "scenario": scenario,
        "overrides": overrides,
        "estimator": estimator,
        "params": merged,
        "render_size": render_size,
        "max_episode_steps": max_episode_steps,
    }


def _resolve_task(owner: str, task: str | None, fixed: str | None) -> str:
    if fixed is None:
        if task is None:
            raise InvalidArgument(f"{owner} needs a task, e.g. task='LandmarkField-v0'")
        if not isinstance(task, str):
            raise TypeError(f"task must be a str, got {type(task).__name__}")
        return task
    if task is not None and task != fixed:
        raise InvalidArgument(f"this class is fixed to task {fixed!r}, got task={task!r}")
    return fixed


def merge_task_params(
    task: str, params: Mapping[str, float] | None, keywords: Mapping[str, float]
) -> dict[str, float] | None:
    """``params`` and the task-parameter keywords as one mapping for the native side.

    Raises:
        TypeError: a keyword is not a parameter of ``task`` (Python's unexpected-keyword
            convention), or a name is given both ways.
    """
    if not keywords:
        return dict(params) if params is not None else None
    info = task_info(task)
    known = [p.name for p in info.params] if info is not None else []
    for name in keywords:
        if name not in known:
            raise TypeError(
                f"unexpected keyword argument {name!r}; the parameters of {task} are "
                f"{', '.join(known) or 'none'}"
            )
        if params is not None and name in params:
            raise TypeError(f"task parameter {name!r} given both in params= and as a keyword")
    return {**(params or {}), **keywords}


def task_info(name: str) -> _swarmslam.TaskInfo | None:
    """The registry entry of native task ``name`` (with or without namespace), if registered."""
    bare = name.split("/", 1)[-1]
    for info in _swarmslam.registered_tasks():
        if info.id.split("/", 1)[-1] == bare:
            return info
    return None
