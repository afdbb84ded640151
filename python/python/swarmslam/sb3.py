"""A Stable-Baselines3 ``VecEnv`` over the native vector env (the fast path for SB3 algorithms).

:class:`SB3VecEnv` adapts a Gymnasium 1.x vector env, normally the native
:class:`swarmslam.SwarmslamVectorEnv`, to SB3's ``stable_baselines3.common.vec_env.VecEnv``
API, so SB3's algorithms step every sub-environment in one native call instead of one Python
``step`` per sub-env (``DummyVecEnv``) or one process per sub-env (``SubprocVecEnv``)::

    from stable_baselines3 import PPO
    from swarmslam.sb3 import make_sb3_vec_env

    venv = make_sb3_vec_env("swarmslam/LandmarkField-v0", num_envs=8)
    model = PPO("MultiInputPolicy", venv).learn(10_000)

**Autoreset.** SB3's contract is that a sub-env whose episode ends on step ``k`` is reset within
step ``k``: that step returns the new episode's first observation, ``done = True``, the ended
episode's last observation in ``infos[i]["terminal_observation"]`` and its last info in
``infos[i]`` (the reset info goes to ``reset_infos[i]``). Gymnasium's ``SAME_STEP`` autoreset
is exactly that (``infos["final_obs"]`` / ``infos["final_info"]`` hold the ended episode's
observation and info), so the adapter needs one native step per SB3 step and no extra reset.
The native default, ``NEXT_STEP``, resets on step ``k + 1`` and ignores that step's action,
which SB3 would record as a transition of its own (a wasted, wrongly attributed sample), so the
adapter requires ``SAME_STEP`` and :func:`make_sb3_vec_env` asks for it.

Stable-Baselines3 is an optional dependency (``pip install 'swarmslam[sb3]'``): ``import
swarmslam`` never imports this module, and importing it without SB3 raises an ``ImportError``
that says how to install it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv

try:
    from stable_baselines3.common.vec_env import VecEnv
    from stable_baselines3.common.vec_env.base_vec_env import VecEnvIndices, VecEnvStepReturn
except ImportError as err:  # pragma: no cover - exercised in a subprocess by the tests
    raise ImportError(
        "swarmslam.sb3 needs Stable-Baselines3 and torch: pip install 'swarmslam[sb3]' "
        "(see python/README.md for the CPU-only torch)"
    ) from err

__all__ = ["SB3VecEnv", "make_sb3_vec_env"]

#: Attributes that SB3 reads per sub-env and the Gymnasium vector env holds as ``single_*``.
_SINGLE_ATTRS = {
    "observation_space": "single_observation_space",
    "action_space": "single_action_space",
}


class SB3VecEnv(VecEnv):
    """Stable-Baselines3's ``VecEnv`` API over a Gymnasium vector env in ``SAME_STEP`` mode.

    The sub-environments of a native vector env are not Python objects, so the per-sub-env
    methods of the API act on the one vector env: :meth:`get_attr` reads an attribute of it
    (the single-env spaces for ``observation_space`` / ``action_space``) once per requested
    index, :meth:`set_attr` sets one on it (only for all sub-envs at once), and
    :meth:`env_method` calls a method of it once for all sub-envs.

    Args:
        venv: A Gymnasium vector env whose ``autoreset_mode`` is ``SAME_STEP``, e.g. from
            ``gymnasium.make_vec(id, num_envs=n, vectorization_mode="vector_entry_point",
            autoreset_mode="SAME_STEP")`` (see :func:`make_sb3_vec_env`). The adapter owns it:
            :meth:`close` closes it.

    Raises:
        TypeError: ``venv`` is not a Gymnasium ``VectorEnv``.
        ValueError: its autoreset mode is not ``SAME_STEP`` (see the module documentation).

    Rewards are returned as float32 and dones as bool, as SB3's ``DummyVecEnv`` returns them.
    """

    def __init__(self, venv: VectorEnv) -> None:
        if not isinstance(venv, VectorEnv):
            raise TypeError(f"venv must be a gymnasium.vector.VectorEnv, got {type(venv).__name__}")
        mode = venv.metadata.get("autoreset_mode", AutoresetMode.NEXT_STEP)
        if mode is not AutoresetMode.SAME_STEP:
            raise ValueError(
                "SB3VecEnv needs a vector env with autoreset_mode=SAME_STEP (SB3 resets an ended "
                f"sub-env within the same step), got {getattr(mode, 'name', mode)}; create it "
                'with gymnasium.make_vec(..., autoreset_mode="SAME_STEP") or make_sb3_vec_env'
            )
        self.venv = venv
        self._actions: np.ndarray | None = None
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)

    def reset(self) -> Any:
        """Reset every sub-env and return the batched first observations.

        The seeds of :meth:`seed` and the options of :meth:`set_options` apply to this reset
        only, as SB3 specifies. Sub-envs with different options are reset in one masked reset
        per distinct options dict. The reset infos go to ``reset_infos``.
        """
        seeds = list(self._seeds)
        # Gymnasium's own vector envs (and the native one) take a list of per-sub-env seeds;
        # VectorEnv.reset's annotation names only an int.
        reset: Any = self.venv.reset
        groups: list[tuple[dict[str, Any], list[int]]] = []
        for i, opts in enumerate(self._options):
            for group_opts, members in groups:
                if group_opts == opts:
                    members.append(i)
                    break
            else:
                groups.append((dict(opts), [i]))
        if len(groups) == 1:
            obs, infos = reset(seed=seeds, options=groups[0][0] or None)
            self.reset_infos = _unbatch_infos(infos, self.num_envs)
        else:
            for opts, members in groups:
                mask = np.zeros(self.num_envs, dtype=np.bool_)
                mask[members] = True
                group_seeds = [s if mask[i] else None for i, s in enumerate(seeds)]
                obs, infos = reset(seed=group_seeds, options={**opts, "reset_mask": mask})
                rows = _unbatch_infos(infos, self.num_envs)
                for i in members:
                    self.reset_infos[i] = rows[i]
        self._reset_seeds()
        self._reset_options()
        self._actions = None
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        """Remember the actions of the next :meth:`step_wait` (the native step is synchronous)."""
        self._actions = np.asarray(actions)

    def step_wait(self) -> VecEnvStepReturn:
        """Step every sub-env with the actions of :meth:`step_async`.

        Returns:
            ``(obs, rewards, dones, infos)``: ``dones[i] = terminated or truncated``; for an
            ended sub-env, ``obs`` holds its reset observation, ``infos[i]`` the ended episode's
            last info with ``"terminal_observation"`` (its last observation) and
            ``"TimeLimit.truncated"`` (``truncated and not terminated``), and ``reset_infos[i]``
            the new episode's reset info.

        Raises:
            RuntimeError: no :meth:`step_async` since the last step or reset.
        """
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async()")
        actions, self._actions = self._actions, None
        obs, rewards, terminated, truncated, batch = self.venv.step(actions)
        dones = np.logical_or(terminated, truncated)
        infos = _unbatch_infos(batch, self.num_envs)
        if dones.any():
            ended = np.flatnonzero(dones)
            final_obs = batch["final_obs"]
            final_infos = _unbatch_infos(batch["final_info"], self.num_envs)
            for e in ended.tolist():
                self.reset_infos[e] = infos[e]
                info = final_infos[e]
                info["terminal_observation"] = _row(final_obs, e)
                infos[e] = info
        for i in range(self.num_envs):
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, np.asarray(rewards, dtype=np.float32), dones, infos

    def close(self) -> None:
        """Close the vector env."""
        self.venv.close()

    def get_images(self) -> Sequence[np.ndarray | None]:
        """One frame per sub-env (``render_mode="rgb_array"``), else ``None`` for each."""
        if self.render_mode != "rgb_array":
            return [None] * self.num_envs
        frames: Any = self.venv.render()
        return list(frames) if frames is not None else [None] * self.num_envs

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """The vector env's attribute ``attr_name``, once per index in ``indices``.

        ``observation_space`` and ``action_space`` give the single-env spaces (what SB3 reads
        from a sub-env). Other attributes are read from the vector env, unwrapping Gymnasium
        vector wrappers.

        Raises:
            AttributeError: the vector env has no such attribute.
        """
        name = _SINGLE_ATTRS.get(attr_name, attr_name)
        value = _vector_attr(self.venv, name)
        return [value for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set ``attr_name`` on the vector env (shared by every sub-env).

        Raises:
            ValueError: ``indices`` selects only some sub-envs (they share the attribute).
        """
        if sorted(set(self._get_indices(indices))) != list(range(self.num_envs)):
            raise ValueError(
                "the sub-envs of a native vector env share their attributes: set_attr needs "
                "indices=None (every sub-env)"
            )
        setattr(self.venv, attr_name, value)

    def env_method(
        self,
        method_name: str,
        *method_args: Any,
        indices: VecEnvIndices = None,
        **method_kwargs: Any,
    ) -> list[Any]:
        """Call the vector env's method ``method_name`` once; its result, once per index.

        Raises:
            AttributeError: the vector env has no such method.
        """
        targets = list(self._get_indices(indices))
        result = _vector_attr(self.venv, method_name)(*method_args, **method_kwargs)
        return [result for _ in targets]

    def env_is_wrapped(
        self, wrapper_class: type[gymnasium.Wrapper], indices: VecEnvIndices = None
    ) -> list[bool]:
        """``False`` for each index: the native sub-envs carry no Gymnasium wrapper.

        (SB3's ``evaluate_policy`` asks this for ``Monitor``; wrap the adapter in SB3's
        ``VecMonitor`` instead.)
        """
        return [False for _ in self._get_indices(indices)]

    def _get_indices(self, indices: VecEnvIndices) -> Iterable[int]:
        """The requested sub-env indices, checked to be in range."""
        out = list(super()._get_indices(indices))
        for i in out:
            if not 0 <= int(i) < self.num_envs:
                raise IndexError(f"sub-env index {i} out of range for {self.num_envs} envs")
        return out


def make_sb3_vec_env(env_id: str, num_envs: int, **kwargs: Any) -> SB3VecEnv:
    """``gymnasium.make_vec(env_id, num_envs, ...)`` on the native vector env, as an SB3 VecEnv.

    Args:
        env_id: A swarmslam id, e.g. ``"swarmslam/LandmarkField-v0"``.
        num_envs: Number of sub-environments.
        **kwargs: Passed to ``gymnasium.make_vec`` (``max_episode_steps``, task parameters,
            ``reset_options``, ``flatten``, ...). ``autoreset_mode`` must be ``SAME_STEP`` if
            given.

    Returns:
        The adapter over a native vector env in ``SAME_STEP`` mode.
    """
    kwargs.setdefault("autoreset_mode", AutoresetMode.SAME_STEP)
    venv = gymnasium.make_vec(
        env_id, num_envs=num_envs, vectorization_mode="vector_entry_point", **kwargs
    )
    return SB3VecEnv(venv)


def _vector_attr(venv: VectorEnv, name: str) -> Any:
    """``venv.name``, else the same attribute of the env under Gymnasium vector wrappers."""
    env: Any = venv
    while True:
        try:
            return getattr(env, name)
        except AttributeError:
            inner = env.__dict__.get("env")
            if inner is None:
                raise
            env = inner


def _row(obs: Any, i: int) -> Any:
    """Sub-env ``i``'s observation of a batched ``Dict``, ``Tuple`` or array observation."""
    if isinstance(obs, dict):
        return {k: _row(v, i) for k, v in obs.items()}
    if isinstance(obs, tuple):
        return tuple(_row(v, i) for v in obs)
    return np.array(obs[i])


def _unbatch_infos(batch: dict[str, Any], n: int) -> list[dict[str, Any]]:
    """Gymnasium's batched vector info (values with ``_key`` masks) as one dict per sub-env.

    Scalars become Python scalars, as a single env reports them; nested dicts recurse.
    """
    out: list[dict[str, Any]] = [{} for _ in range(n)]
    for key, value in batch.items():
        if key.startswith("_") or key in ("final_obs", "final_info"):
            continue
        mask = batch.get(f"_{key}")
        if isinstance(value, dict):
            rows = _unbatch_infos(value, n)
            for i in range(n):
                if mask is None or mask[i]:
                    out[i][key] = rows[i]
            continue
        for i in range(n):
            if mask is None or mask[i]:
                item = value[i]
                out[i][key] = item.item() if isinstance(item, np.generic) else np.array(item)
    return out
