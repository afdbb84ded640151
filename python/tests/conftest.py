"""Shared fixtures of the swarmslam Python tests."""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import gymnasium
import pytest

import swarmslam

TESTS = Path(__file__).resolve().parent
PYTHON_DIR = TESTS.parent
REPO = PYTHON_DIR.parent
SMALL_FIELD = TESTS / "data" / "small_field.toml"

#: Every id the package registers, from the native registry.
TASK_IDS = [t.id for t in swarmslam.registered_tasks()]


@pytest.fixture(params=TASK_IDS)
def task_id(request: pytest.FixtureRequest) -> str:
    return request.param


@pytest.fixture
def small_field() -> Path:
    return SMALL_FIELD


@pytest.fixture
def swarmslam_bin() -> Path:
    """The CLI binary built by cargo (scripts/test.sh exports SWARMSLAM_BIN)."""
    value = os.environ.get("SWARMSLAM_BIN")
    if not value:
        pytest.skip("SWARMSLAM_BIN is not set (scripts/test.sh sets it to the debug CLI the Rust tests built)")
    path = Path(value)
    if not path.is_file():
        pytest.fail(f"SWARMSLAM_BIN={value} does not exist")
    return path


def make_raw(task: str, **kwargs):
    """``gymnasium.make(task, **kwargs).unwrapped`` without any warning escaping."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return gymnasium.make(task, **kwargs).unwrapped
