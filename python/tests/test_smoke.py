"""Import surface, version, exception tree and Gymnasium registration."""

from __future__ import annotations

import gymnasium
import gymnasium.error
import pytest

import swarmslam
from swarmslam import errors

HEADINGS = [
    "Description",
    "Action Space",
    "Observation Space",
    "Rewards",
    "Starting State",
    "Episode End",
    "Arguments",
    "Version History",
]


def test_version_matches_the_crate():
    assert swarmslam.__version__ == swarmslam._swarmslam.__version__
    assert swarmslam.__version__.count(".") == 2


@pytest.mark.parametrize(
    ("cls", "bases"),
    [
        (errors.ScenarioError, (errors.SwarmslamError, ValueError)),
        (errors.ScenarioNotFoundError, (errors.ScenarioError, FileNotFoundError, OSError)),
        (errors.InvalidAction, (errors.SwarmslamError, ValueError)),
        (errors.InvalidArgument, (errors.SwarmslamError, ValueError)),
        (errors.ResetNeeded, (errors.SwarmslamError, gymnasium.error.ResetNeeded)),
        (errors.RunError, (errors.SwarmslamError,)),
        (errors.WorkerDied, (errors.RunError, errors.SwarmslamError)),
    ],
)
def test_exception_tree(cls, bases):
    for base in bases:
        assert issubclass(cls, base), (cls, base)
    assert getattr(swarmslam, cls.__name__) is cls


def test_not_found_error_carries_errno_and_filename():
    e = errors.ScenarioNotFoundError(2, "No such file or directory", "x.toml")
    assert e.errno == 2 and e.filename == "x.toml"
    assert "x.toml" in str(e)


def test_the_six_tasks_are_registered_with_both_entry_points():
    ids = swarmslam.register_envs()  # idempotent
    assert ids == [t.id for t in swarmslam.registered_tasks()]
    assert set(ids) == {
        "swarmslam/PipelineDistrict-v0",
        "swarmslam/TransformerTank-v0",
        "swarmslam/LandmarkField-v0",
        "swarmslam/Scenario-v0",
        "swarmslam/ActiveSLAM-v0",
        "swarmslam/ActiveSLAMDistrict-v0",
    }
    for task in swarmslam.registered_tasks():
        spec = gymnasium.spec(task.id)
        assert spec.namespace == "swarmslam"
        assert spec.max_episode_steps == task.max_episode_steps > 0
        assert spec.entry_point.startswith("swarmslam.envs:")
        assert spec.vector_entry_point.startswith("swarmslam.vector:")


def test_every_task_class_carries_the_gymnasium_docstring(task_id):
    env = gymnasium.make(task_id).unwrapped
    doc = type(env).__doc__
    at = 0
    for heading in HEADINGS:
        i = doc.find(heading, at)
        assert i >= 0, f"{task_id}: heading {heading!r} missing or out of order"
        at = i
    info = next(t for t in swarmslam.registered_tasks() if t.id == task_id)
    assert doc == info.doc
