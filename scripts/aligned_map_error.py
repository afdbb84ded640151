#!/usr/bin/env python3
"""Map error with and without the global drift, from the landmark CSVs of a `swarmslam run --out DIR`.

`landmark_rmse_m` compares each final map with the truth in the world frame, so it includes the
drift that no estimator anchored only at the start pose can observe: a map that is right in shape
but rotated and shifted as a whole scores as badly as a distorted one. This script reports both:

- raw: the RMSE over each trial's matched landmarks, as in `<id>_landmarks.csv` (`error_m`);
- aligned: the same after the rigid 2-D transform (rotation and translation, no scale) that best
  fits the estimates onto their true landmarks (least squares, Kabsch/Umeyama), i.e. the map's
  shape error alone;

per trial and as the mean over trials, and for every estimator pair the mean paired difference with
its standard error (the trials share their noise, so paired differences are the fair comparison).

Usage: scripts/aligned_map_error.py RUN_DIR   (needs numpy)
"""

from __future__ import annotations

import sys
from itertools import combinations
from pathlib import Path

import numpy as np


def rigid_fit_rmse(estimate: np.ndarray, truth: np.ndarray) -> float:
    """RMSE of `estimate` (n × 2) after the least-squares rotation + translation onto `truth`."""
    me, mt = estimate.mean(axis=0), truth.mean(axis=0)
    u, _, vt = np.linalg.svd((estimate - me).T @ (truth - mt))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rotation = vt.T @ np.diag([1.0, d]) @ u.T
    fitted = (estimate - me) @ rotation.T + mt
    return float(np.sqrt(np.mean(np.sum((fitted - truth) ** 2, axis=1))))


def trial_errors(path: Path) -> tuple[float, float]:
    """(raw, aligned) RMSE of one `<id>_landmarks.csv`, over its matched rows."""
    rows = np.genfromtxt(path, delimiter=",", names=True, ndmin=1)
    matched = ~np.isnan(rows["truth_x"])
    est = np.c_[rows["x"], rows["y"]][matched]
    truth = np.c_[rows["truth_x"], rows["truth_y"]][matched]
    raw = float(np.sqrt(np.mean(np.sum((est - truth) ** 2, axis=1))))
    return raw, rigid_fit_rmse(est, truth) if len(est) >= 2 else float("nan")


def main(run_dir: Path) -> None:
    trials = sorted(p for p in run_dir.glob("trial-*") if p.is_dir())
    ids = sorted({p.name.removesuffix("_landmarks.csv") for t in trials for p in t.glob("*_landmarks.csv")})
    if not ids:
        sys.exit(f"{run_dir}: no trial-*/<id>_landmarks.csv (run with --out and an estimator that maps)")
    errors = {}
    for est in ids:
        files = [t / f"{est}_landmarks.csv" for t in trials]
        errors[est] = np.array([trial_errors(f) for f in files if f.is_file()])
        raw, aligned = errors[est][:, 0], errors[est][:, 1]
        print(f"{est:<20} raw {raw.mean():.3f} m   aligned {aligned.mean():.3f} m   ({len(raw)} trials)")
        print(f"{'':<20} per trial raw     {np.array2string(raw, precision=3)}")
        print(f"{'':<20} per trial aligned {np.array2string(aligned, precision=3)}")
    for a, b in combinations(ids, 2):
        if len(errors[a]) != len(errors[b]) or len(errors[a]) < 2:
            continue
        for k, name in ((0, "raw"), (1, "aligned")):
            diff = errors[b][:, k] - errors[a][:, k]
            se = diff.std(ddof=1) / np.sqrt(len(diff))
            print(f"{b} − {a}, {name}: {diff.mean():+.4f} ± {se:.4f} m (mean paired difference ± s.e.)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(Path(sys.argv[1]))
