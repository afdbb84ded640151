#!/usr/bin/env python3
"""Record tests/golden/<scenario>.sha256 from any build of the swarmslam CLI.

    scripts/golden_record.py PATH/TO/swarmslam [SCENARIO ...]

Runs every scenario of tests/golden.rs's list (or the ones named) with that list's trial count and
time limit, and writes the hashes the test compares against, with the test's own rule for
summary.json (the "time_per_step_us" blocks cut out line by line). Used to record the hashes of an
older commit's build before a refactor; `SWARMSLAM_BLESS=1 cargo nextest run -p swarmslam --test
golden` records them from the current build.
"""
import concurrent.futures
import hashlib
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def golden_list():
    text = (ROOT / "tests" / "golden.rs").read_text()
    return [(m[0], m[1], m[2]) for m in re.findall(r"^\s*\((\w+), (\d+), ([0-9.]+)\),$", text, re.M)]


def summary_without_timings(text):
    kept, skipping = [], None
    for line in text.split("\n"):
        indent = len(line) - len(line.lstrip())
        if skipping is not None:
            if indent == skipping and line.lstrip().startswith("}"):
                skipping = None
            continue
        if line.lstrip().startswith('"time_per_step_us"'):
            if line.rstrip().endswith("{"):
                skipping = indent
            continue
        kept.append(line)
    return "\n".join(kept)


def record(binary, name, trials, max_time):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "run"
        subprocess.run(
            [binary, "run", str(ROOT / "scenarios" / f"{name}.toml"), "--trials", trials,
             "--max-time", max_time, "--out", str(out), "--quiet"],
            check=True, capture_output=True)
        sha = lambda b: hashlib.sha256(b).hexdigest()
        hashes = {
            "summary.json": sha(summary_without_timings((out / "summary.json").read_text()).encode()),
            "errors.csv": sha((out / "errors.csv").read_bytes()),
        }
        for tum in sorted(out.glob("*/*.tum")):
            hashes[str(tum.relative_to(out))] = sha(tum.read_bytes())
    lines = "".join(f"{h}  {f}\n" for f, h in sorted(hashes.items()))
    (ROOT / "tests" / "golden" / f"{name}.sha256").write_text(lines)
    return name


def main():
    binary = sys.argv[1]
    wanted = set(sys.argv[2:])
    (ROOT / "tests" / "golden").mkdir(exist_ok=True)
    jobs = [j for j in golden_list() if not wanted or j[0] in wanted]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        for name in pool.map(lambda j: record(binary, *j), jobs):
            print("recorded", name)


if __name__ == "__main__":
    main()
