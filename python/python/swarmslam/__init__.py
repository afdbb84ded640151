"""swarmslam: physics-simulated SLAM and localisation testbed, as Gymnasium environments.

Importing the package registers its environments with Gymnasium (namespace ``swarmslam``)::

    import gymnasium
    import swarmslam  # noqa: F401  (registers the ids)

    env = gymnasium.make("swarmslam/LandmarkField-v0")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

    envs = gymnasium.make_vec(
        "swarmslam/LandmarkField-v0", num_envs=16, vectorization_mode="vector_entry_point"
    )

Episodes can be varied per reset (``env.reset(seed=1, options={"randomize": True})``, or for
every episode ``gymnasium.make(..., reset_options={"randomize": True})``; each task's docstring
lists its options under Starting State). ``clip_actions=True`` clips out-of-range actions.

Registered ids (:func:`registered_tasks` lists them with their documentation):

* ``swarmslam/PipelineDistrict-v0`` -- quadruped looking for a gas leak in a pipeline district;
* ``swarmslam/TransformerTank-v0`` -- sphere robot inspecting points inside a transformer tank;
* ``swarmslam/LandmarkField-v0`` -- waypoints in a Bailey-style landmark field, with an estimator;
* ``swarmslam/Scenario-v0`` -- any scenario file: ``gymnasium.make(..., scenario="path.toml")``;
* ``swarmslam/ActiveSLAM-v0`` -- map a landmark field with FastSLAM in the loop, rewarded from
  the filter's belief (``swarmslam/ActiveSLAMDistrict-v0``: the same in the pipeline district).

Batch experiments: :func:`run_scenario` (the CLI's ``swarmslam run``) and :func:`sweep` (a grid
of overrides, locally or on Ray). Data out: :func:`export` writes each trial's measurement log
(numpy ``.npz`` and ``log.json``), :func:`read_log` reads it and :func:`replay` runs estimators on
it instead of the simulator. Estimators in: subclass :class:`Estimator` and pass instances to
``run_scenario(path, estimators=[...])``. Errors: see :mod:`swarmslam.errors`.
"""

from __future__ import annotations

import gymnasium

from swarmslam import _swarmslam
from swarmslam._swarmslam import TaskInfo, registered_tasks
from swarmslam.envs import (
    ActiveSLAMDistrictEnv,
    ActiveSLAMEnv,
    LandmarkFieldEnv,
    PipelineDistrictEnv,
    ScenarioEnv,
    SwarmslamEnv,
    TransformerTankEnv,
)
from swarmslam.errors import (
    EstimatorFailed,
    InvalidAction,
    InvalidArgument,
    ResetNeeded,
    RunError,
    ScenarioError,
    ScenarioNotFoundError,
    SwarmslamError,
    WorkerDied,
)
from swarmslam.estimator import Estimate, Estimator, EstimatorProtocol
from swarmslam.log import Log, Trial, export, read_log, replay
from swarmslam.sweep import SweepPoint, run_scenario, sweep
from swarmslam.vector import (
    ActiveSLAMDistrictVectorEnv,
    ActiveSLAMVectorEnv,
    LandmarkFieldVectorEnv,
    PipelineDistrictVectorEnv,
    ScenarioVectorEnv,
    SwarmslamVectorEnv,
    TransformerTankVectorEnv,
)

__version__: str = _swarmslam.__version__

__all__ = [
    "ActiveSLAMDistrictEnv",
    "ActiveSLAMDistrictVectorEnv",
    "ActiveSLAMEnv",
    "ActiveSLAMVectorEnv",
    "Estimate",
    "Estimator",
    "EstimatorFailed",
    "EstimatorProtocol",
    "InvalidAction",
    "Log",
    "InvalidArgument",
    "LandmarkFieldEnv",
    "LandmarkFieldVectorEnv",
    "PipelineDistrictEnv",
    "PipelineDistrictVectorEnv",
    "ResetNeeded",
    "RunError",
    "ScenarioEnv",
    "ScenarioError",
    "ScenarioNotFoundError",
    "ScenarioVectorEnv",
    "SwarmslamEnv",
    "SwarmslamError",
    "SwarmslamVectorEnv",
    "SweepPoint",
    "TaskInfo",
    "Trial",
    "TransformerTankEnv",
    "TransformerTankVectorEnv",
    "WorkerDied",
    "__version__",
    "export",
    "register_envs",
    "read_log",
    "registered_tasks",
    "replay",
    "run_scenario",
    "sweep",
]


def register_envs() -> list[str]:
    """Register every native task with Gymnasium (idempotent; runs on ``import swarmslam``).

    Each id gets an ``entry_point`` (a :class:`SwarmslamEnv` subclass), a ``vector_entry_point``
    (a :class:`SwarmslamVectorEnv` subclass, so ``gymnasium.make_vec(...,
    vectorization_mode="vector_entry_point")`` steps all sub-environments natively), the
    task's ``max_episode_steps`` and its ``reward_threshold`` (the bonuses a completed episode
    earns at the default parameters; none for ``Scenario-v0``).

    Returns:
        The registered ids, in the native order.
    """
    from swarmslam import envs, vector

    ids = []
    for task in registered_tasks():
        name = task.id.split("/", 1)[-1]  # "LandmarkField-v0"
        stem = name.rsplit("-v", 1)[0]  # "LandmarkField"
        if hasattr(envs, f"{stem}Env") and hasattr(vector, f"{stem}VectorEnv"):
            entry, vector_entry, kwargs = f"{stem}Env", f"{stem}VectorEnv", {}
        else:  # a task this Python layer has no dedicated class for: the generic classes
            entry, vector_entry, kwargs = "SwarmslamEnv", "SwarmslamVectorEnv", {"task": name}
        if task.id not in gymnasium.registry:
            gymnasium.register(
                id=task.id,
                entry_point=f"swarmslam.envs:{entry}",
                vector_entry_point=f"swarmslam.vector:{vector_entry}",
                max_episode_steps=task.max_episode_steps or None,
                reward_threshold=task.reward_threshold,
                kwargs=kwargs,
            )
        ids.append(task.id)
    return ids


register_envs()
