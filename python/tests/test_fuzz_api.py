"""Hypothesis throws random arrays, dtypes, shapes and keyword arguments at ``make``, ``reset``,
``step`` and ``make_vec``: every failure must be one of the documented exceptions
(``swarmslam.errors``: a ``SwarmslamError``, or the built-in ``TypeError`` / ``ValueError`` for
argument types and shapes; Gymnasium's own errors for its wrappers), never a crash or a Rust
panic (pyo3's ``PanicException`` is no ``Exception``, so it would fail the test).

A fixed, derandomised run of 60 examples per test (each builds an env: about a second each in the
debug build); ``SWARMSLAM_HYPOTHESIS_EXAMPLES`` raises the count for a longer campaign.
"""

from __future__ import annotations

import os
import warnings

import gymnasium
import gymnasium.error
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import swarmslam

TASKS = [
    "swarmslam/LandmarkField-v0",
    "swarmslam/PipelineDistrict-v0",
    "swarmslam/TransformerTank-v0",
]
DOCUMENTED = (swarmslam.SwarmslamError, TypeError, ValueError, gymnasium.error.Error)
EXAMPLES = int(os.environ.get("SWARMSLAM_HYPOTHESIS_EXAMPLES", "60"))
FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, 1, -1, 1e300, -1e-300, float("nan")]),
)
scalars = st.one_of(numbers, st.booleans(), st.text(max_size=8), st.none())
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)
    ),
    max_leaves=8,
)
keys = st.one_of(
    st.sampled_from(
        [
            "sensors.lidar.beams",
            "sensors.landmarks.max_range",
            "estimators.0.particles",
            "estimators[0].particles",
            "timing.dt_controls",
            "robot.kind",
            "trials",
            "seed",
        ]
    ),
    st.text(max_size=20),
)
kwargs = st.fixed_dictionaries(
    {},
    optional={
        "overrides": st.one_of(st.dictionaries(keys, values, max_size=2), values),
        "estimator": st.one_of(st.sampled_from(["none", "ekf_slam", "fastslam1"]), values),
        "params": st.one_of(st.dictionaries(st.text(max_size=20), numbers, max_size=2), values),
        "flatten": st.one_of(st.booleans(), values),
        # Strings only: gymnasium.make itself calls str methods on it before the env exists.
        "render_mode": st.one_of(st.sampled_from([None, "rgb_array"]), st.text(max_size=8)),
        "render_size": st.one_of(st.tuples(st.integers(-2, 64), st.integers(-2, 64)), values),
        "max_episode_steps": st.one_of(st.integers(-3, 2**40), values),
    },
)
dtypes = st.one_of(
    hnp.floating_dtypes(),
    hnp.integer_dtypes(),
    hnp.boolean_dtypes(),
    hnp.complex_number_dtypes(),
    hnp.unsigned_integer_dtypes(),
)
arrays = hnp.arrays(dtypes, hnp.array_shapes(min_dims=0, max_dims=3, max_side=3))
actions = st.one_of(
    arrays,
    hnp.arrays(np.float64, (2,), elements=st.floats(-1.0, 1.0)),
    st.lists(numbers, max_size=3),
    values,
)
seeds = st.one_of(st.none(), st.integers(-(2**70), 2**70), st.floats(), st.text(max_size=4))


def quiet_make(task, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return gymnasium.make(task, **kw)


@FUZZ
@given(task=st.sampled_from(TASKS), kw=kwargs, seed=seeds, steps=st.lists(actions, max_size=6))
def test_make_reset_step_raise_only_documented_errors(task, kw, seed, steps):
    try:
        env = quiet_make(task, **kw)
    except DOCUMENTED:
        return
    try:
        try:
            env.reset(seed=seed)
        except DOCUMENTED:
            try:
                env.reset(seed=0)
            except DOCUMENTED:
                return  # e.g. a render mode Gymnasium cannot serve
        for a in steps:
            try:
                _, reward, terminated, truncated, _ = env.step(a)
            except DOCUMENTED:
                continue
            assert np.isfinite(reward)
            if terminated or truncated:
                env.reset()
    finally:
        env.close()


@FUZZ
@given(
    num_envs=st.one_of(st.integers(-2, 4), values),
    kw=kwargs,
    seed=seeds,
    batch=st.lists(
        st.one_of(arrays, hnp.arrays(np.float64, st.sampled_from([(1, 2), (2, 2), (3, 2)]))),
        max_size=4,
    ),
)
def test_make_vec_raises_only_documented_errors(num_envs, kw, seed, batch):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            envs = gymnasium.make_vec(
                "swarmslam/LandmarkField-v0",
                num_envs=num_envs,
                vectorization_mode="vector_entry_point",
                **kw,
            )
    except DOCUMENTED:
        return
    try:
        try:
            envs.reset(seed=seed)
        except DOCUMENTED:
            try:
                envs.reset(seed=0)
            except DOCUMENTED:
                return
        for a in batch:
            try:
                envs.step(a)
            except DOCUMENTED:
                continue
    finally:
        envs.close()
