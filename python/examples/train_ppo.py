"""Stable-Baselines3 PPO on swarmslam/LandmarkField-v0 through the native vector env.

    pip install 'swarmslam[sb3]'   # stable-baselines3, torch (see python/README.md for CPU-only)
    python examples/train_ppo.py --steps 500000 --num-envs 8 --seed 0 --out ppo_out

Trains PPO (``MultiInputPolicy``) on the Dict observation through :mod:`swarmslam.sb3` (every
sub-env stepped in one native call) and evaluates, every ``--eval-every`` environment steps, the
deterministic policy on the same fixed episode seeds as two baselines: uniformly random actions
and a scripted controller that steers the estimated pose towards the next unreached waypoint at
full speed. Writes ``<out>/ppo_curve.csv`` (one row per evaluation: environment steps, mean and
standard deviation of the undiscounted eval return, success rate, wall time; then one row per
baseline) and ``<out>/ppo_curve.png`` (return against environment steps, the baselines as
horizontal lines).

The observation fields have very different scales (metres, radians, covariances), so PPO sees
them through SB3's ``VecNormalize`` (running mean and variance, also for the reward); the
evaluation uses the training statistics frozen and reports the raw task reward.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

import numpy as np

import swarmslam  # noqa: F401  (registers the swarmslam/* ids)

TASK = "swarmslam/LandmarkField-v0"


def scripted_policy(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Full speed, steering the estimated heading towards the first unreached waypoint."""
    pose, targets = obs["estimate_pose"], obs["targets"]
    actions = np.zeros((pose.shape[0], 2), dtype=np.float32)
    for i in range(pose.shape[0]):
        left = np.flatnonzero(targets[i, :, 2] < 0.5)
        if left.size == 0:
            continue
        tx, ty = targets[i, left[0], :2]
        error = np.arctan2(ty - pose[i, 1], tx - pose[i, 0]) - pose[i, 2]
        error = (error + np.pi) % (2 * np.pi) - np.pi
        actions[i] = (1.0, np.clip(error / np.radians(30.0), -1.0, 1.0))
    return actions


def evaluate(policy, venv, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """One episode per sub-env of ``venv`` from seeds ``seed + i``: (returns, successes)."""
    venv.seed(seed)
    obs = venv.reset()
    n = venv.num_envs
    returns, finished, success = np.zeros(n), np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
    while not finished.all():
        obs, rewards, dones, infos = venv.step(policy(obs))
        returns += np.where(finished, 0.0, rewards)
        for i in np.flatnonzero(dones & ~finished):
            success[i] = infos[i]["success"]
        finished |= dones
    return returns, success


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=500_000, help="environment steps to train")
    parser.add_argument("--num-envs", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("ppo_out"))
    parser.add_argument("--eval-every", type=int, default=25_000, help="environment steps")
    parser.add_argument("--eval-episodes", type=int, default=16)
    parser.add_argument("--eval-seed", type=int, default=10_000, help="eval episode i: seed + i")
    parser.add_argument("--horizon", type=int, default=600, help="max_episode_steps")
    parser.add_argument("--n-steps", type=int, default=256, help="PPO rollout per sub-env")
    parser.add_argument("--gamma", type=float, default=0.99, help="PPO discount")
    parser.add_argument("--ent-coef", type=float, default=0.0, help="PPO entropy bonus")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args()

    try:
        import matplotlib  # noqa: F401  (the plot at the end; fail before training, not after)
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

        from swarmslam.sb3 import make_sb3_vec_env
    except ImportError as err:
        print(
            f"train_ppo.py needs Stable-Baselines3, torch and matplotlib ({err}): "
            "pip install 'swarmslam[sb3]'",
            file=sys.stderr,
        )
        return 2

    torch.set_num_threads(args.threads)
    args.out.mkdir(parents=True, exist_ok=True)
    make = {"max_episode_steps": args.horizon}
    eval_env = make_sb3_vec_env(TASK, args.eval_episodes, **make)
    train_env = VecNormalize(
        VecMonitor(make_sb3_vec_env(TASK, args.num_envs, **make)), gamma=args.gamma
    )
    train_env.seed(args.seed)

    rng = np.random.default_rng(args.seed)
    baselines = {
        "random": lambda obs: rng.uniform(-1, 1, (args.eval_episodes, 2)).astype(np.float32),
        "scripted": scripted_policy,
    }
    base_rows = []
    for name, policy in baselines.items():
        returns, success = evaluate(policy, eval_env, args.eval_seed)
        base_rows.append((name, returns.mean(), returns.std(), success.mean()))
        print(
            f"{name:>8}: return {returns.mean():7.3f} ± {returns.std():.3f}, "
            f"success {success.mean():.2f}",
            flush=True,
        )

    model = PPO(
        "MultiInputPolicy",
        train_env,
        n_steps=args.n_steps,
        batch_size=256,
        n_epochs=10,
        learning_rate=3e-4,
        gamma=args.gamma,
        gae_lambda=0.95,
        ent_coef=args.ent_coef,
        seed=args.seed,
        device="cpu",
        verbose=0,
    )

    curve: list[tuple[int, float, float, float, float]] = []
    start = time.perf_counter()
    eval_seconds = 0.0

    def ppo_policy(obs):
        action, _ = model.predict(train_env.normalize_obs(obs), deterministic=True)
        return action

    def record() -> None:
        nonlocal eval_seconds
        t0 = time.perf_counter()
        returns, success = evaluate(ppo_policy, eval_env, args.eval_seed)
        eval_seconds += time.perf_counter() - t0
        wall = time.perf_counter() - start
        curve.append((model.num_timesteps, returns.mean(), returns.std(), success.mean(), wall))
        print(
            f"{model.num_timesteps:>9} steps  return {returns.mean():7.3f} ± "
            f"{returns.std():.3f}  success {success.mean():.2f}  {wall:6.0f} s",
            flush=True,
        )

    class Evaluate(BaseCallback):
        """Evaluates the policy every ``--eval-every`` environment steps."""

        def __init__(self) -> None:
            super().__init__()
            self.next_eval = args.eval_every

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_eval:
                self.next_eval += args.eval_every
                record()
            return True

    record()
    model.learn(total_timesteps=args.steps, callback=Evaluate())
    if curve[-1][0] != model.num_timesteps:
        record()
    total = time.perf_counter() - start
    print(
        f"trained {model.num_timesteps} env steps in {total:.0f} s wall "
        f"({total - eval_seconds:.0f} s without the evaluations), torch {torch.__version__}"
    )

    csv_path = args.out / "ppo_curve.csv"
    with csv_path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["policy", "env_steps", "mean_return", "std_return", "success_rate", "wall_s"])
        for steps, mean, std, succ, wall in curve:
            w.writerow(["ppo", steps, f"{mean:.4f}", f"{std:.4f}", f"{succ:.3f}", f"{wall:.1f}"])
        for name, mean, std, succ in base_rows:
            w.writerow([name, "", f"{mean:.4f}", f"{std:.4f}", f"{succ:.3f}", ""])
    png_path = args.out / "ppo_curve.png"
    plot(curve, base_rows, png_path, args)
    model.save(args.out / "ppo_model.zip")
    train_env.save(str(args.out / "vecnormalize.pkl"))
    print(f"wrote {csv_path} and {png_path}")
    train_env.close()
    eval_env.close()
    return 0


def plot(curve, base_rows, path: Path, args) -> None:
    """Mean eval return against environment steps, the baselines as horizontal lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = np.array([c[0] for c in curve])
    mean = np.array([c[1] for c in curve])
    std = np.array([c[2] for c in curve])
    fig, ax = plt.subplots(figsize=(6.4, 3.8), dpi=100)
    ax.plot(steps, mean, marker="o", markersize=3, color="tab:blue", label="PPO (deterministic)")
    ax.fill_between(steps, mean - std, mean + std, color="tab:blue", alpha=0.15, lw=0)
    colours = {"random": "tab:red", "scripted": "tab:green"}
    for name, value, _, succ in base_rows:
        ax.axhline(
            value,
            ls="--",
            color=colours.get(name, "grey"),
            label=f"{name} ({value:.1f}, success {succ:.0%})",
        )
    ax.set_xlabel("environment steps")
    ax.set_ylabel(f"mean return ({args.eval_episodes} fixed seeds)")
    ax.set_title(f"PPO on {TASK.split('/')[1]}, {args.num_envs} envs, horizon {args.horizon}")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
