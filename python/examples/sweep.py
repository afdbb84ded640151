"""A parameter sweep: every combination of scenario overrides, on this machine or on Ray.

    python examples/sweep.py scenarios/bailey_example.toml --trials 4 \\
        --grid sensors.landmarks.sigma_r=0.1,0.3 --grid timing.max_time=60
    python examples/sweep.py ... --backend ray     # one Ray task per (point, trial)

Prints the pooled position RMSE of every estimator at every grid point. Both backends give the
same numbers for the same seed.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import swarmslam

REPO = Path(__file__).resolve().parents[2]


def parse_grid(items: list[str]) -> dict[str, list[object]]:
    """``key=v1,v2`` items → ``{key: [v1, v2]}`` (values parsed as JSON when they can be)."""
    grid = {}
    for item in items:
        key, _, values = item.partition("=")
        parsed = []
        for v in values.split(","):
            try:
                parsed.append(json.loads(v))
            except json.JSONDecodeError:
                parsed.append(v)
        grid[key] = parsed
    return grid


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=REPO / "scenarios" / "bailey_example.toml")
    parser.add_argument("--grid", action="append", metavar="KEY=V1,V2,...")
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--backend", choices=["local", "ray"], default="local")
    args = parser.parse_args()

    grid = parse_grid(args.grid or ["sensors.landmarks.sigma_r=0.1,0.3", "timing.max_time=60"])
    points = swarmslam.sweep(
        args.scenario, grid, trials=args.trials, seed=args.seed, backend=args.backend
    )
    for point in points:
        setting = ", ".join(f"{k}={v}" for k, v in point.overrides.items())
        if point.summary is None:
            print(f"{setting}: failed: {point.error}")
            continue
        rmse = {
            est: f"{m['position_rmse_m']['pooled']:.3f} m"
            for est, m in point.summary["estimators"].items()
        }
        print(f"{setting}: position RMSE {rmse}")


if __name__ == "__main__":
    main()
