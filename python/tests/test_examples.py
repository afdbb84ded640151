"""The examples run (a few steps each), as CI would run them."""

from __future__ import annotations

import subprocess
import sys

import pytest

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


def test_train_ppo(tmp_path):
    # SB3 and torch are an optional extra that CI does not install.
    pytest.importorskip("stable_baselines3")
    out = run(
        str(EXAMPLES / "train_ppo.py"),
        *("--steps", "512", "--num-envs", "2", "--n-steps", "128", "--eval-every", "256"),
        *("--eval-episodes", "2", "--horizon", "40", "--out", str(tmp_path)),
    )
    assert "trained 512 env steps" in out
    rows = (tmp_path / "ppo_curve.csv").read_text().splitlines()
    assert rows[0].startswith("policy,env_steps,mean_return")
    policies = [r.split(",")[0] for r in rows[1:]]
    assert policies == ["ppo"] * 3 + ["random", "scripted"]  # at 0, 256 and 512 steps
    assert (tmp_path / "ppo_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_train_ppo_without_sb3_says_how_to_install_it():
    # sys.modules[name] = None makes `import name` fail, as if SB3 were not installed.
    code = (
        "import runpy, sys; sys.modules['stable_baselines3'] = None; "
        f"sys.argv = ['train_ppo.py']; runpy.run_path({str(EXAMPLES / 'train_ppo.py')!r}, "
        "run_name='__main__')"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert "pip install 'swarmslam[sb3]'" in done.stderr
