"""Python estimators in the loop: :class:`Estimator`, :class:`Estimate` and the id rules.

An estimator is any object with four methods (:class:`EstimatorProtocol`); subclassing
:class:`Estimator` is optional and gives the default ``id``. :func:`swarmslam.run_scenario` with
``estimators=[...]`` runs them beside the scenario's own estimators on the same frames::

    class MyFilter(swarmslam.Estimator):
        def reset(self, context):        # start of every trial
            self.pose = np.array(context.initial_pose)
        def predict(self, control, dt):  # every control step: control = (v, w)
            ...
        def update(self, frame):         # steps with a measurement (landmarks, lidar, methane)
            ...
        def estimate(self):              # the pose (x, y, theta), or an Estimate
            return self.pose

The fields of the context and the frame, with units, are in ``docs/python_estimators.md``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy.typing as npt

from swarmslam.errors import InvalidArgument

if TYPE_CHECKING:
    from swarmslam._swarmslam import Context, Frame

__all__ = ["Estimate", "Estimator", "EstimatorProtocol", "estimator_ids"]

_METHODS = ("reset", "predict", "update", "estimate")
_ID = re.compile(r"[A-Za-z0-9_.-]+")


@dataclass
class Estimate:
    """What ``estimate()`` may return instead of a bare pose.

    Attributes:
        pose: ``(x, y, theta)``, metres and radians.
        covariance: 3×3 covariance of ``(x, y, theta)``, or ``None`` (reported as zero).
        landmarks: The map, shape ``(k, 3)``, rows ``(id, x, y)`` (id ``-1`` when unknown;
            metres), or ``None``. Read once, at the end of each trial.
        landmark_covariances: Shape ``(k, 2, 2)``, m², or ``None`` (zero).
    """

    pose: npt.ArrayLike
    covariance: npt.ArrayLike | None = None
    landmarks: npt.ArrayLike | None = None
    landmark_covariances: npt.ArrayLike | None = None


@runtime_checkable
class EstimatorProtocol(Protocol):
    """The four methods the run calls (an ``id`` attribute is optional)."""

    def reset(self, context: Context) -> None:
        """Start a trial: ``context`` holds the initial pose, Δt, sensors and noise."""

    def predict(self, control: tuple[float, float], dt: float) -> None:
        """Every control step: the noisy control ``(v, w)`` held for ``dt`` seconds."""

    def update(self, frame: Frame) -> None:
        """After ``predict``, on steps that carry a measurement."""

    def estimate(self) -> Any:
        """The pose ``(x, y, theta)`` or an :class:`Estimate`."""


def _snake_case(name: str) -> str:
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", "_", name).lower()


class Estimator:
    """Optional base class of Python estimators; subclasses implement the four methods.

    ``id`` names the estimator's row in the summary and its ``<id>.tum`` files; it defaults to
    the class name in snake case (``MyEkf`` → ``my_ekf``) and may be assigned.
    """

    _id: str | None = None

    @property
    def id(self) -> str:
        """The estimator's id (default: the class name in snake case)."""
        return self._id or _snake_case(type(self).__name__)

    @id.setter
    def id(self, value: str) -> None:
        self._id = value

    def reset(self, context: Context) -> None:
        """Start a trial (called before the first step of every trial)."""
        raise NotImplementedError

    def predict(self, control: tuple[float, float], dt: float) -> None:
        """Propagate over one control step with the noisy control ``(v, w)``."""
        raise NotImplementedError

    def update(self, frame: Frame) -> None:
        """Correct with the step's measurements."""
        raise NotImplementedError

    def estimate(self) -> npt.ArrayLike | Estimate:
        """The current pose ``(x, y, theta)`` or an :class:`Estimate`."""
        raise NotImplementedError


def estimator_ids(estimators: list[Any]) -> list[tuple[str, Any]]:
    """``(id, estimator)`` pairs, checked: the four methods exist, ids are valid and unique.

    Raises:
        TypeError: an object lacks one of the methods or its id is not a str.
        swarmslam.InvalidArgument: an id is not usable in file names or is repeated (ids are
            also checked against the scenario's when the run starts).
    """
    pairs = []
    seen: set[str] = set()
    for est in estimators:
        missing = [m for m in _METHODS if not callable(getattr(est, m, None))]
        if missing:
            raise TypeError(
                f"{type(est).__name__} is not an estimator: it has no {', '.join(missing)} method"
            )
        ident = getattr(est, "id", None)
        if ident is None:
            ident = _snake_case(type(est).__name__)
        if not isinstance(ident, str):
            raise TypeError(f"{type(est).__name__}.id must be a str, got {type(ident).__name__}")
        if not _ID.fullmatch(ident):
            raise InvalidArgument(
                f"estimator id {ident!r} is not usable in file names: use letters, digits, _ - ."
            )
        if ident in seen:
            raise InvalidArgument(
                f"estimator id {ident!r} is used twice; give one of them another id"
            )
        seen.add(ident)
        pairs.append((ident, est))
    return pairs

