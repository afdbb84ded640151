"""Type stubs of the native module ``swarmslam._swarmslam`` (python/src/*.rs).

Private: use the ``swarmslam`` package (``SwarmslamEnv``, ``SwarmslamVectorEnv``,
``run_scenario``, ``sweep``). Errors are the classes of ``swarmslam.errors``.
"""

import os
from collections.abc import Iterable, Mapping
from typing import Any, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "__version__",
    "TaskInfo",
    "TaskParam",
    "ObsField",
    "registered_tasks",
    "Env",
    "VecEnv",
    "Context",
    "Frame",
    "scenario_info",
    "run_scenario",
    "run_trial",
    "summarize",
    "export",
    "replay",
]

__version__: str

@final
class TaskParam:
    """A numeric task parameter (``gymnasium.make(..., params={name: value})``)."""

    @property
    def name(self) -> str: ...
    @property
    def default(self) -> float: ...
    @property
    def min(self) -> float: ...
    @property
    def max(self) -> float: ...
    @property
    def integer(self) -> bool: ...
    @property
    def unit(self) -> str: ...
    @property
    def doc(self) -> str: ...

@final
class TaskInfo:
    """What the native registry knows about one task."""

    @property
    def id(self) -> str: ...
    @property
    def default_scenario(self) -> str: ...
    @property
    def max_episode_steps(self) -> int: ...
    @property
    def doc(self) -> str: ...
    @property
    def params(self) -> list[TaskParam]: ...
    @property
    def reward_threshold(self) -> float | None: ...

@final
class ObsField:
    """One field of the observation ``Dict``: shape, bounds and units."""

    @property
    def name(self) -> str: ...
    @property
    def shape(self) -> list[int]: ...
    @property
    def low(self) -> float: ...
    @property
    def high(self) -> float: ...
    @property
    def unit(self) -> str: ...
    @property
    def doc(self) -> str: ...

def registered_tasks() -> list[TaskInfo]:
    """Every registered task, in registration order."""

@final
class Env:
    """One native environment (``swarmslam_envs::gym::Env``)."""

    def __new__(
        cls,
        task: str,
        *,
        scenario: str | os.PathLike[str] | None = None,
        overrides: Mapping[str, Any] | None = None,
        estimator: str | None = None,
        params: Mapping[str, float] | None = None,
        render_size: tuple[int, int] | None = None,
        max_episode_steps: int | None = None,
        clip_actions: bool = False,
        reset_options: Mapping[str, Any] | None = None,
    ) -> Env: ...
    @property
    def task(self) -> str: ...
    @property
    def obs_fields(self) -> list[ObsField]: ...
    @property
    def flat_len(self) -> int: ...
    @property
    def action_meaning(self) -> str: ...
    @property
    def render_fps(self) -> float: ...
    @property
    def max_episode_steps(self) -> int: ...
    def reset(
        self,
        seed: int | None,
        *,
        flatten: bool = False,
        options: Mapping[str, Any] | None = None,
    ) -> tuple[dict[str, npt.NDArray[np.float32]] | npt.NDArray[np.float32], dict[str, Any]]:
        """Start an episode: ``(observation, info)`` with fresh arrays."""
    def step(
        self, action: npt.NDArray[np.float64 | np.float32], *, flatten: bool = False
    ) -> tuple[
        dict[str, npt.NDArray[np.float32]] | npt.NDArray[np.float32],
        float,
        bool,
        bool,
        dict[str, Any],
    ]:
        """Step once: ``(observation, reward, terminated, truncated, info)``."""
    def reset_into(self, seed: int | None, obs: npt.NDArray[np.float32]) -> None:
        """Start an episode and write its first flat observation into ``obs``."""
    def step_into(
        self, action: npt.NDArray[np.float64 | np.float32], obs: npt.NDArray[np.float32]
    ) -> tuple[float, bool, bool]:
        """Step once, writing the flat observation into ``obs``.

        Returns ``(reward, terminated, truncated)``.
        """
    def snapshot(
        self,
    ) -> tuple[int, bool, int, int | None, npt.NDArray[np.float64] | None]:
        """``(origin, pending, draws, episode_seed, actions)``: the seed stream and episode."""
    def restore(
        self,
        origin: int,
        pending: bool,
        draws: int,
        episode_seed: int | None,
        actions: npt.NDArray[np.float64] | None,
        options: Mapping[str, Any] | None = None,
    ) -> None:
        """Rebuild the state of a ``snapshot()`` (reset, then the actions replayed)."""
    def info(self) -> dict[str, Any]:
        """The info dict of the current state (fresh objects on every call)."""
    def render(self) -> npt.NDArray[np.uint8]:
        """The current frame, shape ``(height, width, 3)``."""
    def true_landmarks(self) -> npt.NDArray[np.float64]:
        """The current episode's true landmark positions, shape ``(M, 2)``, metres."""

@final
class VecEnv:
    """``num_envs`` native environments stepped in parallel (``swarmslam_envs::gym::VecEnv``)."""

    def __new__(
        cls,
        task: str,
        num_envs: int,
        *,
        scenario: str | os.PathLike[str] | None = None,
        overrides: Mapping[str, Any] | None = None,
        estimator: str | None = None,
        params: Mapping[str, float] | None = None,
        render_size: tuple[int, int] | None = None,
        max_episode_steps: int | None = None,
        clip_actions: bool = False,
        autoreset_mode: str = "NEXT_STEP",
        reset_options: Mapping[str, Any] | None = None,
    ) -> VecEnv: ...
    @property
    def task(self) -> str: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def obs_fields(self) -> list[ObsField]: ...
    @property
    def flat_len(self) -> int: ...
    @property
    def action_meaning(self) -> str: ...
    @property
    def render_fps(self) -> float: ...
    def reset(
        self,
        seeds: list[int | None],
        obs: npt.NDArray[np.float32],
        mask: npt.NDArray[np.bool_] | None = None,
        options: Mapping[str, Any] | None = None,
    ) -> None:
        """Reset sub-env i with ``seeds[i]`` (where ``mask``); write ``(num_envs, flat_len)`` obs."""
    @property
    def autoreset_mode(self) -> str: ...
    def ended(self) -> npt.NDArray[np.bool_]:
        """SAME_STEP: which sub-envs ended an episode on the last step."""
    def final_obs(self, out: npt.NDArray[np.float32]) -> None:
        """SAME_STEP: write the ended episodes' last observations into their rows of ``out``."""
    def final_infos(self) -> dict[str, Any]:
        """SAME_STEP: the ended episodes' final infos, batched (other rows hold defaults)."""
    def close(self) -> None:
        """Give back the shared worker threads (joined when no vector env holds them)."""
    def step(
        self,
        actions: npt.NDArray[np.float64],
        obs: npt.NDArray[np.float32],
        rewards: npt.NDArray[np.float64],
        terminated: npt.NDArray[np.bool_],
        truncated: npt.NDArray[np.bool_],
    ) -> None:
        """Step every sub-env (GIL released, the autoreset mode applied) into the given buffers."""
    def infos(self) -> dict[str, Any]:
        """Batched infos: one array per key and a ``_key`` mask where a value may be absent."""
    def render(self, index: int) -> npt.NDArray[np.uint8]:
        """Sub-env ``index``'s current frame, shape ``(height, width, 3)``."""

@final
class Context:
    """What ``reset(context)`` of a Python estimator is told (docs/python_estimators.md)."""

    @property
    def id(self) -> str: ...
    @property
    def trial(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def initial_pose(self) -> tuple[float, float, float]: ...
    @property
    def dt(self) -> float: ...
    @property
    def motion_model(self) -> str: ...
    @property
    def wheelbase(self) -> float | None: ...
    @property
    def control_noise(self) -> dict[str, float]: ...
    @property
    def landmark_sensor(self) -> dict[str, float] | None: ...
    @property
    def lidar(self) -> dict[str, float] | None: ...
    @property
    def sensor_offset(self) -> tuple[float, float, float]: ...

@final
class Frame:
    """One control step's measurements, as ``update(frame)`` receives them."""

    @property
    def step(self) -> int: ...
    @property
    def t(self) -> float: ...
    @property
    def dt(self) -> float: ...
    @property
    def control(self) -> tuple[float, float]: ...
    @property
    def landmark_ranges(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def landmark_bearings(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def landmark_ids(self) -> npt.NDArray[np.int64] | None: ...
    @property
    def lidar_ranges(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def methane(self) -> float | None: ...

def scenario_info(
    path: str | os.PathLike[str],
    *,
    trials: int | None = None,
    seed: int | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Load and check a scenario: ``{"name", "seed", "trials", "estimators"}``."""

def run_scenario(
    path: str | os.PathLike[str],
    *,
    trials: int | None = None,
    seed: int | None = None,
    max_time: float | None = None,
    overrides: Mapping[str, Any] | None = None,
    threads: int | None = None,
    records: bool = False,
    estimators: Iterable[tuple[str, Any]] | None = None,
    out: str | os.PathLike[str] | None = None,
) -> tuple[str, list[dict[str, Any]] | None, list[dict[str, Any]]]:
    """Every trial of a scenario: ``(summary_json, records or None, Python estimator failures)``."""

def export(
    path: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    trials: int | None = None,
    seed: int | None = None,
    max_time: float | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> list[str]:
    """Writes each trial's measurement log into ``out``; the paths written, ``log.json`` first."""

def replay(
    log_dir: str | os.PathLike[str],
    *,
    scenario: str | os.PathLike[str] | None = None,
    out: str | os.PathLike[str] | None = None,
    threads: int | None = None,
    records: bool = False,
    estimators: Iterable[tuple[str, Any]] | None = None,
) -> tuple[str, list[dict[str, Any]] | None, list[dict[str, Any]]]:
    """Estimators on an exported log: ``(summary_json, records or None, Python estimator failures)``."""

def run_trial(
    path: str | os.PathLike[str],
    trial: int,
    *,
    seed: int | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Trial ``trial`` alone: its record, identical to that trial's record in a full run."""

def summarize(
    path: str | os.PathLike[str],
    records: Iterable[dict[str, Any]],
    *,
    seed: int | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> str:
    """The summary JSON of a run made of ``records`` (trials ``0..n`` exactly once)."""
