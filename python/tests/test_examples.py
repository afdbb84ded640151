"""The examples run (a few steps each), as CI would run them."""

from __future__ import annotations

import subprocess
import sys

from conftest import PYTHON_DIR, SMALL_FIELD

EXAMPLES = PYTHON_DIR / "examples"


def run(*args: str) -> str:
    done = subprocess.run(
        [sys.executable, *args], check=True, capture_output=True, text=True, timeout=120
    )
    return done.stdout


def test_random_agent(tmp_path):
    frame = tmp_path / "frame.npy"
    out = run(str(EXAMPLES / "random_agent.py"), "--steps", "15", "--render", str(frame))
    assert "episode 1: 15 steps" in out
    assert frame.stat().st_size > 0


def test_vector_env():
    out = run(str(EXAMPLES / "vector_env.py"), "--num-envs", "4", "--steps", "20")
    assert "80 env steps" in out


def test_sweep_example():
    out = run(
        str(EXAMPLES / "sweep.py"),
        str(SMALL_FIELD),
        "--trials",
        "1",
        "--grid",
        "estimators.1.particles=5,10",
    )
    assert out.count("position RMSE") == 2
