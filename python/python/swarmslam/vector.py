"""The vector environment: :class:`SwarmslamVectorEnv`, over the native ``VecEnv``.

All sub-environments step in Rust, in parallel (the calling thread plus ``RAYON_NUM_THREADS - 1``
persistent workers, default one per core, shared by every vector env of the process and joined
when the last one is closed), with the GIL released, writing into batch arrays preallocated here
(envpool's design). Autoreset follows Gymnasium 1.x's ``AutoresetMode`` (``autoreset_mode=``,
default ``NEXT_STEP``):

* ``NEXT_STEP``: a sub-environment that terminates or truncates on step ``k`` is reset on step
  ``k + 1``, whose action for it is ignored; that step returns its reset observation with
  reward 0 and ``terminated = truncated = False``.
* ``SAME_STEP``: it is reset within step ``k``, which returns the reset observation with the
  step's reward and flags; ``infos["final_obs"]`` and ``infos["final_info"]`` (with their
  ``_final_obs`` / ``_final_info`` masks) hold the ended episode's last observation and info.
* ``DISABLED``: no autoreset; reset ended sub-environments with
  ``reset(options={"reset_mask": mask})`` before stepping them again (stepping an ended one
  raises :class:`swarmslam.ResetNeeded`).

Sub-environment ``i`` of ``reset(seed=s)`` matches a single environment reset with
``seed=s + i``, step for step.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar

import numpy as np
from gymnasium import logger
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from swarmslam import _seeding, _spaces, _swarmslam
from swarmslam._env_args import native_args
from swarmslam.envs import task_doc
from swarmslam.errors import InvalidArgument

__all__ = [
    "ActiveSLAMDistrictVectorEnv",
    "ActiveSLAMVectorEnv",
    "LandmarkFieldVectorEnv",
    "PipelineDistrictVectorEnv",
    "ScenarioVectorEnv",
    "SwarmslamVectorEnv",
    "TransformerTankVectorEnv",
]


class SwarmslamVectorEnv(VectorEnv):
    """``num_envs`` copies of a swarmslam task stepped natively in parallel.

    Args:
        task: The native task name (fixed by the task subclasses).
        num_envs: Number of sub-environments (≥ 1).
        scenario: Scenario TOML path (required for ``Scenario-v0``).
        overrides: Dotted scenario keys and values, as for :class:`swarmslam.SwarmslamEnv`.
        estimator: ``id`` of the ``[[estimators]]`` entry run in the loop (default: the first).
        params: Task parameters by name, as for :class:`swarmslam.SwarmslamEnv`.
        flatten: Batched flat ``Box`` observations instead of a batched ``Dict``.
        render_mode: ``None`` or ``"rgb_array"`` (``render()`` returns one frame per sub-env).
        render_size: ``(width, height)`` of rendered images in pixels (default 400 × 400).
        max_episode_steps: Truncate each sub-episode after this many steps (``gymnasium.make_vec``
            passes the registered value); ``None``: only the scenario's own time limit.
        copy: Return fresh arrays from ``reset``/``step`` (default). ``False`` returns the
            preallocated batch buffers themselves, overwritten by the next call.
        clip_actions: Clip finite out-of-range action components into ``[-1, 1]`` instead of
            raising, as for :class:`swarmslam.SwarmslamEnv`.
        reset_options: The reset options of every reset that passes none and of every
            autoreset, as for :class:`swarmslam.SwarmslamEnv` (``{"randomize": True}``
            randomizes every episode of every sub-env, each from its own seed).
        autoreset_mode: A ``gymnasium.vector.AutoresetMode`` (or its name, e.g.
            ``"SAME_STEP"``); default ``NEXT_STEP``. See the module documentation.
        **task_params: Task parameters as keywords, as for :class:`swarmslam.SwarmslamEnv`.
    """

    metadata: dict[str, Any] = {
        "render_modes": ["rgb_array"],
        "render_fps": 10,
        "autoreset_mode": AutoresetMode.NEXT_STEP,
    }

    #: The native task this class is fixed to (``None``: chosen by the ``task`` argument).
    task_name: ClassVar[str | None] = None

    def __init__(
        self,
        task: str | None = None,
        num_envs: int = 1,
        *,
        scenario: str | os.PathLike[str] | None = None,
        overrides: Mapping[str, Any] | None = None,
        estimator: str | None = None,
        params: Mapping[str, float] | None = None,
        flatten: bool = False,
        render_mode: str | None = None,
        render_size: tuple[int, int] | None = None,
        max_episode_steps: int | None = None,
        copy: bool = True,
        clip_actions: bool = False,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        reset_options: Mapping[str, Any] | None = None,
        **task_params: float,
    ) -> None:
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
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)):
            raise TypeError(f"num_envs must be an int, got {type(num_envs).__name__}")
        if num_envs < 1:
            raise InvalidArgument(f"num_envs must be at least 1, got {num_envs}")
        mode = _autoreset_mode(autoreset_mode)
        self._native = _swarmslam.VecEnv(
            task,
            int(num_envs),
            **native,
            clip_actions=_spaces.check_flag(clip_actions),
            autoreset_mode=mode.name,
            reset_options=None if reset_options is None else dict(reset_options),
        )
        self.autoreset_mode = mode
        #: Which sub-envs have had a seed (explicit or from entropy) since construction.
        self._seeded = np.zeros(int(num_envs), dtype=np.bool_)
        self.num_envs = int(num_envs)
        self.render_mode = render_mode
        self.flatten = bool(flatten)
        self.copy = bool(copy)
        fields = self._native.obs_fields
        self._layout = _spaces.field_slices(fields)
        self.single_observation_space = _spaces.observation_space(fields, self.flatten)
        self.single_action_space = _spaces.action_space()
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.metadata = {
            **type(self).metadata,
            "render_fps": self._native.render_fps,
            "autoreset_mode": mode,
        }
        # The batch buffers the native step writes into (envpool-style preallocation).
        n, flat_len = self.num_envs, self._native.flat_len
        self._obs = np.zeros((n, flat_len), dtype=np.float32)
        self._rewards = np.zeros(n, dtype=np.float64)
        self._terminated = np.zeros(n, dtype=np.bool_)
        self._truncated = np.zeros(n, dtype=np.bool_)

    @property
    def task(self) -> str:
        """The native task name, e.g. ``"LandmarkField-v0"``."""
        return self._native.task

    def reset(
        self,
        *,
        seed: int | Sequence[int] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[Any, dict[str, Any]]:
        """Reset every sub-environment.

        Args:
            seed: ``None`` (every sub-env continues its own stream; on the first reset the
                sub-envs get ``b + i`` for one seed ``b`` drawn from OS entropy), an int ``s``
                (sub-env ``i`` gets ``s + i``), or a list of ``num_envs`` seeds, each an int or
                ``None`` (any values).
            options: ``None`` or a dict. ``"reset_mask"``: a bool array of shape
                ``(num_envs,)``; only the sub-envs where it is true are reset (the others'
                observation rows hold their current observation). The other keys are reset
                options as for :meth:`swarmslam.SwarmslamEnv.reset`, applied to every reset
                sub-env with its own seed (autoresets use the constructor's ``reset_options``).

        Returns:
            The batched first observations and the batched info dict (of every sub-env).

        Raises:
            TypeError: a seed is not an int, or ``reset_mask`` is not a bool NumPy array.
            ValueError: ``reset_mask`` has the wrong shape or selects no sub-env.
            swarmslam.InvalidArgument: a seed is out of range, the seed list has the wrong
                length, or a reset option is unknown or rejected.
        """
        mask, rest = _reset_mask(options, self.num_envs)
        seeds, vector_seed = _seeding.vector_seeds(seed, self.num_envs, self._seeded)
        super().reset(seed=vector_seed)
        self._native.reset(seeds, self._obs, mask, rest)
        if mask is None:
            mask = np.ones(self.num_envs, dtype=np.bool_)
        self._rewards[mask] = 0.0
        self._terminated[mask] = False
        self._truncated[mask] = False
        return self._observation(), self._native.infos()

    def step(
        self, actions: np.ndarray
    ) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Step every sub-environment once (in parallel, GIL released).

        Args:
            actions: Shape ``(num_envs, 2)``, components in ``[-1, 1]``. The action of a
                sub-environment being autoreset this step is ignored (but still checked).

        Returns:
            ``(observations, rewards, terminations, truncations, infos)``, batched. Every info
            key holds a fresh array; its ``_key`` mask is a read-only array shared between steps.

        Raises:
            TypeError, ValueError, swarmslam.InvalidAction, swarmslam.ResetNeeded: as for
                :meth:`swarmslam.SwarmslamEnv.step`.
        """
        acts = _spaces.as_actions(actions, (self.num_envs, 2))
        self._native.step(acts, self._obs, self._rewards, self._terminated, self._truncated)
        infos = self._native.infos()
        if self.autoreset_mode is AutoresetMode.SAME_STEP:
            self._add_final(infos)
        if self.copy:
            return (
                self._observation(),
                self._rewards.copy(),
                self._terminated.copy(),
                self._truncated.copy(),
                infos,
            )
        return self._observation(), self._rewards, self._terminated, self._truncated, infos

    def _add_final(self, infos: dict[str, Any]) -> None:
        """``SAME_STEP``: the ended episodes' ``final_obs`` and ``final_info``, as Gymnasium's
        vector envs report them (only on steps where an episode ended)."""
        ended = self._native.ended()
        if not ended.any():
            return
        final = np.zeros_like(self._obs)
        self._native.final_obs(final)
        final_info = self._native.final_infos()
        for key in [k for k in final_info if k.startswith("_")]:
            final_info[key] = ended.copy()
        infos["final_obs"] = final if self.flatten else _spaces.split_batch(final, self._layout)
        infos["_final_obs"] = ended
        infos["final_info"] = final_info
        infos["_final_info"] = ended.copy()

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One H×W×3 uint8 frame per sub-environment when ``render_mode="rgb_array"``."""
        if self.render_mode is None:
            logger.warn(
                "You are calling render() without specifying a render mode; pass "
                'render_mode="rgb_array" to gymnasium.make_vec.'
            )
            return None
        return tuple(self._native.render(i) for i in range(self.num_envs))

    def close_extras(self, **kwargs: Any) -> None:
        """Gives back the worker threads; the last vector env of the process to close joins them.

        The native object itself is freed with the env (stepping after ``close()`` still works,
        on the calling thread alone). Also runs for an env whose constructor failed (Gymnasium's
        ``__del__`` closes it), which has no native object.
        """
        native = getattr(self, "_native", None)
        if native is not None:
            native.close()

    def _observation(self) -> Any:
        if self.flatten:
            return self._obs.copy() if self.copy else self._obs
        # split_batch copies each field, so the Dict never aliases the batch buffer.
        return _spaces.split_batch(self._obs, self._layout)


def _autoreset_mode(mode: Any) -> AutoresetMode:
    """``mode`` as an ``AutoresetMode`` (from the enum, its value or its name).

    Raises:
        swarmslam.InvalidArgument: not one of the three modes.
    """
    if isinstance(mode, AutoresetMode):
        return mode
    if isinstance(mode, str):
        for m in AutoresetMode:
            if mode in (m.name, m.value):
                return m
    raise InvalidArgument(
        "autoreset_mode must be a gymnasium.vector.AutoresetMode (NEXT_STEP, SAME_STEP or "
        f"DISABLED), got {mode!r}"
    )


def _reset_mask(
    options: Mapping[str, Any] | None, num_envs: int
) -> tuple[np.ndarray | None, dict[str, Any] | None]:
    """The ``reset_mask`` of a vector reset's options (``None``: reset every sub-env) and the
    other options (``None`` if there are none: the constructor's apply).

    Raises:
        TypeError, ValueError: as Gymnasium's own vector envs for a bad mask.
    """
    if options is None:
        return None, None
    if not isinstance(options, Mapping):
        raise TypeError(f"options must be a dict or None, got {type(options).__name__}")
    rest = {k: v for k, v in options.items() if k != "reset_mask"} or None
    if "reset_mask" not in options:
        return None, rest
    mask = options["reset_mask"]
    if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_:
        raise TypeError(
            "options['reset_mask'] must be a NumPy bool array, got "
            f"{getattr(mask, 'dtype', type(mask).__name__)}"
        )
    if mask.shape != (num_envs,):
        raise ValueError(f"options['reset_mask'] must have shape ({num_envs},), got {mask.shape}")
    if not mask.any():
        raise ValueError("options['reset_mask'] must select at least one sub-env")
    return np.ascontiguousarray(mask), rest


class PipelineDistrictVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/PipelineDistrict-v0`` (documentation from the native task)."""

    task_name = "PipelineDistrict-v0"


class TransformerTankVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/TransformerTank-v0`` (documentation from the native task)."""

    task_name = "TransformerTank-v0"


class LandmarkFieldVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/LandmarkField-v0`` (documentation from the native task)."""

    task_name = "LandmarkField-v0"


class ScenarioVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/Scenario-v0`` (documentation from the native task)."""

    task_name = "Scenario-v0"


class ActiveSLAMVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/ActiveSLAM-v0`` (documentation from the native task)."""

    task_name = "ActiveSLAM-v0"


class ActiveSLAMDistrictVectorEnv(SwarmslamVectorEnv):
    """Vector ``swarmslam/ActiveSLAMDistrict-v0`` (documentation from the native task)."""

    task_name = "ActiveSLAMDistrict-v0"


for _cls in (
    PipelineDistrictVectorEnv,
    TransformerTankVectorEnv,
    LandmarkFieldVectorEnv,
    ScenarioVectorEnv,
    ActiveSLAMVectorEnv,
    ActiveSLAMDistrictVectorEnv,
):
    _doc = task_doc(_cls.task_name)
    if _doc is not None:
        _cls.__doc__ = f"Vector form ({SwarmslamVectorEnv.__name__}) of:\n\n{_doc}"
del _cls, _doc
