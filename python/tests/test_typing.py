"""The type stubs of the native module match it (mypy.stubtest)."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("mypy") is None, reason="mypy is not installed"
)

#: mypy's cache lives in the venv, not in the source tree.
ENV = {**os.environ, "MYPY_CACHE_DIR": str(Path(sys.prefix) / ".mypy_cache")}


def test_stubs_match_the_native_module():
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "swarmslam._swarmslam"],
        capture_output=True,
        text=True,
        timeout=120,
        env=ENV,
    )
    assert done.returncode == 0, done.stdout + done.stderr
