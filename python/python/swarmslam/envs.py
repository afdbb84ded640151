"""The single environment: :class:`SwarmslamEnv`, a thin ``gymnasium.Env`` over the native ``Env``.

The episode logic (physics, sensors, estimator in the loop, reward, termination) lives in Rust
(``swarmslam_envs::gym``); this class builds the spaces from the native observation spec, checks
argument types and shapes, and converts the native output to Gymnasium's return values. One
subclass per registered task carries that task's documentation (from ``TaskInfo.doc``).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any, ClassVar

import gymnasium
import numpy as np
from gymnasium import logger

from swarmslam import _seeding, _spaces, _swarmslam
from swarmslam._env_args import native_args, task_info

#: Action dtypes the native step reads directly (others are converted first).
_NATIVE_ACTION_DTYPES = (np.dtype(np.float64), np.dtype(np.float32))

__all__ = [
    "ActiveSLAMDistrictEnv",
    "ActiveSLAMEnv",
    "LandmarkFieldEnv",
    "PipelineDistrictEnv",
    "ScenarioEnv",
    "SwarmslamEnv",
    "TransformerTankEnv",
]


class SwarmslamEnv(gymnasium.Env[Any, np.ndarray]):
    """A swarmslam task as a Gymnasium environment (see the task subclasses for each task's doc).

    Args:
        task: The native task name, e.g. ``"LandmarkField-v0"`` (fixed by the task subclasses).
        scenario: Path of a scenario TOML file; required for ``Scenario-v0``, otherwise replaces
            the task's default scenario.
        overrides: Dotted scenario keys and values applied to the scenario text before it is
            parsed, e.g. ``{"sensors.lidar.beams": 360}``. An unknown key or a bad value raises
            :class:`swarmslam.ScenarioError`, exactly as it would in the file.
        estimator: ``id`` of the ``[[estimators]]`` entry run in the loop (default: the first;
            ``"none"``: no estimator even if the scenario lists some).
        params: Task parameters by name (see ``TaskInfo.params``), e.g.
            ``{"collision_penalty": 2.0}``; an unknown name raises ``InvalidArgument``.
        **task_params: The same task parameters as keyword arguments
            (``gymnasium.make(id, collision_penalty=2.0)``, as the task docs write them); a
            name that is no parameter of the task raises ``TypeError`` like any unexpected
            keyword.
        flatten: Observations as one flat float32 ``Box`` (fields concatenated in spec order)
            instead of a ``Dict``.
        render_mode: ``None`` or ``"rgb_array"`` (H×W×3 uint8 top-down image drawn in Rust).
        render_size: ``(width, height)`` of rendered images in pixels (default 400 × 400).
        max_episode_steps: The native time limit in control steps (default: the task's
            registered ``max_episode_steps``). ``gymnasium.make`` applies its own ``TimeLimit``
            wrapper and does not pass its ``max_episode_steps`` here: to run *longer* episodes
            than registered, pass the larger value both to ``make`` and as this argument.
        reset_options: The reset options of every ``reset()`` that passes none (the task's
            docstring lists them under Starting State), e.g. ``{"randomize": True}`` to
            randomize every episode.
        clip_actions: ``True``: finite action components outside ``[-1, 1]`` are clipped into it
            (what an unsquashed Gaussian policy needs). ``False`` (default): they raise
            :class:`swarmslam.InvalidAction`. NaN and infinite components raise either way.

    Seeding follows Gymnasium: the first ``reset()`` without a seed draws one from OS entropy
    (``info["episode_seed"]`` and ``env.np_random_seed`` report it), later unseeded resets
    continue that stream, and ``reset(seed=s)`` restarts it.

    Pickling and ``copy.deepcopy`` rebuild the environment from its constructor arguments and
    restore its seed stream, ``np_random`` and the current episode (replayed from its seed and
    actions, so the copy continues bit for bit as the original would).
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 10}

    #: The native task this class is fixed to (``None``: chosen by the ``task`` argument).
    task_name: ClassVar[str | None] = None

    def __init__(
        self,
        task: str | None = None,
        *,
        scenario: str | os.PathLike[str] | None = None,
        overrides: Mapping[str, Any] | None = None,
        estimator: str | None = None,
        params: Mapping[str, float] | None = None,
        flatten: bool = False,
        render_mode: str | None = None,
        render_size: tuple[int, int] | None = None,
        max_episode_steps: int | None = None,
        clip_actions: bool = False,
        reset_options: Mapping[str, Any] | None = None,
        **task_params: float,
    ) -> None:
        self._init_kwargs: dict[str, Any] = {
            "task": task,
            "scenario": scenario,
            "overrides": None if overrides is None else dict(overrides),
            "estimator": estimator,
            "params": None if params is None else dict(params),
            "flatten": flatten,
            "render_mode": render_mode,
            "render_size": render_size,
            "max_episode_steps": max_episode_steps,
            "clip_actions": clip_actions,
            "reset_options": None if reset_options is None else dict(reset_options),
            **task_params,
        }
        task, native = native_args(
            self,
            task,
            scenario=scenario,
            overrides=overrides,
            estimator=estimator,
            params=params,
            task_params=task_params,
            render_mode=render_mode,
            render_size=render_size,
            max_episode_steps=max_episode_steps,
        )
        self._native = _swarmslam.Env(
            task,
            **native,
            clip_actions=_spaces.check_flag(clip_actions),
            reset_options=self._init_kwargs["reset_options"],
        )
        #: The reset options of the current episode (for pickling).
        self._episode_options: dict[str, Any] | None = self._init_kwargs["reset_options"]
        self.render_mode = render_mode
        self.flatten = bool(flatten)
        self.observation_space = _spaces.observation_space(self._native.obs_fields, self.flatten)
        self.action_space = _spaces.action_space()
        # Per-instance metadata: the frame rate is the scenario's control rate.
        self.metadata = {**type(self).metadata, "render_fps": self._native.render_fps}

    @property
    def task(self) -> str:
        """The native task name, e.g. ``"LandmarkField-v0"``."""
        return self._native.task

    @property
    def action_meaning(self) -> str:
        """What the two action components drive on this robot (and their scaling)."""
        return self._native.action_meaning

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start an episode.

        Follows Gymnasium's seeding rule: ``reset(seed=s)`` reseeds everything
        deterministically (``self.np_random`` and the native episode stream); ``reset()``
        continues the stream, so consecutive episodes differ but the whole sequence is
        reproducible from the last explicit seed. The first reset of an environment never
        seeded draws its seed from OS entropy and seeds both ``np_random`` and the native
        stream with it.

        Args:
            seed: ``None`` or an int in ``[0, 2**64)``.
            options: ``None`` (the constructor's ``reset_options``) or a dict of reset options
                for this episode: ``start``, ``leak_source``, ``wind``, ``targets``,
                ``landmarks``, ``landmark_seed``, ``randomize`` as the task's docstring
                describes them (Starting State).

        Returns:
            The first observation and the info dict.

        Raises:
            TypeError: a seed or option of the wrong type.
            swarmslam.InvalidArgument: a seed out of range, an unknown option, or an option
                value the task rejects (outside the world, in an obstacle, out of range...).
        """
        seed = _spaces.check_seed(seed)
        if options is not None and not isinstance(options, dict):
            raise TypeError(f"options must be a dict or None, got {type(options).__name__}")
        if seed is None and not self._native_seeded:
            lazy = self._np_random_seed if self._np_random is not None else None
            seed = _seeding.first_seed(lazy)
        super().reset(seed=seed)
        options = options or None  # {} is no options, as in Gymnasium
        out = self._native.reset(seed, flatten=self.flatten, options=options)
        self._native_seeded = True
        self._episode_options = self._init_kwargs["reset_options"] if options is None else options
        return out

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Apply one action for one control period.

        Args:
            action: Shape ``(2,)``, each component in ``[-1, 1]``, mapped to the robot's native
                command (see :attr:`action_meaning`).

        Returns:
            ``(observation, reward, terminated, truncated, info)``.

        Raises:
            TypeError: the action is not numeric.
            ValueError: the action's shape is not ``(2,)``.
            swarmslam.InvalidAction: NaN/inf or a component outside ``[-1, 1]`` (a ValueError).
            swarmslam.ResetNeeded: no ``reset()`` yet (a gymnasium.error.ResetNeeded).
        """
        if type(action) is not np.ndarray or action.dtype not in _NATIVE_ACTION_DTYPES:
            action = _spaces.as_actions(action, (2,))
        return self._native.step(action, flatten=self.flatten)

    def render(self) -> np.ndarray | None:  # type: ignore[override]
        """The current frame as an H×W×3 uint8 array when ``render_mode="rgb_array"``.

        Draws the world, the robot, the lidar hits, the estimate and (for particle filters) the
        particles, top-down. Returns ``None`` (with a warning, as Gymnasium's own environments
        do) when no render mode was chosen.
        """
        if self.render_mode is None:
            logger.warn(
                "You are calling render() without specifying a render mode; pass "
                'render_mode="rgb_array" to gymnasium.make.'
            )
            return None
        return self._native.render()

    def true_landmarks(self) -> np.ndarray:
        """The current episode's true landmark positions, an ``(M, 2)`` float64 array in metres.

        In id order, the same ids the landmark observations carry; empty before the first reset.
        This is the truth, for analysis and plots (for example of a ``landmark_seed`` field), not
        part of any observation.
        """
        return self._native.true_landmarks()

    def close(self) -> None:
        """Nothing to release beyond the native object (freed with the env)."""

    #: Whether the native seed stream has been started by a reset (see :meth:`reset`).
    _native_seeded: bool = False

    def __getstate__(self) -> dict[str, Any]:
        """Constructor arguments, seed state and current episode (the native object is not
        pickled: :meth:`__setstate__` rebuilds it)."""
        return {
            "init_kwargs": self._init_kwargs,
            "snapshot": self._native.snapshot(),
            "episode_options": self._episode_options,
            "native_seeded": self._native_seeded,
            "np_random": self._np_random,
            "np_random_seed": self._np_random_seed,
            "spec": self.spec,
        }

    def __setstate__(self, state: dict[str, Any]) -> None:
        """Rebuilds the environment from :meth:`__getstate__`'s state."""
        type(self).__init__(self, **state["init_kwargs"])
        self._native.restore(*state["snapshot"], options=state["episode_options"])
        self._native_seeded = state["native_seeded"]
        self._np_random = state["np_random"]
        self._np_random_seed = state["np_random_seed"]
        self.spec = state["spec"]


def task_doc(name: str) -> str | None:
    """The Gymnasium-style documentation of native task ``name`` (e.g. ``"LandmarkField-v0"``)."""
    info = task_info(name)
    return info.doc if info is not None else None


class PipelineDistrictEnv(SwarmslamEnv):
    """``swarmslam/PipelineDistrict-v0`` (documentation filled in from the native task)."""

    task_name = "PipelineDistrict-v0"


class TransformerTankEnv(SwarmslamEnv):
    """``swarmslam/TransformerTank-v0`` (documentation filled in from the native task)."""

    task_name = "TransformerTank-v0"


class LandmarkFieldEnv(SwarmslamEnv):
    """``swarmslam/LandmarkField-v0`` (documentation filled in from the native task)."""

    task_name = "LandmarkField-v0"


class ScenarioEnv(SwarmslamEnv):
    """``swarmslam/Scenario-v0`` (documentation filled in from the native task)."""

    task_name = "Scenario-v0"


class ActiveSLAMEnv(SwarmslamEnv):
    """``swarmslam/ActiveSLAM-v0`` (documentation filled in from the native task)."""

    task_name = "ActiveSLAM-v0"


class ActiveSLAMDistrictEnv(SwarmslamEnv):
    """``swarmslam/ActiveSLAMDistrict-v0`` (documentation filled in from the native task)."""

    task_name = "ActiveSLAMDistrict-v0"


for _cls in (
    PipelineDistrictEnv,
    TransformerTankEnv,
    LandmarkFieldEnv,
    ScenarioEnv,
    ActiveSLAMEnv,
    ActiveSLAMDistrictEnv,
):
    _cls.__doc__ = task_doc(_cls.task_name) or _cls.__doc__
del _cls
