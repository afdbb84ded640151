#!/usr/bin/env python3
"""Per-trial localisation figures of a `swarmslam run` output folder, from its errors.csv and
summary.json (standard library only).

For each estimator (or those named with --estimators) and each trial it prints:
- the mean position error before the kidnap (or over the whole run without --kidnap);
- the time at which the estimate first converged: error below --threshold metres (default 1)
  for --scans consecutive evaluation steps (default 5);
- with --kidnap T, how long after T the estimate took to recover by the same rule ("never"
  if it did not within the run);
- the NEES median of the run and each trial's mean NEES, from summary.json.

    python3 scripts/localisation_targets.py runs/amcl_building_loop --kidnap 90
"""

import argparse
import csv
import json
import sys
from collections import defaultdict
from pathlib import Path


def converged_at(rows, threshold, scans):
    """The first time from which `scans` consecutive errors are below `threshold`, or None."""
    run = 0
    for k, (t, e) in enumerate(rows):
        run = run + 1 if e < threshold else 0
        if run == scans:
            return rows[k - scans + 1][0]
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--kidnap", type=float, default=None, help="kidnap time, seconds")
    ap.add_argument("--threshold", type=float, default=1.0)
    ap.add_argument("--scans", type=int, default=5)
    ap.add_argument("--estimators", default=None, help="comma-separated ids (default: all)")
    a = ap.parse_args()
    errors = a.run_dir / "errors.csv"
    if not errors.is_file():
        sys.exit(f"{errors}: not found (is {a.run_dir} the output folder of `swarmslam run`?)")
    series = defaultdict(list)
    with errors.open() as f:
        for r in csv.DictReader(f):
            series[(r["estimator"], int(r["trial"]))].append((float(r["t"]), float(r["position_error_m"])))
    summary = json.loads((a.run_dir / "summary.json").read_text())
    nees = {i: e.get("nees") for i, e in summary.get("estimators", {}).items()}
    ids = sorted({k[0] for k in series}, key=lambda i: list(nees).index(i) if i in nees else 0)
    if a.estimators:
        ids = [i for i in ids if i in a.estimators.split(",")]
    print(f"{'estimator':<14} {'trial':>5} {'mean err':>9} {'converged':>10} {'recovered':>10} {'trial NEES':>10}")
    for i in ids:
        per_trial = (nees.get(i) or {}).get("per_trial", [])
        trials = sorted(m for (e, m) in series if e == i)
        for m in trials:
            rows = series[(i, m)]
            before = [e for t, e in rows if a.kidnap is None or t < a.kidnap]
            mean = sum(before) / len(before) if before else float("nan")
            conv = converged_at(rows, a.threshold, a.scans)
            rec = "-"
            if a.kidnap is not None:
                after = [(t, e) for t, e in rows if t >= a.kidnap]
                r = converged_at(after, a.threshold, a.scans)
                rec = "never" if r is None else f"{r - a.kidnap:.1f} s"
            n = per_trial[m] if m < len(per_trial) and per_trial[m] is not None else float("nan")
            conv_s = "never" if conv is None else f"{conv:.1f} s"
            print(f"{i:<14} {m:>5} {mean:>8.3f}m {conv_s:>10} {rec:>10} {n:>10.2f}")
        med = (nees.get(i) or {}).get("median")
        if med is not None:
            print(f"{i:<14} {'all':>5} {'':>9} {'':>10} {'':>10} median {med:.2f}")


if __name__ == "__main__":
    main()
